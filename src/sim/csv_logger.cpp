#include "freefloat/sim/csv_logger.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>
#include <utility>

namespace freefloat {
namespace {

std::string errnoText(int error) { return std::generic_category().message(error); }

}  // namespace

std::vector<Property> csvColumns(const PropertyTree& tree, std::span<const std::string_view> patterns) {
  if (patterns.empty()) throw LogError("CSV log: no patterns, so nothing to log");
  std::vector<Property> columns;
  std::vector<bool> taken(tree.size(), false);
  for (std::string_view pattern : patterns) {
    const std::vector<Property> matched = tree.match(pattern);
    if (matched.empty()) {
      std::string groups;
      for (const std::string& g : tree.topLevelNames()) groups += (groups.empty() ? "" : ", ") + g;
      throw LogError("CSV log: pattern '" + std::string(pattern) + "' matches no property (the tree holds: " +
                     (groups.empty() ? "none, the tree is empty" : groups) + ")");
    }
    for (Property p : matched)
      // The first column is the time already (time[s]): a /time property is not repeated.
      if (!taken[p.index] && tree.path(p) != "/time") {
        taken[p.index] = true;
        columns.push_back(p);
      }
  }
  return columns;
}

char* formatCsvRow(char* out, char* end, double t, std::span<const double> values) {
  const auto put = [&](double x, char separator) {
    out = std::to_chars(out, end, x + 0.0).ptr;  // shortest text that strtod reads back to x; −0 as 0
    *out++ = separator;
  };
  put(t, values.empty() ? '\n' : ',');
  for (std::size_t k = 0; k < values.size(); ++k) put(values[k], k + 1 == values.size() ? '\n' : ',');
  return out;
}

int writeFully(int fd, const char* data, std::size_t size, std::size_t& written) {
  written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd, data + written, size - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    written += static_cast<std::size_t>(n);
  }
  return 0;
}

std::string csvHeader(const PropertyTree& tree, std::span<const Property> columns) {
  std::string header = "time[s]";
  for (Property p : columns) {
    header += ',';
    header += tree.path(p);
    if (const std::string& unit = tree.unit(p); !unit.empty()) {
      std::string u = unit;
      std::replace(u.begin(), u.end(), ' ', '.');
      header += '[' + u + ']';
    }
  }
  return header;
}

CsvLogger::CsvLogger(const PropertyTree& tree, std::filesystem::path file,
                     std::span<const std::string> patterns, const CsvLoggerOptions& options)
    : CsvLogger(tree, std::move(file),
                Patterns{std::vector<std::string_view>(patterns.begin(), patterns.end())}, options) {}

CsvLogger::CsvLogger(const PropertyTree& tree, std::filesystem::path file,
                     std::initializer_list<std::string_view> patterns, const CsvLoggerOptions& options)
    : CsvLogger(tree, std::move(file), Patterns{std::span(patterns.begin(), patterns.size())}, options) {}

std::string logFileProblem(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (file.empty()) return "an empty file name";
  if (fs::is_directory(file, ec)) return "'" + file.string() + "' is a directory";
  // A device or a pipe (/dev/null, /dev/full) is written in place: nothing is made in its folder.
  if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
    return ::access(file.c_str(), W_OK) == 0 ? "" : "'" + file.string() + "' is not writable";
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::exists(folder, ec)) return "its folder '" + folder.string() + "' does not exist";
  if (!fs::is_directory(folder, ec)) return "'" + folder.string() + "' is not a folder";
  if (::access(folder.c_str(), W_OK) != 0) return "its folder '" + folder.string() + "' is not writable";
  if (fs::exists(file, ec) && ::access(file.c_str(), W_OK) != 0)
    return "'" + file.string() + "' is not writable";
  return "";
}

CsvLogger::CsvLogger(const PropertyTree& tree, std::filesystem::path file, Patterns patterns,
                     const CsvLoggerOptions& options)
    : tree_(&tree), file_(std::move(file)), options_(options), clock_(options.period, options.start) {
  if (const std::string problem = logFileProblem(file_); !problem.empty())
    throw LogError("CSV log " + file_.string() + ": cannot be written: " + problem);
  if (!(options_.period >= 0.0) || !std::isfinite(options_.period))
    throw LogError("CSV log " + file_.string() + ": period " + std::to_string(options_.period) +
                   " s; expected a finite period >= 0 (0: a row per call)");
  if (options_.flush_rows < 1)
    throw LogError("CSV log " + file_.string() + ": flush_rows " + std::to_string(options_.flush_rows) +
                   "; expected at least 1");
  columns_ = csvColumns(tree, patterns.list);
  values_.resize(columns_.size());
  header_ = csvHeader(tree, columns_);
  writing_ = file_;
  if (options_.partial_until_close) writing_ += ".partial";
  buffer_.resize(csvRowMaxChars(columns_.size()) * static_cast<std::size_t>(options_.flush_rows));
  fd_ = ::open(writing_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw LogError("CSV log: cannot open " + writing_.string() + " for writing: " + errnoText(errno));
  try {
    const std::string line = header_ + "\n";
    writeAll(line.data(), line.size());
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

CsvLogger::CsvLogger(CsvLogger&& other) noexcept
    : tree_(other.tree_),
      file_(std::move(other.file_)),
      writing_(std::move(other.writing_)),
      options_(other.options_),
      columns_(std::move(other.columns_)),
      values_(std::move(other.values_)),
      header_(std::move(other.header_)),
      buffer_(std::move(other.buffer_)),
      used_(other.used_),
      buffered_rows_(other.buffered_rows_),
      rows_(other.rows_),
      clock_(other.clock_),
      fd_(std::exchange(other.fd_, -1)) {}

CsvLogger::~CsvLogger() {
  if (fd_ < 0) return;
  try {
    writeBuffer();
  } catch (const LogError& e) {
    std::fprintf(stderr, "%s\n", e.what());
  }
  ::close(fd_);
}

void CsvLogger::writeAll(const char* data, std::size_t size) {
  std::size_t written = 0;
  if (const int error = writeFully(fd_, data, size, written); error != 0)
    throw LogError("CSV log: cannot write " + writing_.string() + ": " + errnoText(error));
}

void CsvLogger::writeBuffer() {
  if (used_ == 0) return;
  // Cleared first: a failed write is reported once, not again by the destructor.
  const std::size_t n = std::exchange(used_, 0);
  buffered_rows_ = 0;
  writeAll(buffer_.data(), n);
}

void CsvLogger::log(double t) {
  if (fd_ < 0) throw LogError("CSV log " + file_.string() + ": log() after close()");
  for (std::size_t k = 0; k < columns_.size(); ++k) values_[k] = tree_->value(columns_[k]);
  char* const out = formatCsvRow(buffer_.data() + used_, buffer_.data() + buffer_.size(), t, values_);
  used_ = static_cast<std::size_t>(out - buffer_.data());
  ++rows_;
  if (++buffered_rows_ >= options_.flush_rows) writeBuffer();
}

bool CsvLogger::sample(double t) {
  if (!clock_.due(t)) return false;
  log(t);
  return true;
}

void CsvLogger::flush() {
  if (fd_ >= 0) writeBuffer();
}

void CsvLogger::close() {
  if (fd_ < 0) return;
  try {
    writeBuffer();
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0)
    throw LogError("CSV log: cannot close " + writing_.string() + ": " + errnoText(errno));
  if (options_.partial_until_close) {
    std::error_code error;
    std::filesystem::rename(writing_, file_, error);
    if (error)
      throw LogError("CSV log: cannot rename " + writing_.string() + " to " + file_.string() + ": " +
                     error.message());
    writing_ = file_;
  }
}

}  // namespace freefloat
