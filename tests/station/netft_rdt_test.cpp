// The RDT request and record on the wire, byte for byte against the RDT interface's canonical
// packets and example record.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "freefloat/station/netft_rdt.hpp"

namespace freefloat {
namespace {

using RdtBytes = std::array<std::uint8_t, kRdtRequestSize>;

TEST(NetFtRdt, RequestsAreTheCanonicalPackets) {
  EXPECT_EQ(encodeRdtRequest({RdtCommand::kStartRealtime, 0}),
            (RdtBytes{0x12, 0x34, 0x00, 0x02, 0, 0, 0, 0}));
  EXPECT_EQ(encodeRdtRequest({RdtCommand::kStop, 0}), (RdtBytes{0x12, 0x34, 0x00, 0x00, 0, 0, 0, 0}));
  EXPECT_EQ(encodeRdtRequest({RdtCommand::kSetSoftwareBias, 0}),
            (RdtBytes{0x12, 0x34, 0x00, 0x42, 0, 0, 0, 0}));
  EXPECT_EQ(encodeRdtRequest({RdtCommand::kStartBuffered, 0}),
            (RdtBytes{0x12, 0x34, 0x00, 0x03, 0, 0, 0, 0}));
}

TEST(NetFtRdt, SampleCountIsAll32BitsBigEndian) {
  // Not the low 16 bits twice (a bug a public driver had).
  EXPECT_EQ(encodeRdtRequest({RdtCommand::kStartRealtime, 0x01020304}),
            (RdtBytes{0x12, 0x34, 0x00, 0x02, 0x01, 0x02, 0x03, 0x04}));
  const auto back = decodeRdtRequest(encodeRdtRequest({RdtCommand::kStartBuffered, 0xDEADBEEF}));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->command, RdtCommand::kStartBuffered);
  EXPECT_EQ(back->sample_count, 0xDEADBEEFu);
}

TEST(NetFtRdt, RequestsWithABadHeaderOrLengthAreRefused) {
  const RdtBytes bad_header{0x12, 0x35, 0x00, 0x02, 0, 0, 0, 0};
  EXPECT_FALSE(decodeRdtRequest(bad_header).has_value());
  const std::array<std::uint8_t, 7> short_request{0x12, 0x34, 0x00, 0x02, 0, 0, 0};
  EXPECT_FALSE(decodeRdtRequest(short_request).has_value());
}

// An RDT record: rdt=1, ft=1000, status=0, Fx=+1.5 N, Tz=-0.02 N m at 1e6 counts per unit.
constexpr std::array<std::uint8_t, kRdtRecordSize> kExampleRecord{
    0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x03, 0xE8, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x16, 0xE3, 0x60, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xFF, 0xFF, 0xB1, 0xE0};

TEST(NetFtRdt, TheExampleRecordDecodesToItsWrench) {
  const auto record = decodeRdtRecord(kExampleRecord);
  ASSERT_TRUE(record.has_value());
  EXPECT_EQ(record->rdt_sequence, 1u);
  EXPECT_EQ(record->ft_sequence, 1000u);
  EXPECT_EQ(record->status, 0u);
  const Vector6 w = wrenchFromCounts(record->counts, NetFtScale{});
  Vector6 expected;
  expected << 1.5, 0.0, 0.0, 0.0, 0.0, -0.02;
  EXPECT_LT((w - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(NetFtRdt, TheExampleWrenchEncodesToTheExampleRecord) {
  Vector6 w;
  w << 1.5, 0.0, 0.0, 0.0, 0.0, -0.02;
  RdtRecord record;
  record.rdt_sequence = 1;
  record.ft_sequence = 1000;
  record.counts = countsFromWrench(w, NetFtScale{});
  EXPECT_EQ(encodeRdtRecord(record), kExampleRecord);
}

TEST(NetFtRdt, RecordsRoundTripWithExtremeFields) {
  RdtRecord record;
  record.rdt_sequence = 0xFFFFFFFF;
  record.ft_sequence = 0x80000001;
  record.status = 0x80000000;
  record.counts = {INT32_MIN, INT32_MAX, -1, 0, 1, -123456789};
  const auto back = decodeRdtRecord(encodeRdtRecord(record));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->rdt_sequence, record.rdt_sequence);
  EXPECT_EQ(back->ft_sequence, record.ft_sequence);
  EXPECT_EQ(back->status, record.status);
  EXPECT_EQ(back->counts, record.counts);
  EXPECT_FALSE(decodeRdtRecord(std::span<const std::uint8_t>(kExampleRecord.data(), 35)).has_value());
}

TEST(NetFtRdt, ForcesAndTorquesUseTheirOwnCountsPerUnit) {
  const NetFtScale scale{1000.0, 100000.0};
  Vector6 w;
  w << 1.0, -2.0, 3.0, 0.1, -0.2, 0.3;
  const auto counts = countsFromWrench(w, scale);
  EXPECT_EQ(counts, (std::array<std::int32_t, 6>{1000, -2000, 3000, 10000, -20000, 30000}));
  EXPECT_LT((wrenchFromCounts(counts, scale) - w).cwiseAbs().maxCoeff(), 1e-12);
  Vector6 too_big = w;
  too_big[0] = 3e6;  // 3e9 counts
  EXPECT_THROW((void)countsFromWrench(too_big, scale), std::domain_error);
}

}  // namespace
}  // namespace freefloat
