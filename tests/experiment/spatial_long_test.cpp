// A simulated minute of the spatial testbed (labelled `long`: the asan preset skips it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "spatial_support.hpp"

namespace freefloat {
namespace {

using test::comparedSet;

// A minute of FF-OS: the force loop's errors integrate into drift, which walks the platform out
// of its joints' ranges and speeds; the CoM regulator (the free SR's CoM does not move) holds it.
TEST(SpatialEmulation, TheComRegulatorKeepsALongRunWithinThePlatformsLimits) {
  SpatialCampaign c = test::spatialCampaign();
  c.duration = 60.0;
  const SpatialTrajectory free = runSpatial(c, comparedSet(), SpatialRun::Free);
  const SpatialTrajectory held = runSpatial(c, comparedSet(), SpatialRun::FfOs);
  c.ff_os.com_kp = c.ff_os.com_kd = 0.0;
  const SpatialTrajectory loose = runSpatial(c, comparedSet(), SpatialRun::FfOs);
  const SpatialMetrics h = compare(held, free), l = compare(loose, free);
  std::printf(
      "60 s FF-OS: with the CoM regulator pos %.3g m, euler %.3g rad, peaks speed %.3g torque %.3g "
      "position %.3g; without pos %.3g m, peaks %.3g %.3g %.3g\n",
      h.pos_rms, h.euler_rms, held.peak_speed_ratio, held.peak_torque_ratio, held.peak_position_ratio,
      l.pos_rms, loose.peak_speed_ratio, loose.peak_torque_ratio, loose.peak_position_ratio);
  EXPECT_LT(held.peak_speed_ratio, 1.0);
  EXPECT_LT(held.peak_torque_ratio, 1.0);
  EXPECT_LT(held.peak_position_ratio, 1.0);
  EXPECT_LT(h.pos_rms, 0.25 * l.pos_rms);
  EXPECT_GT(std::max({loose.peak_speed_ratio, loose.peak_torque_ratio, loose.peak_position_ratio}), 1.0);
}

}  // namespace
}  // namespace freefloat
