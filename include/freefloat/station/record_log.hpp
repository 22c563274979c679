#pragma once
// The station's lossless log: the control loop pushes each tick's record (the time and the
// chosen properties) into a preallocated single-producer single-consumer ring, and a writer
// thread of its own turns the records into CsvLogger's rows on disk. The loop never waits
// for the disk: a record that finds the ring full, or that the disk refuses, is counted, never
// silently lost.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "freefloat/sim/csv_logger.hpp"
#include "freefloat/sim/property_tree.hpp"

namespace freefloat {

struct RecordLogOptions {
  /// Records the ring holds: how long the writer may fall behind before records are dropped
  /// (1 << 16 is 65 s at 1 kHz).
  std::size_t capacity = std::size_t{1} << 16;
  /// Records formatted into one write(2) at the most.
  std::size_t flush_every = 256;
  /// Write FILE.partial and rename it to FILE only on a complete, lossless close(), as
  /// `freefloat run` does with its log.
  bool partial_until_close = true;
};

/// What became of the records, final after close().
struct RecordLogStatus {
  std::uint64_t pushed = 0;     // push() calls
  std::uint64_t written = 0;    // records handed to the OS (and synced at close)
  std::uint64_t dropped = 0;    // found the ring full
  std::uint64_t unwritten = 0;  // taken from the ring but not written: a write error
  std::string error;            // the first error, "" if none
  std::filesystem::path file;   // where the log is now: FILE, or FILE.partial
  bool complete = false;        // the log is FILE: closed complete and nothing lost
};

class RecordLog {
 public:
  /// Resolves the columns (csvColumns: a pattern matching nothing throws LogError), opens the
  /// file (LogError naming it if it cannot be), writes the header and starts the writer
  /// thread. A header the disk refuses is not thrown: the log starts failed(), with every
  /// record to come counted unwritten. `tree` must outlive the log.
  RecordLog(const PropertyTree& tree, std::filesystem::path file, std::span<const std::string> patterns,
            const RecordLogOptions& options = {});
  RecordLog(const RecordLog&) = delete;
  RecordLog& operator=(const RecordLog&) = delete;
  /// close(false) if close() was not called; never throws.
  ~RecordLog();

  /// The loop's thread, once a tick: copies t and the columns' present values into the ring's
  /// next slot. Returns false, counting the record dropped, if the ring is full (or the log is
  /// closed). No lock, no allocation, no system call.
  bool push(double t);

  /// The writer could not write (a full disk, an I/O error): from then on every record is
  /// counted unwritten. Cheap enough to read every tick, to raise a logger fault.
  [[nodiscard]] bool failed() const { return failed_.load(std::memory_order_acquire); }
  /// The writer's first error; valid once failed() is true (it is set before the flag).
  [[nodiscard]] const std::string& error() const { return error_; }
  // Counters, readable from any thread while the log runs.
  [[nodiscard]] std::uint64_t pushed() const { return pushed_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t written() const { return written_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t unwritten() const { return unwritten_.load(std::memory_order_relaxed); }

  /// Once the loop has stopped pushing: waits until every pushed record is written or counted,
  /// joins the writer, syncs and closes the file. FILE.partial becomes FILE only when
  /// `complete` (the run ended as planned) and nothing was lost; an interrupted session (a
  /// safe stop, a fault) keeps every record up to the stop in FILE.partial. Never throws: a
  /// problem is in the status's error. Later calls return the same status.
  const RecordLogStatus& close(bool complete);

  /// The header line, without its newline.
  [[nodiscard]] const std::string& header() const { return header_; }
  [[nodiscard]] std::span<const Property> columns() const { return columns_; }

 private:
  void drain();
  void writeBatch(std::uint64_t first, std::size_t count);
  void fail(const std::string& error);

  const PropertyTree* tree_;
  std::filesystem::path file_, writing_;
  RecordLogOptions options_;
  std::vector<Property> columns_;
  std::string header_;
  std::size_t stride_ = 0;             // doubles per record: the time, then the columns
  std::vector<double> slots_;          // capacity × stride, preallocated
  std::vector<char> text_;             // the writer's rows of one batch; never grows
  std::vector<std::size_t> row_ends_;  // where each row of the batch ends in text_
  std::string error_;                  // the writer's first error; set before failed_
  RecordLogStatus status_;
  int fd_ = -1;
  bool closed_ = false;  // the loop's side: close() was called

  // Indices count records since construction (never wrapped): head is the next to push, tail
  // the next to write. Apart on their own cache lines: one thread writes each.
  alignas(64) std::atomic<std::uint64_t> head_{0};
  alignas(64) std::atomic<std::uint64_t> tail_{0};
  alignas(64) std::atomic<std::uint64_t> pushed_{0};
  std::atomic<std::uint64_t> dropped_{0};
  alignas(64) std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> unwritten_{0};
  std::atomic<bool> failed_{false};
  std::atomic<bool> stop_{false};
  std::thread writer_;
};

}  // namespace freefloat
