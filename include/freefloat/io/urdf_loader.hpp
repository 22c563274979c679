#pragma once
// URDF import (liburdfdom) into a Model, with freefloat's joint extensions and checks that
// name the file, line, element and what was expected.
#include <cstdint>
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

/// The largest URDF the loader accepts, in links (and so in joints): far above any robot,
/// low enough that a generated or corrupt file is refused before it costs minutes or gigabytes.
inline constexpr int kMaxUrdfLinks = 100'000;
/// The largest URDF text the loader reads, in bytes: the link limit's files are about 60 MB
/// (a link and its joint take ~600 bytes); past this a file is refused before it is read.
inline constexpr std::uintmax_t kMaxUrdfBytes = 256U << 20U;

struct UrdfOptions {
  RootJoint root = RootJoint::Fixed;
  // Repairs of physically impossible moving bodies, MuJoCo's compiler options by other names.
  // They apply to a moving body after the links welded to it are merged, and only change a
  // body that needs it; left at their defaults, such a body is an error that names them.
  /// kg: a lighter body gets this mass (MuJoCo's boundmass).
  double min_mass = 0.0;
  /// kg m^2: each principal moment about the CoM is at least this (boundinertia).
  double min_inertia = 0.0;
  /// Principal moments breaking the triangle inequality become their mean (balanceinertia).
  bool balance_inertia = false;
};

/// A URDF that cannot be loaded. what() reads "FILE:LINE: <element 'name'>: problem; expected X".
/// A file with several errors gives them all, one a line, in file order of the checks.
class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads a URDF file. The root joint, when planar or floating, is named "root". A root link
/// named "world" is the world itself (docs/urdf.md).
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
/// The word parseRootJoint reads: "fixed", "planar" or "floating".
const char* toString(RootJoint root);

}  // namespace freefloat
