#pragma once
// A value handed between a file and a script: the `lua` controller's parameters (YAML in, a Lua
// table out) and what a campaign's set generator returns (a Lua table in, sets out).
#include <string>
#include <vector>

struct lua_State;

namespace freefloat {

struct ScriptEntry;

struct ScriptValue {
  enum class Kind { Nil, Boolean, Number, String, List, Map };
  Kind kind = Kind::Nil;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<ScriptValue> items;    ///< List
  std::vector<ScriptEntry> entries;  ///< Map, in order
};

struct ScriptEntry {
  std::string key;
  ScriptValue value;
};

/// Pushes `value` as a Lua value (a List as a sequence from 1, a Map as a table).
void pushScriptValue(lua_State* L, const ScriptValue& value);
/// The Lua value at `index` (absolute or relative): a table whose keys are 1..n is a List,
/// one with string keys a Map (keys sorted, so the order does not depend on Lua's hashing).
/// Throws ScriptError naming `what` for functions, userdata, or mixed or non-string keys.
[[nodiscard]] ScriptValue toScriptValue(lua_State* L, int index, const std::string& what);

}  // namespace freefloat
