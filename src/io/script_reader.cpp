#include "freefloat/io/script_reader.hpp"

#include <climits>
#include <cstdio>

#include <lua.hpp>

#include "freefloat/io/number_text.hpp"
#include "freefloat/script/lua_controller.hpp"

namespace freefloat {

ScriptValue toScriptValue(const ConfigNode& node) {
  ScriptValue v;
  switch (node.kind) {
    case ConfigNode::Kind::Null:
      return v;
    case ConfigNode::Kind::Scalar:
      if (node.scalar == "true" || node.scalar == "false") {
        v.kind = ScriptValue::Kind::Boolean;
        v.boolean = node.scalar == "true";
      } else if (parseDecimal(node.scalar, v.number) == NumberStatus::Ok) {
        v.kind = ScriptValue::Kind::Number;
      } else {
        v.kind = ScriptValue::Kind::String;
        v.string = node.scalar;
      }
      return v;
    case ConfigNode::Kind::Sequence:
      v.kind = ScriptValue::Kind::List;
      for (const ConfigNode& item : node.items) v.items.push_back(toScriptValue(item));
      return v;
    case ConfigNode::Kind::Map:
      v.kind = ScriptValue::Kind::Map;
      for (const ConfigEntry& e : node.entries)
        if (e.value.kind != ConfigNode::Kind::Null) v.entries.push_back({e.key, toScriptValue(e.value)});
      return v;
  }
  return v;
}

ConfigNode toConfigNode(const ScriptValue& value, const ConfigSource& source) {
  ConfigNode n;
  n.source = source;
  switch (value.kind) {
    case ScriptValue::Kind::Nil:
      break;
    case ScriptValue::Kind::Boolean:
      n.kind = ConfigNode::Kind::Scalar;
      n.scalar = value.boolean ? "true" : "false";
      break;
    case ScriptValue::Kind::Number: {
      n.kind = ConfigNode::Kind::Scalar;
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", value.number);  // round-trips
      n.scalar = text;
      break;
    }
    case ScriptValue::Kind::String:
      n.kind = ConfigNode::Kind::Scalar;
      n.scalar = value.string;
      break;
    case ScriptValue::Kind::List:
      n.kind = ConfigNode::Kind::Sequence;
      for (const ScriptValue& item : value.items) n.items.push_back(toConfigNode(item, source));
      break;
    case ScriptValue::Kind::Map:
      n.kind = ConfigNode::Kind::Map;
      for (const ScriptEntry& e : value.entries) n.entries.push_back({e.key, toConfigNode(e.value, source)});
      break;
  }
  return n;
}

ConfigNode generateSets(const std::filesystem::path& file, std::uint64_t seed) {
  LuaState lua;
  lua_State* L = lua.get();
  // Draws repeat for a seed: Lua 5.4's generator (xoshiro256**) seeded here, not by the clock.
  lua_getglobal(L, "math");
  lua_getfield(L, -1, "randomseed");
  lua_remove(L, -2);
  lua_pushinteger(L, static_cast<lua_Integer>(seed));
  lua.call(1, 0);
  lua.loadFile(file);
  lua_createtable(L, 0, 1);
  lua_pushinteger(L, static_cast<lua_Integer>(seed));
  lua_setfield(L, -2, "seed");
  lua.call(1, 1);
  ScriptValue sets = toScriptValue(L, -1, file.string() + ": what it returns");
  lua_settop(L, 0);
  if (sets.kind == ScriptValue::Kind::List) {
    ScriptValue document;
    document.kind = ScriptValue::Kind::Map;
    document.entries.push_back({"sets", std::move(sets)});
    sets = std::move(document);
  }
  if (sets.kind != ScriptValue::Kind::Map)
    throw ScriptError(file.string() + ": returns no sets; expected a list of sets, or {sets = {...}}");
  return toConfigNode(sets, ConfigSource(file.string()));
}

namespace {

long readBudget(const ConfigReader& r) { return static_cast<long>(r.number(1, INT_MAX, "instructions")); }

}  // namespace

ControllerSpec readLuaController(const ConfigReader& r) {
  LuaControllerConfig c;
  c.file = r.at("file").existingFilePath();
  if (auto io = r.optional("allow_io")) c.options.allow_io = io->choice({"true", "false"}) == "true";
  if (auto b = r.optional("budget")) c.options.instruction_budget = readBudget(*b);
  // Everything else is the controller's own: its parameters.
  c.params = toScriptValue(r.node());
  std::erase_if(c.params.entries, [](const ScriptEntry& e) {
    return e.key == "file" || e.key == "allow_io" || e.key == "budget";
  });
  return luaControllerSpec(std::move(c));
}

std::optional<ScriptSpec> readScenarioScript(const ConfigReader& root) {
  const auto file = root.optional("script");
  if (!file) {
    for (const char* key : {"script_allow_io", "script_budget"})
      if (auto k = root.optional(key))
        throw k->error("is set without a script", "a `script: FILE.lua` beside it");
    return std::nullopt;
  }
  ScriptSpec spec;
  spec.file = file->existingFilePath();
  if (auto io = root.optional("script_allow_io"))
    spec.options.allow_io = io->choice({"true", "false"}) == "true";
  if (auto b = root.optional("script_budget")) spec.options.instruction_budget = readBudget(*b);
  return spec;
}

}  // namespace freefloat
