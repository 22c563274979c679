// The property tree: handles that survive growth, O(1) values, globs, and errors that say
// what is wrong and what was meant.
#include "freefloat/sim/property_tree.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace freefloat {
namespace {

using ::testing::HasSubstr;

/// The message of the PropertyError that `f` throws ("" if it throws none).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const PropertyError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> paths(const PropertyTree& tree, const std::vector<Property>& handles) {
  std::vector<std::string> out;
  out.reserve(handles.size());
  for (Property p : handles) out.push_back(tree.path(p));
  return out;
}

/// A few signals of the planar testbed, as the run loop would publish them.
PropertyTree testbedTree() {
  PropertyTree tree;
  tree.add("/time", "s", "simulation time");
  tree.addVector("/rp/q", {"x", "y", "psi"}, {"m", "m", "rad"});
  tree.addVector("/rp/v", {"x", "y", "psi"}, {"m/s", "m/s", "rad/s"});
  tree.addVector("/ft/wrench", {"fx", "fy", "fz", "tx", "ty", "tz"}, {"N", "N", "N", "N m", "N m", "N m"});
  tree.addVector("/sr/momentum/linear", {"x", "y", "z"}, "kg m/s");
  tree.addVector("/sr/momentum/angular", {"x", "y", "z"}, "kg m^2/s");
  tree.add("/sr/q/joint1", "rad");
  return tree;
}

TEST(PropertyTree, HandlesAndValuesSurviveLaterAdditions) {
  PropertyTree tree;
  const Property a = tree.add("/a", "m");
  tree.set(a, 1.25);
  std::vector<Property> later;
  later.reserve(1000);
  for (int k = 0; k < 1000; ++k) later.push_back(tree.add("/b/p" + std::to_string(k), ""));  // reallocates
  EXPECT_EQ(tree.value(a), 1.25);
  EXPECT_EQ(tree.path(a), "/a");
  EXPECT_EQ(tree.unit(a), "m");
  EXPECT_EQ(tree.resolve("/a"), a);
  EXPECT_EQ(tree.resolve("/b/p999"), later.back());
  EXPECT_EQ(tree.size(), 1001);
}

TEST(PropertyTree, SetAndGetByHandleAndByBlock) {
  PropertyTree tree;
  const Property t = tree.add("/time", "s", "simulation time");
  EXPECT_EQ(tree.value(t), 0.0);  // a new property reads 0
  tree.set(t, 0.5);
  EXPECT_EQ(tree.value(t), 0.5);
  EXPECT_EQ(tree.description(t), "simulation time");

  const std::vector<std::string> joints{"rp_x", "rp_y", "rp_psi"};
  const PropertyBlock q = tree.addVector("/rp/q", joints, "m");
  ASSERT_EQ(q.size, 3);
  EXPECT_EQ(tree.path(q[2]), "/rp/q/rp_psi");
  const VectorX x = (VectorX(3) << 1.0, -2.0, 3.5).finished();
  tree.set(q, x);
  EXPECT_EQ(tree.value(q[1]), -2.0);
  VectorX y(3);
  tree.get(q, y);
  EXPECT_EQ(y, x);
  tree.set(q[0], 7.0);
  EXPECT_EQ(tree.view(q)[0], 7.0);
  const std::vector<double> z{4.0, 5.0, 6.0};
  tree.set(q, std::span<const double>(z));
  EXPECT_EQ(tree.value(q[2]), 6.0);
  // A fixed-size vector (the wrench, Vector6) publishes the same way.
  const PropertyBlock w = tree.addVector("/ft/wrench", {"fx", "fy", "fz", "tx", "ty", "tz"},
                                         {"N", "N", "N", "N m", "N m", "N m"});
  tree.set(w, Vector6::LinSpaced(1.0, 6.0));
  EXPECT_EQ(tree.value(w[5]), 6.0);
  EXPECT_EQ(tree.unit(w[3]), "N m");
  EXPECT_EQ(tree.unit(w[0]), "N");
}

TEST(PropertyTree, FindAndResolve) {
  const PropertyTree tree = testbedTree();
  EXPECT_EQ(tree.find("/ft/wrench/tz").value(), tree.resolve("/ft/wrench/tz"));
  EXPECT_FALSE(tree.find("/ft/wrench/tw").has_value());
  EXPECT_FALSE(tree.find("/ft/wrench").has_value());  // a group, not a property
  EXPECT_FALSE(tree.find("not a path").has_value());
}

TEST(PropertyTree, StarMatchesWithinOneSegment) {
  const PropertyTree tree = testbedTree();
  EXPECT_EQ(paths(tree, tree.match("/rp/q/*")),
            (std::vector<std::string>{"/rp/q/x", "/rp/q/y", "/rp/q/psi"}));
  EXPECT_EQ(paths(tree, tree.match("/rp/*/psi")), (std::vector<std::string>{"/rp/q/psi", "/rp/v/psi"}));
  EXPECT_EQ(paths(tree, tree.match("/ft/wrench/t*")),
            (std::vector<std::string>{"/ft/wrench/tx", "/ft/wrench/ty", "/ft/wrench/tz"}));
  EXPECT_EQ(paths(tree, tree.match("/*/q/*s*")), (std::vector<std::string>{"/rp/q/psi"}));
  EXPECT_TRUE(tree.match("/rp/*").empty());  // one segment: /rp/q is a group, not a property
  EXPECT_TRUE(tree.match("/sr/*/x").empty());
}

TEST(PropertyTree, QuestionMarkMatchesOneCharacter) {
  const PropertyTree tree = testbedTree();
  EXPECT_EQ(paths(tree, tree.match("/ft/wrench/f?")),
            (std::vector<std::string>{"/ft/wrench/fx", "/ft/wrench/fy", "/ft/wrench/fz"}));
  EXPECT_EQ(paths(tree, tree.match("/ft/wrench/?z")),
            (std::vector<std::string>{"/ft/wrench/fz", "/ft/wrench/tz"}));
  EXPECT_TRUE(tree.match("/ft/wrench/f??").empty());
  EXPECT_TRUE(tree.match("/rp/q/p?").empty());  // ? is exactly one character
}

TEST(PropertyTree, DoubleStarMatchesAnyNumberOfSegments) {
  const PropertyTree tree = testbedTree();
  EXPECT_EQ(paths(tree, tree.match("/sr/**")),
            (std::vector<std::string>{"/sr/momentum/linear/x", "/sr/momentum/linear/y",
                                      "/sr/momentum/linear/z", "/sr/momentum/angular/x",
                                      "/sr/momentum/angular/y", "/sr/momentum/angular/z", "/sr/q/joint1"}));
  EXPECT_EQ(tree.match("/**").size(),
            static_cast<std::size_t>(tree.size()));  // everything, registration order
  EXPECT_EQ(tree.match("/**")[0], tree.resolve("/time"));
  // Zero segments: /**/x reaches /rp/q/x through two, /time/** does not reach /time's children (none).
  EXPECT_EQ(
      paths(tree, tree.match("/**/x")),
      (std::vector<std::string>{"/rp/q/x", "/rp/v/x", "/sr/momentum/linear/x", "/sr/momentum/angular/x"}));
  EXPECT_EQ(paths(tree, tree.match("/**/time")), (std::vector<std::string>{"/time"}));
  EXPECT_EQ(
      paths(tree, tree.match("/sr/**/linear/*")),
      (std::vector<std::string>{"/sr/momentum/linear/x", "/sr/momentum/linear/y", "/sr/momentum/linear/z"}));
  EXPECT_TRUE(tree.match("/ft/**/q").empty());
}

TEST(PropertyTree, MalformedPatternsAreErrors) {
  const PropertyTree tree = testbedTree();
  EXPECT_THAT(errorOf([&] { (void)tree.match("/sr/a**"); }), HasSubstr("'**' must be a whole segment"));
  EXPECT_THAT(errorOf([&] { (void)tree.match("sr/*"); }), HasSubstr("must start with '/'"));
  EXPECT_THAT(errorOf([&] { (void)tree.match("/sr/[xy]"); }), HasSubstr("segment '[xy]' has '['"));
}

TEST(PropertyTree, UnknownPathSuggestsTheClosest) {
  const PropertyTree tree = testbedTree();
  EXPECT_EQ(errorOf([&] { (void)tree.resolve("/ft/wrench/fq"); }),
            "unknown property '/ft/wrench/fq'; did you mean '/ft/wrench/fx'?");
  EXPECT_EQ(errorOf([&] { (void)tree.resolve("/rp/q/phi"); }),
            "unknown property '/rp/q/phi'; did you mean '/rp/q/psi'?");
  EXPECT_EQ(errorOf([&] { (void)tree.resolve("/sr/momentum/angualr/z"); }),
            "unknown property '/sr/momentum/angualr/z'; did you mean '/sr/momentum/angular/z'?");
  EXPECT_EQ(errorOf([&] { (void)PropertyTree().resolve("/a"); }),
            "unknown property '/a' (the tree is empty)");
  // A group names its properties instead.
  EXPECT_EQ(errorOf([&] { (void)tree.resolve("/rp/q"); }),
            "property '/rp/q' is a group of 3 properties, not a property: /rp/q/psi, /rp/q/x, /rp/q/y");
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
  EXPECT_EQ(editDistance("", "abc"), 3);
  EXPECT_EQ(editDistance("abc", "abc"), 0);
}

TEST(PropertyTree, PathsAreValidated) {
  PropertyTree tree;
  EXPECT_EQ(errorOf([&] { tree.add("rp/q/x", "m"); }), "property path 'rp/q/x': must start with '/'");
  EXPECT_EQ(errorOf([&] { tree.add("/rp//x", "m"); }), "property path '/rp//x': segment 2 is empty ('//')");
  EXPECT_EQ(errorOf([&] { tree.add("/rp/q/", "m"); }), "property path '/rp/q/': ends with '/'");
  EXPECT_EQ(errorOf([&] { tree.add("/u/V:rp_x", "V"); }),
            "property path '/u/V:rp_x': segment 'V:rp_x' has ':' (segments are letters, digits and '_')");
  EXPECT_EQ(errorOf([&] { tree.add("/rp/q x", "m"); }),
            "property path '/rp/q x': segment 'q x' has ' ' (segments are letters, digits and '_')");
  EXPECT_EQ(errorOf([&] { tree.add("/", "m"); }),
            "property path '/': the root is not a property; give a segment");
  EXPECT_EQ(errorOf([&] { tree.add("", "m"); }), "empty property path");
  EXPECT_EQ(
      errorOf([&] { tree.add("/a", "N,m"); }),
      "property '/a': unit 'N,m' has a character a CSV header cannot carry (control, non-ASCII, , ; \" [ ])");
  EXPECT_THAT(errorOf([&] { tree.add("/a", " m"); }), HasSubstr("leading or trailing space"));
  EXPECT_THAT(errorOf([&] { tree.add("/a", "N  m"); }), HasSubstr("double space"));
  EXPECT_EQ(tree.size(), 0);  // nothing half-added
  EXPECT_EQ(errorOf([&] { tree.add("/Rp_2/q9", "m"); }), "");
}

TEST(PropertyTree, DuplicatesAndLeafGroupClashesAreErrors) {
  PropertyTree tree;
  tree.add("/rp/q/x", "m");
  EXPECT_EQ(errorOf([&] { tree.add("/rp/q/x", "m"); }), "property '/rp/q/x' is already in the tree");
  EXPECT_EQ(errorOf([&] { tree.add("/rp/q", "m"); }),
            "property '/rp/q': that path is a group of 1 properties (e.g. /rp/q/x); a property is a leaf of "
            "the tree");
  EXPECT_EQ(errorOf([&] { tree.add("/rp/q/x/y", "m"); }),
            "property '/rp/q/x/y': '/rp/q/x' is a property, so it cannot be a group");
  EXPECT_EQ(tree.size(), 1);
}

TEST(PropertyTree, AddVectorIsAllOrNothing) {
  PropertyTree tree;
  tree.add("/u/rp_y", "V");
  EXPECT_EQ(errorOf([&] {
              tree.addVector("/u", {"rp_x", "rp_y", "rp_psi"}, "V");
            }),
            "property '/u/rp_y' is already in the tree");
  EXPECT_EQ(errorOf([&] { tree.addVector("/v", {"a", "a"}, "V"); }), "property '/v/a' is given twice");
  EXPECT_EQ(
      errorOf([&] { tree.addVector("/v", {"V:rp_x"}, "V"); }),
      "properties under '/v': name 'V:rp_x' is not a relative path (segments of letters, digits and '_', "
      "separated by '/')");
  EXPECT_EQ(errorOf([&] {
              tree.addVector("/v", {"a", "a/b"}, "V");
            }),
            "property '/v/a/b': '/v/a' is a property, so it cannot be a group");
  EXPECT_EQ(
      errorOf([&] {
        tree.addVector("/v", {"a/b", "a"}, "V");
      }),
      "property '/v/a': that path is a group of properties (e.g. /v/a/b); a property is a leaf of the tree");
  EXPECT_EQ(errorOf([&] { tree.addVector("/v", {"a//b"}, "V"); }),
            "property path '/v/a//b': segment 3 is empty ('//')");
  EXPECT_EQ(errorOf([&] {
              tree.addVector("/v", {"a", "b"}, {"V", "V", "V"});
            }),
            "properties under '/v': 2 names but 3 units");
  EXPECT_EQ(tree.size(), 1);
  const PropertyBlock u = tree.addVector("/u", {"rp_x", "rp_psi"}, "V");
  EXPECT_EQ(u.first, 1);
  EXPECT_EQ(u.size, 2);
  EXPECT_EQ(tree.resolve("/u/rp_psi"), u[1]);
  // Names may be relative paths: a planar root's coordinates, grouped inputs.
  const PropertyBlock q =
      tree.addVector("/q", {"root/x", "root/y", "root/psi", "sr_wheel"}, {"m", "m", "rad", "rad"});
  EXPECT_EQ(q.first, 3);
  EXPECT_EQ(tree.path(q[2]), "/q/root/psi");
  EXPECT_EQ(tree.unit(q[2]), "rad");
  EXPECT_EQ(tree.match("/q/root/*").size(), 3U);
}

TEST(PropertyTree, TopLevelNames) {
  EXPECT_EQ(testbedTree().topLevelNames(), (std::vector<std::string>{"/ft", "/rp", "/sr", "/time"}));
}

}  // namespace
}  // namespace freefloat
