#include "freefloat/station/netft_rdt.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

namespace freefloat {
namespace {

// Network order by hand: no alignment or host-order assumptions on the byte buffers.
void putBigEndian16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v);
}

void putBigEndian32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 24);
  p[1] = static_cast<std::uint8_t>(v >> 16);
  p[2] = static_cast<std::uint8_t>(v >> 8);
  p[3] = static_cast<std::uint8_t>(v);
}

std::uint16_t bigEndian16(const std::uint8_t* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }

std::uint32_t bigEndian32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

std::string systemError(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

}  // namespace

std::array<std::uint8_t, kRdtRequestSize> encodeRdtRequest(const RdtRequest& request) {
  std::array<std::uint8_t, kRdtRequestSize> bytes{};
  putBigEndian16(bytes.data(), kRdtCommandHeader);
  putBigEndian16(bytes.data() + 2, static_cast<std::uint16_t>(request.command));
  putBigEndian32(bytes.data() + 4, request.sample_count);
  return bytes;
}

std::optional<RdtRequest> decodeRdtRequest(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kRdtRequestSize || bigEndian16(bytes.data()) != kRdtCommandHeader) return std::nullopt;
  return RdtRequest{static_cast<RdtCommand>(bigEndian16(bytes.data() + 2)), bigEndian32(bytes.data() + 4)};
}

std::array<std::uint8_t, kRdtRecordSize> encodeRdtRecord(const RdtRecord& record) {
  std::array<std::uint8_t, kRdtRecordSize> bytes{};
  putBigEndian32(bytes.data(), record.rdt_sequence);
  putBigEndian32(bytes.data() + 4, record.ft_sequence);
  putBigEndian32(bytes.data() + 8, record.status);
  for (std::size_t i = 0; i < 6; ++i)
    putBigEndian32(bytes.data() + 12 + 4 * i, static_cast<std::uint32_t>(record.counts[i]));
  return bytes;
}

std::optional<RdtRecord> decodeRdtRecord(std::span<const std::uint8_t> bytes) {
  if (bytes.size() != kRdtRecordSize) return std::nullopt;
  RdtRecord r;
  r.rdt_sequence = bigEndian32(bytes.data());
  r.ft_sequence = bigEndian32(bytes.data() + 4);
  r.status = bigEndian32(bytes.data() + 8);
  // Two's complement on the wire and in C++20, so the cast is exact.
  for (std::size_t i = 0; i < 6; ++i)
    r.counts[i] = static_cast<std::int32_t>(bigEndian32(bytes.data() + 12 + 4 * i));
  return r;
}

Vector6 wrenchFromCounts(const std::array<std::int32_t, 6>& counts, const NetFtScale& scale) {
  Vector6 w;
  for (int i = 0; i < 6; ++i)
    w[i] = static_cast<double>(counts[static_cast<std::size_t>(i)]) /
           (i < 3 ? scale.counts_per_force : scale.counts_per_torque);
  return w;
}

std::array<std::int32_t, 6> countsFromWrench(const Vector6& wrench, const NetFtScale& scale) {
  std::array<std::int32_t, 6> counts{};
  for (int i = 0; i < 6; ++i) {
    const double c = std::round(wrench[i] * (i < 3 ? scale.counts_per_force : scale.counts_per_torque));
    if (!std::isfinite(c) || c > std::numeric_limits<std::int32_t>::max() ||
        c < std::numeric_limits<std::int32_t>::min())
      throw std::domain_error("countsFromWrench: channel " + std::to_string(i) + " = " +
                              std::to_string(wrench[i]) + " does not fit 32-bit counts");
    counts[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(c);
  }
  return counts;
}

NetFtDriver::NetFtDriver(NetFtDriverOptions options) : options_(std::move(options)) {
  if (options_.stream != RdtCommand::kStartRealtime && options_.stream != RdtCommand::kStartBuffered)
    throw NetFtError("NetFtDriver: stream must be start realtime (0x0002) or start buffered (0x0003)");
  if (!(options_.scale.counts_per_force > 0.0) || !(options_.scale.counts_per_torque > 0.0))
    throw NetFtError("NetFtDriver: counts per force and per torque must be > 0");
  sockaddr_in box{};
  box.sin_family = AF_INET;
  box.sin_port = htons(options_.port);
  if (inet_pton(AF_INET, options_.address.c_str(), &box.sin_addr) != 1)
    throw NetFtError("NetFtDriver: '" + options_.address + "' is not an IPv4 address");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw NetFtError(systemError("NetFtDriver: socket"));
  // 7 kHz of records is ~1 MB/s of kernel buffers at loopback's per-datagram cost: a late
  // tick should find its records, not a full queue (the kernel caps this at rmem_max).
  const int receive_buffer = 1 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
  // Connected: send() reaches the box and the kernel delivers only the box's datagrams.
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&box), sizeof box) != 0) {
    const std::string message = systemError(("NetFtDriver: connect to " + options_.address).c_str());
    ::close(fd_);
    throw NetFtError(message);
  }
  result_.since_last = std::numeric_limits<double>::infinity();
}

NetFtDriver::~NetFtDriver() {
  const auto bytes = encodeRdtRequest({RdtCommand::kStop, 0});
  ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  ::close(fd_);
}

void NetFtDriver::send(RdtCommand command, std::uint32_t sample_count) {
  const auto bytes = encodeRdtRequest({command, sample_count});
  if (::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(bytes.size()))
    throw NetFtError(systemError("NetFtDriver: send"));
}

void NetFtDriver::start(std::uint32_t sample_count) {
  // Records of an earlier stream still queued would otherwise be taken for this one's.
  while (::recv(fd_, buffer_.data(), buffer_.size(), MSG_DONTWAIT | MSG_TRUNC) >= 0 || errno == EINTR) {
  }
  send(options_.stream, sample_count);
  have_sequence_ = false;
}

void NetFtDriver::stop() { send(RdtCommand::kStop, 0); }

void NetFtDriver::bias() { send(RdtCommand::kSetSoftwareBias, 0); }

void NetFtDriver::accept(const RdtRecord& record) {
  if (have_sequence_) {
    // Signed difference modulo 2^32: a wrap of rdt_sequence is a step of one.
    const auto step = static_cast<std::int32_t>(record.rdt_sequence - last_sequence_);
    if (step == 0) {
      ++counters_.duplicates;
      return;
    }
    if (record.rdt_sequence == 1) {
      // A new request restarted the stream (ours, after stale records, or another client's).
      ++counters_.restarts;
    } else if (step < 0) {
      ++counters_.reordered;
      return;
    } else {
      counters_.gaps += static_cast<std::uint64_t>(step - 1);
    }
  }
  have_sequence_ = true;
  last_sequence_ = record.rdt_sequence;
  ++counters_.records;
  ++result_.samples;
  for (std::size_t i = 0; i < 6; ++i) sum_[i] += record.counts[i];
  result_.newest = wrenchFromCounts(record.counts, options_.scale);
  result_.rdt_sequence = record.rdt_sequence;
  result_.ft_sequence = record.ft_sequence;
  result_.status = record.status;
  if (record.status != 0) {
    result_.status_fault = true;
    ++counters_.status_faults;
  }
}

const NetFtPoll& NetFtDriver::poll() {
  result_.samples = 0;
  result_.status_fault = false;
  sum_.fill(0);
  for (;;) {
    // MSG_TRUNC returns the datagram's real length, so an oversized one is seen as such.
    const ssize_t n = ::recv(fd_, buffer_.data(), buffer_.size(), MSG_DONTWAIT | MSG_TRUNC);
    if (n < 0) {
      // EAGAIN: drained. ECONNREFUSED: an ICMP error from an earlier send; nothing to read.
      if (errno == EINTR || errno == ECONNREFUSED) continue;
      break;
    }
    ++counters_.datagrams;
    const auto length = static_cast<std::size_t>(n);
    if (length == 0 || length % kRdtRecordSize != 0 || length > buffer_.size()) {
      ++counters_.malformed;
      continue;
    }
    have_datagram_ = true;
    last_datagram_ = std::chrono::steady_clock::now();
    for (std::size_t offset = 0; offset < length; offset += kRdtRecordSize)
      accept(*decodeRdtRecord(std::span<const std::uint8_t>(buffer_.data() + offset, kRdtRecordSize)));
  }
  if (result_.samples > 0) {
    for (int i = 0; i < 6; ++i)
      result_.average[i] = static_cast<double>(sum_[static_cast<std::size_t>(i)]) / result_.samples /
                           (i < 3 ? options_.scale.counts_per_force : options_.scale.counts_per_torque);
  } else {
    result_.average = result_.newest;
  }
  result_.since_last =
      have_datagram_
          ? std::chrono::duration<double>(std::chrono::steady_clock::now() - last_datagram_).count()
          : std::numeric_limits<double>::infinity();
  return result_;
}

}  // namespace freefloat
