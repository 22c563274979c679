#include "freefloat/station/console.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <string>

// Last, and without its function-like macros (timeout, erase, move) that would clash with our
// names; the file is also kept out of unity builds (src/station/CMakeLists.txt).
#define NCURSES_NOMACROS
#include <curses.h>

namespace freefloat::station {
namespace {

using A = ConsoleAction;
using C = OperatorCommand;

// The one command table (console.hpp): order is the help's and the key line's.
constexpr auto kConsoleCommands = std::to_array<ConsoleCommand>({
    {"arm", A::kPost, C::kArm, "a", "", "arm: watchdogs and limits on, actuators held safe"},
    {"disarm", A::kPost, C::kDisarm, "d", "", "disarm: back to configured (watchdogs off)"},
    {"start", A::kPost, C::kStart, "s", "", "start: the controllers command the actuators"},
    {"stop", A::kPost, C::kStop, "x", "", "stop: actuators held safe, still armed"},
    {"estop", A::kPost, C::kEStop, " e", "", "e-stop: safe-stop now (an operator fault); reset to re-arm"},
    {"reset", A::kPost, C::kReset, "r", "", "reset: safe-stopped back to armed, the fault cleared"},
    {"tare", A::kPost, C::kTare, "t", "", "tare: re-zero the force-torque sensor at its present load"},
    {"move", A::kPost, C::kMove, "", "AXIS X", "move AXIS X: a manual axis to X (m or rad), at its speed"},
    {"jog", A::kPost, C::kJog, "", "AXIS DX", "jog AXIS DX: a manual axis by DX"},
    {"home", A::kPost, C::kHome, "", "", "home: every manual axis to its home"},
    {"speed", A::kPost, C::kSpeed, "", "AXIS V", "speed AXIS V: a manual axis's speed (m/s or rad/s)"},
    {"joints", A::kPost, C::kServoJoints, "", "Q...", "joints Q...: the SR's servos to these angles (rad)"},
    {"sequence", A::kPost, C::kServoSequence, "", "", "sequence: the SR's motion sequence (servo_motion)"},
    {"quit", A::kQuit, C::kFinalize, "q", "", "quit: stop if running, finalize, leave; twice: leave now"},
    {"finalize", A::kQuit, C::kFinalize, "", "", "finalize: the same as quit"},
    {"show", A::kShow, C::kFinalize, "", "GLOB...", "show GLOB...: the signals panel shows these properties"},
    {"help", A::kHelp, C::kFinalize, "?", "", "help: this list, until the next key"},
});

constexpr int kConsoleTitleRows = 3;   // title, fault, timing
constexpr int kConsoleBottomRows = 3;  // message, command line, key help

std::vector<std::string> consoleWords(std::string_view line) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) words.emplace_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

std::string consoleCommonPrefix(const std::vector<std::string>& words) {
  if (words.empty()) return {};
  std::string prefix = words.front();
  for (const std::string& w : words) {
    std::size_t n = 0;
    while (n < prefix.size() && n < w.size() && prefix[n] == w[n]) ++n;
    prefix.resize(n);
  }
  return prefix;
}

std::string consoleKeyName(char key) { return key == ' ' ? "space" : std::string(1, key); }

std::string consoleUpper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

template <typename... Args>
std::string consolePrintf(const char* format, Args... args) {
  std::array<char, 256> buffer{};
  std::snprintf(buffer.data(), buffer.size(), format, args...);  // NOLINT(cppcoreguidelines-pro-type-vararg)
  return buffer.data();
}

void consoleLine(int y, const std::string& text, int width) {
  if (width <= 0) return;
  mvaddnstr(y, 0, text.c_str(), width);
}

}  // namespace

std::span<const ConsoleCommand> consoleCommands() { return kConsoleCommands; }

ParsedCommand parseCommandLine(std::string_view line) {
  ParsedCommand parsed;
  std::vector<std::string> words = consoleWords(line);
  if (words.empty()) return parsed;
  for (const ConsoleCommand& c : consoleCommands()) {
    if (words.front() == c.name) parsed.command = &c;
  }
  if (parsed.command == nullptr) {
    parsed.error = "unknown command '" + words.front() + "' (help lists them)";
    return parsed;
  }
  parsed.arguments.assign(words.begin() + 1, words.end());
  const std::string_view form = parsed.command->arguments;
  // Numbers as strtod reads them, whole words only.
  const auto numeric = [](const std::string& w) {
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);
    return end != w.c_str() && *end == '\0' && std::isfinite(x);
  };
  if (form.empty() && !parsed.arguments.empty()) {
    parsed.error = std::string(parsed.command->name) + " takes no arguments";
  } else if (form == "Q...") {
    if (parsed.arguments.empty() || !std::all_of(parsed.arguments.begin(), parsed.arguments.end(), numeric))
      parsed.error = std::string(parsed.command->name) + " takes numbers: " + parsed.command->help;
  } else if (form.starts_with("AXIS")) {
    if (parsed.arguments.size() != 2 || !numeric(parsed.arguments[1]))
      parsed.error =
          std::string(parsed.command->name) + " takes an axis and a number: " + parsed.command->help;
  } else if (parsed.command->action == A::kShow) {
    if (parsed.arguments.empty()) parsed.error = "show needs at least one glob (show /ft/**)";
    for (const std::string& glob : parsed.arguments) {
      try {
        validatePropertyPattern(glob);
      } catch (const PropertyError& e) {
        parsed.error = e.what();
        break;
      }
    }
  }
  if (!parsed.error.empty()) parsed.command = nullptr;
  return parsed;
}

Completion complete(std::string_view line, const PropertyTree& tree) {
  Completion completion{.candidates = {}, .line = std::string(line)};
  const std::size_t start = line.find_first_not_of(' ');
  const std::string_view text = start == std::string_view::npos ? std::string_view{} : line.substr(start);
  const std::size_t space = text.find(' ');
  if (space == std::string_view::npos) {  // the command word
    for (const ConsoleCommand& c : consoleCommands()) {
      if (std::string_view(c.name).starts_with(text)) completion.candidates.emplace_back(c.name);
    }
    if (completion.candidates.size() == 1) {
      completion.line = completion.candidates.front() + " ";
    } else if (!completion.candidates.empty()) {
      completion.line = consoleCommonPrefix(completion.candidates);
    }
    return completion;
  }
  if (text.substr(0, space) != "show") return completion;
  // A property path, up to its next segment: the tree is too big to list whole.
  const std::size_t word_start = line.find_last_of(' ') + 1;
  const std::string_view word = line.substr(word_start);
  std::set<std::string> seen;
  for (int k = 0; k < tree.size(); ++k) {
    const std::string& path = tree.path(Property{k});
    if (!std::string_view(path).starts_with(word)) continue;
    const std::size_t slash = path.find('/', std::max<std::size_t>(word.size(), 1));
    std::string candidate = slash == std::string::npos ? path : path.substr(0, slash + 1);
    if (seen.insert(candidate).second) completion.candidates.push_back(std::move(candidate));
  }
  if (completion.candidates.empty()) return completion;
  const std::string head(line.substr(0, word_start));
  if (completion.candidates.size() == 1) {
    const std::string& only = completion.candidates.front();
    completion.line = head + only + (only.ends_with('/') ? "" : " ");
  } else {
    completion.line = head + consoleCommonPrefix(completion.candidates);
  }
  return completion;
}

const ConsoleCommand* commandForKey(int key) {
  if (key <= 0 || key > std::numeric_limits<char>::max()) return nullptr;
  for (const ConsoleCommand& c : consoleCommands()) {
    if (std::string_view(c.keys).find(static_cast<char>(key)) != std::string_view::npos) return &c;
  }
  return nullptr;
}

std::string formatTitle(std::string_view name, const StationStatus& status) {
  return std::string(name) + "  " + consoleUpper(toString(status.state)) +
         consolePrintf("  tick %ld  t %.3f s", status.tick, status.t);
}

std::string formatFault(const std::optional<Fault>& fault) {
  if (!fault) return "no fault";
  std::string line = std::string("FAULT ") + toString(fault->kind);
  if (!fault->device.empty()) line += " " + fault->device;
  line += ": " + fault->message + consolePrintf(" (tick %ld)", fault->tick);
  return line;
}

std::string formatDeviceHeader() {
  return consolePrintf("%-18s %-5s %9s %12s %8s %10s", "device", "fresh", "age ms", "sequence", "errors",
                       "status");
}

std::string formatDevice(const DeviceStatus& device) {
  const DeviceHealth& h = device.health;
  return consolePrintf("%-18s %-5s %9.1f %12" PRIu64 " %8" PRIu64 " 0x%08" PRIx32, device.name.c_str(),
                       h.fresh ? "yes" : "no", h.age * 1e3, h.sequence, h.errors, h.status);
}

std::string formatTiming(const StationStatus& status) {
  const LatenessStats& l = status.lateness;
  return consolePrintf("late p50 %.0f us p99 %.0f us max %.0f us  overruns %ld  log %" PRIu64
                       " written %" PRIu64 " lost",
                       l.p50 * 1e6, l.p99 * 1e6, l.max * 1e6, l.overruns, status.logged, status.log_lost);
}

std::vector<std::string> formatSignals(const StationStatus& status, const PropertyTree& tree,
                                       std::span<const std::string> globs) {
  std::vector<std::string> lines;
  std::set<int> shown;
  for (const std::string& glob : globs) {
    std::vector<Property> matches;
    try {
      matches = tree.match(glob);
    } catch (const PropertyError& e) {
      lines.push_back(glob + ": " + e.what());
      continue;
    }
    if (matches.empty()) lines.push_back(glob + ": no property matches");
    for (Property p : matches) {
      if (!shown.insert(p.index).second) continue;
      const double value = static_cast<std::size_t>(p.index) < status.values.size()
                               ? status.values[p.index]
                               : std::numeric_limits<double>::quiet_NaN();
      lines.push_back(consolePrintf("%-40s %14.6g %s", tree.path(p).c_str(), value, tree.unit(p).c_str()));
    }
  }
  return lines;
}

std::string formatKeyHelp() {
  std::string line;
  for (const ConsoleCommand& c : consoleCommands()) {
    if (*c.keys == '\0') continue;
    std::string keys;
    for (const char* k = c.keys; *k != '\0'; ++k) keys += (keys.empty() ? "" : "/") + consoleKeyName(*k);
    line += keys + " " + c.name + " ";
  }
  return line + ": cmd";
}

std::vector<std::string> formatHelp() {
  std::vector<std::string> lines;
  for (const ConsoleCommand& c : consoleCommands()) {
    std::string keys;
    for (const char* k = c.keys; *k != '\0'; ++k) keys += (keys.empty() ? "" : " ") + consoleKeyName(*k);
    lines.push_back(consolePrintf("%-9s %-9s %s", c.name, keys.c_str(), c.help));
  }
  lines.emplace_back(":         Enter runs, Esc cancels, Tab completes (commands, show's paths)");
  return lines;
}

Console::Console(ConsoleTarget& target, ConsoleOptions options)
    : target_(target), options_(std::move(options)) {}

void Console::perform(const ConsoleCommand& command, const std::vector<std::string>& arguments) {
  switch (command.action) {
    case A::kPost: {
      seen_refusals_ = target_.status().refusals;  // a refusal after this one is this command's
      OperatorRequest request{.command = command.command};
      const bool axis = std::string_view(command.arguments).starts_with("AXIS");
      for (std::size_t k = 0; k < arguments.size(); ++k) {
        if (axis && k == 0)
          request.axis = arguments[0];
        else
          request.values.push_back(std::strtod(arguments[k].c_str(), nullptr));
      }
      target_.post(std::move(request));
      message_ = std::string("posted ") + command.name;
      break;
    }
    case A::kQuit:
      if (quitting_) {
        leave_now_ = true;
        break;
      }
      quitting_ = true;
      seen_refusals_ = target_.status().refusals;
      if (target_.status().state == StationState::kRunning) target_.post({.command = OperatorCommand::kStop});
      target_.post({.command = OperatorCommand::kFinalize});
      message_ = "finalizing (q again leaves now)";
      break;
    case A::kShow:
      options_.signals = arguments;
      message_ = "showing " + std::to_string(arguments.size()) + " glob(s)";
      break;
    case A::kHelp:
      help_shown_ = true;
      message_ = "help: any key closes it";
      break;
  }
}

std::string Console::execute(std::string_view line) {
  const ParsedCommand parsed = parseCommandLine(line);
  if (!parsed.error.empty()) {
    message_ = parsed.error;
  } else if (parsed.command != nullptr) {
    perform(*parsed.command, parsed.arguments);
  }
  return message_;
}

bool Console::press(int key) {
  const ConsoleCommand* command = commandForKey(key);
  if (command == nullptr) return false;
  perform(*command, {});
  return true;
}

void Console::editKey(int key) {
  if (key == '\n' || key == '\r' || key == KEY_ENTER) {
    editing_ = false;
    execute(line_);
  } else if (key == 27) {  // Esc
    editing_ = false;
  } else if (key == KEY_BACKSPACE || key == 127 || key == 8) {
    if (!line_.empty()) line_.pop_back();
  } else if (key == '\t') {
    Completion c = complete(line_, target_.properties());
    line_ = std::move(c.line);
    if (c.candidates.size() > 1) {
      message_.clear();
      for (const std::string& candidate : c.candidates) message_ += candidate + "  ";
    }
  } else if (key >= ' ' && key < 127) {
    line_ += static_cast<char>(key);
  }
}

void Console::draw(const StationStatus& status) {
  if (status.refusals != seen_refusals_) {
    message_ = "refused: " + status.refusal;
    seen_refusals_ = status.refusals;
  }
  const int rows = getmaxy(stdscr);
  const int width = getmaxx(stdscr);
  erase();
  const std::string title = formatTitle(options_.name, status);
  consoleLine(0, title, width);
  // The state stands out when safe-stopped: the operator must reset.
  if (status.state == StationState::kSafeStopped) {
    const std::size_t at = options_.name.size() + 2;
    const std::string state = consoleUpper(toString(status.state));
    const int pair = has_colors() ? COLOR_PAIR(1) : 0;
    attron(A_REVERSE | A_BOLD | pair);
    if (static_cast<int>(at) < width)
      mvaddnstr(0, static_cast<int>(at), state.c_str(), width - static_cast<int>(at));
    attroff(A_REVERSE | A_BOLD | pair);
  }
  if (status.fault && has_colors()) attron(COLOR_PAIR(1));
  consoleLine(1, formatFault(status.fault), width);
  if (status.fault && has_colors()) attroff(COLOR_PAIR(1));
  consoleLine(2, formatTiming(status), width);

  // The middle: devices then signals, or the help; cut to what fits.
  std::vector<std::string> middle;
  if (help_shown_) {
    middle = formatHelp();
  } else {
    middle.push_back(formatDeviceHeader());
    for (const DeviceStatus& d : status.devices) middle.push_back(formatDevice(d));
    middle.emplace_back("signals (show GLOB... changes them)");
    for (std::string& s : formatSignals(status, target_.properties(), options_.signals))
      middle.push_back(std::move(s));
  }
  const int room = std::max(0, rows - kConsoleTitleRows - kConsoleBottomRows);
  for (int i = 0; i < room && i < static_cast<int>(middle.size()); ++i) {
    consoleLine(kConsoleTitleRows + i, middle[i], width);
  }
  if (rows > kConsoleTitleRows) {
    consoleLine(rows - 3, message_, width);
    // The bottom-right cell is left alone: writing it would scroll some terminals.
    consoleLine(rows - 1, formatKeyHelp(), width - 1);
  }
  if (editing_) {
    consoleLine(rows - 2, ":" + line_, width);
    curs_set(1);
    move(rows - 2, std::min(width - 1, static_cast<int>(line_.size()) + 1));
  } else {
    curs_set(0);
  }
  refresh();
}

int Console::run() {
  // Restores the terminal however run() ends.
  struct ConsoleScreen {
    explicit ConsoleScreen(int refresh_ms) {
      initscr();
      cbreak();
      noecho();
      keypad(stdscr, TRUE);
      set_escdelay(25);  // Esc cancels at once, not after ncurses' default second
      timeout(refresh_ms);
      if (has_colors()) {
        start_color();
        init_pair(1, COLOR_WHITE, COLOR_RED);
      }
    }
    ~ConsoleScreen() { endwin(); }
    ConsoleScreen(const ConsoleScreen&) = delete;
    ConsoleScreen& operator=(const ConsoleScreen&) = delete;
  } screen(options_.refresh_ms);

  for (;;) {
    const StationStatus status = target_.status();
    if (status.state == StationState::kFinalized) return 0;
    if (leave_now_) return 1;
    draw(status);
    const int key = getch();
    if (key == ERR || key == KEY_RESIZE) continue;
    help_shown_ = false;  // any key closes the help, and still does what it does (e-stop)
    if (editing_) {
      editKey(key);
    } else if (key == ':') {
      editing_ = true;
      line_.clear();
    } else if (!press(key) && key >= ' ' && key < 127) {
      message_ = consolePrintf("key '%c' does nothing (? lists the keys)", key);
    }
  }
}

}  // namespace freefloat::station
