#pragma once
// Numbers as a user types them, read the same way everywhere (URDF attributes, scenario
// values, command-line options): decimal only, locale-free, the whole text or nothing.
// Hexadecimal ("0x10"), "inf" and "nan" are not numbers of a physical quantity.
#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

namespace freefloat {

enum class NumberStatus { Ok, NotANumber, NotFinite };

/// Parses the whole of `text` (surrounding blanks and a leading '+' allowed) as one finite
/// decimal number.
inline NumberStatus parseDecimal(std::string_view text, double& value) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // from_chars rejects '+'
  if (text.empty()) return NumberStatus::NotANumber;
  // chars_format::general: fixed or scientific, never hex.
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) return NumberStatus::NotFinite;  // 1e999
  if (ec != std::errc() || end != text.data() + text.size()) return NumberStatus::NotANumber;
  return std::isfinite(value) ? NumberStatus::Ok : NumberStatus::NotFinite;
}

/// The shortest decimal text that parseDecimal reads back as the same double (std::to_chars):
/// a value written to a file and read again is the value, to the bit.
inline std::string shortestText(double value) {
  std::array<char, 32> buffer{};  // to_chars' longest double is 24 characters
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value + 0.0);  // no "-0"
  return ec == std::errc() ? std::string(buffer.data(), end) : std::string("nan");
}

}  // namespace freefloat
