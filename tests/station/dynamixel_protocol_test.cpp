// Protocol 2.0 byte for byte: the CRC table and check value, protocol2.md's worked examples
// (their CRCs as the e-Manual lists them), the MX-28(2.0) control table's ready-made packets,
// stuffing, and the stream parser's resynchronisation.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "freefloat/station/dynamixel_protocol.hpp"

namespace freefloat::dynamixel {
namespace {

using Bytes = std::vector<std::uint8_t>;

// The CRC bytes a packet ends with, low byte first.
std::uint16_t trailingCrc(const Bytes& packet) {
  return static_cast<std::uint16_t>(packet[packet.size() - 2] | (packet[packet.size() - 1] << 8));
}

Bytes withoutCrc(const Bytes& packet) { return {packet.begin(), packet.end() - 2}; }

TEST(DynamixelCrc, TableAndCheckValueAreCrc16Buypass) {
  EXPECT_EQ(crcTable()[0], 0x0000);
  EXPECT_EQ(crcTable()[1], 0x8005);
  EXPECT_EQ(crcTable()[255], 0x0202);  // (0xFF << 8) shifted through 0x8005 eight times
  const Bytes check{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16(check), 0xFEE8);
  // Incremental: a CRC continued over the rest equals the whole.
  EXPECT_EQ(crc16(Bytes(check.begin() + 4, check.end()), crc16(Bytes(check.begin(), check.begin() + 4))),
            0xFEE8);
}

// protocol2.md's six worked examples, with the CRCs the e-Manual prints for them.
const Bytes kPingId1{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01, 0x19, 0x4E};
const Bytes kReadPresentPosition{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x07, 0x00,
                                 0x02, 0x84, 0x00, 0x04, 0x00, 0x1D, 0x15};
const Bytes kWriteGoal512{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x09, 0x00, 0x03,
                          0x74, 0x00, 0x00, 0x02, 0x00, 0x00, 0xCA, 0x89};
const Bytes kSyncReadTwo{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x09, 0x00, 0x82,
                         0x84, 0x00, 0x04, 0x00, 0x01, 0x02, 0xCE, 0xFA};
const Bytes kSyncWriteTwo{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x11, 0x00, 0x83, 0x74, 0x00, 0x04, 0x00,
                          0x01, 0x96, 0x00, 0x00, 0x00, 0x02, 0xAA, 0x00, 0x00, 0x00, 0x82, 0x87};
const Bytes kStatusPosition166{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x08, 0x00, 0x55,
                               0x00, 0xA6, 0x00, 0x00, 0x00, 0x8C, 0xC0};

TEST(DynamixelCrc, TheWorkedExamplesCarryTheListedCrcs) {
  EXPECT_EQ(crc16(withoutCrc(kPingId1)), 0x4E19);
  EXPECT_EQ(crc16(withoutCrc(kReadPresentPosition)), 0x151D);
  EXPECT_EQ(crc16(withoutCrc(kWriteGoal512)), 0x89CA);
  EXPECT_EQ(crc16(withoutCrc(kSyncReadTwo)), 0xFACE);
  EXPECT_EQ(crc16(withoutCrc(kSyncWriteTwo)), 0x8782);
  EXPECT_EQ(crc16(withoutCrc(kStatusPosition166)), 0xC08C);
}

TEST(DynamixelPacket, TheInstructionsBuildTheWorkedExamples) {
  Bytes out;
  buildPing(1, out);
  EXPECT_EQ(out, kPingId1);
  buildRead(1, 132, 4, out);
  EXPECT_EQ(out, kReadPresentPosition);
  buildWrite(1, 116, Bytes{0x00, 0x02, 0x00, 0x00}, out);
  EXPECT_EQ(out, kWriteGoal512);
  const Bytes two{1, 2};
  buildSyncRead(132, 4, two, out);
  EXPECT_EQ(out, kSyncReadTwo);
  buildSyncWrite32(116, two, std::vector<std::int32_t>{150, 170}, out);
  EXPECT_EQ(out, kSyncWriteTwo);
  buildSyncWrite(116, 4, two, Bytes{0x96, 0, 0, 0, 0xAA, 0, 0, 0}, out);
  EXPECT_EQ(out, kSyncWriteTwo);
  buildStatus(1, 0, Bytes{0xA6, 0, 0, 0}, out);
  EXPECT_EQ(out, kStatusPosition166);
  EXPECT_THROW(buildSyncWrite(116, 4, two, Bytes{1, 2, 3}, out), std::invalid_argument);
}

TEST(DynamixelPacket, TheReadyMadePacketsOfTheReferenceAreBuiltByteForByte) {
  Bytes out;
  buildWrite(1, 11, Bytes{1}, out);  // Operating Mode = 1 (velocity)
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x06, 0x00, 0x03, 0x0B, 0x00, 0x01, 0x47, 0x63}));
  buildWrite(1, 64, Bytes{1}, out);  // Torque Enable = 1
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x06, 0x00, 0x03, 0x40, 0x00, 0x01, 0xDB, 0x66}));
  buildWrite(1, 64, Bytes{0}, out);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x06, 0x00, 0x03, 0x40, 0x00, 0x00, 0xDE, 0xE6}));
  const Bytes four{1, 2, 3, 4};
  buildSyncWrite32(104, four, std::vector<std::int32_t>{100, -100, 50, 0}, out);  // Goal Velocity
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x1B, 0x00, 0x83, 0x68, 0x00, 0x04, 0x00,
                        0x01, 0x64, 0x00, 0x00, 0x00, 0x02, 0x9C, 0xFF, 0xFF, 0xFF, 0x03, 0x32,
                        0x00, 0x00, 0x00, 0x04, 0x00, 0x00, 0x00, 0x00, 0x6C, 0x24}));
  buildSyncRead(128, 8, four, out);  // Present Velocity + Position
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x0B, 0x00, 0x82, 0x80, 0x00, 0x08, 0x00, 0x01, 0x02,
                        0x03, 0x04, 0x27, 0xDE}));
  buildPing(kBroadcastId, out);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x03, 0x00, 0x01, 0x31, 0x42}));
  buildReboot(1, out);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x08, 0x2F, 0x4E}));
}

TEST(DynamixelStuffing, AnFdFollowsEveryHeaderPatternAndComesOffAgain) {
  Bytes out;
  appendStuffed(Bytes{0xFF, 0xFF, 0xFD}, out);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFD, 0xFD}));
  out.clear();
  appendStuffed(Bytes{0xFF, 0xFF, 0xFF, 0xFD, 0xFF, 0xFF, 0xFD, 0x00}, out);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFF, 0xFF, 0xFD, 0xFD, 0xFF, 0xFF, 0xFD, 0xFD, 0x00}));
  out.clear();
  appendStuffed(Bytes{0xFF, 0xFD, 0xFF, 0xFF, 0xFE}, out);
  EXPECT_EQ(out, (Bytes{0xFF, 0xFD, 0xFF, 0xFF, 0xFE}));
  // Random bodies rich in FF and FD: unstuffing gives back the body.
  std::mt19937 random(7);
  const std::uint8_t alphabet[] = {0xFF, 0xFD, 0x00, 0xFE};
  for (int trial = 0; trial < 500; ++trial) {
    Bytes body(static_cast<std::size_t>(random() % 40));
    for (auto& b : body) b = alphabet[random() % 4];
    Bytes stuffed, back;
    appendStuffed(body, stuffed);
    appendUnstuffed(stuffed, back);
    ASSERT_EQ(back, body) << "trial " << trial;
  }
}

TEST(DynamixelStuffing, LengthAndCrcCountTheStuffedBytes) {
  Bytes out;
  buildWrite(1, 116, Bytes{0xFF, 0xFF, 0xFD, 0x05}, out);
  // 03 74 00 FF FF FD FD 05: eight body bytes, LEN = 8 + 2.
  const Bytes body{0x03, 0x74, 0x00, 0xFF, 0xFF, 0xFD, 0xFD, 0x05};
  EXPECT_EQ(Bytes(out.begin() + 7, out.end() - 2), body);
  EXPECT_EQ(out[5], 10);
  EXPECT_EQ(out[6], 0);
  EXPECT_EQ(trailingCrc(out), crc16(withoutCrc(out)));
  PacketParser parser;
  parser.feed(out);
  Packet packet;
  ASSERT_TRUE(parser.next(packet));
  EXPECT_EQ(packet.instruction, static_cast<std::uint8_t>(Instruction::kWrite));
  EXPECT_EQ(packet.params, (Bytes{0x74, 0x00, 0xFF, 0xFF, 0xFD, 0x05}));
}

TEST(DynamixelStatus, TheErrorByteNamesTheAlertAndTheNumber) {
  EXPECT_TRUE(hasAlert(0x84));
  EXPECT_EQ(statusError(0x84), StatusError::kDataRange);
  EXPECT_FALSE(hasAlert(0x07));
  EXPECT_EQ(statusErrorName(statusError(0x07)), "access error");
  EXPECT_EQ(statusErrorName(StatusError::kResultFail), "result fail");
  EXPECT_EQ(statusErrorName(StatusError::kInstructionError), "instruction error");
  EXPECT_EQ(statusErrorName(StatusError::kCrcError), "CRC error");
  EXPECT_EQ(statusErrorName(StatusError::kDataLength), "data length error");
  EXPECT_EQ(statusErrorName(StatusError::kDataLimit), "data limit error");
  EXPECT_EQ(statusErrorName(statusError(0x80)), "none");
  EXPECT_EQ(statusErrorName(statusError(0x09)), "unknown");
  Bytes out;
  buildStatus(3, 0x80 | 0x04, Bytes{0x10}, out);
  PacketParser parser;
  parser.feed(out);
  Packet packet;
  ASSERT_TRUE(parser.next(packet));
  EXPECT_TRUE(packet.isStatus());
  EXPECT_EQ(packet.id, 3);
  EXPECT_EQ(packet.error, 0x84);
  EXPECT_EQ(packet.params, Bytes{0x10});
  EXPECT_EQ(littleEndian(kStatusPosition166, 9, 4), 166u);
}

TEST(DynamixelParser, PacketsArriveWholeWhateverTheChunking) {
  Bytes stream;
  for (const Bytes* p : {&kStatusPosition166, &kPingId1, &kSyncWriteTwo})
    stream.insert(stream.end(), p->begin(), p->end());
  std::mt19937 random(3);
  for (int trial = 0; trial < 50; ++trial) {
    PacketParser parser;
    Packet packet;
    std::vector<std::uint8_t> ids, instructions;
    for (std::size_t at = 0; at < stream.size();) {
      const std::size_t n = std::min<std::size_t>(1 + random() % 7, stream.size() - at);
      parser.feed(std::span<const std::uint8_t>(stream.data() + at, n));
      at += n;
      while (parser.next(packet)) {
        ids.push_back(packet.id);
        instructions.push_back(packet.instruction);
      }
    }
    EXPECT_EQ(ids, (Bytes{1, 1, 0xFE}));
    EXPECT_EQ(instructions, (Bytes{0x55, 0x01, 0x83}));
    EXPECT_EQ(parser.counters().garbage_bytes, 0u);
    EXPECT_EQ(parser.counters().crc_errors, 0u);
  }
}

TEST(DynamixelParser, GarbageBeforeAPacketIsSkippedAndCounted) {
  // Header-like fragments in the garbage must not capture the parser.
  Bytes stream{0x00, 0xFF, 0xFF, 0xFD, 0x07, 0xFF, 0x12};
  const std::size_t garbage = stream.size();
  stream.insert(stream.end(), kStatusPosition166.begin(), kStatusPosition166.end());
  PacketParser parser;
  Packet packet;
  for (const std::uint8_t b : stream) parser.feed(std::span<const std::uint8_t>(&b, 1));
  ASSERT_TRUE(parser.next(packet));
  EXPECT_EQ(littleEndian(packet.params, 0, 4), 166u);
  EXPECT_EQ(parser.counters().garbage_bytes, garbage);
  EXPECT_FALSE(parser.next(packet));
}

TEST(DynamixelParser, ABadCrcIsCountedAndTheNextPacketStillArrives) {
  Bytes corrupt = kStatusPosition166;
  corrupt[9] ^= 0x01;  // a flipped bit in the data
  Bytes stream = corrupt;
  stream.insert(stream.end(), kPingId1.begin(), kPingId1.end());
  PacketParser parser;
  parser.feed(stream);
  Packet packet;
  ASSERT_TRUE(parser.next(packet));
  EXPECT_EQ(packet.instruction, static_cast<std::uint8_t>(Instruction::kPing));
  EXPECT_EQ(parser.counters().crc_errors, 1u);
  EXPECT_EQ(parser.counters().packets, 1u);
}

TEST(DynamixelParser, AnImpossibleLengthDoesNotStallTheStream) {
  // LEN = 0xFFFF would wait for 64 KiB that never come; a packet is found behind it instead.
  Bytes stream{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0xFF, 0xFF};
  stream.insert(stream.end(), kPingId1.begin(), kPingId1.end());
  PacketParser parser;
  parser.feed(stream);
  Packet packet;
  ASSERT_TRUE(parser.next(packet));
  EXPECT_EQ(packet.instruction, static_cast<std::uint8_t>(Instruction::kPing));
  EXPECT_EQ(parser.counters().bad_packets, 1u);
}

}  // namespace
}  // namespace freefloat::dynamixel
