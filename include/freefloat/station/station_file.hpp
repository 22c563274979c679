#pragma once
// STATION.yaml (docs/station.md): the scenario whose controllers the station runs (and whose
// plant the `sim` backend simulates), the devices and their backends, the watchdogs, the soft
// limits, the loop's timing and the log. Every error names file, line, key and what was
// expected.
#include <filesystem>
#include <span>
#include <string>

#include "freefloat/station/station.hpp"

namespace freefloat::station {

/// What the file says, ready to become a Station.
struct StationFile {
  std::filesystem::path file;
  std::filesystem::path scenario;  ///< the scenario file it names
  StationSetup setup;
};

/// Loads STATION.yaml with its includes, applies each "key.path=value" override (station keys,
/// and `scenario.KEY=VALUE` for the scenario's), builds the scenario's controllers and every
/// device. Throws ConfigError at the key, or what a device's backend throws when it opens.
StationFile loadStation(const std::filesystem::path& path, std::span<const std::string> overrides = {});

}  // namespace freefloat::station
