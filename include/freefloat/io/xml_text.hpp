#pragma once
// Text for XML attribute values: what the URDF exporter and the benchmark's MJCF twin write.
#include <array>
#include <charconv>
#include <string>
#include <string_view>

namespace freefloat {

/// `s` with the five characters XML reserves replaced by their entities.
inline std::string xmlEscaped(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// The shortest decimal that reads back as exactly x (std::to_chars' guarantee); −0 as 0,
/// and "inf", "-inf" or "nan" for what is not finite (callers that must not write those check).
inline std::string xmlNumber(double x) {
  if (x == 0.0) return "0";
  std::array<char, 32> buffer{};  // the longest double, "-2.2250738585072014e-308", is 24
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return {buffer.data(), result.ptr};
}

/// Three numbers separated by spaces, as URDF's xyz and rpy attributes hold them.
template <class Vector>
std::string xmlNumbers(const Vector& v) {
  return xmlNumber(v[0]) + " " + xmlNumber(v[1]) + " " + xmlNumber(v[2]);
}

/// A name as messages quote it.
inline std::string quotedName(std::string_view s) { return "'" + std::string(s) + "'"; }

}  // namespace freefloat
