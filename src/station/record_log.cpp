#include "freefloat/station/record_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <string_view>
#include <system_error>
#include <utility>

namespace freefloat {
namespace {

// The writer polls an empty ring at this period rather than being woken: a wake-up (a
// condition variable, a futex) would be a system call in push(). A ring of seconds of
// records makes a millisecond of lag free.
constexpr auto kRecordLogIdlePoll = std::chrono::milliseconds(1);

std::string recordLogErrno(int error) { return std::generic_category().message(error); }

}  // namespace

RecordLog::RecordLog(const PropertyTree& tree, std::filesystem::path file,
                     std::span<const std::string> patterns, const RecordLogOptions& options)
    : tree_(&tree), file_(std::move(file)), options_(options) {
  const std::vector<std::string_view> views(patterns.begin(), patterns.end());
  columns_ = csvColumns(tree, views);
  if (options_.capacity < 1 || options_.flush_every < 1)
    throw LogError("record log " + file_.string() + ": capacity and flush_every must be at least 1");
  writing_ = file_;
  if (options_.partial_until_close) writing_ += ".partial";
  if (const std::string problem = logFileProblem(writing_); !problem.empty())
    throw LogError("record log " + file_.string() + ": cannot be written: " + problem);
  header_ = csvHeader(tree, columns_);
  stride_ = columns_.size() + 1;
  slots_.resize(options_.capacity * stride_);
  text_.resize(options_.flush_every * csvRowMaxChars(columns_.size()));
  row_ends_.resize(options_.flush_every);

  fd_ = ::open(writing_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw LogError("record log: cannot open " + writing_.string() + " for writing: " + recordLogErrno(errno));
  const std::string line = header_ + "\n";
  std::size_t sent = 0;
  if (const int error = writeFully(fd_, line.data(), line.size(), sent); error != 0)
    fail("cannot write the header of " + writing_.string() + ": " + recordLogErrno(error));
  writer_ = std::thread([this] { drain(); });
}

RecordLog::~RecordLog() {
  try {
    close(false);
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw
  }
}

bool RecordLog::push(double t) {
  pushed_.fetch_add(1, std::memory_order_relaxed);
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  if (closed_ || head - tail_.load(std::memory_order_acquire) >= options_.capacity) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  double* slot = slots_.data() + (head % options_.capacity) * stride_;
  slot[0] = t;
  for (std::size_t k = 0; k < columns_.size(); ++k) slot[k + 1] = tree_->value(columns_[k]);
  head_.store(head + 1, std::memory_order_release);  // publishes the slot to the writer
  return true;
}

void RecordLog::drain() {
  std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  for (;;) {
    // stop_ before head_: once stop is seen, head holds every record pushed before close().
    const bool stopping = stop_.load(std::memory_order_acquire);
    const std::uint64_t head = head_.load(std::memory_order_acquire);
    if (head == tail) {
      if (stopping) return;
      std::this_thread::sleep_for(kRecordLogIdlePoll);
      continue;
    }
    // A batch never wraps the ring, so its records are consecutive slots.
    const std::uint64_t to_end = options_.capacity - tail % options_.capacity;
    const auto count =
        static_cast<std::size_t>(std::min<std::uint64_t>({head - tail, options_.flush_every, to_end}));
    writeBatch(tail, count);
    tail += count;
    tail_.store(tail, std::memory_order_release);  // hands the slots back to push()
  }
}

void RecordLog::writeBatch(std::uint64_t first, std::size_t count) {
  // After an error the file ends at what the disk took: later records are counted, not
  // written after a hole.
  if (failed_.load(std::memory_order_relaxed)) {
    unwritten_.fetch_add(count, std::memory_order_relaxed);
    return;
  }
  const double* slot = slots_.data() + (first % options_.capacity) * stride_;
  char* out = text_.data();
  char* const end = text_.data() + text_.size();
  for (std::size_t k = 0; k < count; ++k, slot += stride_) {
    out = formatCsvRow(out, end, slot[0], std::span<const double>(slot + 1, columns_.size()));
    row_ends_[k] = static_cast<std::size_t>(out - text_.data());
  }
  std::size_t sent = 0;
  const int error = writeFully(fd_, text_.data(), static_cast<std::size_t>(out - text_.data()), sent);
  // Rows the OS took whole are written; a row cut short by the error is not.
  const auto whole = static_cast<std::size_t>(
      std::upper_bound(row_ends_.begin(), row_ends_.begin() + count, sent) - row_ends_.begin());
  written_.fetch_add(whole, std::memory_order_relaxed);
  if (error != 0) {
    unwritten_.fetch_add(count - whole, std::memory_order_relaxed);
    fail("cannot write " + writing_.string() + ": " + recordLogErrno(error));
  }
}

void RecordLog::fail(const std::string& error) {
  if (failed_.load(std::memory_order_relaxed)) return;
  error_ = error;
  failed_.store(true, std::memory_order_release);  // error_ is visible to whoever sees failed()
}

const RecordLogStatus& RecordLog::close(bool complete) {
  if (closed_) return status_;
  closed_ = true;
  stop_.store(true, std::memory_order_release);
  if (writer_.joinable()) writer_.join();
  status_.pushed = pushed();
  status_.written = written();
  status_.dropped = dropped();
  status_.unwritten = unwritten();
  status_.error = error_;
  const auto note = [&](const std::string& problem) {
    if (status_.error.empty()) status_.error = problem;
  };
  // On disk, not only in the kernel: a special file (/dev/null) may not support a sync.
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS)
    note("cannot sync " + writing_.string() + ": " + recordLogErrno(errno));
  if (::close(std::exchange(fd_, -1)) != 0)
    note("cannot close " + writing_.string() + ": " + recordLogErrno(errno));
  status_.file = writing_;
  const bool lossless = status_.dropped == 0 && status_.unwritten == 0 && status_.error.empty();
  if (!options_.partial_until_close) {
    status_.complete = complete && lossless;
  } else if (complete && lossless) {
    std::error_code ec;
    std::filesystem::rename(writing_, file_, ec);
    if (ec) {
      note("cannot rename " + writing_.string() + " to " + file_.string() + ": " + ec.message());
    } else {
      status_.file = file_;
      status_.complete = true;
    }
  }
  return status_;
}

}  // namespace freefloat
