#pragma once
// The CSV logger: properties chosen by globs, one row per log time, each row handed to the OS
// as it is written, so a run that throws or crashes keeps every row logged before it.
#include <cstddef>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "freefloat/sim/property_tree.hpp"
#include "freefloat/sim/sample_clock.hpp"

namespace freefloat {

/// A file that cannot be opened or written, or a pattern that matches nothing.
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Why `file` could not be written as a log, or "" if it can: a directory, a folder that does
/// not exist or is not writable, a file that is read-only (a device such as /dev/null needs
/// no writable folder). Checked before a run, so that a bad log path fails in seconds, not at
/// the end of the simulation.
std::string logFileProblem(const std::filesystem::path& file);

struct CsvLoggerOptions {
  /// Seconds between rows written by sample(); 0 writes a row at every call.
  double period = 0.0;
  /// Time of sample()'s first row; row n is due at start + n * period (counted, not summed).
  double start = 0.0;
  /// Rows kept before one write(2): 1 hands every row to the OS at once (a crash loses
  /// nothing); more saves system calls, and a crash (not an exception) loses up to that many.
  int flush_rows = 1;
  /// Write FILE.partial and rename it to FILE only on close(): a run that fails leaves
  /// FILE.partial, never a FILE that looks complete (as `freefloat run` does with its log).
  bool partial_until_close = false;
};

class CsvLogger {
 public:
  /// Opens `file` (truncating it), selects the properties matching `patterns` (in pattern
  /// order, then registration order; a property matched twice is logged once) and writes the
  /// header. Throws LogError for a pattern that matches nothing or a file that cannot be
  /// opened, PropertyError for a malformed pattern. `tree` must outlive the logger; properties
  /// added to it later are not logged.
  CsvLogger(const PropertyTree& tree, std::filesystem::path file, std::span<const std::string> patterns,
            const CsvLoggerOptions& options = {});
  CsvLogger(const PropertyTree& tree, std::filesystem::path file,
            std::initializer_list<std::string_view> patterns, const CsvLoggerOptions& options = {});
  CsvLogger(CsvLogger&& other) noexcept;
  CsvLogger& operator=(CsvLogger&&) = delete;
  CsvLogger(const CsvLogger&) = delete;
  CsvLogger& operator=(const CsvLogger&) = delete;
  /// Writes what is buffered and closes the file; never throws (an error goes to stderr). In
  /// partial_until_close mode the file keeps its .partial name: only close() completes it.
  ~CsvLogger();

  /// Writes one row now: t, then every column's current value. No allocation.
  void log(double t);
  /// Writes a row if t has reached the next log time (see CsvLoggerOptions::period); returns
  /// whether it did. A caller slower than the period gets one row per call, never a burst.
  bool sample(double t);
  /// Hands buffered rows to the OS (only needed with flush_rows > 1).
  void flush();
  /// Flushes, closes and, in partial_until_close mode, renames FILE.partial to FILE. Later
  /// log() or sample() calls throw LogError. Idempotent.
  void close();

  /// The header line, without its newline.
  [[nodiscard]] const std::string& header() const { return header_; }
  [[nodiscard]] std::span<const Property> columns() const { return columns_; }
  /// The file being written now (FILE.partial until close() in partial_until_close mode).
  [[nodiscard]] const std::filesystem::path& file() const { return writing_; }
  [[nodiscard]] long rows() const { return rows_; }

  /// Longest text std::to_chars writes for a double in its shortest round-trip form.
  static constexpr int kMaxNumberChars = 24;

 private:
  struct Patterns {
    std::span<const std::string_view> list;
  };
  CsvLogger(const PropertyTree& tree, std::filesystem::path file, Patterns patterns,
            const CsvLoggerOptions& options);
  void writeBuffer();
  void writeAll(const char* data, std::size_t size);

  const PropertyTree* tree_;
  std::filesystem::path file_, writing_;
  CsvLoggerOptions options_;
  std::vector<Property> columns_;
  std::vector<double> values_;  // the columns' values of the row being written
  std::string header_;
  std::vector<char> buffer_;  // flush_rows rows of the longest possible length: never grows
  std::size_t used_ = 0;
  int buffered_rows_ = 0;
  long rows_ = 0;
  SampleClock clock_;  // the log times start + n·period
  int fd_ = -1;
};

/// Formats the header: `time[s]` then `path[unit]` per column (a bare path when the unit is
/// empty); a space inside a unit is written '.', the product of UCUM, because PlotJuggler
/// guesses the delimiter by counting spaces against commas.
[[nodiscard]] std::string csvHeader(const PropertyTree& tree, std::span<const Property> columns);

/// A log's columns: the properties matching `patterns`, in pattern order, then registration
/// order, each once; /time is left out (the first column is the time already). Throws
/// LogError for no patterns or a pattern that matches nothing (naming the tree's groups),
/// PropertyError for a malformed pattern.
[[nodiscard]] std::vector<Property> csvColumns(const PropertyTree& tree,
                                               std::span<const std::string_view> patterns);

/// The longest row formatCsvRow writes for `columns` values besides the time: every number at
/// its longest plus a separator or the newline each.
[[nodiscard]] constexpr std::size_t csvRowMaxChars(std::size_t columns) {
  return (columns + 1) * (CsvLogger::kMaxNumberChars + 1);
}

/// Writes the row `t,v1,v2,...\n` at `out` and returns its end; each number is std::to_chars's
/// shortest text that strtod reads back exactly, -0 written as 0. [out, end) must hold
/// csvRowMaxChars(values.size()) chars. No allocation: both CSV writers format through it.
char* formatCsvRow(char* out, char* end, double t, std::span<const double> values);

/// Writes all `size` bytes to `fd`, again after EINTR or a short write. Returns 0, or the
/// errno of the write that failed; `written` says how many bytes went out either way.
int writeFully(int fd, const char* data, std::size_t size, std::size_t& written);

}  // namespace freefloat
