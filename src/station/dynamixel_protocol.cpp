#include "freefloat/station/dynamixel_protocol.hpp"

#include <algorithm>
#include <stdexcept>

namespace freefloat::dynamixel {
namespace {

constexpr std::array<std::uint16_t, 256> makeCrcTable() {
  std::array<std::uint16_t, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    unsigned crc = i << 8;
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 0x8000u) ? (crc << 1) ^ 0x8005u : crc << 1;
    table[i] = static_cast<std::uint16_t>(crc);
  }
  return table;
}

constexpr std::array<std::uint16_t, 256> kCrcTable = makeCrcTable();

// How much of FF FF FD the last bytes match (0..2), for stuffing and unstuffing alike.
int nextMatch(int matched, std::uint8_t b) {
  if (b == 0xFF) return matched >= 1 ? 2 : 1;
  return 0;
}

// Appends one body byte, and the stuffed FD after a completed FF FF FD.
void stuffByte(int& matched, std::uint8_t b, std::vector<std::uint8_t>& out) {
  out.push_back(b);
  if (matched == 2 && b == 0xFD) {
    out.push_back(0xFD);
    matched = 0;
  } else {
    matched = nextMatch(matched, b);
  }
}

void putLittleEndian16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

// Header, id and a LEN to fill in; then the body (instruction first) through stuffByte.
void beginPacket(std::uint8_t id, std::vector<std::uint8_t>& out) {
  out.clear();
  out.insert(out.end(), kHeader.begin(), kHeader.end());
  out.push_back(id);
  out.push_back(0);
  out.push_back(0);
}

// LEN counts the stuffed body and the CRC; the CRC covers header to last parameter.
void endPacket(std::vector<std::uint8_t>& out) {
  const auto length = static_cast<std::uint16_t>(out.size() - 7 + 2);
  out[5] = static_cast<std::uint8_t>(length);
  out[6] = static_cast<std::uint8_t>(length >> 8);
  putLittleEndian16(out, crc16(out));
}

// A sync instruction's packet up to its per-id part: broadcast, INST, address and length.
void beginSync(Instruction instruction, std::uint16_t address, std::uint16_t length, int& matched,
               std::vector<std::uint8_t>& out) {
  beginPacket(kBroadcastId, out);
  for (const std::uint8_t b : {static_cast<std::uint8_t>(instruction), static_cast<std::uint8_t>(address),
                               static_cast<std::uint8_t>(address >> 8), static_cast<std::uint8_t>(length),
                               static_cast<std::uint8_t>(length >> 8)})
    stuffByte(matched, b, out);
}

}  // namespace

const std::array<std::uint16_t, 256>& crcTable() { return kCrcTable; }

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (const std::uint8_t b : bytes)
    crc = static_cast<std::uint16_t>((crc << 8) ^ kCrcTable[((crc >> 8) ^ b) & 0xFFu]);
  return crc;
}

void appendStuffed(std::span<const std::uint8_t> body, std::vector<std::uint8_t>& out) {
  int matched = 0;
  for (const std::uint8_t b : body) stuffByte(matched, b, out);
}

void appendUnstuffed(std::span<const std::uint8_t> body, std::vector<std::uint8_t>& out) {
  int matched = 0;
  bool after_pattern = false;
  for (const std::uint8_t b : body) {
    if (after_pattern) {
      after_pattern = false;
      if (b == 0xFD) continue;  // the stuffed byte
    }
    out.push_back(b);
    if (matched == 2 && b == 0xFD) {
      after_pattern = true;
      matched = 0;
    } else {
      matched = nextMatch(matched, b);
    }
  }
}

void buildPacket(std::uint8_t id, std::uint8_t instruction, std::span<const std::uint8_t> params,
                 std::vector<std::uint8_t>& out) {
  beginPacket(id, out);
  int matched = 0;
  stuffByte(matched, instruction, out);
  for (const std::uint8_t b : params) stuffByte(matched, b, out);
  endPacket(out);
}

void buildInstruction(std::uint8_t id, Instruction instruction, std::span<const std::uint8_t> params,
                      std::vector<std::uint8_t>& out) {
  buildPacket(id, static_cast<std::uint8_t>(instruction), params, out);
}

void buildStatus(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> params,
                 std::vector<std::uint8_t>& out) {
  beginPacket(id, out);
  int matched = 0;
  stuffByte(matched, static_cast<std::uint8_t>(Instruction::kStatus), out);
  stuffByte(matched, error, out);
  for (const std::uint8_t b : params) stuffByte(matched, b, out);
  endPacket(out);
}

void buildPing(std::uint8_t id, std::vector<std::uint8_t>& out) {
  buildInstruction(id, Instruction::kPing, {}, out);
}

void buildRead(std::uint8_t id, std::uint16_t address, std::uint16_t length, std::vector<std::uint8_t>& out) {
  const std::array<std::uint8_t, 4> params{
      static_cast<std::uint8_t>(address), static_cast<std::uint8_t>(address >> 8),
      static_cast<std::uint8_t>(length), static_cast<std::uint8_t>(length >> 8)};
  buildInstruction(id, Instruction::kRead, params, out);
}

void buildWrite(std::uint8_t id, std::uint16_t address, std::span<const std::uint8_t> data,
                std::vector<std::uint8_t>& out) {
  beginPacket(id, out);
  int matched = 0;
  stuffByte(matched, static_cast<std::uint8_t>(Instruction::kWrite), out);
  stuffByte(matched, static_cast<std::uint8_t>(address), out);
  stuffByte(matched, static_cast<std::uint8_t>(address >> 8), out);
  for (const std::uint8_t b : data) stuffByte(matched, b, out);
  endPacket(out);
}

void buildReboot(std::uint8_t id, std::vector<std::uint8_t>& out) {
  buildInstruction(id, Instruction::kReboot, {}, out);
}

void buildSyncRead(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids,
                   std::vector<std::uint8_t>& out) {
  int matched = 0;
  beginSync(Instruction::kSyncRead, address, length, matched, out);
  for (const std::uint8_t id : ids) stuffByte(matched, id, out);
  endPacket(out);
}

void buildSyncWrite(std::uint16_t address, std::uint16_t length, std::span<const std::uint8_t> ids,
                    std::span<const std::uint8_t> data, std::vector<std::uint8_t>& out) {
  if (data.size() != ids.size() * length)
    throw std::invalid_argument("buildSyncWrite: " + std::to_string(data.size()) + " data bytes for " +
                                std::to_string(ids.size()) + " ids of " + std::to_string(length) + " bytes");
  int matched = 0;
  beginSync(Instruction::kSyncWrite, address, length, matched, out);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    stuffByte(matched, ids[k], out);
    for (std::size_t j = 0; j < length; ++j) stuffByte(matched, data[k * length + j], out);
  }
  endPacket(out);
}

void buildSyncWrite32(std::uint16_t address, std::span<const std::uint8_t> ids,
                      std::span<const std::int32_t> values, std::vector<std::uint8_t>& out) {
  if (values.size() != ids.size())
    throw std::invalid_argument("buildSyncWrite32: " + std::to_string(values.size()) + " values for " +
                                std::to_string(ids.size()) + " ids");
  beginPacket(kBroadcastId, out);
  int matched = 0;
  for (const std::uint8_t b :
       {static_cast<std::uint8_t>(Instruction::kSyncWrite), static_cast<std::uint8_t>(address),
        static_cast<std::uint8_t>(address >> 8), std::uint8_t{4}, std::uint8_t{0}})
    stuffByte(matched, b, out);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    stuffByte(matched, ids[k], out);
    const auto v = static_cast<std::uint32_t>(values[k]);
    for (int shift = 0; shift < 32; shift += 8)
      stuffByte(matched, static_cast<std::uint8_t>(v >> shift), out);
  }
  endPacket(out);
}

std::string_view statusErrorName(StatusError error) {
  switch (error) {
    case StatusError::kNone:
      return "none";
    case StatusError::kResultFail:
      return "result fail";
    case StatusError::kInstructionError:
      return "instruction error";
    case StatusError::kCrcError:
      return "CRC error";
    case StatusError::kDataRange:
      return "data range error";
    case StatusError::kDataLength:
      return "data length error";
    case StatusError::kDataLimit:
      return "data limit error";
    case StatusError::kAccess:
      return "access error";
  }
  return "unknown";
}

std::uint32_t littleEndian(std::span<const std::uint8_t> bytes, std::size_t offset, std::size_t size) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < size && i < 4; ++i)
    if (offset + i < bytes.size()) v |= std::uint32_t{bytes[offset + i]} << (8 * i);
  return v;
}

PacketParser::PacketParser(std::size_t reserve) { buffer_.reserve(reserve); }

void PacketParser::compact() {
  if (start_ == 0) return;
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
  start_ = 0;
}

void PacketParser::feed(std::span<const std::uint8_t> bytes) {
  compact();
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void PacketParser::clear() {
  buffer_.clear();
  start_ = 0;
}

bool PacketParser::next(Packet& out) {
  for (;;) {
    const std::uint8_t* data = buffer_.data();
    const std::size_t end = buffer_.size();
    // Find FF FF FD 00; keep a tail that may be the start of one.
    std::size_t at = start_;
    while (at + 4 <= end && !std::equal(kHeader.begin(), kHeader.end(), data + at)) ++at;
    if (at + 4 > end) {
      const std::size_t keep_from = end >= 3 ? std::max(start_, end - 3) : start_;
      counters_.garbage_bytes += keep_from - start_;
      start_ = keep_from;
      return false;
    }
    counters_.garbage_bytes += at - start_;
    start_ = at;
    if (end - at < 7) return false;
    const std::uint8_t id = data[at + 4];
    const std::size_t length = data[at + 5] | (std::size_t{data[at + 6]} << 8);
    if (length < 3 || length > kMaxLength || (id > kMaxId && id != kBroadcastId)) {
      ++counters_.bad_packets;
      ++start_;
      continue;
    }
    const std::size_t total = 7 + length;
    if (end - at < total) return false;
    const std::uint16_t wire_crc =
        static_cast<std::uint16_t>(data[at + total - 2] | (data[at + total - 1] << 8));
    if (crc16(std::span<const std::uint8_t>(data + at, total - 2)) != wire_crc) {
      ++counters_.crc_errors;
      ++start_;
      continue;
    }
    out.params.clear();
    appendUnstuffed(std::span<const std::uint8_t>(data + at + 7, length - 2), out.params);
    out.id = id;
    out.instruction = out.params.front();
    std::size_t skip = 1;
    out.error = 0;
    if (out.isStatus()) {
      if (out.params.size() < 2 || id == kBroadcastId) {
        ++counters_.bad_packets;
        ++start_;
        continue;
      }
      out.error = out.params[1];
      skip = 2;
    }
    out.params.erase(out.params.begin(), out.params.begin() + static_cast<std::ptrdiff_t>(skip));
    start_ = at + total;
    ++counters_.packets;
    return true;
  }
}

}  // namespace freefloat::dynamixel
