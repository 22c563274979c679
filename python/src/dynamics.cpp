// Models and the rigid-body algorithms on numpy arrays. Vectors come in as Eigen::Ref of the
// caller's float64 array (read in place; other dtypes or strides are converted once); results
// go out as new arrays, so that a later call cannot overwrite what an earlier one returned.
#include <optional>
#include <stdexcept>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/center_of_mass.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/jacobian.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "freefloat/multibody/passive_forces.hpp"
#include "freefloat/multibody/rnea.hpp"

#include "bindings.hpp"

namespace freefloat::python {

namespace {

// The algorithms index without checks (assertions, off in Release): sizes are checked here.
void requireLength(const char* name, Eigen::Index got, int expected, const char* size_name) {
  if (got != expected)
    throw std::invalid_argument(std::string(name) + ": expected " + std::to_string(expected) + " numbers (" +
                                size_name + " = " + std::to_string(expected) + "), got " +
                                std::to_string(got));
}

void requireData(const Model& model, const Data& data) {
  const bool fits = static_cast<int>(data.X_world.size()) == model.nbodies() &&
                    data.qdd.size() == model.nv() && data.sin_q.size() == model.nq() &&
                    data.independent.empty() != model.hasMimic();
  if (!fits)
    throw std::invalid_argument("data: made for another model; expected freefloat.Data(model) of model '" +
                                model.name() + "'");
}

void requireState(const Model& model, const Data& data, ConstVectorRef q) {
  requireData(model, data);
  requireLength("q", q.size(), model.nq(), "nq");
}

void requireState(const Model& model, const Data& data, ConstVectorRef q, ConstVectorRef v) {
  requireState(model, data, q);
  requireLength("v", v.size(), model.nv(), "nv");
}

void requireBody(const Model& model, int root) {
  if (root < 0 || root >= model.nbodies())
    throw std::invalid_argument("root: body " + std::to_string(root) +
                                " is not in the model; expected 0 (all) to " +
                                std::to_string(model.nbodies() - 1));
}

int frameIndex(const Model& model, const std::string& name) {
  if (const auto id = model.frameId(name)) return *id;
  throw std::invalid_argument("frame '" + name + "' is not in model '" + model.name() +
                              "'; Model.frame_names lists its frames");
}

void requireFrame(const Model& model, int frame) {
  if (frame < 0 || frame >= static_cast<int>(model.frames().size()))
    throw std::invalid_argument("frame " + std::to_string(frame) + " is not in the model; expected 0 to " +
                                std::to_string(static_cast<int>(model.frames().size()) - 1));
}

ReferenceFrame parseReference(const std::string& text) {
  if (text == "world") return ReferenceFrame::World;
  if (text == "local_world_aligned") return ReferenceFrame::LocalWorldAligned;
  if (text == "local") return ReferenceFrame::Local;
  throw std::invalid_argument("reference '" + text + "'; expected world, local_world_aligned or local");
}

Matrix6X frameJacobianAt(const Model& model, Data& data, ConstVectorRef q, int frame,
                         const std::string& reference) {
  requireState(model, data, q);
  requireFrame(model, frame);
  const ReferenceFrame ref = parseReference(reference);
  computeJointJacobians(model, data, q);
  Matrix6X J(6, model.nv());
  frameJacobian(model, data, frame, ref, J);
  return J;
}

// The pose as a 4 × 4 homogeneous matrix, the form numpy users expect.
Eigen::Matrix4d framePose(const Model& model, Data& data, ConstVectorRef q, int frame) {
  requireState(model, data, q);
  requireFrame(model, frame);
  forwardKinematics(model, data, q);
  const Transform X = framePlacement(model, data, frame);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = X.rotation;
  T.topRightCorner<3, 1>() = X.translation;
  return T;
}

py::list jointList(const Model& model) {
  py::list joints;
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    py::dict e;
    e["name"] = j.name;
    e["type"] = std::string(toString(j.type));
    e["idx_q"] = j.idx_q;
    e["idx_v"] = j.idx_v;
    e["nq"] = j.nq;
    e["nv"] = j.nv;
    e["parent"] = model.bodyName(j.parent);
    e["child"] = model.bodyName(i);
    joints.append(e);
  }
  return joints;
}

UrdfOptions urdfOptions(const std::string& root, double min_mass, double min_inertia, bool balance_inertia) {
  return {.root = parseRootJoint(root),
          .min_mass = min_mass,
          .min_inertia = min_inertia,
          .balance_inertia = balance_inertia};
}

}  // namespace

void bindDynamics(py::module_& m) {
  py::class_<Model>(m, "Model", "A kinematic tree: bodies, joints, inertias, drives, frames (immutable)")
      .def_property_readonly("name", &Model::name)
      .def_property_readonly("nq", &Model::nq)
      .def_property_readonly("nv", &Model::nv)
      .def_property_readonly("nbodies", &Model::nbodies, "bodies, the world (body 0) included")
      .def_property_readonly("njoints", &Model::njoints)
      .def_property_readonly("total_mass", &Model::totalMass, "kg, of the moving bodies")
      .def_property_readonly("gravity", [](const Model& self) -> Vector3 { return self.gravity(); })
      .def_property_readonly("has_mimic", &Model::hasMimic)
      .def_property_readonly("joints", &jointList,
                             "one dict per joint in q order, as `freefloat eval --json`")
      .def_property_readonly("body_names",
                             [](const Model& self) {
                               std::vector<std::string> names;
                               names.reserve(static_cast<std::size_t>(self.nbodies()));
                               for (int i = 0; i < self.nbodies(); ++i) names.push_back(self.bodyName(i));
                               return names;
                             })
      .def_property_readonly("frame_names",
                             [](const Model& self) {
                               std::vector<std::string> names;
                               names.reserve(self.frames().size());
                               for (const Frame& f : self.frames()) names.push_back(f.name);
                               return names;
                             })
      .def("body_id", &Model::bodyId, py::arg("name"), "index of a body, or None")
      .def("joint_id", &Model::jointId, py::arg("name"), "index of a joint (= its child body), or None")
      .def("frame_id", &Model::frameId, py::arg("name"), "index of a frame, or None")
      .def("neutral_configuration", &Model::neutralConfiguration)
      .def(
          "with_gravity", [](const Model& self, const Vector3& g) { return self.withGravity(g); },
          py::arg("gravity"), "a copy under another gravity, world frame, m/s^2")
      .def("__repr__", [](const Model& self) {
        return "<freefloat.Model '" + self.name() + "': nq " + std::to_string(self.nq()) + ", nv " +
               std::to_string(self.nv()) + ", " + std::to_string(self.njoints()) + " joints>";
      });

  py::class_<Data>(m, "Data", "The workspace the algorithms write into, made once for a model")
      .def(py::init<const Model&>(), py::arg("model"));

  m.def(
      "load_urdf",
      [](const std::string& path, const std::string& root, double min_mass, double min_inertia,
         bool balance_inertia) {
        return loadUrdf(path, urdfOptions(root, min_mass, min_inertia, balance_inertia));
      },
      py::arg("path"), py::arg("root") = "fixed", py::arg("min_mass") = 0.0, py::arg("min_inertia") = 0.0,
      py::arg("balance_inertia") = false,
      "Loads a URDF; root is fixed, planar or floating (the CLI's --base). Raises UrdfError.");
  m.def(
      "load_urdf_string",
      [](const std::string& xml, const std::string& root, const std::string& source) {
        return loadUrdfString(xml, urdfOptions(root, 0.0, 0.0, false), source);
      },
      py::arg("xml"), py::arg("root") = "fixed", py::arg("source") = "<string>");

  m.def(
      "aba",
      [](const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau) -> VectorX {
        requireState(model, data, q, v);
        requireLength("tau", tau.size(), model.nv(), "nv");
        return aba(model, data, q, v, tau);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"),
      "qdd = M^-1 (tau - n(q, v)), articulated-body algorithm, rotors exact");
  m.def(
      "crba",
      [](const Model& model, Data& data, ConstVectorRef q) -> MatrixX {
        requireState(model, data, q);
        return crba(model, data, q);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "the joint-space mass matrix M(q), nv x nv");
  m.def(
      "rnea",
      [](const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
         const std::optional<Vector3>& gravity) -> VectorX {
        requireState(model, data, q, v);
        requireLength("a", a.size(), model.nv(), "nv");
        return rnea(model, data, q, v, a, RneaOptions{.gravity = gravity});
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"),
      py::arg("gravity") = py::none(),
      "tau = M(q) a + C(q, v) v + g(q), recursive Newton-Euler; gravity defaults to the model's");
  m.def(
      "nonlinear_effects",
      [](const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) -> VectorX {
        requireState(model, data, q, v);
        return nonLinearEffects(model, data, q, v);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "n = C(q, v) v + g(q)");
  m.def(
      "generalized_gravity",
      [](const Model& model, Data& data, ConstVectorRef q) -> VectorX {
        requireState(model, data, q);
        return generalizedGravity(model, data, q);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "g(q)");
  m.def(
      "passive_forces",
      [](const Model& model, ConstVectorRef q, ConstVectorRef v) -> VectorX {
        requireLength("q", q.size(), model.nq(), "nq");
        requireLength("v", v.size(), model.nv(), "nv");
        VectorX tau(model.nv());
        passiveJointForces(model, q, v, tau);
        return tau;
      },
      py::arg("model"), py::arg("q"), py::arg("v"),
      "the joints' own springs, dampers and friction (tau_passive)");
  m.def(
      "joint_jacobians",
      [](const Model& model, Data& data, ConstVectorRef q) -> Matrix6X {
        requireState(model, data, q);
        return computeJointJacobians(model, data, q);
      },
      py::arg("model"), py::arg("data"), py::arg("q"),
      "the joints' motion axes in world, 6 x nv [angular; linear]");
  m.def("frame_jacobian", &frameJacobianAt, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"),
        py::arg("reference") = "local_world_aligned",
        "a frame's Jacobian, 6 x nv [angular; linear]; reference world, local_world_aligned or local");
  m.def(
      "frame_jacobian",
      [](const Model& model, Data& data, ConstVectorRef q, const std::string& frame,
         const std::string& reference) {
        return frameJacobianAt(model, data, q, frameIndex(model, frame), reference);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"),
      py::arg("reference") = "local_world_aligned");
  m.def("frame_placement", &framePose, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"),
        "a frame's pose in the world, 4 x 4 homogeneous");
  m.def(
      "frame_placement",
      [](const Model& model, Data& data, ConstVectorRef q, const std::string& frame) {
        return framePose(model, data, q, frameIndex(model, frame));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"));
  m.def(
      "center_of_mass",
      [](const Model& model, Data& data, ConstVectorRef q, int root) -> Vector3 {
        requireState(model, data, q);
        requireBody(model, root);
        return centerOfMass(model, data, q, root);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("root") = 0,
      "centre of mass (world, m) of the subtree rooted at body root (0: every body)");
  m.def(
      "center_of_mass_jacobian",
      [](const Model& model, Data& data, ConstVectorRef q) -> Eigen::Matrix<double, 3, Eigen::Dynamic> {
        requireState(model, data, q);
        return centerOfMassJacobian(model, data, q);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "d(com)/dv, 3 x nv");
  m.def(
      "momentum",
      [](const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, int root,
         const std::optional<Vector3>& point) {
        requireState(model, data, q, v);
        requireBody(model, root);
        const Force h = momentum(model, data, q, v, root, point.value_or(Vector3::Zero()));
        return py::make_tuple(Vector3(h.linear), Vector3(h.angular));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("root") = 0,
      py::arg("point") = py::none(),  // not an array here: `import freefloat` needs no numpy
      "(linear kg m/s, angular kg m^2/s about point), world frame, rotors included");
  m.def(
      "kinetic_energy",
      [](const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
        requireState(model, data, q, v);
        return kineticEnergy(model, data, q, v);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "J, bodies, rotors and armature");
  m.def(
      "potential_energy",
      [](const Model& model, Data& data, ConstVectorRef q) {
        requireState(model, data, q);
        return potentialEnergy(model, data, q);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), "J, gravity and compliant joints' springs");
}

}  // namespace freefloat::python
