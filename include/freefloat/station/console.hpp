#pragma once
// The operator console: a terminal UI (ncurses) over a running station. It only reads the
// station's snapshots and posts commands, so a slow terminal never delays the loop. It talks to
// a ConsoleTarget, not to Station itself, so that its keys and commands can be tested against a
// scripted station; the command table, the parser, the completion and the panel lines are free
// functions for the same reason (docs/station.md, "The operator console").
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "freefloat/sim/property_tree.hpp"
#include "freefloat/station/station.hpp"

namespace freefloat::station {

/// What the console needs of a station.
class ConsoleTarget {
 public:
  virtual ~ConsoleTarget() = default;
  [[nodiscard]] virtual StationStatus status() const = 0;
  virtual void post(OperatorRequest request) = 0;
  [[nodiscard]] virtual const PropertyTree& properties() const = 0;
};

/// The console over a real Station (which must outlive it).
class StationConsoleTarget final : public ConsoleTarget {
 public:
  explicit StationConsoleTarget(Station& station) : station_(station) {}
  [[nodiscard]] StationStatus status() const override { return station_.status(); }
  void post(OperatorRequest request) override { station_.post(std::move(request)); }
  [[nodiscard]] const PropertyTree& properties() const override { return station_.properties(); }

 private:
  Station& station_;
};

struct ConsoleOptions {
  std::string name = "station";  ///< shown in the title line
  /// Property globs of the signals panel (the `show` command replaces them).
  std::vector<std::string> signals = {"/ft/measured/*", "/station/**"};
  int refresh_ms = 50;  ///< redraw and input poll period (20 Hz)
};

/// What a command-line word or a key does.
enum class ConsoleAction {
  kPost,  ///< post `command` to the station
  kQuit,  ///< finalize (stop first when running) and leave once finalized; twice: leave now
  kShow,  ///< set the signals panel's globs
  kHelp,  ///< list every command and key
};

/// One row of the console's command table: the parser, the completion, the key help line and
/// `help` all read this one table.
struct ConsoleCommand {
  const char* name;         ///< the command-line word
  ConsoleAction action;     ///<
  OperatorCommand command;  ///< for kPost (and kQuit: kFinalize)
  const char* keys;         ///< single keys that do the same ("" none; ' ' is space)
  const char* arguments;    ///< "" or how the arguments read: "GLOB...", "Q..." (numbers), "AXIS X"
  const char* help;         ///< one line
};

[[nodiscard]] std::span<const ConsoleCommand> consoleCommands();

/// A parsed command line. Neither a command nor an error: the line was blank.
struct ParsedCommand {
  const ConsoleCommand* command = nullptr;
  std::vector<std::string> arguments;
  std::string error;  ///< what is wrong, one line
};

/// Words split on blanks; the first is the command. Checks the arguments (show's globs are
/// validated as property patterns).
[[nodiscard]] ParsedCommand parseCommandLine(std::string_view line);

/// What Tab does to a command line.
struct Completion {
  std::vector<std::string> candidates;  ///< every way the last word can go on
  std::string line;                     ///< the line completed as far as they all agree
};

/// Completes the command word, or for `show` the last word as a property path of `tree`, one
/// segment at a time ("/ft/me" → "/ft/measured/"). A unique command or whole path gets a space.
[[nodiscard]] Completion complete(std::string_view line, const PropertyTree& tree);

/// The console's single-key command, if `key` is one.
[[nodiscard]] const ConsoleCommand* commandForKey(int key);

// The panels' lines, as drawn (plain text, no attributes).

/// "NAME  STATE  tick N  t T s".
[[nodiscard]] std::string formatTitle(std::string_view name, const StationStatus& status);
/// The active fault ("FAULT kind device: message (tick N)"), or "no fault".
[[nodiscard]] std::string formatFault(const std::optional<Fault>& fault);
/// The device table's header and one row per device.
[[nodiscard]] std::string formatDeviceHeader();
[[nodiscard]] std::string formatDevice(const DeviceStatus& device);
/// Loop lateness, overruns and the log's counts.
[[nodiscard]] std::string formatTiming(const StationStatus& status);
/// One line per property matching `globs` (in their order, each once): path, value, unit.
/// A glob matching nothing gets a line that says so.
[[nodiscard]] std::vector<std::string> formatSignals(const StationStatus& status, const PropertyTree& tree,
                                                     std::span<const std::string> globs);
/// The bottom line: every key.
[[nodiscard]] std::string formatKeyHelp();
/// `help`: every command and key, one line each.
[[nodiscard]] std::vector<std::string> formatHelp();

class Console {
 public:
  Console(ConsoleTarget& target, ConsoleOptions options);

  /// Takes the terminal (stdin/stdout) until the station is finalized (0) or the operator
  /// leaves before that (1). Restores the terminal on return and on an exception.
  int run();

  /// The command line's effect, without a terminal: what run() does on Enter. Returns the
  /// message line's new text.
  std::string execute(std::string_view line);
  /// A single key's effect (not ':'); false if the key means nothing.
  bool press(int key);

  [[nodiscard]] const std::vector<std::string>& signals() const { return options_.signals; }
  [[nodiscard]] bool helpShown() const { return help_shown_; }
  /// The operator asked to leave twice, or the station is finalized after a quit.
  [[nodiscard]] bool leaving() const { return leave_now_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  void perform(const ConsoleCommand& command, const std::vector<std::string>& arguments);
  void draw(const StationStatus& status);
  void editKey(int key);

  ConsoleTarget& target_;
  ConsoleOptions options_;
  std::string message_;              // the last command's result
  std::uint64_t seen_refusals_ = 0;  // status().refusals already shown
  std::string line_;                 // the command line being edited
  bool editing_ = false;
  bool help_shown_ = false;
  bool quitting_ = false;
  bool leave_now_ = false;
};

}  // namespace freefloat::station
