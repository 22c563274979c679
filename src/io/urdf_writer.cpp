// URDF export. Each body is a link carrying its (merged) inertia; each other frame is a massless
// link on a fixed joint; numbers are written in the shortest form that parses back to the same
// double. A value that the loader turns into something else (an axis it normalises, a centre of
// mass and CoM inertia it shifts to the link origin, rpy it turns into a rotation through
// urdfdom's quaternion) is written, where one is near, as a fixed point of that load-then-export
// map, so that exporting a re-loaded export gives the same text.
#include "freefloat/io/urdf_writer.hpp"
#include "freefloat/io/xml_text.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <vector>

namespace freefloat {

namespace {

constexpr double kLargest = std::numeric_limits<double>::max();

[[noreturn]] void fail(const std::string& problem) { throw UrdfWriteError("URDF export: " + problem); }

/// A value written to the file must be finite (the loader rejects inf and nan).
double finite(double x, const std::string& what) {
  if (!std::isfinite(x)) fail(what + " is " + xmlNumber(x) + ", which a URDF number cannot be");
  return x;
}

// ---- fixed points of load ∘ export -----------------------------------------------------

template <std::size_t N>
using Values = std::array<double, N>;

template <std::size_t N>
Values<N> withoutNegativeZero(Values<N> x) {
  for (double& e : x)
    if (e == 0.0) e = 0.0;
  return x;
}

/// Iterates x ← step(x) from x0 until a value repeats and returns the smallest value of the
/// cycle: starting again from step(result), which is on the same cycle, gives the same result.
/// x0 itself when no cycle shows within `max_steps` (each step may add rounding error).
template <std::size_t N, class Step>
Values<N> stableValue(const Values<N>& x0, const Step& step, int max_steps) {
  std::vector<Values<N>> seen = {withoutNegativeZero(x0)};
  for (int k = 0; k < max_steps; ++k) {
    const Values<N> next = withoutNegativeZero(step(seen.back()));
    const auto repeat = std::find(seen.begin(), seen.end(), next);
    if (repeat != seen.end()) return *std::min_element(repeat, seen.end());
    seen.push_back(next);
  }
  return seen.front();
}

/// What the loader makes of one joint's rpy and axis and its child's inertial, found by loading
/// a one-joint URDF: the real code path (urdfdom's quaternion, compiled in its own library), not
/// a copy of it that another compiler or -ffp-contract could round differently.
struct LoadedBack {
  Matrix3 rotation;
  Vector3 axis;
  Inertia inertia;
};

LoadedBack loadBack(const Values<3>& rpy, const Values<3>& axis, double mass, const Values<9>& x) {
  const auto list = [](const double* v, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += (i == 0 ? "" : " ") + xmlNumber(v[i]);
    return out;
  };
  const std::string xml =
      "<robot name=\"check\"><link name=\"a\"/><joint name=\"j\" type=\"continuous\"><parent link=\"a\"/>"
      "<child link=\"b\"/><origin xyz=\"0 0 0\" rpy=\"" +
      list(rpy.data(), 3) + "\"/><axis xyz=\"" + list(axis.data(), 3) +
      "\"/></joint><link name=\"b\"><inertial><origin xyz=\"" + list(x.data(), 3) +
      "\" rpy=\"0 0 0\"/><mass value=\"" + xmlNumber(mass) + "\"/><inertia ixx=\"" + xmlNumber(x[3]) +
      "\" ixy=\"" + xmlNumber(x[6]) + "\" ixz=\"" + xmlNumber(x[7]) + "\" iyy=\"" + xmlNumber(x[4]) +
      "\" iyz=\"" + xmlNumber(x[8]) + "\" izz=\"" + xmlNumber(x[5]) + "\"/></inertial></link></robot>";
  try {
    const Model m = loadUrdfString(xml, {}, "<URDF export check>");
    return {m.joint(1).placement.rotation, m.joint(1).axis, m.inertia(1)};
  } catch (const UrdfError& e) {
    fail(std::string("the loader would reject the export: ") + e.what());
  }
}

constexpr Values<3> kNoRotation = {0.0, 0.0, 0.0};
constexpr Values<3> kUnitAxis = {0.0, 0.0, 1.0};
constexpr Values<9> kUnitInertia = {0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0};

/// Roll, pitch, yaw with R = R_z(yaw) R_y(pitch) R_x(roll). Roll and pitch come from R_z(yaw)ᵀ R
/// (whose (1, 0) entry is zero by the choice of yaw), not from R alone: near pitch = ±π/2 yaw is
/// ill-conditioned, and this keeps the three angles consistent, so R is rebuilt to rounding.
Values<3> rpyOf(const Matrix3& R) {
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const double s = std::sin(yaw), c = std::cos(yaw);
  const double pitch = std::atan2(-R(2, 0), c * R(0, 0) + s * R(1, 0));
  const double roll = std::atan2(s * R(0, 2) - c * R(1, 2), c * R(1, 1) - s * R(0, 1));
  return {roll, pitch, yaw};
}

/// rpy → matrix → rpy rounds all three angles at once, so that map random-walks rather than
/// settling: 8 steps find a cycle for about 5 rotations in 6 (measured), within 9 ε of R; the
/// others keep the direct angles (about 5 ε), whose last digits a re-export may change.
Values<3> exportedRpy(const Matrix3& R) {
  constexpr int kSteps = 8;
  return stableValue(
      rpyOf(R),
      [](const Values<3>& rpy) { return rpyOf(loadBack(rpy, kUnitAxis, 1.0, kUnitInertia).rotation); },
      kSteps);
}

/// Normalising an axis and shifting an inertia to the CoM and back are near projections: they
/// settle in a step or two.
constexpr int kProjectionSteps = 16;

/// ModelBuilder normalises a joint axis; written as its fixed point.
Values<3> stableAxis(const Vector3& axis) {
  return stableValue(
      Values<3>{axis[0], axis[1], axis[2]},
      [](const Values<3>& a) {
        const Vector3 v = loadBack(kNoRotation, a, 1.0, kUnitInertia).axis;
        return Values<3>{v[0], v[1], v[2]};
      },
      kProjectionSteps);
}

/// Centre of mass c and the inertia about it (xx yy zz xy xz yz), in the link's axes.
Values<9> centroidal(const Inertia& I) {
  const Vector3 c = I.centerOfMass();
  const Matrix3 Ic = I.rotationalAboutCenterOfMass();
  return {c[0], c[1], c[2], Ic(0, 0), Ic(1, 1), Ic(2, 2), Ic(0, 1), Ic(0, 2), Ic(1, 2)};
}

Values<9> stableInertia(const Inertia& I) {
  return stableValue(
      centroidal(I),
      [&](const Values<9>& x) { return centroidal(loadBack(kNoRotation, kUnitAxis, I.mass, x).inertia); },
      kProjectionSteps);
}

// ---- the document ----------------------------------------------------------------------

bool isIdentity(const Transform& X) {
  return X.rotation == Matrix3::Identity() && X.translation == Vector3::Zero();
}

std::string originElement(const Transform& X, const std::string& what) {
  for (int i = 0; i < 3; ++i) finite(X.translation[i], what + " translation");
  for (int i = 0; i < 9; ++i) finite(X.rotation.data()[i], what + " rotation");
  const Values<3> rpy = exportedRpy(X.rotation);
  return "<origin xyz=\"" + xmlNumbers(X.translation) + "\" rpy=\"" +
         xmlNumbers(Vector3(rpy[0], rpy[1], rpy[2])) + "\"/>";
}

class Writer {
 public:
  Writer(const Model& model, const UrdfWriteOptions& options) : model_(model), options_(options) {}

  std::string write() {
    root_ = urdfRootJoint(model_);
    checkTree();
    assignLinks();

    out_ = "<?xml version=\"1.0\"?>\n";
    out_ += "<!-- Written by freefloat's URDF export. Load it with the root joint ";
    out_ += toString(root_);
    out_ += " (UrdfOptions::root, --base). -->\n";
    const std::string robot = model_.name().empty() ? "robot" : model_.name();
    out_ += "<robot name=\"" + xmlEscaped(robot) + "\" xmlns:freefloat=\"urn:freefloat\">\n";
    const int first = root_ == RootJoint::Fixed ? 0 : 1;  // the URDF root link's body
    for (int b = first; b < model_.nbodies(); ++b) {
      if (b > first) jointElement(b);
      linkElement(b);
      for (const int f : frames_on_[b]) frameElements(f);
    }
    out_ += "</robot>\n";
    return std::move(out_);
  }

 private:
  void checkTree() {
    if (root_ != RootJoint::Fixed && !isIdentity(model_.joint(1).placement))
      fail("the " + std::string(toString(model_.joint(1).type)) + " root joint " +
           quotedName(model_.joint(1).name) +
           " has a placement other than the identity, which the loader's root joint always has");
    for (int b = 1; b < model_.nbodies(); ++b) {
      const Joint& j = model_.joint(b);
      const bool root_joint = b == 1 && root_ != RootJoint::Fixed;
      if (!root_joint && !j.isOneDof() && !j.isMimic())
        fail("joint " + quotedName(j.name) + " is " + std::string(toString(j.type)) +
             " below the root; a URDF tree can hold only revolute, continuous, prismatic and fixed "
             "joints (a planar or floating root joint is the loader's choice)");
      if (root_ != RootJoint::Fixed && b > 1 && model_.parent(b) == 0)
        fail("body " + quotedName(model_.bodyName(b)) + " hangs on the world beside the " +
             std::string(toString(model_.joint(1).type)) +
             " root; a URDF has one root link, which the root joint moves");
      if (root_ != RootJoint::Fixed && b > 1 && j.name == "root")
        fail("joint " + quotedName(j.name) +
             " below the root: the loader reserves that name for its root joint");
    }
  }

  /// Link names: the root link, one per body, one per remaining frame (frames_on_).
  void assignLinks() {
    const int n = model_.nbodies();
    link_names_.assign(n, "");
    frames_on_.assign(n, {});
    const std::vector<Frame>& frames = model_.frames();
    std::vector<bool> used(frames.size(), false);
    if (!frames.empty()) used[0] = true;  // ModelBuilder's own "world" frame
    if (root_ == RootJoint::Fixed) {
      // A loaded fixed-base model keeps its URDF root link as the first frame on the world.
      if (frames.size() > 1 && frames[1].body == 0 && isIdentity(frames[1].placement)) {
        link_names_[0] = frames[1].name;
        used[1] = true;
      } else {
        link_names_[0] = options_.root_link;
      }
    }
    for (int b = 1; b < n; ++b) {
      link_names_[b] = model_.bodyName(b);
      for (std::size_t f = 0; f < frames.size(); ++f)
        if (!used[f] && frames[f].body == b && frames[f].name == link_names_[b] &&
            isIdentity(frames[f].placement)) {
          used[f] = true;  // the body's own frame: the link itself
          break;
        }
    }
    for (std::size_t f = 0; f < frames.size(); ++f) {
      if (used[f]) continue;
      if (root_ != RootJoint::Fixed && frames[f].body == 0)
        fail("frame " + quotedName(frames[f].name) +
             " is fixed to the world, which a URDF with a moving root cannot express");
      frames_on_[frames[f].body].push_back(static_cast<int>(f));
    }

    std::set<std::string> links;
    const auto addLink = [&](const std::string& name) {
      if (name.empty()) fail("a body or frame has no name; a URDF link needs one");
      if (!links.insert(name).second)
        fail("two links would be named " + quotedName(name) + "; URDF link names must be unique");
    };
    for (int b = root_ == RootJoint::Fixed ? 0 : 1; b < n; ++b) addLink(link_names_[b]);
    for (int b = 0; b < n; ++b)
      for (const int f : frames_on_[b]) addLink(frames[f].name);

    for (int b = root_ == RootJoint::Fixed ? 1 : 2; b < n; ++b) {
      const std::string& name = model_.joint(b).name;
      if (name.empty()) fail("the joint of body " + quotedName(model_.bodyName(b)) + " has no name");
      if (!joint_names_.insert(name).second)
        fail("two joints are named " + quotedName(name) + "; URDF joint names must be unique");
    }
    // The fixed joints of frames get names of their own, unique among all joints.
    frame_joint_names_.assign(frames.size(), "");
    for (int b = 0; b < n; ++b)
      for (const int f : frames_on_[b]) {
        std::string name = frames[f].name + "_joint";
        for (int k = 2; joint_names_.contains(name); ++k)
          name = frames[f].name + "_joint" + std::to_string(k);
        joint_names_.insert(name);
        frame_joint_names_[f] = name;
      }
  }

  void linkElement(int b) {
    const std::string& name = link_names_[b];
    if (b == 0) {  // the world's inertia is not the model's
      out_ += "  <link name=\"" + xmlEscaped(name) + "\"/>\n";
      return;
    }
    const Inertia& I = model_.inertia(b);
    const std::string what = "body " + quotedName(model_.bodyName(b));
    if (!(finite(I.mass, what + " mass") > 0.0))
      fail(what + " has mass " + xmlNumber(I.mass) + "; a link moved by a joint needs a mass > 0");
    for (int i = 0; i < 3; ++i) finite(I.first_moment[i], what + " first moment of mass");
    for (int i = 0; i < 9; ++i) finite(I.rotational.data()[i], what + " rotational inertia");
    const Values<9> x = stableInertia(I);
    out_ += "  <link name=\"" + xmlEscaped(name) + "\">\n";
    out_ += "    <inertial>\n";
    out_ += "      <origin xyz=\"" + xmlNumbers(Vector3(x[0], x[1], x[2])) + "\" rpy=\"0 0 0\"/>\n";
    out_ += "      <mass value=\"" + xmlNumber(I.mass) + "\"/>\n";
    out_ += "      <inertia ixx=\"" + xmlNumber(x[3]) + "\" ixy=\"" + xmlNumber(x[6]) + "\" ixz=\"" +
            xmlNumber(x[7]) + "\" iyy=\"" + xmlNumber(x[4]) + "\" iyz=\"" + xmlNumber(x[8]) + "\" izz=\"" +
            xmlNumber(x[5]) + "\"/>\n";
    out_ += "    </inertial>\n";
    out_ += "  </link>\n";
  }

  void frameElements(int f) {
    const Frame& frame = model_.frames()[f];
    out_ += "  <joint name=\"" + xmlEscaped(frame_joint_names_[f]) + "\" type=\"fixed\">\n";
    out_ += "    <parent link=\"" + xmlEscaped(link_names_[frame.body]) + "\"/>\n";
    out_ += "    <child link=\"" + xmlEscaped(frame.name) + "\"/>\n";
    out_ += "    " + originElement(frame.placement, "frame " + quotedName(frame.name)) + "\n";
    out_ += "  </joint>\n";
    out_ += "  <link name=\"" + xmlEscaped(frame.name) + "\"/>\n";
  }

  /// A limit the model leaves infinite is written as the largest double (URDF has no infinity).
  static std::string limitNumber(double x, const std::string& what) {
    if (std::isinf(x)) return xmlNumber(x > 0.0 ? kLargest : -kLargest);
    return xmlNumber(finite(x, what));
  }

  void jointElement(int b) {
    const Joint& j = model_.joint(b);
    const std::string what = "joint " + quotedName(j.name);
    const bool revolute = j.type == JointType::Revolute;
    const JointLimits& l = j.limits;
    const bool bounded = !(l.lower == -std::numeric_limits<double>::infinity() &&
                           l.upper == std::numeric_limits<double>::infinity());
    const char* type = revolute ? (bounded ? "revolute" : "continuous") : "prismatic";
    out_ += "  <joint name=\"" + xmlEscaped(j.name) + "\" type=\"" + type + "\">\n";
    out_ += "    <parent link=\"" + xmlEscaped(link_names_[model_.parent(b)]) + "\"/>\n";
    out_ += "    <child link=\"" + xmlEscaped(link_names_[b]) + "\"/>\n";
    out_ += "    " + originElement(j.placement, what + " placement") + "\n";
    for (int i = 0; i < 3; ++i) finite(j.axis[i], what + " axis");
    const Values<3> axis = stableAxis(j.axis);
    out_ += "    <axis xyz=\"" + xmlNumbers(Vector3(axis[0], axis[1], axis[2])) + "\"/>\n";

    if (std::isnan(l.lower) || std::isnan(l.upper) || l.lower > l.upper)
      fail(what + " has limits [" + xmlNumber(l.lower) + ", " + xmlNumber(l.upper) +
           "]; expected lower <= upper");
    if (!(l.effort >= 0.0) || !(l.velocity >= 0.0))
      fail(what + " has a negative or undefined effort or velocity limit");
    const bool rated = std::isfinite(l.effort) || std::isfinite(l.velocity);
    if (bounded || !revolute) {
      out_ += "    <limit lower=\"" + limitNumber(l.lower, what + " lower limit") + "\" upper=\"" +
              limitNumber(l.upper, what + " upper limit") + "\" effort=\"" +
              limitNumber(l.effort, what + " effort limit") + "\" velocity=\"" +
              limitNumber(l.velocity, what + " velocity limit") + "\"/>\n";
    } else if (rated) {
      out_ += "    <limit effort=\"" + limitNumber(l.effort, what + " effort limit") + "\" velocity=\"" +
              limitNumber(l.velocity, what + " velocity limit") + "\"/>\n";
    }

    nonNegative(j.viscous_friction, what + " viscous friction");
    nonNegative(j.coulomb_friction, what + " Coulomb friction");
    if (j.viscous_friction != 0.0 || j.coulomb_friction != 0.0)
      out_ += "    <dynamics damping=\"" + xmlNumber(j.viscous_friction) + "\" friction=\"" +
              xmlNumber(j.coulomb_friction) + "\"/>\n";
    nonNegative(j.rotor_inertia, what + " rotor inertia");
    if (j.rotor_inertia != 0.0 || j.gear_ratio != 1.0) {
      if (!(finite(j.gear_ratio, what + " gear ratio") != 0.0))
        fail(what + " has gear ratio 0; expected a non-zero gear ratio");
      out_ += "    <freefloat:rotor inertia=\"" + xmlNumber(j.rotor_inertia) + "\" gear_ratio=\"" +
              xmlNumber(j.gear_ratio) + "\"/>\n";
    }
    nonNegative(j.armature, what + " armature");
    if (j.armature != 0.0) out_ += "    <freefloat:armature value=\"" + xmlNumber(j.armature) + "\"/>\n";
    if (j.compliance) {
      const JointCompliance& c = *j.compliance;
      if (!(finite(c.stiffness, what + " stiffness") > 0.0))
        fail(what + " has compliance stiffness " + xmlNumber(c.stiffness) + "; expected a stiffness > 0");
      nonNegative(c.damping, what + " compliance damping");
      out_ += "    <freefloat:compliance stiffness=\"" + xmlNumber(c.stiffness) + "\" damping=\"" +
              xmlNumber(c.damping) + "\" rest=\"" + xmlNumber(finite(c.rest, what + " compliance rest")) +
              "\"/>\n";
    }
    if (j.mimic)  // resolved to the root leader: the same coupling, whatever chain declared it
      out_ += "    <mimic joint=\"" + xmlEscaped(model_.joint(j.mimic->leader).name) + "\" multiplier=\"" +
              xmlNumber(j.mimic->multiplier) + "\" offset=\"" + xmlNumber(j.mimic->offset) + "\"/>\n";
    out_ += "  </joint>\n";
  }

  static void nonNegative(double x, const std::string& what) {
    if (!(finite(x, what) >= 0.0)) fail(what + " is " + xmlNumber(x) + "; expected a value >= 0");
  }

  const Model& model_;
  const UrdfWriteOptions& options_;
  RootJoint root_ = RootJoint::Fixed;
  std::vector<std::string> link_names_;      // per body; [0] the root link of a fixed base
  std::vector<std::vector<int>> frames_on_;  // per body: frames written as links, model order
  std::vector<std::string> frame_joint_names_;
  std::set<std::string> joint_names_;
  std::string out_;
};

}  // namespace

RootJoint urdfRootJoint(const Model& model) {
  if (model.nbodies() < 2 || model.parent(1) != 0) return RootJoint::Fixed;
  const JointType t = model.joint(1).type;
  if (t == JointType::Planar) return RootJoint::Planar;
  return t == JointType::FreeFlyer ? RootJoint::FreeFlyer : RootJoint::Fixed;
}

std::string toUrdf(const Model& model, const UrdfWriteOptions& options) {
  return Writer(model, options).write();
}

RootJoint writeUrdf(const Model& model, const std::string& path, const UrdfWriteOptions& options) {
  const std::string text = toUrdf(model, options);
  std::ofstream file(path, std::ios::binary);
  if (!file) fail(path + ": cannot open file for writing");
  file << text;
  file.close();
  if (!file) fail(path + ": cannot write file");
  return urdfRootJoint(model);
}

}  // namespace freefloat
