#pragma once
// Results files of the experiment layer. A TextFile is opened or an error naming it, written, and closed
// by close(), which throws if anything written was lost (a full disk), so that a report is
// never moved into place with a short file in it.
//
// Every CSV freefloat writes has one dialect (docs/properties.md): a header of `name[unit]`
// (units in SI, spaces as dots: `kg.m^2/s`), the time column first as `time[s]`, commas, no
// negative zero.
#include <array>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

namespace freefloat::experiment_detail {

/// ",key[unit]" for each metric: the CSV header columns of the campaigns' per-set tables.
template <std::size_t N>
std::string unitColumns(const std::array<const char*, N>& keys, const std::array<const char*, N>& units) {
  std::string out;
  for (std::size_t k = 0; k < N; ++k) out += std::string(",") + keys[k] + "[" + units[k] + "]";
  return out;
}

/// x in scientific notation with `digits` after the point, as the reports' tables print it
/// (+ 0.0: no "-0").
inline std::string scientific(double x, int digits) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(digits) << x + 0.0;
  return out.str();
}

class TextFile {
 public:
  explicit TextFile(const std::filesystem::path& path) : path_(path), out_(path) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
  }
  template <class T>
  TextFile& operator<<(const T& x) {
    out_ << x;
    return *this;
  }
  /// x + 0 is x, but −0 becomes 0: no "-0" in a table or a CSV.
  TextFile& operator<<(double x) {
    out_ << x + 0.0;
    return *this;
  }
  /// Closes the file; throws if anything written to it was lost.
  void close() {
    out_.close();
    if (!out_) throw std::runtime_error("cannot write " + path_.string());
  }
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

/// Moves a finished report from `partial` to `dir`, replacing the old one whole: `dir` holds
/// either the previous report or the new one, never a mix.
inline void replaceDirectory(const std::filesystem::path& partial, const std::filesystem::path& dir) {
  const std::filesystem::path old = dir.string() + ".old";
  std::filesystem::remove_all(old);
  if (std::filesystem::exists(dir)) std::filesystem::rename(dir, old);
  std::filesystem::rename(partial, dir);
  std::filesystem::remove_all(old);
}

}  // namespace freefloat::experiment_detail
