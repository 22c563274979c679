// `freefloat eval`: a model's summary, or its dynamics at one state, as text or JSON.
// How a user checks a model, and how another engine can be compared with ours.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "freefloat/io/urdf_loader.hpp"
#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/center_of_mass.hpp"
#include "freefloat/multibody/configuration.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/energy.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "freefloat/multibody/passive_forces.hpp"
#include "freefloat/multibody/rnea.hpp"

namespace freefloat::apps {

namespace {

constexpr const char* kEvalHelp = R"(Usage: freefloat eval MODEL.urdf [OPTIONS]

Without a state, prints the model's summary: coordinates, joints, bodies, mass.
With --q, --v or --tau (or --json), evaluates the dynamics at that state: mass matrix
M (CRBA), nonlinear effects n = C(q,v)v + g(q), forward dynamics qdd = M^-1 (tau - n)
(ABA, rotors exact), momentum about the world origin, kinetic and potential energy.

Options:
  --base fixed|planar|floating  How the URDF's root link joins the world (default fixed)
  --min-mass KG                 Repair: a moving body lighter than this gets this mass
  --min-inertia KGM2            Repair: each principal moment about a moving body's CoM at
                                least this
  --balance-inertia             Repair: principal moments breaking the triangle inequality
                                become their mean (docs/urdf.md)
  --q a,b,...                   Configuration (nq numbers; free-flyer: x y z qx qy qz qw).
                                Default: the neutral configuration
  --v a,b,...                   Velocity (nv numbers; free-flyer: linear, angular in the
                                base frame). Default: zero
  --tau a,b,...                 Generalised forces (nv numbers). Default: zero
  --gravity gx,gy,gz            Gravity in the world frame, m/s^2 (default 0,0,-9.81)
  --json                        Print one JSON object (keys in docs/eval.md)
  --bench                       Also time ABA, CRBA and RNEA here: median ns per call
  -h, --help                    Show this help

qdd is the rigid-body forward dynamics under tau and gravity; qdd_passive adds the
joints' own springs, dampers and friction (tau_passive).
)";

}  // namespace

EvalOptions parseEvalArguments(std::span<const std::string> args) {
  EvalOptions o;
  ArgumentCursor cursor(args);
  while (cursor.next()) {
    const std::string& arg = cursor.name();
    auto value = [&cursor] { return cursor.value(); };
    if (arg == "--base") {
      try {
        o.loader.root = parseRootJoint(value());
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--base: ") + e.what());
      }
    } else if (arg == "--min-mass" || arg == "--min-inertia") {
      const std::string text = value();
      const auto x = parseList(arg, text);
      if (x.size() != 1 || !(x[0] >= 0.0))
        throw UsageError(arg + ": expected one number >= 0, got '" + text + "'");
      (arg == "--min-mass" ? o.loader.min_mass : o.loader.min_inertia) = x[0];
    } else if (arg == "--balance-inertia") {
      o.loader.balance_inertia = true;
    } else if (arg == "--q") {
      o.q = parseList(arg, value());
    } else if (arg == "--v") {
      o.v = parseList(arg, value());
    } else if (arg == "--tau") {
      o.tau = parseList(arg, value());
    } else if (arg == "--gravity") {
      const auto g = parseList(arg, value());
      if (g.size() != 3)
        throw UsageError("--gravity: expected 3 numbers gx,gy,gz, got " + std::to_string(g.size()));
      o.gravity = Vector3(g[0], g[1], g[2]);
    } else if (arg == "--json") {
      o.json = true;
    } else if (arg == "--bench") {
      o.bench = true;
    } else if (cursor.isOption()) {
      throw UsageError(
          "unknown option '" + arg +
          "'; expected one of --base, --min-mass, --min-inertia, --balance-inertia, --q, --v, --tau, "
          "--gravity, --json, --bench, --help");
    } else if (o.model_path.empty()) {
      o.model_path = arg;
    } else {
      throw UsageError("unexpected argument '" + arg + "'; expected a single MODEL.urdf");
    }
  }
  if (o.model_path.empty()) throw UsageError("expected a MODEL.urdf (see freefloat eval --help)");
  return o;
}

namespace {

VectorX toVector(const std::string& option, const std::vector<double>& x, int n, const char* size_name) {
  if (static_cast<int>(x.size()) != n)
    throw UsageError(option + ": expected " + std::to_string(n) + " numbers (" + size_name + " = " +
                     std::to_string(n) + "), got " + std::to_string(x.size()));
  return Eigen::Map<const VectorX>(x.data(), n);
}

void checkQuaternions(const Model& model, VectorX& q) {
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    if (j.type != JointType::FreeFlyer) continue;
    const double n = q.segment<4>(j.idx_q + 3).norm();
    if (std::abs(n - 1.0) > 1e-6)
      throw UsageError("--q: the quaternion of joint '" + j.name + "' (q[" + std::to_string(j.idx_q + 3) +
                       ".." + std::to_string(j.idx_q + 6) + "]) has norm " + std::to_string(n) +
                       "; expected a unit quaternion qx,qy,qz,qw");
    q.segment<4>(j.idx_q + 3) /= n;
  }
}

/// Median over batches of the ns per call of f; each batch runs ≥ 2 ms.
template <class F>
double medianNanoseconds(F&& f) {
  using Clock = std::chrono::steady_clock;
  int calls = 1;
  for (;;) {  // size the batch
    const auto t0 = Clock::now();
    for (int k = 0; k < calls; ++k) f();
    if (Clock::now() - t0 > std::chrono::milliseconds(2)) break;
    calls *= 2;
  }
  std::vector<double> samples;
  for (int batch = 0; batch < 21; ++batch) {
    const auto t0 = Clock::now();
    for (int k = 0; k < calls; ++k) f();
    samples.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / calls);
  }
  std::nth_element(samples.begin(), samples.begin() + 10, samples.end());
  return samples[10];
}

nlohmann::json matrixJson(const Eigen::Ref<const MatrixX>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}
nlohmann::json vectorJson(const Eigen::Ref<const VectorX>& x) {
  return nlohmann::json(std::vector<double>(x.data(), x.data() + x.size()));
}

nlohmann::json jointsJson(const Model& model) {
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    nlohmann::json e{{"name", j.name},
                     {"type", std::string(toString(j.type))},
                     {"idx_q", j.idx_q},
                     {"idx_v", j.idx_v},
                     {"nq", j.nq},
                     {"nv", j.nv},
                     {"parent", model.bodyName(j.parent)},
                     {"child", model.bodyName(i)}};
    if (j.nv == 1 || j.isMimic()) e["axis"] = {j.axis.x(), j.axis.y(), j.axis.z()};
    if (j.mimic)
      e["mimic"] = {{"leader", model.joint(j.mimic->leader).name},
                    {"multiplier", j.mimic->multiplier},
                    {"offset", j.mimic->offset}};
    if (j.compliance)
      e["compliance"] = {{"stiffness", j.compliance->stiffness},
                         {"damping", j.compliance->damping},
                         {"rest", j.compliance->rest}};
    if (j.hasRotor()) e["rotor"] = {{"inertia", j.rotor_inertia}, {"gear_ratio", j.gear_ratio}};
    if (j.armature != 0.0) e["armature"] = j.armature;
    if (j.viscous_friction != 0.0 || j.coulomb_friction != 0.0)
      e["friction"] = {{"viscous", j.viscous_friction}, {"coulomb", j.coulomb_friction}};
    joints.push_back(e);
  }
  return joints;
}

void printSummary(const Model& model, const Vector3& com, RootJoint root) {
  // A fixed root link is welded to the world: its mass is not moving mass.
  const char* root_mass = root == RootJoint::Fixed ? " kg (a fixed root link belongs to the world)" : " kg";
  std::cout << "model " << model.name() << ": nq = " << model.nq() << ", nv = " << model.nv() << ", "
            << model.njoints() << " moving bodies, " << model.frames().size() << " frames\n"
            << "moving mass " << model.totalMass() << root_mass << ", centre of mass at q (" << com.x()
            << ", " << com.y() << ", " << com.z() << ") m, gravity (" << model.gravity().x() << ", "
            << model.gravity().y() << ", " << model.gravity().z() << ") m/s^2\n\n";
  // Columns as wide as the longest name in them, and a space more (real robots' link names
  // run to 30 characters).
  std::size_t joint_w = 5, body_w = 6;
  for (int i = 1; i < model.nbodies(); ++i) {
    joint_w = std::max(joint_w, model.joint(i).name.size());
    body_w = std::max(body_w, model.bodyName(i).size());
  }
  body_w = std::max(body_w, model.bodyName(0).size());
  const auto jw = static_cast<int>(joint_w + 2), bw = static_cast<int>(body_w + 2);
  std::cout << std::left << std::setw(4) << "#" << std::setw(jw) << "joint" << std::setw(11) << "type"
            << std::setw(8) << "q" << std::setw(8) << "v" << std::setw(bw) << "parent" << std::setw(bw)
            << "body" << std::setw(10) << "mass kg"
            << "drive / passive\n";
  for (int i = 1; i < model.nbodies(); ++i) {
    const Joint& j = model.joint(i);
    std::ostringstream extra;
    if (j.mimic)
      extra << "mimic of " << model.joint(j.mimic->leader).name << " (" << j.mimic->multiplier << " q + "
            << j.mimic->offset << ") ";
    if (j.hasRotor()) extra << "rotor J=" << j.rotor_inertia << " N=" << j.gear_ratio << " ";
    if (j.armature != 0.0) extra << "armature " << j.armature << " ";
    if (j.compliance)
      extra << "spring k=" << j.compliance->stiffness << " d=" << j.compliance->damping << " ";
    if (j.viscous_friction != 0.0 || j.coulomb_friction != 0.0)
      extra << "friction " << j.viscous_friction << "/" << j.coulomb_friction;
    const std::string qs =
        j.nq == 0 ? "-"
                  : std::to_string(j.idx_q) + (j.nq > 1 ? ".." + std::to_string(j.idx_q + j.nq - 1) : "");
    const std::string vs =
        j.nv == 0 ? "-"
                  : std::to_string(j.idx_v) + (j.nv > 1 ? ".." + std::to_string(j.idx_v + j.nv - 1) : "");
    std::cout << std::setw(4) << i << std::setw(jw) << j.name << std::setw(11) << toString(j.type)
              << std::setw(8) << qs << std::setw(8) << vs << std::setw(bw) << model.bodyName(j.parent)
              << std::setw(bw) << model.bodyName(i) << std::setw(10) << model.inertia(i).mass << " "
              << extra.str() << "\n";
  }
}

// An input in range can still overflow double arithmetic (--q 1e308): no inf or nan is ever
// printed as an answer.
void requireFinite(const char* name, const Eigen::Ref<const MatrixX>& x) {
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      if (!std::isfinite(x(r, c))) {
        std::ostringstream where;
        where << name;
        if (x.size() > 1)
          where << "[" << (x.cols() > 1 ? std::to_string(r) + "," + std::to_string(c) : std::to_string(r))
                << "]";
        throw std::runtime_error(where.str() + " is " + (std::isnan(x(r, c)) ? "nan" : "infinite") +
                                 ": the state or the model overflowed double arithmetic; expected q, v, tau "
                                 "and the model's numbers within physical ranges");
      }
}

void printVector(const char* name, const Eigen::Ref<const VectorX>& x) {
  std::cout << std::left << std::setw(12) << name;
  for (Eigen::Index k = 0; k < x.size(); ++k) std::cout << (k ? " " : "") << x[k];
  std::cout << "\n";
}

}  // namespace

int evalCommand(std::span<const std::string> args) {
  if (std::any_of(args.begin(), args.end(),
                  [](const std::string& a) { return a == "-h" || a == "--help"; })) {
    std::cout << kEvalHelp;
    return kOk;
  }
  return runCommand("eval", [&] {
    const EvalOptions o = parseEvalArguments(args);
    Model model = loadUrdf(o.model_path, o.loader);
    if (o.gravity) model = model.withGravity(*o.gravity);
    Data data(model);
    const int nq = model.nq(), nv = model.nv();
    VectorX q = o.q ? toVector("--q", *o.q, nq, "nq") : model.neutralConfiguration();
    checkQuaternions(model, q);
    const VectorX v = o.v ? toVector("--v", *o.v, nv, "nv") : VectorX::Zero(nv);
    const VectorX tau = o.tau ? toVector("--tau", *o.tau, nv, "nv") : VectorX::Zero(nv);
    const bool has_state = o.q || o.v || o.tau;

    const Vector3 com = centerOfMass(model, data, q);
    requireFinite("centre of mass", com);
    if (!o.json && !has_state && !o.bench) {
      printSummary(model, com, o.loader.root);
      return kOk;
    }

    const MatrixX M = crba(model, data, q);
    const VectorX nle = nonLinearEffects(model, data, q, v);
    const VectorX g = generalizedGravity(model, data, q);
    const VectorX qdd = aba(model, data, q, v, tau);
    VectorX tau_passive(nv);
    passiveJointForces(model, q, v, tau_passive);
    const VectorX qdd_passive = aba(model, data, q, v, tau + tau_passive);
    const Force h = momentum(model, data, q, v);
    const double T = kineticEnergy(model, data, q, v);
    const double V = potentialEnergy(model, data, q);
    requireFinite("M", M);
    requireFinite("qdd", qdd);
    requireFinite("nle", nle);
    requireFinite("gravity torque", g);
    requireFinite("tau_passive", tau_passive);
    requireFinite("qdd_passive", qdd_passive);
    requireFinite("linear momentum", h.linear);
    requireFinite("angular momentum", h.angular);
    requireFinite("kinetic energy", VectorX::Constant(1, T));
    requireFinite("potential energy", VectorX::Constant(1, V));

    std::optional<nlohmann::json> bench;
    if (o.bench) {
      std::mt19937 rng(42);  // a fixed pseudo-random state, as in bench/
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      const VectorX bq = randomConfiguration(model, rng);
      VectorX bv(nv), bt(nv);
      for (auto& x : bv) x = u(rng);
      for (auto& x : bt) x = u(rng);
      bench = nlohmann::json{{"aba", medianNanoseconds([&] { aba(model, data, bq, bv, bt); })},
                             {"crba", medianNanoseconds([&] { crba(model, data, bq); })},
                             {"rnea", medianNanoseconds([&] { rnea(model, data, bq, bv, bt); })}};
    }

    if (o.json) {
      nlohmann::json out{{"model", model.name()},
                         {"nq", nq},
                         {"nv", nv},
                         {"mass", model.totalMass()},
                         {"com", {com.x(), com.y(), com.z()}},
                         {"gravity", {model.gravity().x(), model.gravity().y(), model.gravity().z()}},
                         {"joints", jointsJson(model)},
                         {"q", vectorJson(q)},
                         {"v", vectorJson(v)},
                         {"tau", vectorJson(tau)},
                         {"qdd", vectorJson(qdd)},
                         {"M", matrixJson(M)},
                         {"nle", vectorJson(nle)},
                         {"gravity_torque", vectorJson(g)},
                         {"tau_passive", vectorJson(tau_passive)},
                         {"qdd_passive", vectorJson(qdd_passive)},
                         {"momentum",
                          {{"linear", {h.linear.x(), h.linear.y(), h.linear.z()}},
                           {"angular", {h.angular.x(), h.angular.y(), h.angular.z()}}}},
                         {"energy", {{"kinetic", T}, {"potential", V}}}};
      if (bench) out["bench_ns"] = *bench;
      std::cout << out.dump(2) << "\n";
      return kOk;
    }

    std::cout << std::setprecision(10);
    printSummary(model, com, o.loader.root);
    std::cout << "\nat the state given:\n";
    printVector("q", q);
    printVector("v", v);
    printVector("tau", tau);
    printVector("qdd", qdd);
    printVector("qdd_passive", qdd_passive);
    printVector("nle", nle);
    printVector("g(q)", g);
    std::cout << "M =\n" << M << "\n";
    std::cout << "momentum about the world origin: linear (" << h.linear.transpose() << ") kg m/s, angular ("
              << h.angular.transpose() << ") kg m^2/s\n";
    std::cout << "energy: kinetic " << T << " J, potential " << V << " J\n";
    if (bench)
      std::cout << "median ns per call: aba " << (*bench)["aba"].get<double>() << ", crba "
                << (*bench)["crba"].get<double>() << ", rnea " << (*bench)["rnea"].get<double>() << "\n";
    return kOk;
  });
}

}  // namespace freefloat::apps
