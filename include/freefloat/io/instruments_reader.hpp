#pragma once
// One sensor path's imperfections as scenario files and the planar campaign's `sensor` write
// them (docs/scenario.md, instruments): six channels each, ATI order Fx Fy Fz Tx Ty Tz (or the
// six gauges), and the sensor frame's misalignment.
#include <initializer_list>

#include "freefloat/io/config_reader.hpp"
#include "freefloat/sensing/channel_chain.hpp"

namespace freefloat {

/// Reads `noise`, `bias`, `drift`, `saturation`, `resolution` (6 numbers each, in `unit`),
/// `latency` (whole samples) and `misalignment` (roll, pitch, yaw in rad) over the values
/// already in `channels` and `misalignment`. Throws ConfigError for any other key than these
/// and `also` (keys the caller reads itself from the same map, e.g. the campaign's `seed`).
void readChannelImperfections(const ConfigReader& r, ChannelImperfections& channels, Vector3& misalignment,
                              const char* unit, std::initializer_list<const char*> also = {});

}  // namespace freefloat
