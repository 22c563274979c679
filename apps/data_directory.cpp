#include "data_directory.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>

// The data folder relative to the folder of the installed executable: from GNUInstallDirs'
// BINDIR to DATADIR/freefloat (apps/CMakeLists.txt), so it holds for any install prefix.
#ifndef FREEFLOAT_DATA_FROM_BINDIR
#define FREEFLOAT_DATA_FROM_BINDIR "../share/freefloat"
#endif

namespace freefloat::apps {

namespace {

namespace fs = std::filesystem;

bool isDirectory(const fs::path& path) {
  std::error_code error;
  return fs::is_directory(path, error);
}

bool isIdentifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
}

// Whether `text` (a CMakeLists.txt) calls project(freefloat ...); CMake's command names are
// case-insensitive.
bool declaresFreefloatProject(const std::string& text) {
  std::string lower(text.size(), ' ');
  for (std::size_t i = 0; i < text.size(); ++i)
    lower[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
  const auto skipSpace = [&](std::size_t i) {
    while (i < lower.size() && std::isspace(static_cast<unsigned char>(lower[i])) != 0) ++i;
    return i;
  };
  for (std::size_t at = lower.find("project"); at != std::string::npos; at = lower.find("project", at + 1)) {
    if (at > 0 && isIdentifierChar(lower[at - 1])) continue;
    std::size_t i = skipSpace(at + 7);
    if (i >= lower.size() || lower[i] != '(') continue;
    i = skipSpace(i + 1);
    std::size_t end = i;
    while (end < text.size() && isIdentifierChar(text[end])) ++end;
    if (text.compare(i, end - i, "freefloat") == 0) return true;
  }
  return false;
}

bool isSourceTree(const fs::path& dir) {
  if (!isDirectory(dir / "experiments") || !isDirectory(dir / "models")) return false;
  std::ifstream in(dir / "CMakeLists.txt");
  if (!in) return false;
  return declaresFreefloatProject(std::string(std::istreambuf_iterator<char>(in), {}));
}

}  // namespace

fs::path executablePath() {
  std::error_code error;
  fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("/proc/self/exe: " + error.message());
  return exe;
}

fs::path dataDirectory() {
  if (const char* env = std::getenv("FREEFLOAT_DATA_DIR"); env != nullptr && *env != '\0') {
    fs::path dir = fs::absolute(env);
    if (!isDirectory(dir))
      throw std::runtime_error("FREEFLOAT_DATA_DIR=" + std::string(env) +
                               " is not a directory; expected the folder holding models/, scenarios/ "
                               "and experiments/ (PREFIX/share/freefloat, or the source tree)");
    return dir;
  }
  fs::path exe;
  try {
    exe = executablePath();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("cannot find the shipped models/, scenarios/ and experiments/: ") +
                             e.what() + "; set FREEFLOAT_DATA_DIR to the folder that holds them");
  }
  const fs::path bin = exe.parent_path();
  fs::path installed = (bin / FREEFLOAT_DATA_FROM_BINDIR).lexically_normal();
  if (isDirectory(installed)) return installed;
  for (fs::path dir = bin; !dir.empty(); dir = dir.parent_path()) {
    if (isSourceTree(dir)) return dir;
    if (dir == dir.root_path()) break;
  }
  throw std::runtime_error("cannot find the shipped models/, scenarios/ and experiments/: looked for " +
                           installed.string() + " (an installed freefloat), then in " + bin.string() +
                           " and each folder above it for a freefloat source tree (experiments/, models/ "
                           "and the CMakeLists.txt of project freefloat); set FREEFLOAT_DATA_DIR to the "
                           "folder that holds them");
}

}  // namespace freefloat::apps
