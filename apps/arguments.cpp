#include "arguments.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "freefloat/io/config_tree.hpp"
#include "freefloat/io/number_text.hpp"

namespace freefloat::apps {

namespace {

bool toFinite(const std::string& text, double& x) { return parseDecimal(text, x) == NumberStatus::Ok; }

}  // namespace

bool ArgumentCursor::next() {
  if (next_ >= args_.size()) return false;
  name_ = args_[next_++];
  inline_value_.reset();
  if (name_.rfind("--", 0) == 0 && name_.find('=') != std::string::npos) {
    inline_value_ = name_.substr(name_.find('=') + 1);
    name_.resize(name_.find('='));
  }
  return true;
}

std::string ArgumentCursor::value() {
  if (inline_value_) return *std::exchange(inline_value_, std::nullopt);
  if (next_ >= args_.size()) throw UsageError(name_ + ": expected a value after it");
  return args_[next_++];
}

std::string overrideValue(ArgumentCursor& cursor) {
  std::string assignment = cursor.value();
  try {
    checkOverrideSyntax(assignment);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  return assignment;
}

std::vector<double> parseList(const std::string& option, const std::string& text) {
  std::vector<double> out;
  // Every item between commas counts, an empty last one too ("1,2," is a typo, not [1, 2]).
  for (std::size_t at = 0; at <= text.size() && !text.empty();) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    at = comma + 1;
    double x = 0.0;
    if (!toFinite(item, x))
      throw UsageError(option + ": '" + item + "' (item " + std::to_string(out.size() + 1) +
                       ") is not a finite number; expected a comma-separated list of numbers");
    out.push_back(x);
  }
  if (out.empty()) throw UsageError(option + ": expected a comma-separated list of numbers, got ''");
  return out;
}

double parseNumber(const std::string& option, const std::string& text) {
  double x = 0.0;
  if (!toFinite(text, x)) throw UsageError(option + ": '" + text + "' is not a finite number");
  return x;
}

int parseWholeNumber(const std::string& option, const std::string& text, int lo, int hi) {
  const double x = parseNumber(option, text);
  if (!(x >= lo && x <= hi && x == std::floor(x)))
    throw UsageError(option + ": expected a whole number from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", got '" + text + "'");
  return static_cast<int>(x);
}

std::vector<int> parseNumberList(const std::string& option, const std::string& noun,
                                 const std::string& text) {
  std::vector<int> out;
  for (const double x : parseList(option, text)) {
    if (x < 1 || x != std::floor(x) || x > 1e7)
      throw UsageError(option + ": expected " + noun + " numbers >= 1, got " + text);
    const int k = static_cast<int>(x);
    if (std::find(out.begin(), out.end(), k) != out.end())
      throw UsageError(option + ": " + noun + " " + std::to_string(k) + " is named twice in " + text);
    out.push_back(k);
  }
  return out;
}

}  // namespace freefloat::apps
