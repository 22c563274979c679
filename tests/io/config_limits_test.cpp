// What a small hostile or mistaken configuration can cost: the loader bounds how far YAML's
// aliases, nesting and includes may expand, and names the file and line where it stopped,
// instead of running out of memory or stack (the inputs are generated here, not committed).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "freefloat/io/config_tree.hpp"

namespace freefloat {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

std::string errorOfString(const std::string& text) {
  try {
    (void)loadConfigString(text, "laughs.yaml", ".");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// Nine levels of ten aliases of the level below: 600 bytes that mean 10⁹ values.
std::string billionLaughs() {
  std::string y = "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int k = 1; k <= 9; ++k) {
    const std::string below = "*a" + std::to_string(k - 1);
    y += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
    for (int i = 0; i < 10; ++i) y += (i ? ", " : "") + below;
    y += "]\n";
  }
  return y;
}

TEST(ConfigLimits, NestedAliasesStopAtTheValueBudgetNamingTheLine) {
  const std::string text = billionLaughs();
  EXPECT_LT(text.size(), 700U);
  // The budget runs out inside the first level big enough to exceed it (10⁶ values: a6).
  EXPECT_THAT(
      errorOfString(text),
      MatchesRegex("laughs\\.yaml:[0-9]+:[0-9]+: the configuration expands to more than 250000 values "
                   "\\(aliases of aliases\\?\\); expected a configuration of at most that size"));
  // A few levels of the same aliases are an ordinary file (10⁴ values): aliases stay usable.
  std::string small;
  for (std::size_t line = 0, at = 0; line < 5; ++line) {
    const std::size_t end = text.find('\n', at);
    small += text.substr(at, end + 1 - at);
    at = end + 1;
  }
  EXPECT_NO_THROW((void)loadConfigString(small, "small.yaml", "."));
}

TEST(ConfigLimits, DeepNestingIsRefusedNotAStackOverflow) {
  const std::string deep = "a: " + std::string(300, '[') + std::string(300, ']') + "\n";
  EXPECT_THAT(errorOfString(deep), HasSubstr("nested more than 200 levels deep"));
  // Past yaml-cpp's own parser guard, the parser's error is reported at its line.
  const std::string deeper = "a: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  EXPECT_THAT(errorOfString(deeper), HasSubstr("laughs.yaml:1:"));
}

TEST(ConfigLimits, AMapOfManyKeysLoads) {
  std::string y;
  for (int k = 0; k < 20000; ++k) y += "key" + std::to_string(k) + ": " + std::to_string(k) + "\n";
  const ConfigNode n = loadConfigString(y, "many.yaml", ".");
  ASSERT_EQ(n.entries.size(), 20000U);
  EXPECT_EQ(n.entries.back().value.scalar, "19999");
  EXPECT_THAT(errorOfString(y + "key7: again\n"), HasSubstr("laughs.yaml:20001:1: key7: duplicate key"));
}

TEST(ConfigLimits, IncludesThatRepeatFilesExponentiallyAreBounded) {
  // f0 includes f1 twice, f1 includes f2 twice, ...: 2^12 reads of f12 without a bound.
  const auto dir = std::filesystem::temp_directory_path() / "freefloat_include_bomb_test";
  std::filesystem::create_directories(dir);
  for (int k = 0; k < 12; ++k) {
    const std::string next = "f" + std::to_string(k + 1) + ".yaml";
    std::ofstream(dir / ("f" + std::to_string(k) + ".yaml")) << "include: [" << next << ", " << next << "]\n";
  }
  std::ofstream(dir / "f12.yaml") << "x: 1\n";
  try {
    (void)loadConfigFile(dir / "f0.yaml");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(": include: more than 256 files read for one configuration"));
  }
  // Two levels of the same are fine.
  EXPECT_EQ(loadConfigFile(dir / "f10.yaml").find("x")->scalar, "1");
}

TEST(ConfigLimits, ADirectoryIsNotAnEmptyConfiguration) {
  const auto dir = std::filesystem::temp_directory_path() / "freefloat_config_dir_test";
  std::filesystem::create_directories(dir);
  try {
    (void)loadConfigFile(dir);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("' is a directory; expected a configuration file"));
  }
}

}  // namespace
}  // namespace freefloat
