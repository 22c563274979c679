#include "mjcf_writer.hpp"
#include "freefloat/io/xml_text.hpp"

#include <cstdio>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

namespace freefloat::bench {

namespace {

// %.17g: the XML must carry every bit of the freefloat numbers.
std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
std::string vec(const Vector3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

class Writer {
 public:
  explicit Writer(const Model& model) : model_(model), children_(static_cast<std::size_t>(model.nbodies())) {
    for (int i = 1; i < model.nbodies(); ++i) children_[model.parent(i)].push_back(i);
  }

  std::string write() {
    out_ += "<mujoco model=\"" + xmlEscaped(model_.name()) + "\">\n";
    // Inertias come from <inertial> only; angles would be radians if any were written.
    out_ += "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
    out_ += "  <option gravity=\"" + vec(model_.gravity()) + "\">\n";
    // Rigid-body dynamics only: no contacts, no constraint solver (limits, frictionloss).
    out_ += "    <flag contact=\"disable\" constraint=\"disable\"/>\n";
    out_ += "  </option>\n  <worldbody>\n";
    for (const int c : children_[0]) body(c, 2);
    out_ += "  </worldbody>\n</mujoco>\n";
    return out_;
  }

 private:
  void line(int depth, const std::string& text) {
    out_.append(2 * static_cast<std::size_t>(depth), ' ');
    out_ += text;
    out_ += '\n';
  }

  void body(int i, int depth) {
    const Joint& j = model_.joint(i);
    const Eigen::Quaterniond quat(j.placement.rotation);
    line(depth, "<body name=\"" + xmlEscaped(model_.bodyName(i)) + "\" pos=\"" +
                    vec(j.placement.translation) + "\" quat=\"" + num(quat.w()) + " " + vec(quat.vec()) +
                    "\">");

    const Inertia& I = model_.inertia(i);
    const Matrix3 Ic = I.rotationalAboutCenterOfMass();
    line(depth + 1, "<inertial pos=\"" + vec(I.centerOfMass()) + "\" mass=\"" + num(I.mass) +
                        "\" fullinertia=\"" + num(Ic(0, 0)) + " " + num(Ic(1, 1)) + " " + num(Ic(2, 2)) +
                        " " + num(Ic(0, 1)) + " " + num(Ic(0, 2)) + " " + num(Ic(1, 2)) + "\"/>");

    const std::string name = xmlEscaped(j.name);
    switch (j.type) {
      case JointType::Revolute:
      case JointType::Prismatic:
        line(depth + 1, oneDofJoint(j, name));
        break;
      case JointType::Planar:
        line(depth + 1, "<joint name=\"" + name + "_x\" type=\"slide\" axis=\"1 0 0\"/>");
        line(depth + 1, "<joint name=\"" + name + "_y\" type=\"slide\" axis=\"0 1 0\"/>");
        line(depth + 1, "<joint name=\"" + name + "_psi\" type=\"hinge\" axis=\"0 0 1\"/>");
        break;
      case JointType::FreeFlyer:
        if (j.parent != 0)
          throw std::invalid_argument("writeMjcf: free-flyer joint '" + j.name +
                                      "' is not at the root; MuJoCo allows free joints only there");
        line(depth + 1, "<freejoint name=\"" + name + "\"/>");
        break;
    }
    for (const int c : children_[i]) body(c, depth + 1);
    line(depth, "</body>");
  }

  static std::string oneDofJoint(const Joint& j, const std::string& name) {
    std::string s = "<joint name=\"" + name + "\" type=\"" +
                    (j.type == JointType::Revolute ? "hinge" : "slide") + "\" axis=\"" + vec(j.axis) + "\"";
    // MuJoCo's rotor is armature only: N²·J_m on q̈, nothing on the parent body.
    const double armature = j.armature + (j.hasRotor() ? j.gear_ratio * j.gear_ratio * j.rotor_inertia : 0.0);
    double damping = j.viscous_friction;
    if (j.compliance) {
      damping += j.compliance->damping;
      s +=
          " stiffness=\"" + num(j.compliance->stiffness) + "\" springref=\"" + num(j.compliance->rest) + "\"";
    }
    if (damping != 0.0) s += " damping=\"" + num(damping) + "\"";
    if (armature != 0.0) s += " armature=\"" + num(armature) + "\"";
    return s + "/>";
  }

  const Model& model_;
  std::vector<std::vector<int>> children_;
  std::string out_;
};

}  // namespace

std::string writeMjcf(const Model& model) { return Writer(model).write(); }

}  // namespace freefloat::bench
