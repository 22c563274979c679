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
/// A file with several errors gives them all, one a line, in file order of the checks.
class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads a URDF file. The root joint, when planar or floating, is named "root".
/// Bodies are the links moved by joints, depth first, children in the file's joint order (so q
/// follows the file); a link on a fixed joint merges its inertia into its parent's body. Every
/// link is a frame of its own name. Extensions inside <joint>: <freefloat:rotor inertia
/// gear_ratio/>, <freefloat:armature value/>, <freefloat:compliance stiffness damping rest/>.
Model loadUrdf(const std::string& path, const UrdfOptions& options = {});

/// Loads URDF text; `source` names it in error messages.
Model loadUrdfString(const std::string& xml, const UrdfOptions& options = {},
                     const std::string& source = "<string>");

/// Parses "fixed", "planar" or "floating" (the CLI's --base); throws std::invalid_argument.
RootJoint parseRootJoint(const std::string& text);

}  // namespace freefloat
