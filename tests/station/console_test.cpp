// The operator console: its command table, parser, completion and panel lines without a
// terminal, then the whole console on a pseudo terminal against a scripted station: keys and
// commands do what the help says.
#include "freefloat/station/console.hpp"
#include "freefloat/station/station_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace freefloat::station {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

// A station without a loop: its state follows the lifecycle as each command is posted.
class ScriptedStation final : public ConsoleTarget {
 public:
  ScriptedStation() {
    tree_.addVector("/ft/measured", {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"},
                    {"N", "N", "N", "N m", "N m", "N m"});
    tree_.add("/station/tick", "");
    tree_.add("/encoder/q1", "rad");
    status_.values.assign(static_cast<std::size_t>(tree_.size()), 0.0);
    status_.values[0] = 12.5;
    status_.devices = {
        {"netft", DeviceHealth{.fresh = true, .age = 0.002, .sequence = 41, .errors = 3, .status = 0}}};
  }

  [[nodiscard]] StationStatus status() const override { return status_; }
  [[nodiscard]] const PropertyTree& properties() const override { return tree_; }

  void post(OperatorRequest request) override {
    const OperatorCommand command = request.command;
    posted.push_back(command);
    requests.push_back(request);
    if (report_fd >= 0) {
      const auto byte = static_cast<char>(command);
      (void)!write(report_fd, &byte, 1);
    }
    using S = StationState;
    S& s = status_.state;
    switch (command) {
      case OperatorCommand::kArm:
        if (s == S::kConfigured) s = S::kArmed;
        break;
      case OperatorCommand::kDisarm:
        if (s == S::kArmed) s = S::kConfigured;
        break;
      case OperatorCommand::kStart:
        if (s == S::kArmed) s = S::kRunning;
        break;
      case OperatorCommand::kStop:
        if (s == S::kRunning) s = S::kArmed;
        break;
      case OperatorCommand::kEStop:
        if (s == S::kArmed || s == S::kRunning) {
          s = S::kSafeStopped;
          status_.fault =
              Fault{.kind = FaultKind::kOperatorStop, .device = "", .message = "e-stop", .tick = 7};
        }
        break;
      case OperatorCommand::kReset:
        if (s == S::kSafeStopped) s = S::kArmed;
        status_.fault.reset();
        break;
      case OperatorCommand::kFinalize:
        if (s == S::kRunning) {
          status_.refusal = "finalize: running (stop first)";
          ++status_.refusals;
        } else {
          s = S::kFinalized;
        }
        break;
      default:  // the manual and servo commands leave the state as it is
        break;
    }
  }

  std::vector<OperatorCommand> posted;
  std::vector<OperatorRequest> requests;
  int report_fd = -1;  // each posted command as one byte (the pty test's child)
  StationStatus status_;

 private:
  PropertyTree tree_;
};

TEST(ConsoleCommands, NamesAreUniqueAndEveryKeyIsInTheHelpLineAndTheHelp) {
  std::set<std::string> names;
  const std::string key_help = formatKeyHelp();
  const std::vector<std::string> help = formatHelp();
  EXPECT_LE(key_help.size(), 79U) << key_help;  // a plain 80-column terminal
  for (const ConsoleCommand& c : consoleCommands()) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    EXPECT_TRUE(std::any_of(help.begin(), help.end(), [&](const std::string& l) {
      return l.starts_with(c.name);
    })) << c.name;
    for (const char* k = c.keys; *k != '\0'; ++k) {
      EXPECT_EQ(commandForKey(*k), &c) << *k;
      EXPECT_THAT(key_help, HasSubstr(std::string(*k == ' ' ? "space" : std::string(1, *k)))) << c.name;
    }
    if (*c.keys != '\0') EXPECT_THAT(key_help, HasSubstr(c.name));
  }
  EXPECT_THAT(key_help, HasSubstr(": cmd"));
  EXPECT_EQ(commandForKey('z'), nullptr);
  EXPECT_EQ(commandForKey(-1), nullptr);
  EXPECT_EQ(commandForKey(' ')->command, OperatorCommand::kEStop);
  EXPECT_EQ(commandForKey('e')->command, OperatorCommand::kEStop);
}

TEST(ConsoleParser, CommandsArgumentsAndErrors) {
  ParsedCommand p = parseCommandLine("  start  ");
  ASSERT_NE(p.command, nullptr);
  EXPECT_EQ(p.command->command, OperatorCommand::kStart);
  EXPECT_TRUE(p.error.empty());

  p = parseCommandLine("bogus 1");
  EXPECT_EQ(p.command, nullptr);
  EXPECT_EQ(p.error, "unknown command 'bogus' (help lists them)");

  p = parseCommandLine("arm now");
  EXPECT_EQ(p.command, nullptr);
  EXPECT_EQ(p.error, "arm takes no arguments");

  p = parseCommandLine("show /ft/** /station/*");
  ASSERT_NE(p.command, nullptr);
  EXPECT_EQ(p.command->action, ConsoleAction::kShow);
  EXPECT_THAT(p.arguments, ElementsAre("/ft/**", "/station/*"));

  EXPECT_THAT(parseCommandLine("show").error, HasSubstr("at least one glob"));
  EXPECT_FALSE(parseCommandLine("show ft[").error.empty());
  EXPECT_EQ(parseCommandLine("quit").command->action, ConsoleAction::kQuit);
  EXPECT_EQ(parseCommandLine("finalize").command->command, OperatorCommand::kFinalize);

  p = parseCommandLine("   ");
  EXPECT_EQ(p.command, nullptr);
  EXPECT_TRUE(p.error.empty());
}

TEST(ConsoleCompletion, CommandWordsAndPropertyPathsSegmentBySegment) {
  const ScriptedStation station;
  const PropertyTree& tree = station.properties();

  Completion c = complete("he", tree);
  EXPECT_THAT(c.candidates, ElementsAre("help"));
  EXPECT_EQ(c.line, "help ");

  c = complete("s", tree);
  EXPECT_THAT(c.candidates, ElementsAre("start", "stop", "speed", "sequence", "show"));
  EXPECT_EQ(c.line, "s");
  c = complete("st", tree);
  EXPECT_THAT(c.candidates, ElementsAre("start", "stop"));
  EXPECT_EQ(c.line, "st");
  EXPECT_EQ(complete("", tree).candidates.size(), consoleCommands().size());
  EXPECT_TRUE(complete("xyz", tree).candidates.empty());
  EXPECT_EQ(complete("xyz", tree).line, "xyz");

  c = complete("show ", tree);
  EXPECT_THAT(c.candidates, ElementsAre("/ft/", "/station/", "/encoder/"));
  EXPECT_EQ(c.line, "show /");
  EXPECT_EQ(complete("show /f", tree).line, "show /ft/");
  EXPECT_EQ(complete("show /ft/me", tree).line, "show /ft/measured/");
  c = complete("show /ft/measured/F", tree);
  EXPECT_THAT(c.candidates, ElementsAre("/ft/measured/Fx", "/ft/measured/Fy", "/ft/measured/Fz"));
  EXPECT_EQ(c.line, "show /ft/measured/F");
  EXPECT_EQ(complete("show /ft/** /encoder/q", tree).line, "show /ft/** /encoder/q1 ");
  EXPECT_TRUE(complete("arm /f", tree).candidates.empty());
}

TEST(ConsolePanels, LinesSayWhatTheStatusHolds) {
  ScriptedStation station;
  StationStatus s = station.status();
  s.state = StationState::kSafeStopped;
  s.tick = 1234;
  s.t = 1.234;
  EXPECT_EQ(formatTitle("bench", s), "bench  SAFE_STOPPED  tick 1234  t 1.234 s");

  EXPECT_EQ(formatFault(std::nullopt), "no fault");
  EXPECT_EQ(formatFault(
                Fault{.kind = FaultKind::kOperatorStop, .device = "netft", .message = "pressed", .tick = 9}),
            "FAULT operator_stop netft: pressed (tick 9)");

  const std::string device = formatDevice(s.devices.front());
  EXPECT_THAT(device, HasSubstr("netft"));
  EXPECT_THAT(device, HasSubstr("2.0"));  // ms
  EXPECT_THAT(device, HasSubstr("41"));
  EXPECT_THAT(device, HasSubstr("0x00000000"));
  EXPECT_EQ(formatDeviceHeader().size(), device.size());

  s.lateness = LatenessStats{.ticks = 10, .p50 = 12e-6, .p99 = 80e-6, .max = 250e-6, .overruns = 2};
  s.logged = 99;
  s.log_lost = 1;
  EXPECT_EQ(formatTiming(s), "late p50 12 us p99 80 us max 250 us  overruns 2  log 99 written 1 lost");

  const std::vector<std::string> globs = {"/ft/measured/F*", "/ft/**", "/nothing/*"};
  const std::vector<std::string> lines = formatSignals(s, station.properties(), globs);
  ASSERT_EQ(lines.size(), 7U);  // Fx..Fz, then Tx..Tz once each, then the miss
  EXPECT_THAT(lines[0], HasSubstr("/ft/measured/Fx"));
  EXPECT_THAT(lines[0], HasSubstr("12.5 N"));
  EXPECT_THAT(lines[5], HasSubstr("N m"));
  EXPECT_EQ(lines[6], "/nothing/*: no property matches");
  for (const std::string& l : lines) EXPECT_LE(l.size(), 80U) << l;
}

TEST(ConsoleLogic, KeysAndCommandsPostWhatTheTableSays) {
  ScriptedStation station;
  Console console(station, ConsoleOptions{});
  EXPECT_TRUE(console.press('a'));
  EXPECT_FALSE(console.press('z'));
  EXPECT_EQ(console.execute("start"), "posted start");
  EXPECT_EQ(console.execute("bogus"), "unknown command 'bogus' (help lists them)");
  console.execute("show /encoder/*");
  EXPECT_THAT(console.signals(), ElementsAre("/encoder/*"));
  console.execute("help");
  EXPECT_TRUE(console.helpShown());
  // Quitting a running station stops it first, then finalizes it.
  EXPECT_TRUE(console.press('q'));
  EXPECT_THAT(station.posted, ElementsAre(OperatorCommand::kArm, OperatorCommand::kStart,
                                          OperatorCommand::kStop, OperatorCommand::kFinalize));
  EXPECT_EQ(station.status().state, StationState::kFinalized);
  EXPECT_FALSE(console.leaving());
  console.press('q');  // a second quit leaves without waiting
  EXPECT_TRUE(console.leaving());
}

// What an xterm shows after the console's bytes: ncurses redraws only what changed (a cursor
// move, "ARM", a delete-characters), so text is looked for on this model, not in the bytes.
// The sequences are those of xterm's terminfo that ncurses uses; the rest are skipped.
class ConsoleScreenModel {
 public:
  static constexpr int kRows = 24, kCols = 80;

  void feed(std::string_view bytes) {
    for (char ch : bytes) step(ch);
  }
  [[nodiscard]] std::string text() const {
    std::string all;
    for (const std::string& row : cells_) all += row + "\n";
    return all;
  }

 private:
  void step(char ch) {
    if (!sequence_.empty()) return escape(ch);
    if (ch == '\x1b') {
      sequence_ = "\x1b";
    } else if (ch == '\r') {
      col_ = 0;
    } else if (ch == '\n') {
      lineFeed();
    } else if (ch == '\b') {
      col_ = std::max(0, col_ - 1);
    } else if (ch == '\t') {
      col_ = std::min(kCols - 1, (col_ / 8 + 1) * 8);
    } else if (static_cast<unsigned char>(ch) >= ' ') {
      put(ch);
    }
  }
  void put(char ch) {
    if (col_ >= kCols) {  // xterm wraps late: at the next character
      col_ = 0;
      lineFeed();
    }
    cells_[row_][col_++] = ch;
    last_ = ch;
  }
  void lineFeed() {
    if (row_ == bottom_) {
      scroll(top_, 1);
    } else {
      row_ = std::min(kRows - 1, row_ + 1);
    }
  }
  // n > 0: the lines from `from` to the region's bottom move up n; n < 0: down.
  void scroll(int from, int n) {
    for (int k = 0; k < std::abs(n); ++k) {
      if (n > 0) {
        for (int r = from; r < bottom_; ++r) cells_[r] = cells_[r + 1];
        cells_[bottom_] = blank();
      } else {
        for (int r = bottom_; r > from; --r) cells_[r] = cells_[r - 1];
        cells_[from] = blank();
      }
    }
  }
  static std::string blank() { return std::string(kCols, ' '); }
  void escape(char ch) {
    sequence_ += ch;
    if (sequence_.size() == 2) {
      if (ch == '[' || ch == ']' || ch == '(' || ch == ')') return;  // more follows
      if (ch == 'M') {                                               // reverse index
        if (row_ == top_)
          scroll(top_, -1);
        else
          row_ = std::max(0, row_ - 1);
      } else if (ch == '7') {
        saved_ = {row_, col_};
      } else if (ch == '8') {
        row_ = saved_.first;
        col_ = saved_.second;
      }
      sequence_.clear();
      return;
    }
    if (sequence_[1] == '(' || sequence_[1] == ')') return sequence_.clear();
    if (sequence_[1] == ']') {  // an operating-system command: up to BEL or ST
      if (ch == '\a' || sequence_.ends_with("\x1b\\")) sequence_.clear();
      return;
    }
    if (ch < '@' || ch > '~') return;  // a parameter byte: the final one is still to come
    const bool is_private = sequence_[2] == '?' || sequence_[2] == '>';
    std::vector<int> p;
    int value = -1;
    for (char c : sequence_.substr(2, sequence_.size() - 3)) {
      if (c >= '0' && c <= '9') {
        value = (value < 0 ? 0 : value * 10) + (c - '0');
      } else if (c == ';') {
        p.push_back(value);
        value = -1;
      }
    }
    p.push_back(value);
    sequence_.clear();
    if (!is_private) csi(ch, p);
  }
  void csi(char final, const std::vector<int>& p) {
    auto arg = [&](std::size_t i, int fallback) { return i < p.size() && p[i] > 0 ? p[i] : fallback; };
    const int n = arg(0, 1);
    std::string& line = cells_[row_];
    switch (final) {
      case 'H':
      case 'f':
        row_ = std::clamp(arg(0, 1) - 1, 0, kRows - 1);
        col_ = std::clamp(arg(1, 1) - 1, 0, kCols - 1);
        break;
      case 'A':
        row_ = std::max(0, row_ - n);
        break;
      case 'B':
        row_ = std::min(kRows - 1, row_ + n);
        break;
      case 'C':
        col_ = std::min(kCols - 1, col_ + n);
        break;
      case 'D':
        col_ = std::max(0, std::min(col_, kCols - 1) - n);
        break;
      case 'd':
        row_ = std::clamp(n - 1, 0, kRows - 1);
        break;
      case 'G':
        col_ = std::clamp(n - 1, 0, kCols - 1);
        break;
      case 'K': {
        const int mode = p.front() < 0 ? 0 : p.front();
        const int c = std::min(col_, kCols);
        if (mode == 0) line.replace(c, kCols - c, kCols - c, ' ');
        if (mode == 1) line.replace(0, std::min(c + 1, kCols), std::min(c + 1, kCols), ' ');
        if (mode == 2) line = blank();
        break;
      }
      case 'J': {
        const int mode = p.front() < 0 ? 0 : p.front();
        if (mode == 0) {
          csi('K', {0});
          for (int r = row_ + 1; r < kRows; ++r) cells_[r] = blank();
        } else {
          for (std::string& r : cells_) r = blank();
        }
        break;
      }
      case 'P': {  // delete characters: the rest of the line moves left
        const int c = std::min(col_, kCols - 1), k = std::min(n, kCols - c);
        line.erase(c, k);
        line.append(k, ' ');
        break;
      }
      case '@': {
        const int c = std::min(col_, kCols - 1), k = std::min(n, kCols - c);
        line.insert(c, k, ' ');
        line.resize(kCols);
        break;
      }
      case 'X': {
        const int c = std::min(col_, kCols - 1), k = std::min(n, kCols - c);
        line.replace(c, k, k, ' ');
        break;
      }
      case 'b':  // repeat the last character
        for (int k = 0; k < n; ++k) put(last_);
        break;
      case 'L':
        if (row_ >= top_ && row_ <= bottom_) scroll(row_, -n);
        break;
      case 'M':
        if (row_ >= top_ && row_ <= bottom_) scroll(row_, n);
        break;
      case 'S':
        scroll(top_, n);
        break;
      case 'T':
        scroll(top_, -n);
        break;
      case 'r':
        top_ = std::clamp(arg(0, 1) - 1, 0, kRows - 1);
        bottom_ = std::clamp(arg(1, kRows) - 1, top_, kRows - 1);
        row_ = col_ = 0;
        break;
      default:  // attributes, modes: nothing on the text
        break;
    }
  }

  std::vector<std::string> cells_ = std::vector<std::string>(kRows, blank());
  int row_ = 0, col_ = 0, top_ = 0, bottom_ = kRows - 1;
  std::pair<int, int> saved_{0, 0};
  char last_ = ' ';
  std::string sequence_;
};

// The parent's end of the console's pseudo terminal, and the pipe its child reports posted
// commands on. Every wait is a read with a deadline, never a sleep.
class ConsolePty : public ::testing::Test {
 protected:
  void SetUp() override {
    std::array<int, 2> fds{};
    ASSERT_EQ(pipe(fds.data()), 0);
    winsize size{.ws_row = 24, .ws_col = 80, .ws_xpixel = 0, .ws_ypixel = 0};
    pid_ = forkpty(&master_, nullptr, nullptr, &size);
    ASSERT_GE(pid_, 0);
    if (pid_ == 0) {  // the child: the console on the pty's slave, against a scripted station
      close(fds[0]);
      setenv("TERM", "xterm", 1);
      unsetenv("LINES");  // they would override the window's size
      unsetenv("COLUMNS");
      int code = 3;
      try {
        code = runConsole(fds[1]);
      } catch (...) {
        code = 4;  // the parent sees an exit status the console never returns
      }
      _exit(code);
    }
    close(fds[1]);
    report_ = fds[0];
  }

  // The child's console: against a scripted station that reports what is posted on `report`.
  virtual int runConsole(int report) {
    ScriptedStation station;
    station.report_fd = report;
    Console console(station, ConsoleOptions{.name = "testbed"});
    return console.run();
  }

  void TearDown() override {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (master_ >= 0) close(master_);
    if (report_ >= 0) close(report_);
  }

  void send(const std::string& keys) {
    ASSERT_EQ(write(master_, keys.data(), keys.size()), ssize_t(keys.size()));
  }

  // Reads the console's output until the screen shows `text`.
  bool readUntil(const std::string& text, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (screen_.text().find(text) == std::string::npos) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      pollfd p{.fd = master_, .events = POLLIN, .revents = 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      std::array<char, 4096> buffer{};
      const ssize_t n = read(master_, buffer.data(), buffer.size());
      if (n <= 0) return false;  // the child closed the terminal
      screen_.feed({buffer.data(), static_cast<std::size_t>(n)});
    }
    return true;
  }
  [[nodiscard]] std::string shown() const { return screen_.text(); }

  std::optional<OperatorCommand> nextPosted() {
    pollfd p{.fd = report_, .events = POLLIN, .revents = 0};
    char byte = 0;
    if (poll(&p, 1, 5000) != 1 || read(report_, &byte, 1) != 1) return std::nullopt;
    return static_cast<OperatorCommand>(byte);
  }

  // The child's exit status, once it has exited (within a few seconds), else -1.
  int exitStatus() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      readUntil("\x01never", std::chrono::milliseconds(50));  // drain the screen meanwhile
    }
    return -1;
  }

  pid_t pid_ = -1;
  int master_ = -1, report_ = -1;
  bool reaped_ = false;
  ConsoleScreenModel screen_;
};

TEST_F(ConsolePty, KeysAndCommandsDoWhatTheHelpSays) {
  ASSERT_TRUE(readUntil("CONFIGURED")) << shown();
  EXPECT_TRUE(readUntil("testbed"));
  EXPECT_TRUE(readUntil("/ft/measured/Fx"));

  send("a");
  EXPECT_EQ(nextPosted(), OperatorCommand::kArm);
  EXPECT_TRUE(readUntil("ARMED")) << shown();

  send(":start\r");
  EXPECT_EQ(nextPosted(), OperatorCommand::kStart);
  EXPECT_TRUE(readUntil("RUNNING")) << shown();

  send(" ");
  EXPECT_EQ(nextPosted(), OperatorCommand::kEStop);
  EXPECT_TRUE(readUntil("SAFE_STOPPED")) << shown();
  EXPECT_TRUE(readUntil("operator_stop")) << shown();
  send("r");
  EXPECT_EQ(nextPosted(), OperatorCommand::kReset);

  // Tab completes "he" to help: Enter then shows the help, not an unknown command.
  send(":he\t\r");
  EXPECT_TRUE(readUntil("e-stop: safe-stop now")) << shown();
  EXPECT_TRUE(readUntil("quit: stop if running")) << shown();
  EXPECT_THAT(shown(), Not(HasSubstr("unknown command")));

  send(":bogus\r");
  EXPECT_TRUE(readUntil("unknown command 'bogus'")) << shown();

  send("q");
  EXPECT_EQ(nextPosted(), OperatorCommand::kFinalize);
  EXPECT_EQ(exitStatus(), 0);
}

// The same console over a real station: stations/planar_sim.yaml on the sim backend, in real
// time, under the operator's keys and commands.
class ConsolePtyStation : public ConsolePty {
 protected:
  int runConsole(int /*report*/) override {
    const char* dir = std::getenv("FREEFLOAT_SOURCE_DIR");
    StationFile f =
        loadStation(std::string(dir != nullptr ? dir : ".") + "/stations/planar_sim.yaml",
                    std::vector<std::string>{"autostart=false", "realtime=false", "duration=~", "log=~"});
    Station station(std::move(f.setup));
    station.launch();
    StationConsoleTarget target(station);
    Console console(target, ConsoleOptions{.name = "planar"});
    const int code = console.run();
    const StationSummary summary = station.join();
    return code == 0 && summary.state == StationState::kFinalized ? 0 : 5;
  }
};

TEST_F(ConsolePtyStation, TheOperatorArmsStartsStopsAndQuitsARealStation) {
  ASSERT_TRUE(readUntil("CONFIGURED")) << shown();
  send("a");
  EXPECT_TRUE(readUntil("ARMED")) << shown();
  send("s");
  EXPECT_TRUE(readUntil("RUNNING")) << shown();
  send(":move rp_x 0.01\r");  // the shipped station has no manual axes
  EXPECT_TRUE(readUntil("refused: no manual axis 'rp_x' (the station's: none)")) << shown();
  send(":joints 0.1\r");
  EXPECT_TRUE(readUntil("refused: the station has no servos")) << shown();
  send(" ");
  EXPECT_TRUE(readUntil("SAFE_STOPPED")) << shown();
  EXPECT_TRUE(readUntil("operator_stop")) << shown();
  send("r");
  EXPECT_TRUE(readUntil("ARMED")) << shown();
  EXPECT_TRUE(readUntil("posted reset")) << shown();
  send(":move rp_x 0.01\r");  // the same refusal again: shown again
  EXPECT_TRUE(readUntil("refused: no manual axis")) << shown();
  send("q");
  EXPECT_EQ(exitStatus(), 0);
}

}  // namespace
}  // namespace freefloat::station
