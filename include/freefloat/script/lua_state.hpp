#pragma once
// A Lua 5.4 interpreter as freefloat runs user scripts in it: sandboxed (the base, math,
// string and table libraries only, unless a file allows io), with an instruction budget per
// call so that a runaway loop stops the run instead of hanging it, and every error as
// "FILE.lua:LINE: message". The binding is ours, over Lua's C API (docs/scripting.md).
#include <filesystem>
#include <stdexcept>
#include <string>

struct lua_State;

namespace freefloat {

/// An error raised in, or about, a script: its message reads "FILE.lua:LINE: message".
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LuaOptions {
  /// Open io, os and package (require) too: the scenario's `script_allow_io: true`.
  bool allow_io = false;
  /// Lua VM instructions one budget allows (LuaState::resetBudget); past it the call stops with
  /// an error at the line it reached. 10 million: about 10-50 ms of Lua, far past a control tick.
  long instruction_budget = 10'000'000;
};

class LuaState {
 public:
  explicit LuaState(const LuaOptions& options = {});
  LuaState(const LuaState&) = delete;
  LuaState& operator=(const LuaState&) = delete;
  ~LuaState();

  [[nodiscard]] lua_State* get() const { return L_; }
  [[nodiscard]] const LuaOptions& options() const { return options_; }

  /// Compiles FILE (text only, never precompiled bytecode) and leaves the chunk on the stack.
  /// Its messages name the file as `name` (the path as the scenario resolved it).
  void loadFile(const std::filesystem::path& file);
  /// Compiles `text` as the chunk named `name` ("FILE.lua"); leaves it on the stack.
  void loadString(const std::string& text, const std::string& name);
  /// Calls the function below its `nargs` arguments on the stack, leaving `nresults` results;
  /// a Lua error (or the budget) throws ScriptError with Lua's "FILE:LINE: message".
  void call(int nargs, int nresults);
  /// Starts a new instruction budget: the count of every call until the next reset.
  void resetBudget();

 private:
  lua_State* L_;
  LuaOptions options_;
};

/// "FILE:LINE" of the Lua function at stack index `index` (where it was defined).
[[nodiscard]] std::string whereDefined(lua_State* L, int index);

}  // namespace freefloat
