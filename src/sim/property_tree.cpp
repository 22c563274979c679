#include "freefloat/sim/property_tree.hpp"

#include <algorithm>
#include <numeric>

namespace freefloat {
namespace {

bool isSegmentChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

/// The segments of an absolute path or pattern ("/a/b" -> {a, b}); assumes it starts with '/'.
std::vector<std::string_view> segments(std::string_view path) {
  std::vector<std::string_view> out;
  std::size_t start = 1;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    out.push_back(path.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

/// Common checks of paths and patterns: absolute, no empty segment, allowed characters.
void validateSegments(std::string_view what, std::string_view path, bool glob) {
  if (path.empty()) throw PropertyError("empty property " + std::string(what));
  if (path.front() != '/')
    throw PropertyError("property " + std::string(what) + " " + quoted(path) + ": must start with '/'");
  if (path.size() == 1)
    throw PropertyError("property " + std::string(what) + " '/': the root is not a property; give a segment");
  if (path.back() == '/')
    throw PropertyError("property " + std::string(what) + " " + quoted(path) + ": ends with '/'");
  const auto segs = segments(path);
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const std::string_view s = segs[k];
    const std::string where = "property " + std::string(what) + " " + quoted(path) + ": ";
    if (s.empty()) throw PropertyError(where + "segment " + std::to_string(k + 1) + " is empty ('//')");
    if (glob && s.find("**") != std::string_view::npos && s != "**")
      throw PropertyError(where + "segment " + quoted(s) + ": '**' must be a whole segment");
    for (char c : s)
      if (!isSegmentChar(c) && !(glob && (c == '*' || c == '?')))
        throw PropertyError(where + "segment " + quoted(s) + " has " + quoted(std::string_view(&c, 1)) +
                            (glob ? " (segments are letters, digits, '_' and the wildcards * ? **)"
                                  : " (segments are letters, digits and '_')"));
  }
}

/// A unit goes into CSV headers and displays: printable ASCII without the CSV and header
/// delimiters, single interior spaces only.
void validateUnit(std::string_view path, std::string_view unit) {
  const std::string where = "property " + quoted(path) + ": unit " + quoted(unit);
  for (char c : unit)
    if (c < 0x20 || c > 0x7e || c == ',' || c == ';' || c == '"' || c == '[' || c == ']')
      throw PropertyError(where +
                          " has a character a CSV header cannot carry (control, non-ASCII, , ; \" [ ])");
  if (!unit.empty() && (unit.front() == ' ' || unit.back() == ' '))
    throw PropertyError(where + " has a leading or trailing space");
  if (unit.find("  ") != std::string_view::npos) throw PropertyError(where + " has a double space");
}

/// Wildcard match of one segment: '*' any run, '?' one character (iterative, backtracking on '*').
bool matchSegment(std::string_view pat, std::string_view s) {
  std::size_t p = 0, i = 0, star = std::string_view::npos, mark = 0;
  while (i < s.size()) {
    if (p < pat.size() && (pat[p] == '?' || pat[p] == s[i])) {
      ++p;
      ++i;
    } else if (p < pat.size() && pat[p] == '*') {
      star = p++;
      mark = i;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      i = ++mark;
    } else {
      return false;
    }
  }
  while (p < pat.size() && pat[p] == '*') ++p;
  return p == pat.size();
}

bool matchFrom(std::span<const std::string_view> pat, std::span<const std::string_view> path) {
  if (pat.empty()) return path.empty();
  if (pat.front() == "**") {
    for (std::size_t k = 0; k <= path.size(); ++k)
      if (matchFrom(pat.subspan(1), path.subspan(k))) return true;
    return false;
  }
  return !path.empty() && matchSegment(pat.front(), path.front()) &&
         matchFrom(pat.subspan(1), path.subspan(1));
}

}  // namespace

void validatePropertyPath(std::string_view path) { validateSegments("path", path, false); }

void validatePropertyPattern(std::string_view pattern) { validateSegments("pattern", pattern, true); }

bool matchesPattern(std::string_view pattern, std::string_view path) {
  const auto pat = segments(pattern), segs = segments(path);
  return matchFrom(pat, segs);
}

int editDistance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

void PropertyTree::checkNew(std::string_view path, std::string_view unit,
                            const std::vector<std::string>& pending) const {
  validatePropertyPath(path);
  validateUnit(path, unit);
  if (index_.contains(path)) throw PropertyError("property " + quoted(path) + " is already in the tree");
  // The paths of the same addVector call must not clash with one another either.
  for (const std::string& other : pending) {
    if (other == path) throw PropertyError("property " + quoted(path) + " is given twice");
    if (path.starts_with(other + "/"))
      throw PropertyError("property " + quoted(path) + ": " + quoted(other) +
                          " is a property, so it cannot be a group");
    if (other.starts_with(std::string(path) + "/"))
      throw PropertyError("property " + quoted(path) + ": that path is a group of properties (e.g. " + other +
                          "); a property is a leaf of the tree");
  }
  if (auto g = groups_.find(path); g != groups_.end()) {
    const auto child = index_.lower_bound(std::string(path) + "/");
    throw PropertyError("property " + quoted(path) + ": that path is a group of " +
                        std::to_string(g->second) + " properties (e.g. " + child->first +
                        "); a property is a leaf of the tree");
  }
  for (std::size_t k = path.find('/', 1); k != std::string_view::npos; k = path.find('/', k + 1))
    if (index_.contains(path.substr(0, k)))
      throw PropertyError("property " + quoted(path) + ": " + quoted(path.substr(0, k)) +
                          " is a property, so it cannot be a group");
}

Property PropertyTree::addChecked(std::string path, std::string_view unit, std::string_view description) {
  const int index = size();
  for (std::size_t k = path.find('/', 1); k != std::string::npos; k = path.find('/', k + 1))
    ++groups_[path.substr(0, k)];
  index_.emplace(path, index);
  entries_.push_back({std::move(path), std::string(unit), std::string(description)});
  values_.push_back(0.0);
  return {index};
}

Property PropertyTree::add(std::string_view path, std::string_view unit, std::string_view description) {
  checkNew(path, unit, {});
  return addChecked(std::string(path), unit, description);
}

PropertyBlock PropertyTree::addVectorImpl(std::string_view prefix, std::span<const std::string_view> names,
                                          std::span<const std::string_view> units,
                                          std::string_view description) {
  if (units.size() != 1 && units.size() != names.size())
    throw PropertyError("properties under " + quoted(prefix) + ": " + std::to_string(names.size()) +
                        " names but " + std::to_string(units.size()) + " units");
  std::vector<std::string> paths;
  paths.reserve(names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string_view name = names[k];
    if (name.empty() || name.front() == '/' ||
        !std::all_of(name.begin(), name.end(), [](char c) { return isSegmentChar(c) || c == '/'; }))
      throw PropertyError("properties under " + quoted(prefix) + ": name " + quoted(name) +
                          " is not a relative path (segments of letters, digits and '_', separated by '/')");
    std::string path = std::string(prefix) + "/" + std::string(names[k]);
    checkNew(path, units[units.size() == 1 ? 0 : k], paths);
    paths.push_back(std::move(path));
  }
  const int first = size();
  for (std::size_t k = 0; k < paths.size(); ++k)
    addChecked(std::move(paths[k]), units[units.size() == 1 ? 0 : k], description);
  return {first, static_cast<int>(names.size())};
}

PropertyBlock PropertyTree::addVector(std::string_view prefix, std::span<const std::string> names,
                                      std::string_view unit, std::string_view description) {
  const std::vector<std::string_view> views(names.begin(), names.end());
  return addVectorImpl(prefix, views, std::span(&unit, 1), description);
}

PropertyBlock PropertyTree::addVector(std::string_view prefix, std::initializer_list<std::string_view> names,
                                      std::string_view unit, std::string_view description) {
  return addVectorImpl(prefix, std::span(names.begin(), names.size()), std::span(&unit, 1), description);
}

PropertyBlock PropertyTree::addVector(std::string_view prefix, std::initializer_list<std::string_view> names,
                                      std::initializer_list<std::string_view> units,
                                      std::string_view description) {
  return addVectorImpl(prefix, std::span(names.begin(), names.size()), std::span(units.begin(), units.size()),
                       description);
}

std::optional<Property> PropertyTree::find(std::string_view path) const {
  const auto it = index_.find(path);
  if (it == index_.end()) return std::nullopt;
  return Property{it->second};
}

Property PropertyTree::resolve(std::string_view path) const {
  if (auto p = find(path)) return *p;
  validatePropertyPath(path);
  if (auto g = groups_.find(path); g != groups_.end()) {
    std::string list;
    int shown = 0;
    const std::string prefix = std::string(path) + "/";
    for (auto it = index_.lower_bound(prefix); it != index_.end() && it->first.starts_with(prefix); ++it) {
      if (shown++ == 6) {
        list += ", ...";
        break;
      }
      list += (list.empty() ? "" : ", ") + it->first;
    }
    throw PropertyError("property " + quoted(path) + " is a group of " + std::to_string(g->second) +
                        " properties, not a property: " + list);
  }
  if (entries_.empty()) throw PropertyError("unknown property " + quoted(path) + " (the tree is empty)");
  const Entry* best = &entries_.front();
  int best_distance = editDistance(path, best->path);
  for (const Entry& e : entries_)
    if (const int d = editDistance(path, e.path); d < best_distance) {
      best = &e;
      best_distance = d;
    }
  throw PropertyError("unknown property " + quoted(path) + "; did you mean " + quoted(best->path) + "?");
}

std::vector<Property> PropertyTree::match(std::string_view pattern) const {
  validatePropertyPattern(pattern);
  const auto pat = segments(pattern);
  std::vector<Property> out;
  for (int k = 0; k < size(); ++k)
    if (matchFrom(pat, segments(entries_[k].path))) out.push_back({k});
  return out;
}

std::vector<std::string> PropertyTree::topLevelNames() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) {
    std::string top = e.path.substr(0, e.path.find('/', 1));
    if (std::find(out.begin(), out.end(), top) == out.end()) out.push_back(std::move(top));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace freefloat
