#pragma once
// URDF import (liburdfdom) into a Model, with freefloat's joint extensions and checks that
// name the file, line, element and what was expected.
#include <stdexcept>
#include <string>

#include "freefloat/multibody/model.hpp"

namespace freefloat {

/// How the URDF's root link is attached to the world.
enum class RootJoint {
  Fixed,      ///< welded (a robot on the lab floor)
  Planar,     ///< x, y, ψ in the world's horizontal plane (the planar SR, III.1)
  FreeFlyer,  ///< position + unit quaternion (the spatial SR, III.62)
};

struct UrdfOptions {
  RootJoint root = RootJoint::Fixed;
};

/// A URDF that cannot be loaded. what() reads "FILE:LINE: <element 'name'>: problem; expected X".
class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads a URDF file. The root joint, when planar or floating, is named "root".
Model loadUrdf(const std::string& path, const UrdfOptions& options = {});

/// Loads URDF text; `source` names it in error messages.
Model loadUrdfString(const std::string& xml, const UrdfOptions& options = {},
                     const std::string& source = "<string>");

/// Parses "fixed", "planar" or "floating" (the CLI's --base); throws std::invalid_argument.
RootJoint parseRootJoint(const std::string& text);

}  // namespace freefloat
