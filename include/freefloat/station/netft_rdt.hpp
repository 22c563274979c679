#pragma once
// ATI Net F/T raw data transfer (RDT) over UDP: the 8-byte request, the 36-byte record
// (big-endian, ATI's RDT interface of the Net F/T and Axia manuals) and NetFtDriver, which a control tick
// polls for every record that arrived since the last tick.
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "freefloat/spatial/fwd.hpp"

namespace freefloat {

/// The box's RDT port (UDP) and the first field every request carries.
inline constexpr std::uint16_t kRdtPort = 49152;
inline constexpr std::uint16_t kRdtCommandHeader = 0x1234;
inline constexpr std::size_t kRdtRequestSize = 8;
inline constexpr std::size_t kRdtRecordSize = 36;
/// The box's internal F/T sample rate: ft_sequence counts at it, whatever the RDT rate.
inline constexpr double kNetFtInternalRateHz = 7000.0;

/// RDT request commands.
enum class RdtCommand : std::uint16_t {
  kStop = 0x0000,
  kStartRealtime = 0x0002,  // one record per datagram; Net F/T and Axia both accept it
  kStartBuffered = 0x0003,  // several records per datagram
  kSetSoftwareBias = 0x0042,
};

struct RdtRequest {
  RdtCommand command = RdtCommand::kStop;
  /// Records to send; 0 = until a stop.
  std::uint32_t sample_count = 0;
};

/// The request on the wire: header, command, sample count, all big-endian (32 bits of it:
/// some drivers pack only the low 16 twice).
std::array<std::uint8_t, kRdtRequestSize> encodeRdtRequest(const RdtRequest& request);
/// A request from its 8 bytes, or nothing if the length or header is wrong (the command is
/// not checked: the emulator ignores unknown ones, as the box does).
std::optional<RdtRequest> decodeRdtRequest(std::span<const std::uint8_t> bytes);

/// One record: sequence numbers, status word and the six channels in counts, ATI order.
struct RdtRecord {
  std::uint32_t rdt_sequence = 0;  // 1 for the first record of a request; wraps
  std::uint32_t ft_sequence = 0;   // the box's sample counter since power-up (7 kHz); wraps
  std::uint32_t status = 0;        // 0 = healthy; any bit set is a fault
  std::array<std::int32_t, 6> counts{};
};

std::array<std::uint8_t, kRdtRecordSize> encodeRdtRecord(const RdtRecord& record);
/// A record from exactly kRdtRecordSize bytes, or nothing.
std::optional<RdtRecord> decodeRdtRecord(std::span<const std::uint8_t> bytes);

/// The box's scale: counts per N and per N m (netftapi2.xml's cfgcpf and cfgcpt; always read
/// them from the box, 1e6 is only the common value).
struct NetFtScale {
  double counts_per_force = 1e6;
  double counts_per_torque = 1e6;
};

/// [Fx Fy Fz Tx Ty Tz] in N and N m (ATI order, as the sensing layer's readings).
Vector6 wrenchFromCounts(const std::array<std::int32_t, 6>& counts, const NetFtScale& scale);
/// The nearest counts of a wrench; throws std::domain_error if a channel is not finite or
/// does not fit an int32.
std::array<std::int32_t, 6> countsFromWrench(const Vector6& wrench, const NetFtScale& scale);

/// A socket that cannot be opened, an address that does not parse, a send that fails.
class NetFtError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NetFtDriverOptions {
  /// The box's IPv4 address (factory default 192.168.1.1).
  std::string address = "192.168.1.1";
  std::uint16_t port = kRdtPort;
  NetFtScale scale;
  /// kStartRealtime or kStartBuffered.
  RdtCommand stream = RdtCommand::kStartRealtime;
};

/// What one poll() found.
struct NetFtPoll {
  /// Records accepted in this poll (in sequence and well formed).
  int samples = 0;
  /// The newest accepted record's wrench; held from an earlier poll when samples == 0.
  Vector6 newest = Vector6::Zero();
  /// The mean of this poll's accepted records (the force loops' oversampled value); the
  /// newest when samples == 0.
  Vector6 average = Vector6::Zero();
  std::uint32_t rdt_sequence = 0;  // of the newest accepted record
  std::uint32_t ft_sequence = 0;
  /// Status word of the newest record, and whether any record of this poll had one != 0.
  std::uint32_t status = 0;
  bool status_fault = false;
  /// Seconds since the last well-formed datagram arrived (any sequence); infinity before
  /// the first. For the watchdog upstream.
  double since_last = 0.0;
};

/// Totals since construction (start() does not reset them).
struct NetFtCounters {
  std::uint64_t datagrams = 0;  // received, well formed or not
  std::uint64_t records = 0;    // accepted
  /// Records missing from the accepted stream: rdt_sequence steps of more than one. A record
  /// that arrives late is dropped, so it counts here and in `reordered`.
  std::uint64_t gaps = 0;
  std::uint64_t reordered = 0;      // sequence older than the last accepted: dropped
  std::uint64_t duplicates = 0;     // sequence equal to the last accepted: dropped
  std::uint64_t malformed = 0;      // datagrams whose length is not a whole number of records
  std::uint64_t status_faults = 0;  // accepted records with a non-zero status word
  /// Records numbered 1 after others: the box began a new stream (a start request, perhaps
  /// another client's: the box streams to the last requester). Accepted, not a reorder.
  std::uint64_t restarts = 0;
};

/// The Net F/T's RDT stream over a non-blocking UDP socket connected to the box, so only its
/// datagrams arrive. Not thread safe: one control loop owns it.
class NetFtDriver {
 public:
  /// Opens and connects the socket; sends nothing yet. Throws NetFtError.
  explicit NetFtDriver(NetFtDriverOptions options);
  /// Sends a stop (best effort) and closes the socket.
  ~NetFtDriver();
  NetFtDriver(const NetFtDriver&) = delete;
  NetFtDriver& operator=(const NetFtDriver&) = delete;

  /// Requests the stream (options.stream; sample_count 0 = until stop). Drops what is queued
  /// first; the box restarts rdt_sequence at 1, so the sequence check starts over.
  void start(std::uint32_t sample_count = 0);
  void stop();
  /// The box's software bias: it tares to its present load.
  void bias();

  /// Drains every datagram that arrived, without blocking or allocating. Call once a tick.
  const NetFtPoll& poll();

  [[nodiscard]] const NetFtCounters& counters() const { return counters_; }
  [[nodiscard]] const NetFtDriverOptions& options() const { return options_; }

 private:
  void send(RdtCommand command, std::uint32_t sample_count);
  void accept(const RdtRecord& record);

  NetFtDriverOptions options_;
  int fd_ = -1;
  NetFtCounters counters_;
  NetFtPoll result_;
  bool have_sequence_ = false;
  std::uint32_t last_sequence_ = 0;
  bool have_datagram_ = false;
  std::chrono::steady_clock::time_point last_datagram_{};
  std::array<std::int64_t, 6> sum_{};
  // A buffered datagram carries up to 40 records (1440 bytes); larger ones are malformed.
  std::array<std::uint8_t, 2048> buffer_{};
};

}  // namespace freefloat
