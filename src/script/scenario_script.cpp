#include "freefloat/script/scenario_script.hpp"

#include <vector>

#include <lua.hpp>

namespace freefloat {

namespace {

enum class Phase { Load, Start, Tick, Stop };

// What a handle may be written as: an input of this tick, the script's own signal, or nothing.
constexpr int kUnresolved = -3, kReadOnly = -2, kOwnSignal = -1;

// The property path of an input: /u/voltage/JOINT for "V:JOINT", /u/thrust/Tk for "Tk".
std::string inputPath(const std::string& name) {
  return name.rfind("V:", 0) == 0 ? "/u/voltage/" + name.substr(2) : "/u/thrust/" + name;
}

}  // namespace

struct ScenarioScript::State {
  LuaState lua;
  PropertyTree* tree;
  ControlContext context;
  std::vector<int> access;  // by property index: kUnresolved, kReadOnly, kOwnSignal or the input
  std::vector<std::pair<int, int>> excitations;  // input index, registry reference of its function
  std::span<double> inputs;                      // this tick's, during on_tick
  Phase phase = Phase::Load;
  std::optional<std::string> stop_reason;
  int on_tick = LUA_NOREF;

  State(const LuaOptions& options, PropertyTree& properties, ControlContext c)
      : lua(options), tree(&properties), context(std::move(c)) {}

  [[nodiscard]] int inputIndex(const std::string& name) const {
    for (std::size_t k = 0; k < context.inputs.size(); ++k)
      if (context.inputs[k] == name) return static_cast<int>(k);
    return -1;
  }
  // The handle of `path`, marking how it may be written.
  int resolve(const std::string& path) {
    const Property p = tree->resolve(path);  // PropertyError names the closest path
    if (static_cast<int>(access.size()) < tree->size())
      access.resize(static_cast<std::size_t>(tree->size()), kUnresolved);
    int& a = access[static_cast<std::size_t>(p.index)];
    if (a == kUnresolved) {
      a = kReadOnly;
      for (std::size_t k = 0; k < context.inputs.size(); ++k)
        if (inputPath(context.inputs[k]) == path) a = static_cast<int>(k);
    }
    return p.index;
  }
};

namespace {

using State = ScenarioScript::State;

State& stateOf(lua_State* L) { return *static_cast<State*>(lua_touserdata(L, lua_upvalueindex(1))); }

// A C++ exception becomes a Lua error at the script's line: nothing C++ is alive when Lua
// unwinds (lua_error is a longjmp).
template <int (*F)(lua_State*, State&)>
int guarded(lua_State* L) {
  try {
    return F(L, stateOf(L));
  } catch (const std::exception& e) {
    luaL_where(L, 1);
    lua_pushstring(L, e.what());
    lua_concat(L, 2);
  }
  return lua_error(L);
}

// A handle argument: one that property() or signal() gave.
int handleArgument(lua_State* L, State& s, int arg) {
  const lua_Integer h = luaL_checkinteger(L, arg);
  if (h < 0 || h >= static_cast<lua_Integer>(s.access.size()) ||
      s.access[static_cast<std::size_t>(h)] == kUnresolved)
    return luaL_argerror(L, arg, "not a handle from freefloat.property or freefloat.signal");
  return static_cast<int>(h);
}

int apiProperty(lua_State* L, State& s) {
  const char* path = luaL_checkstring(L, 1);
  if (s.phase != Phase::Load && s.phase != Phase::Start)
    return luaL_error(L,
                      "freefloat.property('%s'): resolve paths at the top level or in on_start, and "
                      "keep the handle for on_tick",
                      path);
  lua_pushinteger(L, s.resolve(path));
  return 1;
}

int apiGet(lua_State* L, State& s) {
  const int h = handleArgument(L, s, 1);
  const int a = s.access[static_cast<std::size_t>(h)];
  // An input during a tick reads what it holds so far this tick (its excitation, a write).
  lua_pushnumber(
      L, a >= 0 && s.phase == Phase::Tick ? s.inputs[static_cast<std::size_t>(a)] : s.tree->value({h}));
  return 1;
}

int apiSet(lua_State* L, State& s) {
  const int h = handleArgument(L, s, 1);
  const double x = luaL_checknumber(L, 2);
  const int a = s.access[static_cast<std::size_t>(h)];
  if (a == kOwnSignal) {
    s.tree->set({h}, x);
  } else if (a >= 0) {
    if (s.phase != Phase::Tick)
      return luaL_error(L, "freefloat.set: input %s is commanded in on_tick only",
                        s.context.inputs[static_cast<std::size_t>(a)].c_str());
    s.inputs[static_cast<std::size_t>(a)] = x;
  } else {
    return luaL_error(L,
                      "freefloat.set: %s is published by the run (read-only); a script writes the inputs "
                      "(/u/...) and its own signals (freefloat.signal)",
                      s.tree->path({h}).c_str());
  }
  return 0;
}

int apiSignal(lua_State* L, State& s) {
  const char* name = luaL_checkstring(L, 1);
  const char* unit = luaL_optstring(L, 2, "");
  if (s.phase != Phase::Load)
    return luaL_error(L,
                      "freefloat.signal('%s'): declare signals at the top level (the log's columns are "
                      "fixed before on_start)",
                      name);
  const Property p = s.tree->add(std::string("/script/") + name, unit, "a signal of the scenario's script");
  s.access.resize(static_cast<std::size_t>(s.tree->size()), kUnresolved);
  s.access[static_cast<std::size_t>(p.index)] = kOwnSignal;
  lua_pushinteger(L, p.index);
  return 1;
}

int apiExcitation(lua_State* L, State& s) {
  const char* name = luaL_checkstring(L, 1);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  if (s.phase != Phase::Load && s.phase != Phase::Start)
    return luaL_error(L, "freefloat.excitation('%s'): set excitations at the top level or in on_start", name);
  const int k = s.inputIndex(name);
  if (k < 0) {
    std::string inputs;
    for (const std::string& n : s.context.inputs) inputs += (inputs.empty() ? "" : ", ") + n;
    throw std::invalid_argument(std::string("freefloat.excitation: no input '") + name +
                                "'; expected one of " + inputs);
  }
  lua_pushvalue(L, 2);
  s.excitations.emplace_back(k, luaL_ref(L, LUA_REGISTRYINDEX));
  return 0;
}

int apiStop(lua_State* L, State& s) {
  const char* reason = luaL_optstring(L, 1, "stopped by the script");
  if (!s.stop_reason) s.stop_reason = reason;
  return 0;
}

// The script's `freefloat` table: its API, the inputs' names and the control period.
void openApi(State& s) {
  lua_State* L = s.lua.get();
  lua_newtable(L);
  const auto add = [&](const char* name, lua_CFunction f) {
    lua_pushlightuserdata(L, &s);
    lua_pushcclosure(L, f, 1);
    lua_setfield(L, -2, name);
  };
  add("property", guarded<apiProperty>);
  add("get", guarded<apiGet>);
  add("set", guarded<apiSet>);
  add("signal", guarded<apiSignal>);
  add("excitation", guarded<apiExcitation>);
  add("stop", guarded<apiStop>);
  lua_createtable(L, static_cast<int>(s.context.inputs.size()), 0);
  for (std::size_t k = 0; k < s.context.inputs.size(); ++k) {
    lua_pushstring(L, s.context.inputs[k].c_str());
    lua_rawseti(L, -2, static_cast<lua_Integer>(k) + 1);
  }
  lua_setfield(L, -2, "inputs");
  lua_pushnumber(L, s.context.period);
  lua_setfield(L, -2, "period");
  lua_setglobal(L, "freefloat");
}

// Calls the global function `name` if the script defines one, with one argument pushed by `arg`.
template <class PushArgument>
void callIfDefined(State& s, const char* name, PushArgument arg) {
  lua_State* L = s.lua.get();
  if (lua_getglobal(L, name) != LUA_TFUNCTION) {
    lua_pop(L, 1);
    return;
  }
  s.lua.call(arg(L), 0);
}

}  // namespace

ScenarioScript::ScenarioScript(const ScriptSpec& spec, PropertyTree& tree, const ControlContext& context)
    : state_(std::make_unique<State>(spec.options, tree, context)) {
  openApi(*state_);
  state_->lua.loadFile(spec.file);
  state_->lua.call(0, 0);
}

ScenarioScript::~ScenarioScript() = default;

void ScenarioScript::start(PropertyTree& tree) {
  State& s = *state_;
  s.tree = &tree;
  s.phase = Phase::Start;
  s.lua.resetBudget();
  callIfDefined(s, "on_start", [](lua_State*) { return 0; });
  lua_State* L = s.lua.get();
  if (lua_getglobal(L, "on_tick") == LUA_TFUNCTION) {
    s.on_tick = luaL_ref(L, LUA_REGISTRYINDEX);
  } else {
    lua_pop(L, 1);
  }
  s.phase = Phase::Tick;
}

void ScenarioScript::beforeControl(double t, PropertyTree& tree, std::span<double> inputs) {
  State& s = *state_;
  lua_State* L = s.lua.get();
  s.tree = &tree;
  s.inputs = inputs;
  s.lua.resetBudget();  // one budget for the whole tick
  for (const auto& [k, ref] : s.excitations) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, ref);
    lua_pushnumber(L, t);
    s.lua.call(1, 1);
    if (lua_type(L, -1) != LUA_TNUMBER) {
      const std::string got = luaL_typename(L, -1);
      lua_pop(L, 1);
      lua_rawgeti(L, LUA_REGISTRYINDEX, ref);
      const std::string where = whereDefined(L, -1);
      lua_pop(L, 1);
      throw ScriptError(where + ": the excitation of " + s.context.inputs[static_cast<std::size_t>(k)] +
                        " returned a " + got + "; expected a number");
    }
    inputs[static_cast<std::size_t>(k)] = lua_tonumber(L, -1);
    lua_pop(L, 1);
  }
  if (s.on_tick != LUA_NOREF) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, s.on_tick);
    lua_pushnumber(L, t);
    s.lua.call(1, 0);
  }
}

std::optional<std::string> ScenarioScript::stopRequested() const { return state_->stop_reason; }

void ScenarioScript::stop(const std::string& reason) {
  State& s = *state_;
  s.phase = Phase::Stop;
  s.lua.resetBudget();
  callIfDefined(s, "on_stop", [&reason](lua_State* L) {
    lua_pushstring(L, reason.c_str());
    return 1;
  });
}

}  // namespace freefloat
