#include "freefloat/script/lua_state.hpp"

#include <climits>
#include <fstream>
#include <iostream>
#include <sstream>

#include <lua.hpp>

namespace freefloat {

namespace {

LuaState*& owner(lua_State* L) { return *static_cast<LuaState**>(lua_getextraspace(L)); }

// The count hook: the budget is spent, so the call stops where it got to.
void budgetHook(lua_State* L, lua_Debug* ar) {
  lua_getinfo(L, "Sl", ar);
  lua_pushfstring(
      L, "%s:%d: ran past its instruction budget of %I in one call or tick (a loop that never ends?)",
      ar->short_src, ar->currentline, static_cast<lua_Integer>(owner(L)->options().instruction_budget));
  lua_error(L);
}

// print() to stderr: stdout carries what freefloat prints (a summary, --json).
int printToStderr(lua_State* L) {
  const int n = lua_gettop(L);
  for (int i = 1; i <= n; ++i) {
    std::size_t size = 0;
    const char* s = luaL_tolstring(L, i, &size);
    if (i > 1) std::cerr << '\t';
    std::cerr.write(s, static_cast<std::streamsize>(size));
    lua_pop(L, 1);
  }
  std::cerr << '\n';
  return 0;
}

}  // namespace

LuaState::LuaState(const LuaOptions& options) : L_(luaL_newstate()), options_(options) {
  if (L_ == nullptr) throw std::bad_alloc();
  if (options_.instruction_budget < 1 || options_.instruction_budget > INT_MAX) {
    lua_close(L_);
    throw std::invalid_argument("lua: the instruction budget must be in [1, " + std::to_string(INT_MAX) +
                                "]");
  }
  owner(L_) = this;
  const auto open = [this](const char* name, lua_CFunction f) {
    luaL_requiref(L_, name, f, 1);
    lua_pop(L_, 1);
  };
  open(LUA_GNAME, luaopen_base);
  open(LUA_MATHLIBNAME, luaopen_math);
  open(LUA_STRLIBNAME, luaopen_string);
  open(LUA_TABLIBNAME, luaopen_table);
  if (options_.allow_io) {
    open(LUA_IOLIBNAME, luaopen_io);
    open(LUA_OSLIBNAME, luaopen_os);
    open(LUA_LOADLIBNAME, luaopen_package);
  } else {
    // The base library's ways to read files or run bytecode (which can crash the VM).
    for (const char* name : {"dofile", "loadfile", "load"}) {
      lua_pushnil(L_);
      lua_setglobal(L_, name);
    }
  }
  lua_pushcfunction(L_, printToStderr);
  lua_setglobal(L_, "print");
  resetBudget();
}

LuaState::~LuaState() { lua_close(L_); }

void LuaState::resetBudget() {
  lua_sethook(L_, budgetHook, LUA_MASKCOUNT, static_cast<int>(options_.instruction_budget));
}

void LuaState::loadString(const std::string& text, const std::string& name) {
  const std::string chunk = "@" + name;
  if (luaL_loadbufferx(L_, text.data(), text.size(), chunk.c_str(), "t") != LUA_OK) {
    std::string message = lua_tostring(L_, -1);
    lua_pop(L_, 1);
    throw ScriptError(message);
  }
}

void LuaState::loadFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in) throw ScriptError(file.string() + ": cannot be read");
  // Lua shortens names past 60 characters from the left: a path under the working directory
  // is named relative to it.
  std::filesystem::path shown = file.lexically_normal();
  std::error_code ec;
  const std::filesystem::path relative = shown.lexically_proximate(std::filesystem::current_path(ec));
  if (!ec && !relative.empty() && *relative.begin() != "..") shown = relative;
  loadString(text.str(), shown.string());
}

void LuaState::call(int nargs, int nresults) {
  if (lua_pcall(L_, nargs, nresults, 0) == LUA_OK) return;
  std::string message = lua_type(L_, -1) == LUA_TSTRING
                            ? std::string(lua_tostring(L_, -1))
                            : std::string("a Lua error whose value is a ") + luaL_typename(L_, -1);
  lua_pop(L_, 1);
  throw ScriptError(message);
}

std::string whereDefined(lua_State* L, int index) {
  lua_Debug ar;
  lua_pushvalue(L, index);
  if (lua_getinfo(L, ">S", &ar) == 0) return "?";
  return std::string(ar.short_src) + ":" + std::to_string(ar.linedefined);
}

}  // namespace freefloat
