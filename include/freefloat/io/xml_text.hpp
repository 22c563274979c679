#pragma once
// Text for XML attribute values: what the URDF exporter and the benchmark's MJCF twin write.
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

}  // namespace freefloat
