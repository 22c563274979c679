#pragma once
// What every command's argument parsing shares: the usage error and number parsing.
#include <cstddef>
#include <iostream>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"

namespace freefloat::apps {

/// A bad command line: the command prints it and exits with kUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Walks a command's arguments: `--name value`, `--name=value`, flags and positionals.
class ArgumentCursor {
 public:
  explicit ArgumentCursor(std::span<const std::string> args) : args_(args) {}
  /// Moves to the next argument; false when there is none.
  bool next();
  /// The argument, without an inline `=value`.
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] bool isOption() const { return name_.rfind('-', 0) == 0; }
  /// The option's value: the inline one, or the next argument (UsageError if none).
  std::string value();

 private:
  std::span<const std::string> args_;
  std::size_t next_ = 0;
  std::string name_;
  std::optional<std::string> inline_value_;
};

/// Runs a command's body and turns its errors into the shared exit statuses: a UsageError is
/// kUsage, any other exception kFailure, each printed as "freefloat COMMAND: message".
template <class Body>
int runCommand(const char* command, Body body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << "freefloat " << command << ": " << e.what() << "\n";
    return kUsage;
  } catch (const std::exception& e) {
    std::cerr << "freefloat " << command << ": " << e.what() << "\n";
    return kFailure;
  }
}

/// The value of a `--set KEY.PATH=VALUE`, its syntax checked here: a malformed one is a
/// usage error (exit 2), like any other bad argument.
std::string overrideValue(ArgumentCursor& cursor);

/// "a,b,c" → numbers; names `option` and the bad item in the error.
std::vector<double> parseList(const std::string& option, const std::string& text);

/// One finite number; names `option` in the error.
double parseNumber(const std::string& option, const std::string& text);

/// A whole number in [lo, hi] (checked before the cast: --jobs 2e50 is an error, not UB).
int parseWholeNumber(const std::string& option, const std::string& text, int lo, int hi);

/// "a,b,c" → whole numbers >= 1, each named once (set numbers, run numbers: `noun`).
std::vector<int> parseNumberList(const std::string& option, const std::string& noun, const std::string& text);

}  // namespace freefloat::apps
