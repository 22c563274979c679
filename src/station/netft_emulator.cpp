#include "freefloat/station/netft_emulator.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace freefloat {

NetFtEmulator::NetFtEmulator(WrenchSource source, const NetFtEmulatorOptions& options)
    : source_(std::move(source)), options_(options), epoch_(std::chrono::steady_clock::now()) {
  if (!source_) throw NetFtError("NetFtEmulator: no wrench source");
  if (!(options_.rate_hz > 0.0) || options_.rate_hz > 1e5)
    throw NetFtError("NetFtEmulator: rate " + std::to_string(options_.rate_hz) + " Hz, expected (0, 1e5]");
  if (options_.records_per_datagram < 1 || options_.records_per_datagram > static_cast<int>(batch_.size()))
    throw NetFtError("NetFtEmulator: records per datagram must be 1.." + std::to_string(batch_.size()));
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw NetFtError(std::string("NetFtEmulator: socket: ") + std::strerror(errno));
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(options_.port);
  local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof local;
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0 ||
      ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &length) != 0) {
    const std::string message = std::string("NetFtEmulator: bind 127.0.0.1: ") + std::strerror(errno);
    ::close(fd_);
    throw NetFtError(message);
  }
  port_ = ntohs(local.sin_port);
  thread_ = std::thread([this] { run(); });
}

NetFtEmulator::~NetFtEmulator() {
  quit_ = true;
  thread_.join();
  ::close(fd_);
}

double NetFtEmulator::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

NetFtEmulatorCounters NetFtEmulator::counters() const {
  const std::lock_guard lock(mutex_);
  return counters_;
}

void NetFtEmulator::dropEvery(int k) {
  const std::lock_guard lock(mutex_);
  drop_every_ = std::max(k, 0);
}

void NetFtEmulator::dropFraction(double p, std::uint32_t seed) {
  const std::lock_guard lock(mutex_);
  drop_fraction_ = std::clamp(p, 0.0, 1.0);
  random_.seed(seed);
}

void NetFtEmulator::reorderPairs(int pairs) {
  const std::lock_guard lock(mutex_);
  reorder_pairs_ = std::max(pairs, 0);
}

void NetFtEmulator::duplicate(int count) {
  const std::lock_guard lock(mutex_);
  duplicates_ = std::max(count, 0);
}

void NetFtEmulator::delay(int packets) {
  const std::lock_guard lock(mutex_);
  delay_packets_ = std::max(packets, 0);
}

void NetFtEmulator::stall(double seconds) {
  const std::lock_guard lock(mutex_);
  stall_until_ = now() + std::max(seconds, 0.0);
}

void NetFtEmulator::setStatus(std::uint32_t status) {
  const std::lock_guard lock(mutex_);
  status_ = status;
}

void NetFtEmulator::sendMalformed(int count, std::size_t length) {
  const std::lock_guard lock(mutex_);
  malformed_pending_ += std::max(count, 0);
  // A whole number of records would be a valid buffered datagram, not a malformed one.
  malformed_length_ = length % kRdtRecordSize == 0 ? length + 1 : length;
}

void NetFtEmulator::clearFaults() {
  const std::lock_guard lock(mutex_);
  drop_every_ = 0;
  drop_fraction_ = 0.0;
  reorder_pairs_ = duplicates_ = delay_packets_ = 0;
  stall_until_ = 0.0;
  status_ = 0;
}

void NetFtEmulator::run() {
  while (!quit_) {
    // Sleep until the next record is due or a request arrives, at most 20 ms (to see quit_).
    double wait = 0.02;
    if (streaming_)
      wait = std::clamp(stream_start_ + static_cast<double>(stream_index_) / options_.rate_hz - now(), 0.0,
                        wait);
    const auto ns = static_cast<long>(wait * 1e9);
    const timespec timeout{ns / 1'000'000'000L, ns % 1'000'000'000L};
    pollfd p{fd_, POLLIN, 0};
    ::ppoll(&p, 1, &timeout, nullptr);
    handleRequests(now());
    emitDue(now());
  }
}

void NetFtEmulator::handleRequests(double now) {
  for (;;) {
    std::array<std::uint8_t, 64> bytes{};
    sockaddr_in from{};
    socklen_t from_length = sizeof from;
    const ssize_t n = ::recvfrom(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT,
                                 reinterpret_cast<sockaddr*>(&from), &from_length);
    if (n < 0) {
      if (errno == EINTR || errno == ECONNREFUSED) continue;
      return;
    }
    const auto request =
        decodeRdtRequest(std::span<const std::uint8_t>(bytes.data(), static_cast<std::size_t>(n)));
    if (!request) continue;  // the box ignores what it cannot parse
    {
      const std::lock_guard lock(mutex_);
      ++counters_.requests;
    }
    switch (request->command) {
      case RdtCommand::kStartRealtime:
      case RdtCommand::kStartBuffered:
        // A new request takes the stream over (one client) and restarts rdt_sequence at 1.
        flushBatch();
        client_address_ = from.sin_addr.s_addr;
        client_port_ = from.sin_port;
        have_client_ = true;
        buffered_ = request->command == RdtCommand::kStartBuffered;
        sequence_ = 0;
        remaining_ = request->sample_count;
        counted_ = request->sample_count > 0;
        stream_start_ = now;
        stream_index_ = 0;
        held_for_ = -1;
        streaming_ = true;
        break;
      case RdtCommand::kStop:
        flushBatch();
        streaming_ = false;
        held_for_ = -1;
        break;
      case RdtCommand::kSetSoftwareBias: {
        // The box tares to its present load: later records read the change from it.
        bias_ = source_(now);
        const std::lock_guard lock(mutex_);
        ++counters_.biases;
        break;
      }
      default:
        break;
    }
  }
}

void NetFtEmulator::emitDue(double now) {
  int malformed = 0;
  std::size_t malformed_length = 0;
  double stall_until = 0.0;
  {
    const std::lock_guard lock(mutex_);
    if (have_client_) std::swap(malformed, malformed_pending_);
    malformed_length = malformed_length_;
    stall_until = stall_until_;
  }
  if (malformed > 0) {
    const std::vector<std::uint8_t> junk(malformed_length, 0xA5);
    for (int i = 0; i < malformed; ++i) sendDatagram(junk.data(), junk.size());
    const std::lock_guard lock(mutex_);
    counters_.malformed += static_cast<std::uint64_t>(malformed);
  }
  while (streaming_) {
    const double t = stream_start_ + static_cast<double>(stream_index_) / options_.rate_hz;
    if (t > now) break;
    // A stalled box makes no records: the schedule restarts where the stall ends.
    if (t < stall_until) {
      stream_start_ = stall_until;
      stream_index_ = 0;
      continue;
    }
    ++stream_index_;
    emitRecord(t);
    if (counted_ && --remaining_ == 0) {
      flushBatch();
      streaming_ = false;
    }
  }
}

void NetFtEmulator::emitRecord(double t) {
  RdtRecord record;
  record.rdt_sequence = ++sequence_;
  record.ft_sequence = static_cast<std::uint32_t>(std::llround(t * kNetFtInternalRateHz));
  record.counts = countsFromWrench(source_(t) - bias_, options_.scale);
  enum class Action { kSend, kDrop, kHold, kTwice } action = Action::kSend;
  {
    const std::lock_guard lock(mutex_);
    record.status = status_;
    ++counters_.records;
    const bool drop =
        (drop_every_ > 0 && record.rdt_sequence % static_cast<std::uint32_t>(drop_every_) == 0) ||
        (drop_fraction_ > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(random_) < drop_fraction_);
    if (drop) {
      action = Action::kDrop;
      ++counters_.dropped;
    } else if (held_for_ < 0 && reorder_pairs_ > 0) {
      --reorder_pairs_;
      held_for_ = 1;
      action = Action::kHold;
    } else if (held_for_ < 0 && delay_packets_ > 0) {
      held_for_ = delay_packets_;
      delay_packets_ = 0;
      action = Action::kHold;
    } else if (duplicates_ > 0) {
      --duplicates_;
      ++counters_.duplicated;
      action = Action::kTwice;
    }
  }
  switch (action) {
    case Action::kDrop:
      return;
    case Action::kHold:
      held_ = record;
      return;
    case Action::kTwice:
      send(record);
      send(record);
      break;
    case Action::kSend:
      send(record);
      break;
  }
  if (held_for_ > 0) --held_for_;
  if (held_for_ == 0) {
    send(held_);
    held_for_ = -1;
    const std::lock_guard lock(mutex_);
    ++counters_.reordered;
  }
}

void NetFtEmulator::send(const RdtRecord& record) {
  batch_[static_cast<std::size_t>(batched_++)] = record;
  if (!buffered_ || batched_ >= options_.records_per_datagram) flushBatch();
}

void NetFtEmulator::flushBatch() {
  if (batched_ == 0) return;
  std::array<std::uint8_t, kRdtRecordSize * 64> bytes{};
  for (int i = 0; i < batched_; ++i) {
    const auto one = encodeRdtRecord(batch_[static_cast<std::size_t>(i)]);
    std::copy(one.begin(), one.end(), bytes.begin() + static_cast<std::ptrdiff_t>(i) * kRdtRecordSize);
  }
  sendDatagram(bytes.data(), static_cast<std::size_t>(batched_) * kRdtRecordSize);
  batched_ = 0;
}

void NetFtEmulator::sendDatagram(const std::uint8_t* bytes, std::size_t length) {
  if (!have_client_) return;
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = client_address_;
  to.sin_port = client_port_;
  // A full socket buffer or a vanished client loses the datagram, as a network would.
  ::sendto(fd_, bytes, length, MSG_DONTWAIT | MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&to),
           sizeof to);
  const std::lock_guard lock(mutex_);
  ++counters_.datagrams;
}

}  // namespace freefloat
