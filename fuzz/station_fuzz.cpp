// libFuzzer target: arbitrary bytes as what a serial line or the network delivers to the
// station's drivers. The Dynamixel stream parser takes them in chunks whose sizes the input's
// first byte sets; every packet it returns must re-encode to a frame it parses back to the
// same packet. Each 36-byte window is also decoded as a Net F/T RDT record. A crash, a
// sanitizer report, a leak, a hang or a broken round trip is a finding.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "freefloat/station/dynamixel_protocol.hpp"
#include "freefloat/station/netft_rdt.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using namespace freefloat;
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  const std::size_t chunk = 1 + data[0] % 64U;
  dynamixel::PacketParser parser;
  dynamixel::Packet packet;
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    parser.feed(bytes.subspan(at, std::min(chunk, bytes.size() - at)));
    while (parser.next(packet)) {
      // Built again (a status packet with its error byte) and parsed by a fresh parser: the same packet.
      std::vector<std::uint8_t> frame;
      if (packet.isStatus())
        dynamixel::buildStatus(packet.id, packet.error, packet.params, frame);
      else
        dynamixel::buildPacket(packet.id, packet.instruction, packet.params, frame);
      dynamixel::PacketParser again;
      again.feed(frame);
      dynamixel::Packet copy;
      if (!again.next(copy) || copy.id != packet.id || copy.instruction != packet.instruction ||
          copy.params != packet.params || (packet.isStatus() && copy.error != packet.error))
        std::abort();
    }
  }
  for (std::size_t at = 0; at + kRdtRecordSize <= bytes.size(); at += kRdtRecordSize)
    (void)decodeRdtRecord(bytes.subspan(at, kRdtRecordSize));
  (void)decodeRdtRequest(bytes.first(std::min<std::size_t>(bytes.size(), kRdtRequestSize)));
  return 0;
}
