#include "arguments.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace freefloat::apps {

namespace {

bool toFinite(const std::string& text, double& x) {
  std::size_t used = 0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used != 0 && used == text.size() && std::isfinite(x);
}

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

std::vector<double> parseList(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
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

}  // namespace freefloat::apps
