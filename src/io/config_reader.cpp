#include "freefloat/io/config_reader.hpp"

#include "freefloat/io/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace freefloat {

namespace {

std::string kindName(const ConfigNode& n) {
  switch (n.kind) {
    case ConfigNode::Kind::Scalar:
      return "'" + n.scalar + "'";
    case ConfigNode::Kind::Sequence:
      return "a list";
    case ConfigNode::Kind::Map:
      return "a map";
    case ConfigNode::Kind::Null:
      break;
  }
  return "nothing";
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string join(std::initializer_list<const char*> words) {
  std::string out;
  for (const char* w : words) out += (out.empty() ? "" : ", ") + std::string(w);
  return out;
}

}  // namespace

ConfigError ConfigReader::error(const std::string& problem, const std::string& expected) const {
  return {node_->source, path_, problem, expected};
}

// A key set to null (`~`) is absent: that is how a file drops what an included one set.
bool ConfigReader::has(const std::string& key) const {
  if (!node_->isMap()) return false;
  const ConfigNode* child = node_->find(key);
  return child != nullptr && child->kind != ConfigNode::Kind::Null;
}

ConfigReader ConfigReader::at(const std::string& key) const {
  if (!node_->isMap()) throw error("is " + kindName(*node_), "a map with key '" + key + "'");
  const ConfigNode* child = node_->find(key);
  const std::string child_path = path_.empty() ? key : path_ + "." + key;
  if (child == nullptr || child->kind == ConfigNode::Kind::Null)
    throw ConfigError(child ? child->source : node_->source, child_path, "missing required value");
  return {*child, child_path};
}

std::optional<ConfigReader> ConfigReader::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return at(key);
}

void ConfigReader::expectKeys(std::initializer_list<const char*> allowed) const {
  expectKeys(std::span<const char* const>(allowed.begin(), allowed.size()));
}

void ConfigReader::expectKeys(std::span<const char* const> allowed) const {
  const std::vector<std::string> names(allowed.begin(), allowed.end());
  std::string listed;
  for (const std::string& n : names) listed += (listed.empty() ? "" : ", ") + n;
  if (!node_->isMap()) throw error("is " + kindName(*node_), "a map with keys " + listed);
  for (const auto& [key, value] : node_->entries) {
    if (std::find(names.begin(), names.end(), key) != names.end()) continue;
    const auto suggestion = didYouMean(key, names);
    throw ConfigError(value.source, path_.empty() ? key : path_ + "." + key,
                      "unknown key" + (suggestion ? " (did you mean '" + *suggestion + "'?)" : std::string()),
                      "one of " + listed);
  }
}

std::filesystem::path ConfigReader::filePath() const {
  std::filesystem::path named(string());
  const ConfigSource& from = node_->source;
  if (named.is_absolute() || from.file.rfind("--set ", 0) == 0) return named;
  return std::filesystem::path(from.directory.empty()
                                   ? std::filesystem::path(from.file).parent_path().string()
                                   : from.directory) /
         named;
}

std::filesystem::path ConfigReader::existingFilePath() const {
  std::filesystem::path path = filePath();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const std::filesystem::path resolved = std::filesystem::absolute(path, ec).lexically_normal();
    const bool is_directory = std::filesystem::is_directory(path, ec);
    throw error(std::string(is_directory ? "is a directory, not a file: '" : "cannot open '") + string() +
                    "' (resolved to " + resolved.string() + ")",
                "an existing file, relative to the file that names it");
  }
  return path;
}

std::vector<std::string> ConfigReader::keys() const {
  if (!node_->isMap()) throw error("is " + kindName(*node_), "a map");
  std::vector<std::string> out;
  for (const auto& [key, value] : node_->entries)
    if (value.kind != ConfigNode::Kind::Null) out.push_back(key);
  return out;
}

std::vector<ConfigReader> ConfigReader::items() const {
  if (!node_->isSequence()) throw error("is " + kindName(*node_), "a list");
  std::vector<ConfigReader> out;
  out.reserve(node_->items.size());
  for (std::size_t k = 0; k < node_->items.size(); ++k)
    out.emplace_back(node_->items[k], path_ + "[" + std::to_string(k) + "]");
  return out;
}

std::string ConfigReader::string() const {
  if (!node_->isScalar()) throw error("is " + kindName(*node_), "a string");
  return node_->scalar;
}

double ConfigReader::number() const {
  if (!node_->isScalar()) throw error("is " + kindName(*node_), "a number");
  const std::string& s = node_->scalar;
  double x = 0.0;
  if (parseDecimal(s, x) != NumberStatus::Ok)
    throw error("'" + s + "' is not a finite number", "a decimal number");
  return x;
}

double ConfigReader::number(double lo, double hi, const char* unit, bool open_lo) const {
  const double x = number();
  const bool low_ok = open_lo ? x > lo : x >= lo;
  if (!low_ok || x > hi) {
    std::string range = std::string(open_lo ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "]";
    if (hi == std::numeric_limits<double>::infinity()) range = std::string(open_lo ? "> " : ">= ") + fmt(lo);
    throw error(node_->scalar + " " + unit + " is out of range",
                "a value " + range + (unit[0] ? std::string(" ") + unit : ""));
  }
  return x;
}

double ConfigReader::positive(const char* unit) const {
  return number(0.0, std::numeric_limits<double>::infinity(), unit, true);
}

double ConfigReader::nonNegative(const char* unit) const {
  return number(0.0, std::numeric_limits<double>::infinity(), unit);
}

std::vector<double> ConfigReader::numbers(int size) const {
  std::vector<double> out;
  for (const ConfigReader& item : items()) out.push_back(item.number());
  if (size >= 0 && static_cast<int>(out.size()) != size)
    throw error("has " + std::to_string(out.size()) + " numbers",
                "a list of " + std::to_string(size) + " numbers");
  return out;
}

std::string ConfigReader::choice(std::initializer_list<const char*> choices) const {
  std::string s = string();
  for (const char* c : choices)
    if (s == c) return s;
  std::vector<std::string> names(choices.begin(), choices.end());
  const auto suggestion = didYouMean(s, names);
  throw error("'" + s + "' is not a valid choice" +
                  (suggestion ? " (did you mean '" + *suggestion + "'?)" : std::string()),
              "one of " + join(choices));
}

}  // namespace freefloat
