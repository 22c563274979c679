// The campaigns and the lab run on several threads give the numbers one thread gives, bit for
// bit (each set or variant runs whole on one thread). Labelled `parallel`: CI runs it under
// ThreadSanitizer.
#include <gtest/gtest.h>

#include <cstdlib>

#include "freefloat/experiment/planar_campaign.hpp"
#include "freefloat/experiment/planar_lab.hpp"
#include "freefloat/experiment/spatial_campaign.hpp"

namespace freefloat {
namespace {

std::string experiment(const std::string& file) {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  return std::string(dir ? dir : ".") + "/experiments/" + file;
}

TEST(ParallelCampaign, ThreadsDoNotChangeTheNumbers) {
  const std::vector<std::string> shorter{"duration=0.3"};
  PlanarCampaign c = loadPlanarCampaign(experiment("planar_campaign.yaml"), shorter);
  c.sets = {c.sets[0], c.sets[32], c.sets[48]};  // an arm set, a thruster set, a servo test
  for (std::size_t k = 0; k < c.sets.size(); ++k) c.sets[k].number = static_cast<int>(k) + 1;
  const std::array<int, 1> keep{2};
  const CampaignOutcome one = runPlanarCampaign(c, 1, keep), three = runPlanarCampaign(c, 3, keep);
  ASSERT_EQ(one.sets.size(), 3u);
  for (std::size_t s = 0; s < 3; ++s)
    for (std::size_t k = 0; k < kComparedRuns.size(); ++k) {
      EXPECT_EQ(values(one.sets[s].metrics[k]), values(three.sets[s].metrics[k]));
      EXPECT_EQ(values(one.sets[s].quality[k]), values(three.sets[s].quality[k]));
    }
  EXPECT_TRUE(one.sets[0].runs.empty());
  ASSERT_EQ(three.sets[1].runs.size(), kPlanarRuns.size());  // kept for figures
  EXPECT_EQ(one.sets[1].runs[5].pose, three.sets[1].runs[5].pose);
}

TEST(ParallelLab, ThreadsDoNotChangeTheNumbers) {
  const std::vector<std::string> shorter{"duration=0.5"};
  const PlanarLab lab = loadPlanarLab(experiment("planar_lab.yaml"), shorter);
  const std::vector<LabRun> one = runPlanarLab(lab, 1), three = runPlanarLab(lab, 3);
  ASSERT_EQ(one.size(), 3u);
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].rms_fx, three[k].rms_fx) << one[k].name;
    EXPECT_EQ(one[k].com_drift_final, three[k].com_drift_final) << one[k].name;
    EXPECT_EQ(one[k].series, three[k].series) << one[k].name;
  }
}

TEST(ParallelSpatialCampaign, ThreadsDoNotChangeTheNumbers) {
  const std::vector<std::string> shorter{"duration=0.2"};
  const SpatialCampaign c = loadSpatialCampaign(experiment("spatial_campaign.yaml"), shorter);
  const SpatialOutcome one = runSpatialCampaign(c, 1), three = runSpatialCampaign(c, 3);
  ASSERT_EQ(one.sets.size(), c.sets.size());
  for (std::size_t s = 0; s < one.sets.size(); ++s)
    for (std::size_t k = 0; k < 2; ++k)
      EXPECT_EQ(values(one.sets[s].metrics[k]), values(three.sets[s].metrics[k]));
  ASSERT_EQ(three.sets[0].runs.size(), kSpatialRuns.size());  // the figure set's trajectories
  EXPECT_EQ(one.sets[0].runs[2].position, three.sets[0].runs[2].position);
}

}  // namespace
}  // namespace freefloat
