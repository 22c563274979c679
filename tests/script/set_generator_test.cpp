// Campaign sets from a Lua generator: the shipped one repeats for a seed and changes with it,
// its sets read as a sets file's would, and its mistakes name the script.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "freefloat/experiment/excitation_sets.hpp"
#include "freefloat/io/config_tree.hpp"
#include "freefloat/script/lua_state.hpp"

namespace freefloat {
namespace {

using ::testing::HasSubstr;

const std::vector<std::string> kInputs{"V:sr_wheel", "V:sr_joint1", "V:sr_joint2", "V:sr_joint3",
                                       "V:sr_joint4"};
const std::vector<std::string> kJoints{"sr_wheel", "sr_joint1", "sr_joint2", "sr_joint3", "sr_joint4"};

std::filesystem::path shipped() {
  const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  return std::filesystem::path(dir ? dir : ".") / "experiments" / "planar_sets_random.lua";
}

TEST(SetGenerator, TheShippedOneRepeatsForASeedAndChangesWithIt) {
  const auto a = loadExcitationSets(shipped(), kInputs, kJoints, 7);
  const auto b = loadExcitationSets(shipped(), kInputs, kJoints, 7);
  const auto c = loadExcitationSets(shipped(), kInputs, kJoints, 8);
  ASSERT_EQ(a.size(), 12u);
  ASSERT_EQ(c.size(), 12u);
  bool differs = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].name, b[k].name);
    ASSERT_EQ(a[k].inputs.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      const Excitation& e = a[k].inputs[i].excitation;
      EXPECT_EQ(e.kind, Excitation::Kind::Sine);
      EXPECT_EQ(e.amplitude, b[k].inputs[i].excitation.amplitude);  // bit for bit
      EXPECT_GE(e.amplitude, 1.0);
      EXPECT_LE(e.amplitude, 2.5);
      EXPECT_NEAR(e.frequency * 2 * M_PI, a[k].omega, 1e-12);  // omega read as the files' omega
      differs = differs || e.amplitude != c[k].inputs[i].excitation.amplitude;
    }
    EXPECT_EQ(a[k].number, static_cast<int>(k) + 1);
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a[0].group, "random arm (seed 7)");
}

TEST(SetGenerator, MistakesNameTheScript) {
  const auto dir = std::filesystem::temp_directory_path() / "freefloat_set_generator";
  std::filesystem::create_directories(dir);
  const auto errorOf = [&](const std::string& lua) -> std::string {
    std::ofstream(dir / "gen.lua") << lua;
    try {
      (void)loadExcitationSets(dir / "gen.lua", kInputs, kJoints);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(errorOf("local x = nil\nreturn x.y\n"), HasSubstr("gen.lua:2: attempt to index a nil value"));
  EXPECT_THAT(errorOf("return 5\n"), HasSubstr("gen.lua: returns no sets"));
  EXPECT_THAT(errorOf("return {{name = 'a', inputs = {['V:nothing'] = {constant = 1}}}}\n"),
              HasSubstr("gen.lua: sets[0].inputs.V:nothing: no input"));
  EXPECT_THAT(errorOf("return {{name = 'a', inputs = {['V:sr_joint1'] = {constant = 1}}, color = 3}}\n"),
              HasSubstr("color"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace freefloat
