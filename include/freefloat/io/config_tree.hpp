#pragma once
// YAML documents as trees whose every node remembers where it came from (file, line, column,
// or a --set argument), so that includes and command-line overrides can be merged and an
// error still names the right file and line. Parsing is yaml-cpp's; merging and checking ours.
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace freefloat {

/// Where a value was written: "FILE:LINE:COLUMN" (1-based), or "--set KEY=VALUE".
struct ConfigSource {
  ConfigSource() = default;
  // Implicit, so that {file, line, column} makes one.
  ConfigSource(std::string file_name, int line_number = 0, int column_number = 0)
      : file(std::move(file_name)), line(line_number), column(column_number) {}

  std::string file;
  int line = 0, column = 0;
  /// The folder that paths written here are relative to: the file's, or the base folder a
  /// string was loaded with. Empty for a `--set` (the working directory).
  std::string directory;
  [[nodiscard]] std::string str() const;
};

/// A scenario or plant file that cannot be used. what() reads
/// "FILE:LINE:COLUMN: key.path: problem; expected WHAT".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const ConfigSource& where, const std::string& key_path, const std::string& problem,
              const std::string& expected = "");
};

struct ConfigEntry;

struct ConfigNode {
  enum class Kind { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  std::string scalar;                // Scalar
  std::vector<ConfigNode> items;     // Sequence
  std::vector<ConfigEntry> entries;  // Map, in file order
  ConfigSource source;

  [[nodiscard]] bool isMap() const { return kind == Kind::Map; }
  [[nodiscard]] bool isScalar() const { return kind == Kind::Scalar; }
  [[nodiscard]] bool isSequence() const { return kind == Kind::Sequence; }
  [[nodiscard]] const ConfigNode* find(std::string_view key) const;
  ConfigNode* find(std::string_view key);
};

struct ConfigEntry {
  std::string key;
  ConfigNode value;
};

/// Loads a file and its includes: a top-level `include:` (a path or a list of paths, relative
/// to the including file) is loaded first, in order, and the including file's own keys are
/// merged over it. Throws ConfigError for a missing or cyclic include (naming the chain).
ConfigNode loadConfigFile(const std::filesystem::path& path);
/// The same for text (its includes resolve against `base_dir`).
ConfigNode loadConfigString(const std::string& text, const std::string& source,
                            const std::filesystem::path& base_dir);

/// Maps merge key by key, recursively; anything else in `over` replaces what `base` had.
void mergeConfig(ConfigNode& base, const ConfigNode& over);

/// Applies "a.b.c=value" to the tree: the value (parsed as YAML, so "0.21", "[1, 2]" and
/// "{k: v}" work) replaces or creates a.b.c. Throws ConfigError for a malformed assignment or
/// a path that runs through a value that is not a map.
void applyOverride(ConfigNode& root, const std::string& assignment);

/// Throws the ConfigError applyOverride would for the assignment's own text (no '=', an
/// empty key, a value that is not YAML), so that a command line can say so before reading a file.
void checkOverrideSyntax(const std::string& assignment);

/// The closest of `candidates` to `word` by edit distance, if it is close enough to suggest.
std::optional<std::string> didYouMean(std::string_view word, std::span<const std::string> candidates);

}  // namespace freefloat
