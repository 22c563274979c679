// libFuzzer target: arbitrary bytes as URDF text. A UrdfError or another std::exception is the
// loader rejecting the input, as it should; a crash, a sanitizer report, a leak or a hang is a
// finding.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "freefloat/io/urdf_loader.hpp"

namespace {

/// Loads `text` with `root`; false when the loader rejects it.
bool load(const std::string& text, freefloat::RootJoint root) {
  try {
    const freefloat::Model model = freefloat::loadUrdfString(text, {.root = root}, "fuzz.urdf");
    return model.nq() >= 0;
  } catch (const freefloat::UrdfError&) {
    return false;  // an expected rejection, with its message
  } catch (const std::exception&) {
    return false;  // an expected rejection from a dependency (urdfdom, the standard library)
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // A file the fixed base accepts also goes through the moving bases' checks and root joints
  // (a massless base, the reserved name "root"); seeds stay plain URDF files.
  if (load(text, freefloat::RootJoint::Fixed)) {
    load(text, freefloat::RootJoint::Planar);
    load(text, freefloat::RootJoint::FreeFlyer);
  }
  return 0;
}
