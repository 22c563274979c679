#pragma once
// Internal to the io layer: gathering "FILE:LINE: <element 'name'>: problem; expected X"
// diagnostics, strict number parsing and did-you-mean suggestions for the loaders.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "freefloat/io/number_text.hpp"

namespace freefloat::io_detail {

/// Where a diagnostic points: a line of the source and the element it concerns.
struct Where {
  int line = 0;
  std::string element;  ///< "<link 'arm'>", or empty for the document itself
};

/// "<tag 'name'>", or "<tag>" when the element has no name yet.
inline std::string elementLabel(std::string_view tag, std::string_view name) {
  std::string s = "<" + std::string(tag);
  if (!name.empty()) s += " '" + std::string(name) + "'";
  return s + ">";
}

/// Collects every input error of a file so that one run reports them all (Drake's parser
/// does the same); the caller throws once, with the first error first.
class Diagnostics {
 public:
  explicit Diagnostics(std::string source) : source_(std::move(source)) {}

  void error(const Where& where, std::string_view problem, std::string_view expected) {
    std::string text = source_;
    if (where.line > 0) text += ":" + std::to_string(where.line);
    text += ": ";
    if (!where.element.empty()) text += where.element + ": ";
    text += problem;
    if (!expected.empty()) text += "; expected " + std::string(expected);
    errors_.push_back(std::move(text));
    kinds_.emplace_back(expected);
  }

  [[nodiscard]] bool empty() const { return errors_.empty(); }
  [[nodiscard]] std::size_t count() const { return errors_.size(); }
  [[nodiscard]] const std::string& source() const { return source_; }

  /// All errors, one a line; long lists are cut so the first ones stay readable, but the
  /// first error of every kind (what it expected) is always shown, so a flood of one problem
  /// does not hide another.
  [[nodiscard]] std::string text() const {
    constexpr std::size_t kShown = 20;
    std::string out;
    std::unordered_set<std::string_view> kinds;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < errors_.size(); ++i) {
      if (!kinds.insert(kinds_[i]).second && i >= kShown) continue;
      out += (shown == 0 ? "" : "\n") + errors_[i];
      ++shown;
    }
    if (errors_.size() > shown)
      out += "\n" + source_ + ": ... and " + std::to_string(errors_.size() - shown) +
             " more errors of the kinds above";
    return out;
  }

 private:
  std::string source_;
  std::vector<std::string> errors_;
  std::vector<std::string> kinds_;  // per error: what it expected, which names its kind
};

/// Edit distance counting a swap of neighbours as one edit (optimal string alignment), for
/// suggestions on misspelt names: "bsae" is one edit from "base".
/// Optimal-string-alignment distance of a and b (edits and adjacent swaps), or cap + 1 when
/// it exceeds cap. Only cells within cap of the diagonal are computed, so two long names cost
/// O(cap · length) time and memory, not O(length²) (a fuzzer found 15 000-character names).
inline std::size_t editDistance(std::string_view a, std::string_view b, std::size_t cap = 2) {
  const std::size_t n = a.size(), m = b.size(), far = cap + 1;
  if ((n > m ? n - m : m - n) > cap) return far;
  // Rows i-2, i-1, i over j = 0..m; cells outside the band hold `far`.
  std::vector<std::size_t> r2(m + 1, far), r1(m + 1, far), r0(m + 1, far);
  for (std::size_t j = 0; j <= std::min(m, cap); ++j) r1[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    std::fill(r0.begin(), r0.end(), far);
    const std::size_t lo = i > cap ? i - cap : 0, hi = std::min(m, i + cap);
    if (lo == 0) r0[0] = i;
    for (std::size_t j = std::max<std::size_t>(lo, 1); j <= hi; ++j) {
      std::size_t d = std::min({r1[j] + 1, r0[j - 1] + 1, r1[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d = std::min(d, r2[j - 2] + 1);
      r0[j] = std::min(d, far);
    }
    std::swap(r2, r1);
    std::swap(r1, r0);
  }
  return std::min(r1[m], far);
}

/// The candidate closest to `name` if it is close enough to be a typo of it.
template <class Names>
std::optional<std::string> closestName(std::string_view name, const Names& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::string_view candidate(c);
    const std::size_t d = editDistance(name, candidate);
    // At most 2 edits, and fewer than half the word: "rotr" → "rotor", not "ball" → "fixed".
    if (d == 0 || d > 2 || 2 * d >= candidate.size()) continue;
    if (!best || d < best_distance) {
      best = std::string(candidate);
      best_distance = d;
    }
  }
  return best;
}

/// " (did you mean 'x'?)" or "" when nothing is close.
template <class Names>
std::string didYouMean(std::string_view name, const Names& candidates, std::string_view quote_open = "'",
                       std::string_view quote_close = "'") {
  const auto best = closestName(name, candidates);
  if (!best) return "";
  return " (did you mean " + std::string(quote_open) + *best + std::string(quote_close) + "?)";
}

using freefloat::NumberStatus;

/// Splits a blank-separated list ("0 0.1 0") into its words.
inline std::vector<std::string_view> splitWords(std::string_view text) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < text.size() && !(text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
    if (i > start) words.push_back(text.substr(start, i - start));
  }
  return words;
}

/// A number for a message: short, and exact enough to find it in the file.
inline std::string formatNumber(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

}  // namespace freefloat::io_detail
