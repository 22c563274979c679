#pragma once
// Default parameters of an ATI Mini40-class six-axis sensor.
// Sources are in docs/sensing.md; EST marks a value no citable source gave.
#include <array>
#include <string_view>

#include "freefloat/sensing/gauge_sampler.hpp"
#include "freefloat/sensing/wrench_sampler.hpp"

namespace freefloat {

/// One calibration of a sensor body: rated range and resolution per axis, ATI order,
/// N and N·m.
struct ForceTorqueRating {
  std::string_view calibration;
  std::array<double, 6> range;
  std::array<double, 6> resolution;
};

/// SI-40-2: ranges from ATI's calibration file FT7928.cal (its `max`); resolution EST.
inline constexpr ForceTorqueRating kMini40SI40_2{
    "SI-40-2",
    {40.0, 40.0, 120.0, 2.0, 2.0, 2.0},
    {1.0 / 100, 1.0 / 100, 1.0 / 50, 1.0 / 4000, 1.0 / 4000, 1.0 / 4000}};

/// SI-80-4: ranges from the calibration file of Mini40 FT12288 (its quote gives no Tz: 4 N·m is
/// inferred); resolution EST.
inline constexpr ForceTorqueRating kMini40SI80_4{
    "SI-80-4",
    {80.0, 80.0, 240.0, 4.0, 4.0, 4.0},
    {1.0 / 50, 1.0 / 50, 1.0 / 25, 1.0 / 2000, 1.0 / 2000, 1.0 / 2000}};

/// SI-20-1: EST throughout (ranges from ATI's SI-<Fxy>-<Txyz> naming and the 3:1 Fz:Fxy of the others).
inline constexpr ForceTorqueRating kMini40SI20_1{
    "SI-20-1",
    {20.0, 20.0, 60.0, 1.0, 1.0, 1.0},
    {1.0 / 200, 1.0 / 200, 1.0 / 100, 1.0 / 8000, 1.0 / 8000, 1.0 / 8000}};

/// Gauge-amplifier output range of the Mini40 DAQ transducer, ±10 V (FT7928.cal OutputRange).
inline constexpr double kMini40OutputRangeVolts = 10.0;
/// Gauge voltage noise σ, V: EST, chosen so that C maps it to one SI-40-2 count on Fx.
inline constexpr double kMini40GaugeNoiseVolts = 0.6e-3;
/// ADC step, V: EST, a 16-bit converter over ±10 V.
inline constexpr double kDaqAdcStepVolts = 20.0 / 65536.0;

Vector6 toVector6(const std::array<double, 6>& a);

/// The wrench path of a sensor of this rating as it comes from the box: noise σ = 1 count
/// (EST), quantisation to the resolution, saturation at the rated range.
/// Bias, drift, latency and misalignment stay off: they belong to a run, not to the sensor.
WrenchImperfections typicalWrenchImperfections(const ForceTorqueRating& rating);

/// The gauge path of the Mini40 through a DAQ card: noise kMini40GaugeNoiseVolts, ADC step
/// kDaqAdcStepVolts, saturation at kMini40OutputRangeVolts; the rest off.
GaugeImperfections typicalGaugeImperfections();

}  // namespace freefloat
