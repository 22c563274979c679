#pragma once
// A plant assembled from several URDF files (a platform, a space robot, ...) joined at links,
// each join either a weld or the force-torque sensor's compliant joints generated from their
// parameters. Composition is at the XML level: the result is one URDF text, loaded as any
// other (docs/scenario.md, `plant.parts`).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/multibody/model.hpp"

namespace freefloat {

/// The sensor's passive spring-damper joints (III.25-III.27, III.66-III.70) between a part's
/// root link and its parent: joint k is NAME_AXIS_k, and the n − 1 bodies between them are
/// NAME_link_AXIS_k. Each joint rests at 0; its frame is the attachment's origin.
struct SensorJointsSpec {
  std::string name = "ft";
  std::vector<std::string> axes;   ///< 3 or 6 of x, y, z (prismatic), rx, ry, rz (revolute), base to tip
  std::vector<double> stiffness;   ///< N/m or N m/rad, one per axis
  std::vector<double> damping;     ///< N s/m or N m s/rad
  std::vector<double> deflection;  ///< joint limits ±, m or rad
  std::vector<double> load;        ///< effort limits, N or N m
  std::vector<double> velocity;    ///< velocity limits, m/s or rad/s
  double body_mass = 0.0;          ///< each intermediate body, kg
  Vector3 body_center_of_mass = Vector3::Zero();  ///< in the joint frame, m
  Matrix3 body_inertia = Matrix3::Zero();         ///< about the CoM, joint-frame axes, kg m²
};

/// One URDF of the plant and how it joins the parts before it.
struct UrdfPart {
  std::filesystem::path urdf;
  std::string prefix;  ///< prepended to each of its link and joint names
  // The join (none on the first part, whose root link is the plant's root):
  std::string parent;                      ///< a link of an earlier part, or of an earlier sensor
  Vector3 xyz = Vector3::Zero();           ///< the part's root link frame in `parent` (m) ...
  Vector3 rpy = Vector3::Zero();           ///< ... and its rotation (rad), at zero sensor deflection
  std::string joint;                       ///< the weld's name; default ROOTLINK_joint
  std::optional<SensorJointsSpec> sensor;  ///< instead of a weld
};

/// A composition that cannot be done. `part` (when set) and `key` say where, in the scenario's
/// words ("urdf", "attach.parent", "attach.sensor.axes"); what() reads "part K (FILE): KEY:
/// PROBLEM; expected WHAT".
class UrdfCompositionError : public std::runtime_error {
 public:
  UrdfCompositionError(std::optional<std::size_t> part, const std::string& file, std::string key,
                       std::string problem, std::string expected);
  std::optional<std::size_t> part;
  std::string key, problem, expected;
};

struct ComposedUrdf {
  std::string urdf;                        ///< the assembled plant as one URDF text
  Model model;                             ///< loadUrdfString of it
  std::vector<std::string> sensor_joints;  ///< the generated sensor's joints, base to tip (or none)
};

/// Joins the parts in order: each part's elements follow the earlier parts' (so its coordinates
/// follow theirs in q), after the weld or sensor joints that hang its root link on its parent.
/// Each part is first loaded alone (the first with options.root, the others fixed) so that its
/// own errors name its file and line. At most one part may carry a sensor. The robot is named
/// `robot_name`, or after the first part's robot when that is empty.
ComposedUrdf composeUrdf(std::span<const UrdfPart> parts, const UrdfOptions& options = {},
                         const std::string& robot_name = "");

}  // namespace freefloat
