#pragma once
// The shipped spatial campaign, for the spatial tests.
#include <cstdlib>
#include <string>

#include "freefloat/experiment/spatial_campaign.hpp"

namespace freefloat::test {

inline std::string experimentPath(const std::string& file) {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  return std::string(dir ? dir : ".") + "/experiments/" + file;
}

inline const SpatialCampaign& spatialCampaign() {
  static const SpatialCampaign c = loadSpatialCampaign(experimentPath("spatial_campaign.yaml"));
  return c;
}

/// Set 1, the one compared with the thesis (docs/campaign.md).
inline const ExcitationSet& comparedSet() { return spatialCampaign().sets.front(); }

}  // namespace freefloat::test
