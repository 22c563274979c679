#pragma once
// ROBOTIS Dynamixel Protocol 2.0 (the ROBOTIS e-Manual, protocol2): packets FF FF FD 00 | ID | LEN | INST |
// PARAM | CRC, byte stuffing, CRC-16 (polynomial 0x8005), the instructions the station uses,
// the status packet's error byte, and a parser for a byte stream that arrives in pieces.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace freefloat::dynamixel {

inline constexpr std::array<std::uint8_t, 4> kHeader{0xFF, 0xFF, 0xFD, 0x00};
inline constexpr std::uint8_t kBroadcastId = 0xFE;
inline constexpr std::uint8_t kMaxId = 0xFC;
/// Bytes around the parameters: header 4, ID 1, LEN 2, INST 1, CRC 2.
inline constexpr std::size_t kPacketOverhead = 10;
/// The longest LEN the parser takes (ROBOTIS's own rx buffer is of this order); a longer one
/// is a corrupt length field, not a packet to wait for.
inline constexpr std::size_t kMaxLength = 1024;

enum class Instruction : std::uint8_t {
  kPing = 0x01,
  kRead = 0x02,
  kWrite = 0x03,
  kRegWrite = 0x04,
  kAction = 0x05,
  kFactoryReset = 0x06,
  kReboot = 0x08,
  kClear = 0x10,
  kStatus = 0x55,
  kSyncRead = 0x82,
  kSyncWrite = 0x83,
  kBulkRead = 0x92,
  kBulkWrite = 0x93,
};

/// The CRC-16 table of polynomial 0x8005, MSB first (table[1] = 0x8005).
const std::array<std::uint16_t, 256>& crcTable();
/// CRC-16/BUYPASS: initial `crc` 0, no reflection, no final XOR; "123456789" gives 0xFEE8.
std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0);

/// Appends `body` to `out` with an FD after every FF FF FD (the receiver would take it for a
/// header otherwise).
void appendStuffed(std::span<const std::uint8_t> body, std::vector<std::uint8_t>& out);
/// Appends `body` to `out` with every FD that follows FF FF FD removed.
void appendUnstuffed(std::span<const std::uint8_t> body, std::vector<std::uint8_t>& out);

/// Replaces `out` by the packet: header, id, LEN (after stuffing), the stuffed instruction
/// and parameters, CRC low byte first. `out` keeps its capacity, so a reused buffer does not
/// allocate.
void buildPacket(std::uint8_t id, std::uint8_t instruction, std::span<const std::uint8_t> params,
                 std::vector<std::uint8_t>& out);
void buildInstruction(std::uint8_t id, Instruction instruction, std::span<const std::uint8_t> params,
                      std::vector<std::uint8_t>& out);
/// A status packet: INST 0x55, then the error byte, then `params`.
void buildStatus(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> params,
                 std::vector<std::uint8_t>& out);

// The instructions the station sends. Multi-byte values are little-endian.
void buildPing(std::uint8_t id, std::vector<std::uint8_t>& out);
void buildRead(std::uint8_t id, std::uint16_t address, std::uint16_t length, std::vector<std::uint8_t>& out);
void buildWrite(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data,
                std::vector<std::uint8_t>& out);
void buildReboot(std::uint8_t id, std::vector<std::uint8_t>& out);
/// One status packet per id comes back, in the order of `ids`.
void buildSyncRead(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids,
                   std::vector<std::uint8_t>& out);
/// `data` holds length bytes per id, in the order of `ids`. Throws std::invalid_argument if
/// its size is not ids.size() * length.
void buildSyncWrite(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids,
                    std::span<const std::uint8_t> data, std::vector<std::uint8_t>& out);
/// The same, for 4-byte values (goal positions): little-endian int32 each.
void buildSyncWrite32(std::uint16_t address, std::span<const std::uint8_t> ids,
                      std::span<const std::int32_t> values, std::vector<std::uint8_t>& out);

/// Bit 7 of a status packet's error byte: the servo has a hardware error (read register 70).
inline constexpr std::uint8_t kAlertBit = 0x80;

/// Bits 6..0 of the error byte.
enum class StatusError : std::uint8_t {
  kNone = 0,
  kResultFail = 1,
  kInstructionError = 2,
  kCrcError = 3,
  kDataRange = 4,
  kDataLength = 5,
  kDataLimit = 6,
  kAccess = 7,
};
[[nodiscard]] inline bool hasAlert(std::uint8_t error) { return (error & kAlertBit) != 0; }
[[nodiscard]] inline StatusError statusError(std::uint8_t error) {
  return static_cast<StatusError>(error & 0x7F);
}
/// "result fail", "instruction error", ...; "none" for 0, "unknown" past 7.
std::string_view statusErrorName(StatusError error);

/// Hardware Error Status (register 70) bits, MX (2.0) and X series.
enum HardwareError : std::uint8_t {
  kInputVoltageError = 1 << 0,
  kOverheatingError = 1 << 2,
  kMotorEncoderError = 1 << 3,
  kElectricalShockError = 1 << 4,
  kOverloadError = 1 << 5,
};

/// One packet as received: unstuffed parameters (for a status packet, after the error byte).
struct Packet {
  std::uint8_t id = 0;
  std::uint8_t instruction = 0;
  std::uint8_t error = 0;  // status packets only
  std::vector<std::uint8_t> params;

  [[nodiscard]] bool isStatus() const {
    return instruction == static_cast<std::uint8_t>(Instruction::kStatus);
  }
};

/// Little-endian integers out of parameters; 0 where the bytes are missing.
std::uint32_t littleEndian(std::span<const std::uint8_t> bytes, std::size_t offset, std::size_t size);

/// What the parser threw away.
struct ParserCounters {
  std::uint64_t packets = 0;        // delivered
  std::uint64_t crc_errors = 0;     // complete packets whose CRC did not match
  std::uint64_t garbage_bytes = 0;  // bytes skipped while looking for a header
  std::uint64_t bad_packets = 0;    // a header with an impossible length, ID or layout
};

/// Takes bytes as they come (any chunking) and delivers whole packets. After garbage or a bad
/// CRC it resynchronises on the next header: it drops the first byte of the bad candidate and
/// searches again, so a real packet inside what looked like one is not lost.
class PacketParser {
 public:
  explicit PacketParser(std::size_t reserve = 4096);
  void feed(std::span<const std::uint8_t> bytes);
  /// The next complete packet into `out` (its params' capacity reused); false if none yet.
  bool next(Packet& out);
  /// Forgets buffered bytes (a new transaction after a timeout).
  void clear();

  [[nodiscard]] const ParserCounters& counters() const { return counters_; }
  [[nodiscard]] std::size_t buffered() const { return buffer_.size() - start_; }

 private:
  void compact();

  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;  // bytes before it are consumed
  ParserCounters counters_;
};

}  // namespace freefloat::dynamixel
