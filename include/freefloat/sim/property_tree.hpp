#pragma once
// The property tree: every signal of a run (states, inputs, sensor readings, controller
// internals, metrics) under a '/'-separated path with its unit. Paths are resolved once, to
// handles; reading or writing through a handle in a control tick is an index into one array.
#include <cassert>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "freefloat/spatial/fwd.hpp"

namespace freefloat {

/// A bad path, unit or pattern, a duplicate, or an unknown path; the message says which.
class PropertyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A handle to one property of a PropertyTree: its index in registration order. Handles stay
/// valid for the tree's lifetime (nothing is ever removed or reordered).
struct Property {
  int index = -1;
  friend bool operator==(Property, Property) = default;
};

/// Properties registered together by addVector: consecutive indices, so a whole vector is
/// published or read with one copy.
struct PropertyBlock {
  int first = 0;
  int size = 0;
  [[nodiscard]] Property operator[](int k) const {
    assert(k >= 0 && k < size);
    return {first + k};
  }
};

class PropertyTree {
 public:
  /// Registers a property at `path` (absolute, '/'-separated, segments [A-Za-z0-9_]+) with
  /// value 0. `unit` is SI as the SI brochure writes it ("m", "rad", "N m", "kg m/s"; "" for
  /// none). Throws PropertyError for a bad path or unit, a duplicate, or a path that is a
  /// group of other properties (or under a property): a property is a leaf of the tree.
  Property add(std::string_view path, std::string_view unit, std::string_view description = {});

  /// Registers prefix/name for each name (a segment, or a relative path: "root/x"), with one
  /// unit or one unit per name; all or none (a bad name registers nothing). The handles are
  /// consecutive: a PropertyBlock.
  PropertyBlock addVector(std::string_view prefix, std::span<const std::string> names, std::string_view unit,
                          std::string_view description = {});
  PropertyBlock addVector(std::string_view prefix, std::initializer_list<std::string_view> names,
                          std::string_view unit, std::string_view description = {});
  PropertyBlock addVector(std::string_view prefix, std::initializer_list<std::string_view> names,
                          std::initializer_list<std::string_view> units, std::string_view description = {});

  // The hot path: no look-up, no allocation. Handles come from this tree.
  [[nodiscard]] double value(Property p) const {
    assert(p.index >= 0 && p.index < size());
    return values_[p.index];
  }
  void set(Property p, double x) {
    assert(p.index >= 0 && p.index < size());
    values_[p.index] = x;
  }
  /// Publishes a whole vector (x.size() == b.size).
  void set(PropertyBlock b, const Eigen::Ref<const VectorX>& x) {
    assert(x.size() == b.size && b.first + b.size <= size());
    view(b) = x;
  }
  void set(PropertyBlock b, std::span<const double> x) {
    assert(static_cast<int>(x.size()) == b.size && b.first + b.size <= size());
    view(b) = Eigen::Map<const VectorX>(x.data(), b.size);
  }
  /// Reads a whole vector into x (x.size() == b.size).
  void get(PropertyBlock b, Eigen::Ref<VectorX> x) const {
    assert(x.size() == b.size && b.first + b.size <= size());
    x = view(b);
  }
  /// The block's values in place; valid until the next add (which may move the storage).
  [[nodiscard]] Eigen::Map<const VectorX> view(PropertyBlock b) const {
    return {values_.data() + b.first, b.size};
  }
  [[nodiscard]] Eigen::Map<VectorX> view(PropertyBlock b) { return {values_.data() + b.first, b.size}; }

  /// The handle of `path`, if it is a property.
  [[nodiscard]] std::optional<Property> find(std::string_view path) const;
  /// The handle of `path`; throws PropertyError naming the closest existing path (edit distance),
  /// or the group's properties when `path` is a group.
  [[nodiscard]] Property resolve(std::string_view path) const;
  /// The properties whose paths match `pattern`, in registration order: `*` matches any run of
  /// characters within a segment, `?` one character, a `**` segment any number of segments
  /// (zero included). Matching nothing is not an error here (it is for the logger). Throws
  /// PropertyError for a malformed pattern.
  [[nodiscard]] std::vector<Property> match(std::string_view pattern) const;

  [[nodiscard]] int size() const { return static_cast<int>(values_.size()); }
  [[nodiscard]] const std::string& path(Property p) const { return entries_[p.index].path; }
  [[nodiscard]] const std::string& unit(Property p) const { return entries_[p.index].unit; }
  [[nodiscard]] const std::string& description(Property p) const { return entries_[p.index].description; }
  /// Every value by index: a snapshot source for a viewer. Valid until the next add.
  [[nodiscard]] std::span<const double> values() const { return values_; }
  /// The first segment of every path ("/ft", "/rp", "/time", ...), sorted: what an error can list.
  [[nodiscard]] std::vector<std::string> topLevelNames() const;

 private:
  struct Entry {
    std::string path, unit, description;
  };
  // Validation of one new path against the tree and against `pending` (a vector in progress).
  void checkNew(std::string_view path, std::string_view unit, const std::vector<std::string>& pending) const;
  Property addChecked(std::string path, std::string_view unit, std::string_view description);
  PropertyBlock addVectorImpl(std::string_view prefix, std::span<const std::string_view> names,
                              std::span<const std::string_view> units, std::string_view description);

  std::vector<double> values_;  // contiguous, by index: the hot path reads only this
  std::vector<Entry> entries_;
  std::map<std::string, int, std::less<>> index_;   // path -> index
  std::map<std::string, int, std::less<>> groups_;  // interior path -> properties under it
};

/// Throws PropertyError unless `path` is absolute with segments [A-Za-z0-9_]+.
void validatePropertyPath(std::string_view path);
/// Throws PropertyError unless `pattern` is a valid glob (segments of [A-Za-z0-9_*?], or `**`).
void validatePropertyPattern(std::string_view pattern);
/// Whether `path` matches the glob `pattern` (both assumed valid).
[[nodiscard]] bool matchesPattern(std::string_view pattern, std::string_view path);
/// Levenshtein distance: insertions, deletions and substitutions of one character.
[[nodiscard]] int editDistance(std::string_view a, std::string_view b);

}  // namespace freefloat
