#pragma once
// The shipped models, for the io tests: their path, when the source tree is known.
#include <cstdlib>
#include <filesystem>
#include <optional>

namespace freefloat::test {

inline std::optional<std::filesystem::path> shippedModel(const char* file) {
  const char* source_dir = std::getenv("FREEFLOAT_SOURCE_DIR");
  if (source_dir == nullptr) return std::nullopt;
  auto path = std::filesystem::path(source_dir) / "models" / file;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return path;
}

}  // namespace freefloat::test
