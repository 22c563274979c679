#include "freefloat/io/config_tree.hpp"

#include <yaml-cpp/yaml.h>

#include "diagnostics.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <unordered_set>

namespace freefloat {

std::string ConfigSource::str() const {
  if (line == 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

namespace {

std::string message(const ConfigSource& where, const std::string& key_path, const std::string& problem,
                    const std::string& expected) {
  std::string m = where.str() + ": ";
  if (!key_path.empty()) m += key_path + ": ";
  m += problem;
  if (!expected.empty()) m += "; expected " + expected;
  return m;
}

// What one load may grow to, so that a small hostile file cannot take the machine: YAML's
// aliases share nodes that this conversion copies (a 600-byte "billion laughs" file expands
// to 10⁹ values), and includes may repeat a file. A scenario is a few hundred values (the 55
// planar sets 1,266); the bound leaves room for long tables.
constexpr std::size_t kMaxValues = 250'000;  // scalars, lists and maps, over every included file
constexpr int kMaxDepth = 200;               // nesting of lists and maps
constexpr std::size_t kMaxFiles = 256;       // files read for one load, includes counted
constexpr std::uintmax_t kMaxFileBytes = 64U << 20U;

struct LoadBudget {
  std::size_t values = 0;
  std::size_t files = 0;
};

ConfigNode convert(const YAML::Node& y, const std::string& file, LoadBudget& budget, int depth) {
  ConfigNode n;
  const YAML::Mark mark = y.Mark();
  n.source = {file, mark.line + 1, mark.column + 1};
  if (++budget.values > kMaxValues)
    throw ConfigError(n.source, "",
                      "the configuration expands to more than " + std::to_string(kMaxValues) +
                          " values (aliases of aliases?)",
                      "a configuration of at most that size");
  if (depth > kMaxDepth)
    throw ConfigError(n.source, "", "nested more than " + std::to_string(kMaxDepth) + " levels deep",
                      "lists and maps nested at most that deep");
  switch (y.Type()) {
    case YAML::NodeType::Scalar:
      n.kind = ConfigNode::Kind::Scalar;
      n.scalar = y.Scalar();
      break;
    case YAML::NodeType::Sequence:
      n.kind = ConfigNode::Kind::Sequence;
      for (const YAML::Node& item : y) n.items.push_back(convert(item, file, budget, depth + 1));
      break;
    case YAML::NodeType::Map: {
      n.kind = ConfigNode::Kind::Map;
      std::unordered_set<std::string> keys;  // a map of many keys stays linear
      for (const auto& kv : y) {
        std::string key = kv.first.Scalar();
        if (!keys.insert(key).second) {
          const YAML::Mark k = kv.first.Mark();
          throw ConfigError({file, k.line + 1, k.column + 1}, key, "duplicate key", "each key once in a map");
        }
        n.entries.push_back({std::move(key), convert(kv.second, file, budget, depth + 1)});
      }
      break;
    }
    default:
      n.kind = ConfigNode::Kind::Null;
  }
  return n;
}

// An empty or null document is an empty map for a file; for a --set value (`~`) it is null,
// which drops the key (docs/scenario.md).
ConfigNode parse(const std::string& text, const std::string& source, LoadBudget& budget,
                 bool null_is_empty_map = true) {
  try {
    const YAML::Node y = YAML::Load(text);
    if (!null_is_empty_map && y.IsNull()) return ConfigNode{};
    if (!y.IsDefined() || y.IsNull()) {
      ConfigNode empty;
      empty.kind = ConfigNode::Kind::Map;
      empty.source = {source, 1, 1};
      return empty;
    }
    return convert(y, source, budget, 0);
  } catch (const YAML::Exception& e) {
    throw ConfigError({source, e.mark.line + 1, e.mark.column + 1}, "", "not valid YAML: " + e.msg);
  }
}

std::string readFile(const std::filesystem::path& path, const ConfigSource& from, LoadBudget& budget) {
  if (++budget.files > kMaxFiles)
    throw ConfigError(from, "include",
                      "more than " + std::to_string(kMaxFiles) + " files read for one configuration",
                      "includes that do not repeat files exponentially");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(from, "", "'" + path.string() + "' is a directory", "a configuration file");
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxFileBytes)
    throw ConfigError(from, "", "'" + path.string() + "' is " + std::to_string(bytes >> 20U) + " MiB",
                      "a configuration file of at most " + std::to_string(kMaxFileBytes >> 20U) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(from, "", "cannot read '" + path.string() + "'", "an existing, readable file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every node of one document resolves its relative paths against that document's folder.
void setDirectory(ConfigNode& node, const std::string& dir) {
  node.source.directory = dir;
  for (ConfigEntry& e : node.entries) setDirectory(e.value, dir);
  for (ConfigNode& item : node.items) setDirectory(item, dir);
}

ConfigNode loadWithIncludes(const std::string& text, const std::string& source,
                            const std::filesystem::path& dir, std::vector<std::filesystem::path>& chain,
                            LoadBudget& budget) {
  ConfigNode self = parse(text, source, budget);
  setDirectory(self, dir.string());
  if (!self.isMap())
    throw ConfigError(self.source, "", "the document is not a map", "key: value pairs at the top");
  const auto it = std::find_if(self.entries.begin(), self.entries.end(),
                               [](const ConfigEntry& e) { return e.key == "include"; });
  if (it == self.entries.end()) return self;
  std::vector<const ConfigNode*> paths;  // into self, which outlives them
  if (it->value.isScalar()) {
    paths.push_back(&it->value);
  } else if (it->value.isSequence()) {
    for (const ConfigNode& p : it->value.items) paths.push_back(&p);
  } else {
    throw ConfigError(it->value.source, "include", "not a path", "a file path or a list of file paths");
  }
  ConfigNode merged;
  merged.kind = ConfigNode::Kind::Map;
  merged.source = self.source;
  for (const ConfigNode* p : paths) {
    if (!p->isScalar()) throw ConfigError(p->source, "include", "not a path", "a file path");
    const std::filesystem::path file = dir / p->scalar;
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
    if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
      std::string cycle;
      for (const auto& c : chain) cycle += c.filename().string() + " -> ";
      throw ConfigError(p->source, "include", "cyclic include: " + cycle + canonical.filename().string(),
                        "a file that does not include itself");
    }
    chain.push_back(canonical);
    const ConfigNode inner =
        loadWithIncludes(readFile(file, p->source, budget), file.string(), file.parent_path(), chain, budget);
    chain.pop_back();
    mergeConfig(merged, inner);
  }
  self.entries.erase(it);
  mergeConfig(merged, self);
  return merged;
}

}  // namespace

ConfigError::ConfigError(const ConfigSource& where, const std::string& key_path, const std::string& problem,
                         const std::string& expected)
    : std::runtime_error(message(where, key_path, problem, expected)) {}

const ConfigNode* ConfigNode::find(std::string_view key) const {
  for (const auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}
ConfigNode* ConfigNode::find(std::string_view key) {
  for (auto& [k, v] : entries)
    if (k == key) return &v;
  return nullptr;
}

ConfigNode loadConfigFile(const std::filesystem::path& path) {
  std::error_code ec;
  std::vector<std::filesystem::path> chain{std::filesystem::weakly_canonical(path, ec)};
  LoadBudget budget;
  return loadWithIncludes(readFile(path, {path.string()}, budget), path.string(), path.parent_path(), chain,
                          budget);
}

ConfigNode loadConfigString(const std::string& text, const std::string& source,
                            const std::filesystem::path& base_dir) {
  std::vector<std::filesystem::path> chain;
  LoadBudget budget;
  return loadWithIncludes(text, source, base_dir, chain, budget);
}

void mergeConfig(ConfigNode& base, const ConfigNode& over) {
  if (!base.isMap() || !over.isMap()) {
    base = over;
    return;
  }
  for (const auto& [key, value] : over.entries) {
    if (ConfigNode* mine = base.find(key)) {
      mergeConfig(*mine, value);
    } else {
      base.entries.push_back({key, value});
    }
  }
}

namespace {

struct Override {
  std::string path;
  std::vector<std::string> keys;
  ConfigNode value;
};

// KEY.PATH=VALUE, the value in YAML: what is wrong with the text itself, whatever the tree.
Override parseOverride(const std::string& assignment, const ConfigSource& from) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(from, "", "not an assignment", "KEY.PATH=VALUE, e.g. simulation.duration=5");
  Override o{.path = assignment.substr(0, eq)};
  // An empty value is an empty string (--set log.file=), not YAML's empty document.
  if (eq + 1 == assignment.size()) {
    o.value.kind = ConfigNode::Kind::Scalar;
  } else {
    LoadBudget budget;
    o.value = parse(assignment.substr(eq + 1), from.file, budget, false);
  }
  // Every key between dots counts, an empty last one too ("a.b." is a typo).
  for (std::size_t at = 0; at <= o.path.size();) {
    const std::size_t dot = std::min(o.path.find('.', at), o.path.size());
    if (dot == at) throw ConfigError(from, o.path, "empty key in the path", "keys separated by single dots");
    o.keys.push_back(o.path.substr(at, dot - at));
    at = dot + 1;
  }
  return o;
}

}  // namespace

void checkOverrideSyntax(const std::string& assignment) {
  (void)parseOverride(assignment, {"--set " + assignment});
}

void applyOverride(ConfigNode& root, const std::string& assignment) {
  const ConfigSource from{"--set " + assignment};
  Override parsed = parseOverride(assignment, from);
  const std::vector<std::string>& keys = parsed.keys;
  ConfigNode& value = parsed.value;
  std::string walked;
  ConfigNode* node = &root;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (node->kind == ConfigNode::Kind::Null) node->kind = ConfigNode::Kind::Map;
    if (!node->isMap())
      throw ConfigError(from, walked, "is not a map, so it has no key '" + keys[k] + "'",
                        "a path through maps");
    walked += (walked.empty() ? "" : ".") + keys[k];
    ConfigNode* child = node->find(keys[k]);
    if (child == nullptr) {
      node->entries.push_back({keys[k], ConfigNode{}});
      child = &node->entries.back().value;
      child->source = from;
    }
    node = child;
  }
  // Keep the --set as the source of everything it wrote, so errors point at the argument.
  std::vector<ConfigNode*> todo{&value};
  while (!todo.empty()) {
    ConfigNode* n = todo.back();
    todo.pop_back();
    n->source = from;
    for (auto& item : n->items) todo.push_back(&item);
    for (auto& [k, v] : n->entries) todo.push_back(&v);
  }
  if (value.isMap() && node->isMap()) {
    mergeConfig(*node, value);
  } else {
    *node = std::move(value);
  }
}

std::optional<std::string> didYouMean(std::string_view word, std::span<const std::string> candidates) {
  return io_detail::closestName(word,
                                candidates);  // the URDF loader's rule: at most 2 edits, under half the word
}

}  // namespace freefloat
