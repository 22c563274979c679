#include "freefloat/script/lua_controller.hpp"

#include <lua.hpp>

namespace freefloat {

namespace {

// The context a controller's chunk gets: the period, the inputs with their saturation (a list,
// and by name), the encoders' joints (a list, and their index by name).
void pushContext(lua_State* L, const ControlContext& c) {
  lua_newtable(L);
  lua_pushnumber(L, c.period);
  lua_setfield(L, -2, "period");
  lua_createtable(L, static_cast<int>(c.inputs.size()), 0);  // inputs
  lua_newtable(L);                                           // input
  for (std::size_t k = 0; k < c.inputs.size(); ++k) {
    lua_newtable(L);
    lua_pushstring(L, c.inputs[k].c_str());
    lua_setfield(L, -2, "name");
    lua_pushinteger(L, static_cast<lua_Integer>(k) + 1);
    lua_setfield(L, -2, "index");
    lua_pushnumber(L, c.input_min[k]);
    lua_setfield(L, -2, "min");
    lua_pushnumber(L, c.input_max[k]);
    lua_setfield(L, -2, "max");
    lua_pushvalue(L, -1);
    lua_setfield(L, -3, c.inputs[k].c_str());
    lua_rawseti(L, -3, static_cast<lua_Integer>(k) + 1);
  }
  lua_setfield(L, -3, "input");
  lua_setfield(L, -2, "inputs");
  lua_createtable(L, static_cast<int>(c.encoders.size()), 0);  // encoders
  lua_newtable(L);                                             // encoder
  for (std::size_t k = 0; k < c.encoders.size(); ++k) {
    lua_pushinteger(L, static_cast<lua_Integer>(k) + 1);
    lua_setfield(L, -2, c.encoders[k].c_str());
    lua_pushstring(L, c.encoders[k].c_str());
    lua_rawseti(L, -3, static_cast<lua_Integer>(k) + 1);
  }
  lua_setfield(L, -3, "encoder");
  lua_setfield(L, -2, "encoders");
}

int newReference(lua_State* L, int size) {
  lua_createtable(L, size, 1);
  return luaL_ref(L, LUA_REGISTRYINDEX);
}

// The string at t[k] (raw), or "" when it is not a string.
std::string rawString(lua_State* L, int table, lua_Integer k) {
  lua_rawgeti(L, table, k);
  std::string s = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "";
  lua_pop(L, 1);
  return s;
}

}  // namespace

LuaController::LuaController(const LuaControllerConfig& config, const ControlContext& context)
    : lua_(config.options), file_(config.file.string()) {
  lua_State* L = lua_.get();
  lua_.loadFile(config.file);
  pushScriptValue(L, config.params);
  pushContext(L, context);
  lua_.call(2, 1);
  if (!lua_istable(L, -1)) {
    const std::string got = luaL_typename(L, -1);
    lua_pop(L, 1);
    throw ScriptError(file_ + ": returns a " + got +
                      "; expected the controller: a table with outputs and update");
  }
  const int ctl = lua_gettop(L);
  if (lua_getfield(L, ctl, "outputs") != LUA_TTABLE) {
    lua_settop(L, 0);
    throw ScriptError(
        file_ +
        ": the controller has no outputs; expected outputs = {\"V:...\", ...}, the inputs it commands");
  }
  const auto n = static_cast<lua_Integer>(lua_rawlen(L, -1));
  for (lua_Integer k = 1; k <= n; ++k) {
    std::string name = rawString(L, lua_gettop(L), k);
    if (name.empty()) {
      lua_settop(L, 0);
      throw ScriptError(file_ + ": outputs[" + std::to_string(k) + "] is not an input's name");
    }
    outputs_.push_back(context.input(name));  // std::invalid_argument names what is missing
    output_names_.push_back(std::move(name));
  }
  lua_pop(L, 1);
  if (lua_getfield(L, ctl, "signals") == LUA_TTABLE) {
    const auto ns = static_cast<lua_Integer>(lua_rawlen(L, -1));
    for (lua_Integer k = 1; k <= ns; ++k) {
      lua_rawgeti(L, -1, k);
      const int item = lua_gettop(L);
      ControllerSignal signal{lua_istable(L, item) ? rawString(L, item, 1) : "",
                              lua_istable(L, item) ? rawString(L, item, 2) : ""};
      lua_pop(L, 1);
      if (signal.name.empty()) {
        lua_settop(L, 0);
        throw ScriptError(file_ + ": signals[" + std::to_string(k) + "] is not {\"name\", \"unit\"}");
      }
      signals_.push_back(std::move(signal));
    }
  }
  lua_pop(L, 1);
  values_.assign(signals_.size(), 0.0);
  if (lua_getfield(L, ctl, "update") != LUA_TFUNCTION) {
    lua_settop(L, 0);
    throw ScriptError(file_ + ": the controller has no update function; expected update(m, u, s)");
  }
  update_ = luaL_ref(L, LUA_REGISTRYINDEX);
  controller_ = luaL_ref(L, LUA_REGISTRYINDEX);  // pops the table
  // m = {t, wrench, encoders}, reused: a tick allocates nothing.
  lua_createtable(L, 0, 3);
  lua_createtable(L, 6, 0);
  for (int k = 1; k <= 6; ++k) {
    lua_pushnumber(L, 0.0);
    lua_rawseti(L, -2, k);
  }
  lua_pushvalue(L, -1);
  wrench_ = luaL_ref(L, LUA_REGISTRYINDEX);
  lua_setfield(L, -2, "wrench");
  lua_createtable(L, static_cast<int>(context.encoders.size()), 0);
  lua_pushvalue(L, -1);
  encoders_ = luaL_ref(L, LUA_REGISTRYINDEX);
  lua_setfield(L, -2, "encoders");
  m_ = luaL_ref(L, LUA_REGISTRYINDEX);
  u_ = newReference(L, static_cast<int>(outputs_.size()));
  s_ = newReference(L, static_cast<int>(signals_.size()));
}

LuaController::~LuaController() = default;

void LuaController::reset() {
  lua_State* L = lua_.get();
  lua_rawgeti(L, LUA_REGISTRYINDEX, controller_);
  if (lua_getfield(L, -1, "reset") == LUA_TFUNCTION) {
    lua_remove(L, -2);
    lua_.resetBudget();
    lua_.call(0, 0);
  } else {
    lua_pop(L, 2);
  }
  values_.assign(values_.size(), 0.0);
}

void LuaController::update(const Measurement& m, std::span<double> command) {
  lua_State* L = lua_.get();
  lua_.resetBudget();
  lua_rawgeti(L, LUA_REGISTRYINDEX, update_);
  lua_rawgeti(L, LUA_REGISTRYINDEX, m_);
  lua_pushnumber(L, m.t);
  lua_setfield(L, -2, "t");
  lua_rawgeti(L, LUA_REGISTRYINDEX, wrench_);
  for (int k = 0; k < 6; ++k) {
    lua_pushnumber(L, m.wrench[k]);
    lua_rawseti(L, -2, k + 1);
  }
  lua_pop(L, 1);
  lua_rawgeti(L, LUA_REGISTRYINDEX, encoders_);
  for (Eigen::Index k = 0; k < m.joint_positions.size(); ++k) {
    lua_pushnumber(L, m.joint_positions[k]);
    lua_rawseti(L, -2, k + 1);
  }
  lua_pop(L, 1);
  lua_rawgeti(L, LUA_REGISTRYINDEX, u_);
  for (std::size_t k = 0; k < outputs_.size(); ++k) {  // an output left unset is an error, not the last value
    lua_pushnil(L);
    lua_rawseti(L, -2, static_cast<lua_Integer>(k) + 1);
  }
  lua_rawgeti(L, LUA_REGISTRYINDEX, s_);
  lua_.call(3, 0);
  lua_rawgeti(L, LUA_REGISTRYINDEX, u_);
  for (std::size_t k = 0; k < outputs_.size(); ++k) {
    if (lua_rawgeti(L, -1, static_cast<lua_Integer>(k) + 1) != LUA_TNUMBER) {
      const std::string got = luaL_typename(L, -1);
      lua_settop(L, 0);
      lua_rawgeti(L, LUA_REGISTRYINDEX, update_);
      const std::string where = whereDefined(L, -1);
      lua_settop(L, 0);
      throw ScriptError(where + ": update left u[" + std::to_string(k + 1) + "] (" + output_names_[k] + ") " +
                        got + "; expected a number");
    }
    command[k] = lua_tonumber(L, -1);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  if (values_.empty()) return;
  lua_rawgeti(L, LUA_REGISTRYINDEX, s_);
  for (std::size_t k = 0; k < values_.size(); ++k) {
    lua_rawgeti(L, -1, static_cast<lua_Integer>(k) + 1);
    values_[k] = lua_type(L, -1) == LUA_TNUMBER ? lua_tonumber(L, -1) : 0.0;
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
}

ControllerSpec luaControllerSpec(LuaControllerConfig config) {
  auto shared = std::make_shared<const LuaControllerConfig>(std::move(config));
  return {.kind = "lua",
          .config = shared,
          .build = [shared](const ControlContext& c) -> std::unique_ptr<Controller> {
            return std::make_unique<LuaController>(*shared, c);
          }};
}

}  // namespace freefloat
