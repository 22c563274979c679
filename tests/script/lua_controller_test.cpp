// Lua controllers: ticked like the C++ ones (their commands saturated by the loop, their
// signals published), their parameters and context from the scenario, and their mistakes
// named with the file and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "script_fixture.hpp"

namespace freefloat {
namespace {

using ::testing::HasSubstr;

using LuaControllerTest = test::ScriptRun;

constexpr const char* kInstruments =
    "instruments: {encoders: {rp_x: {counts_per_revolution: 2000}, rp_psi: {counts_per_revolution: 2000}}}\n";

TEST_F(LuaControllerTest, CommandsItsOutputsThroughTheLoopsSaturation) {
  write("push.lua", R"(
local params, context = ...
local psi = context.encoder.rp_psi
local c = {outputs = {"V:rp_x", "V:rp_y"}, signals = {{"lua/fz", "N"}, {"lua/psi", "rad"}, {"lua/max", "V"}}}
function c.update(m, u, s)
  u[1] = params.volts
  u[2] = params.volts * 10          -- past the 48 V the scenario allows
  s[1], s[2], s[3] = m.wrench[3], m.encoders[psi], context.input["V:rp_y"].max
end
return c
)");
  const Scenario sc = scenario(std::string(kInstruments) +
                               "inputs: {V:rp_x: {min: -48, max: 48}, V:rp_y: {min: -48, max: 48}}\n"
                               "controller: {lua: {file: push.lua, volts: 6}}\n");
  const auto sim = simulation(sc);
  (void)sim->run();
  EXPECT_EQ(value(*sim, "/u/voltage/rp_x"), 6.0);
  EXPECT_EQ(value(*sim, "/u/voltage/rp_y"), 48.0);
  EXPECT_EQ(value(*sim, "/controller/lua/max"), 48.0);
  EXPECT_EQ(value(*sim, "/controller/lua/fz"), value(*sim, "/ft/measured/fz"));
  EXPECT_EQ(value(*sim, "/controller/lua/psi"), value(*sim, "/encoder/rp_psi"));
}

TEST_F(LuaControllerTest, MistakesNameTheFileAndLine) {
  const auto errorOf = [&](const std::string& lua) -> std::string {
    write("c.lua", lua);
    try {
      const auto sim = simulation(scenario(std::string(kInstruments) + "controller: {lua: {file: c.lua}}\n"));
      (void)sim->run();
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(errorOf("return 3"), HasSubstr("c.lua: returns a number; expected the controller"));
  EXPECT_THAT(errorOf("return {update = function() end}"), HasSubstr("c.lua: the controller has no outputs"));
  EXPECT_THAT(errorOf("return {outputs = {'V:rp_x'}}"),
              HasSubstr("c.lua: the controller has no update function"));
  // An output that is not an input: the scenario's line, and what there is.
  const std::string unknown = errorOf("return {outputs = {'V:rp_q'}, update = function() end}");
  EXPECT_THAT(unknown, HasSubstr("scenario.yaml:"));
  EXPECT_THAT(unknown, HasSubstr("V:rp_q"));
  EXPECT_THAT(errorOf("local c = {outputs = {'V:rp_x'}}\nfunction c.update(m, u, s)\nend\nreturn c\n"),
              HasSubstr("c.lua:2: update left u[1] (V:rp_x) nil; expected a number"));
  EXPECT_THAT(errorOf("local c = {outputs = {'V:rp_x'}}\nfunction c.update(m, u, s)\n  u[1] = "
                      "m.nothing.x\nend\nreturn c\n"),
              HasSubstr("c.lua:3: attempt to index a nil value (field 'nothing')"));
}

}  // namespace
}  // namespace freefloat
