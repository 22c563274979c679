#pragma once
// What every command's argument parsing shares: the usage error and number parsing.
#include <stdexcept>
#include <string>
#include <vector>

namespace freefloat::apps {

/// A bad command line: the command prints it and exits with kUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "a,b,c" → numbers; names `option` and the bad item in the error.
std::vector<double> parseList(const std::string& option, const std::string& text);

/// One finite number; names `option` in the error.
double parseNumber(const std::string& option, const std::string& text);

}  // namespace freefloat::apps
