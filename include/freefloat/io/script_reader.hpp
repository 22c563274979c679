#pragma once
// What scenario and campaign files say of Lua (docs/scripting.md): a scenario's `script`, the
// `lua` controller kind, and the conversions between YAML nodes and the values scripts trade.
#include <cstdint>
#include <filesystem>
#include <string>

#include "freefloat/control/controller_spec.hpp"
#include "freefloat/io/config_reader.hpp"
#include "freefloat/script/scenario_script.hpp"
#include "freefloat/script/script_value.hpp"

namespace freefloat {

/// A YAML node as a script sees it: "true"/"false" as booleans, decimal numbers as numbers,
/// other scalars as strings; null entries of a map are left out (absent, as everywhere).
[[nodiscard]] ScriptValue toScriptValue(const ConfigNode& node);
/// A script's value as a YAML node whose every part says it came from `source`.
[[nodiscard]] ConfigNode toConfigNode(const ScriptValue& value, const ConfigSource& source);

/// A campaign's sets from a Lua generator (`sets: FILE.lua`): the chunk is called with
/// {seed = seed}, after math.randomseed(seed), and returns the list of sets (each a table with a
/// sets file's keys) or {sets = {...}}. The result as the document a sets file would be: a map
/// with `sets`, every node's source FILE.lua. Throws ScriptError for a Lua error.
[[nodiscard]] ConfigNode generateSets(const std::filesystem::path& file, std::uint64_t seed);

/// `controller: {lua: {file: FILE.lua, allow_io, budget, ...params}}`.
[[nodiscard]] ControllerSpec readLuaController(const ConfigReader& r);
/// The top level's `script`, `script_allow_io` and `script_budget`; nullopt without `script`.
[[nodiscard]] std::optional<ScriptSpec> readScenarioScript(const ConfigReader& root);

}  // namespace freefloat
