// The Lua runtime: the sandbox opens only what it should, the instruction budget stops a
// runaway loop at its line, and every error reads FILE:LINE: message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <lua.hpp>

#include "freefloat/script/lua_state.hpp"

namespace freefloat {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

bool evaluatesTrue(LuaState& lua, const std::string& expression) {
  lua.loadString("return " + expression, "check.lua");
  lua.call(0, 1);
  const bool yes = lua_toboolean(lua.get(), -1) != 0;
  lua_pop(lua.get(), 1);
  return yes;
}

TEST(LuaSandbox, OpensBaseMathStringTableAndNothingThatReachesTheMachine) {
  LuaState lua;
  EXPECT_TRUE(evaluatesTrue(lua,
                            "type(math.sin) == 'function' and type(string.format) == 'function' and "
                            "type(table.insert) == 'function' and type(pairs) == 'function'"));
  for (const char* name : {"io", "os", "require", "package", "dofile", "loadfile", "load", "debug"})
    EXPECT_TRUE(evaluatesTrue(lua, std::string(name) + " == nil")) << name;
}

TEST(LuaSandbox, AllowIoOpensIoOsAndRequire) {
  LuaState lua({.allow_io = true});
  EXPECT_TRUE(evaluatesTrue(lua,
                            "type(io.open) == 'function' and type(os.time) == 'function' and "
                            "type(require) == 'function'"));
  EXPECT_TRUE(evaluatesTrue(lua, "debug == nil"));  // never: it can break the sandbox's own hooks
}

TEST(LuaBudget, StopsARunawayLoopAtItsLine) {
  LuaState lua({.instruction_budget = 100000});
  lua.loadString("local n = 0\nwhile true do\n  n = n + 1\nend\n", "spin.lua");
  try {
    lua.call(0, 0);
    FAIL() << "the loop ran past its budget";
  } catch (const ScriptError& e) {
    EXPECT_THAT(e.what(), StartsWith("spin.lua:"));
    EXPECT_THAT(e.what(), HasSubstr("ran past its instruction budget of 100000"));
  }
  // A new budget: the state is usable again.
  lua.resetBudget();
  EXPECT_TRUE(evaluatesTrue(lua, "1 + 1 == 2"));
}

TEST(LuaBudget, IsPerResetNotPerState) {
  // 1000 calls of a loop of ~100 instructions each, with a budget of 10000 renewed per call.
  LuaState lua({.instruction_budget = 10000});
  lua.loadString("function f() local s = 0 for i = 1, 20 do s = s + i end return s end", "f.lua");
  lua.call(0, 0);
  for (int k = 0; k < 1000; ++k) {
    lua.resetBudget();
    lua_getglobal(lua.get(), "f");
    lua.call(0, 1);
    ASSERT_EQ(lua_tointeger(lua.get(), -1), 210);
    lua_pop(lua.get(), 1);
  }
}

TEST(LuaErrors, ReadFileLineMessage) {
  LuaState lua;
  try {
    lua.loadString("local x = 1\nlocal y = = 2\n", "syntax.lua");
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_THAT(e.what(), StartsWith("syntax.lua:2:"));
  }
  lua.loadString("local t = nil\n\nreturn t.x\n", "runtime.lua");
  try {
    lua.call(0, 1);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_THAT(e.what(), StartsWith("runtime.lua:3: attempt to index a nil value"));
  }
  lua.loadString("error('my reason')", "raise.lua");
  EXPECT_THROW(
      {
        try {
          lua.call(0, 0);
        } catch (const ScriptError& e) {
          EXPECT_STREQ(e.what(), "raise.lua:1: my reason");
          throw;
        }
      },
      ScriptError);
  EXPECT_THROW(lua.loadFile("/nonexistent/x.lua"), ScriptError);
}

TEST(LuaErrors, ABudgetOutsideIntsRangeIsRefused) {
  EXPECT_THROW(LuaState({.instruction_budget = 0}), std::invalid_argument);
  EXPECT_THROW(LuaState({.instruction_budget = 1L << 40}), std::invalid_argument);
}

}  // namespace
}  // namespace freefloat
