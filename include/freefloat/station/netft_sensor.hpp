#pragma once
// The `netft` backend of the force-torque sensor: an ATI Net F/T box over UDP RDT
// (netft_rdt.hpp). Each read drains every record that arrived since the last tick and gives
// their mean (the box streams faster than the loop; the force loops want the oversampled
// value). For hardware-in-the-loop runs without hardware the device can own a NetFtEmulator
// on 127.0.0.1 that the simulated plant feeds.
#include <memory>

#include "freefloat/station/devices.hpp"
#include "freefloat/station/netft_emulator.hpp"
#include "freefloat/station/netft_rdt.hpp"

namespace freefloat::station {

class NetFtSensor final : public ForceTorqueSensor {
 public:
  /// `newest`: report the newest record instead of the mean. With `emulator`, the driver's
  /// address and port are the emulator's. Throws NetFtError.
  NetFtSensor(std::string name, NetFtDriverOptions options, bool newest = false,
              std::unique_ptr<NetFtEmulator> emulator = {});

  /// Requests the stream.
  void start() override;
  void stop() noexcept override;
  /// health(): fresh when a record arrived (a duplicate too), age since the last datagram, the newest
  /// record's rdt_sequence, errors = gaps + reordered + malformed, status = the newest status word (or 1 when
  /// some record of the tick had one and the newest has not).
  void read(Vector6& wrench) override;
  /// The box's software bias.
  void tare() override { driver_->bias(); }

  [[nodiscard]] const NetFtDriver& driver() const { return *driver_; }
  /// The emulated box (hardware-in-the-loop without hardware), or nullptr.
  [[nodiscard]] NetFtEmulator* emulator() { return emulator_.get(); }

 private:
  std::unique_ptr<NetFtEmulator> emulator_;  // before the driver: it must outlive it
  std::unique_ptr<NetFtDriver> driver_;
  bool newest_;
  std::uint64_t duplicates_ = 0;  // the driver's count at the last read
};

}  // namespace freefloat::station
