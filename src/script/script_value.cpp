#include "freefloat/script/script_value.hpp"

#include <algorithm>

#include <lua.hpp>

#include "freefloat/script/lua_state.hpp"

namespace freefloat {

void pushScriptValue(lua_State* L, const ScriptValue& value) {
  switch (value.kind) {
    case ScriptValue::Kind::Nil:
      lua_pushnil(L);
      return;
    case ScriptValue::Kind::Boolean:
      lua_pushboolean(L, value.boolean ? 1 : 0);
      return;
    case ScriptValue::Kind::Number:
      lua_pushnumber(L, value.number);
      return;
    case ScriptValue::Kind::String:
      lua_pushlstring(L, value.string.data(), value.string.size());
      return;
    case ScriptValue::Kind::List:
      lua_createtable(L, static_cast<int>(value.items.size()), 0);
      for (std::size_t k = 0; k < value.items.size(); ++k) {
        pushScriptValue(L, value.items[k]);
        lua_rawseti(L, -2, static_cast<lua_Integer>(k) + 1);
      }
      return;
    case ScriptValue::Kind::Map:
      lua_createtable(L, 0, static_cast<int>(value.entries.size()));
      for (const auto& [key, item] : value.entries) {
        pushScriptValue(L, item);
        lua_setfield(L, -2, key.c_str());
      }
      return;
  }
}

ScriptValue toScriptValue(lua_State* L, int index, const std::string& what) {
  index = lua_absindex(L, index);
  ScriptValue v;
  switch (lua_type(L, index)) {
    case LUA_TNIL:
      return v;
    case LUA_TBOOLEAN:
      v.kind = ScriptValue::Kind::Boolean;
      v.boolean = lua_toboolean(L, index) != 0;
      return v;
    case LUA_TNUMBER:
      v.kind = ScriptValue::Kind::Number;
      v.number = lua_tonumber(L, index);
      return v;
    case LUA_TSTRING:
      v.kind = ScriptValue::Kind::String;
      v.string = lua_tostring(L, index);
      return v;
    case LUA_TTABLE:
      break;
    default:
      throw ScriptError(what + " is a " + luaL_typename(L, index) +
                        "; expected a number, string, boolean or table");
  }
  // A table: its keys decide whether it is a list or a map. Raw access only: no metamethod
  // runs outside a protected call.
  std::vector<std::string> named;
  lua_Integer numbered = 0;
  lua_pushnil(L);
  while (lua_next(L, index) != 0) {
    lua_pop(L, 1);  // the value; the key stays for lua_next
    if (lua_type(L, -1) == LUA_TSTRING) {
      named.emplace_back(lua_tostring(L, -1));
    } else if (lua_isinteger(L, -1) != 0) {
      ++numbered;
    } else {
      lua_pop(L, 1);
      throw ScriptError(what + " has a key that is neither a string nor an integer");
    }
  }
  if (!named.empty() && numbered > 0)
    throw ScriptError(what + " mixes string keys and list items; expected a list or a map");
  if (numbered > 0) {
    v.kind = ScriptValue::Kind::List;
    for (lua_Integer k = 1; k <= numbered; ++k) {
      lua_rawgeti(L, index, k);
      if (lua_isnil(L, -1)) {
        lua_pop(L, 1);
        throw ScriptError(what + " is a list with holes (no item " + std::to_string(k) + ")");
      }
      ScriptValue item = toScriptValue(L, -1, what + "[" + std::to_string(k) + "]");
      lua_pop(L, 1);
      v.items.push_back(std::move(item));
    }
    return v;
  }
  v.kind = ScriptValue::Kind::Map;
  std::sort(named.begin(), named.end());
  for (const std::string& key : named) {
    lua_pushlstring(L, key.data(), key.size());
    lua_rawget(L, index);
    ScriptValue item = toScriptValue(L, -1, what + "." + key);
    lua_pop(L, 1);
    v.entries.push_back({key, std::move(item)});
  }
  return v;
}

}  // namespace freefloat
