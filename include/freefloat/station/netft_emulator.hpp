#pragma once
// A Net F/T box on 127.0.0.1 for tests and hardware-in-the-loop without hardware: it answers
// RDT requests on its own UDP port and streams records of a wrench callback from its own
// thread, with faults injected on demand (drops, reorders, duplicates, delays, stalls, status
// bits, malformed datagrams).
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <random>
#include <thread>

#include "freefloat/spatial/fwd.hpp"
#include "freefloat/station/netft_rdt.hpp"

namespace freefloat {

/// The wrench [Fx Fy Fz Tx Ty Tz] (N, N m) at t seconds after the emulator was made. Called
/// on the emulator's thread, once per record and once per bias.
using WrenchSource = std::function<Vector6(double t)>;

struct NetFtEmulatorOptions {
  /// Records per second (the real box: 1 to 7000).
  double rate_hz = 1000.0;
  NetFtScale scale;
  /// Records per datagram in buffered mode (0x0003); realtime mode sends one.
  int records_per_datagram = 4;
  /// UDP port on 127.0.0.1; 0 picks a free one (see port()).
  std::uint16_t port = 0;
};

/// What the emulator did, to compare with a driver's counters.
struct NetFtEmulatorCounters {
  std::uint64_t records = 0;     // records made (each a new rdt_sequence)
  std::uint64_t datagrams = 0;   // datagrams sent, malformed ones included
  std::uint64_t dropped = 0;     // records never sent
  std::uint64_t reordered = 0;   // records sent after their successor (pairs swapped, delays)
  std::uint64_t duplicated = 0;  // records sent a second time
  std::uint64_t malformed = 0;   // malformed datagrams sent
  std::uint64_t requests = 0;    // well-formed requests received
  std::uint64_t biases = 0;
};

class NetFtEmulator {
 public:
  /// Binds the socket and starts the thread; streaming waits for a start request. Throws
  /// NetFtError.
  explicit NetFtEmulator(WrenchSource source, const NetFtEmulatorOptions& options = {});
  /// Stops and joins the thread.
  ~NetFtEmulator();
  NetFtEmulator(const NetFtEmulator&) = delete;
  NetFtEmulator& operator=(const NetFtEmulator&) = delete;

  [[nodiscard]] std::uint16_t port() const { return port_; }
  [[nodiscard]] bool streaming() const { return streaming_.load(); }
  [[nodiscard]] NetFtEmulatorCounters counters() const;

  // Faults. Each takes effect from the next record made; 0 turns a periodic one off.
  /// Records whose rdt_sequence is a multiple of k are not sent.
  void dropEvery(int k);
  /// Each record is not sent with probability p (a seeded draw: the same faults each run).
  void dropFraction(double p, std::uint32_t seed = 1);
  /// The next `pairs` pairs of records go out swapped (n+1 before n).
  void reorderPairs(int pairs);
  /// The next `count` records go out twice.
  void duplicate(int count);
  /// The next record is held back and sent after `packets` later ones.
  void delay(int packets);
  /// Nothing is sent (and no record made) for `seconds`; the sequence resumes without a gap.
  void stall(double seconds);
  /// The status word of every record from now on.
  void setStatus(std::uint32_t status);
  /// `count` datagrams of `length` bytes (not a multiple of 36), besides the stream.
  void sendMalformed(int count = 1, std::size_t length = 20);
  /// All faults off (the status word back to 0).
  void clearFaults();

 private:
  void run();
  void handleRequests(double now);
  void emitDue(double now);
  void emitRecord(double t);
  void send(const RdtRecord& record);  // through the batch in buffered mode
  void flushBatch();
  void sendDatagram(const std::uint8_t* bytes, std::size_t length);
  double now() const;

  WrenchSource source_;
  NetFtEmulatorOptions options_;
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::chrono::steady_clock::time_point epoch_;
  std::atomic<bool> quit_{false};
  std::atomic<bool> streaming_{false};

  // Owned by the thread.
  bool have_client_ = false;
  std::uint32_t client_address_ = 0;  // the last requester, network order: the stream goes there
  std::uint16_t client_port_ = 0;
  bool buffered_ = false;
  std::uint32_t sequence_ = 0;
  std::uint32_t remaining_ = 0;  // records left of a counted request; 0 = unlimited
  bool counted_ = false;
  double stream_start_ = 0.0;  // record n of a request is due at stream_start_ + n / rate_hz
  std::uint64_t stream_index_ = 0;
  std::array<RdtRecord, 64> batch_{};  // records waiting for a buffered datagram
  int batched_ = 0;
  Vector6 bias_ = Vector6::Zero();
  RdtRecord held_{};  // a record waiting behind `held_for_` others (reorder, delay)
  int held_for_ = -1;

  // Shared with the test thread, under mutex_.
  mutable std::mutex mutex_;
  NetFtEmulatorCounters counters_;
  int drop_every_ = 0;
  double drop_fraction_ = 0.0;
  std::mt19937 random_{1};
  int reorder_pairs_ = 0;
  int duplicates_ = 0;
  int delay_packets_ = 0;
  double stall_until_ = 0.0;
  std::uint32_t status_ = 0;
  int malformed_pending_ = 0;
  std::size_t malformed_length_ = 20;

  std::thread thread_;
};

}  // namespace freefloat
