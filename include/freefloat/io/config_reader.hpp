#pragma once
// Typed, checked reading of a ConfigNode: every getter knows its key path, so every error
// names file, line, column, key and what was expected; unknown keys get a did-you-mean.
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "freefloat/io/config_tree.hpp"

namespace freefloat {

class ConfigReader {
 public:
  ConfigReader(const ConfigNode& node, std::string key_path) : node_(&node), path_(std::move(key_path)) {}

  [[nodiscard]] const ConfigNode& node() const { return *node_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] bool has(const std::string& key) const;
  /// The child at `key`; ConfigError if absent ("missing required value"). A key whose value
  /// is null (`~`) is absent everywhere (has, at, optional, keys): a file drops with `key: ~`
  /// what a file it includes set.
  [[nodiscard]] ConfigReader at(const std::string& key) const;
  [[nodiscard]] std::optional<ConfigReader> optional(const std::string& key) const;

  /// This node must be a map whose keys are all among `allowed` (unknown key: did you mean).
  void expectKeys(std::initializer_list<const char*> allowed) const;
  void expectKeys(std::span<const char* const> allowed) const;
  /// The keys of a map, in file order (ConfigError if not a map).
  [[nodiscard]] std::vector<std::string> keys() const;
  /// The items of a sequence (ConfigError if not a sequence).
  [[nodiscard]] std::vector<ConfigReader> items() const;

  [[nodiscard]] std::string string() const;
  /// A path value: as written when absolute; else relative to the file that wrote it, or to
  /// the working directory when a `--set` wrote it.
  [[nodiscard]] std::filesystem::path filePath() const;
  /// filePath() of a file that must exist: a ConfigError at this key naming what it was
  /// resolved to when it does not (a missing URDF is the scenario's error, not the loader's).
  [[nodiscard]] std::filesystem::path existingFilePath() const;
  [[nodiscard]] double number() const;
  /// A number in [lo, hi] (inclusive unless told), naming the unit in the error.
  [[nodiscard]] double number(double lo, double hi, const char* unit, bool open_lo = false) const;
  [[nodiscard]] double positive(const char* unit) const;           ///< > 0
  [[nodiscard]] double nonNegative(const char* unit) const;        ///< ≥ 0
  [[nodiscard]] std::vector<double> numbers(int size = -1) const;  ///< a sequence of numbers
  /// One of `choices` (error lists them).
  [[nodiscard]] std::string choice(std::initializer_list<const char*> choices) const;

  /// A ConfigError at this node.
  [[nodiscard]] ConfigError error(const std::string& problem, const std::string& expected = "") const;

 private:
  const ConfigNode* node_;
  std::string path_;
};

}  // namespace freefloat
