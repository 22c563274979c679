#include "freefloat/experiment/planar_campaign.hpp"

#include "freefloat/experiment/unwrap.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>

#include "freefloat/control/controller_spec.hpp"
#include "freefloat/io/config_reader.hpp"
#include "freefloat/io/scenario.hpp"
#include "freefloat/multibody/body_scaling.hpp"
#include "freefloat/multibody/momentum.hpp"
#include "freefloat/sim/simulation.hpp"
#include "parallel_sets.hpp"
#include "run_inputs.hpp"

namespace freefloat {

const char* runKey(PlanarRun run) {
  switch (run) {
    case PlanarRun::AT:
      return "AT";
    case PlanarRun::MT:
      return "MT";
    case PlanarRun::HilAt:
      return "HIL-ASR-AT";
    case PlanarRun::HilMt:
      return "HIL-ASR-MT";
    case PlanarRun::Ff:
      return "FF-ASR";
    case PlanarRun::FfCom:
      return "FF-COM-ASR";
    case PlanarRun::Ff2:
      return "FF2-ASR";
    case PlanarRun::MT2:
      return "MT2";
    case PlanarRun::HilMt2:
      return "HIL-ASR-MT2";
  }
  return "?";
}

std::array<double, 6> values(const PlanarMetrics& m) { return {m.dpx, m.dpy, m.dhz, m.dr, m.dpsi, m.dtheta}; }

PlanarMetrics compare(const SrTrajectory& run, const SrTrajectory& reference) {
  const Eigen::Index n = std::min(run.pose.rows(), reference.pose.rows());
  if (n == 0) throw std::invalid_argument("compare: an empty trajectory");
  const auto rms = [n](const auto& a, const auto& b) {
    return ((a.topRows(n) - b.topRows(n)).colwise().squaredNorm().array() / static_cast<double>(n))
        .sqrt()
        .transpose()
        .eval();
  };
  const Eigen::ArrayXd pose = rms(run.pose, reference.pose);
  const Eigen::ArrayXd joints = rms(run.joints, reference.joints);
  const Eigen::ArrayXd momentum = rms(run.momentum, reference.momentum);
  PlanarMetrics m;
  m.dpx = momentum[0];
  m.dpy = momentum[1];
  m.dhz = momentum[2];
  m.dr = std::hypot(pose[0], pose[1]);
  m.dpsi = pose[2];
  m.dtheta = std::sqrt(joints.square().sum());
  return m;
}

namespace {

bool isFreeFloating(PlanarRun r) { return r == PlanarRun::AT || r == PlanarRun::MT || r == PlanarRun::MT2; }
bool isHil(PlanarRun r) { return r == PlanarRun::HilAt || r == PlanarRun::HilMt || r == PlanarRun::HilMt2; }

// Reads the SR's base pose, joints and momentum off either plant.
class SrRecorder {
 public:
  SrRecorder(const PlanarCampaign& c, const Plant& plant, bool rates, long samples)
      : model_(plant.model()), data_(model_), rates_(rates) {
    const auto base = model_.bodyId(c.base_body);
    if (!base) throw std::invalid_argument("campaign: no body '" + c.base_body + "' in " + model_.name());
    base_ = *base;
    // The SR's mass: its base's subtree (bodies are depth-first, parent(i) < i).
    std::vector<bool> in_sr(static_cast<std::size_t>(model_.nbodies()), false);
    for (int i = base_; i < model_.nbodies(); ++i) {
      in_sr[static_cast<std::size_t>(i)] = i == base_ || in_sr[static_cast<std::size_t>(model_.parent(i))];
      if (in_sr[static_cast<std::size_t>(i)]) out_.mass += model_.inertia(i).mass;
    }
    for (const std::string& j : c.sr_joints) {
      const auto id = model_.jointId(j);
      if (!id) throw std::invalid_argument("campaign: no joint '" + j + "' in " + model_.name());
      joint_q_.push_back(model_.joint(*id).idx_q);
      joint_v_.push_back(model_.joint(*id).idx_v);
    }
    const auto n = static_cast<Eigen::Index>(samples);
    const auto nj = static_cast<Eigen::Index>(joint_q_.size());
    out_.t.reserve(static_cast<std::size_t>(samples));
    out_.pose.resize(n, 3);
    out_.joints.resize(n, nj);
    out_.momentum.resize(n, 3);
    if (plant.hasSensor()) out_.wrench.resize(n, 3);
    if (rates_) {
      velocity_.resize(n, 3 + nj);
      acceleration_.resize(n, 3 + nj);
    }
  }

  void record(double t, Plant& plant, const VectorX& q, const VectorX& v) {
    const auto k = static_cast<Eigen::Index>(out_.t.size());
    if (k >= out_.pose.rows()) return;
    out_.t.push_back(t);
    const Force h = momentum(model_, data_, q, v, base_);  // runs the kinematics
    const Transform& X = data_.X_world[base_];
    double psi = std::atan2(X.rotation(1, 0), X.rotation(0, 0));
    if (k > 0) psi = unwrapped(previous_psi_, psi);
    previous_psi_ = psi;
    out_.pose.row(k) << X.translation.x(), X.translation.y(), psi;
    for (std::size_t j = 0; j < joint_q_.size(); ++j)
      out_.joints(k, static_cast<Eigen::Index>(j)) = q[joint_q_[j]];
    out_.momentum.row(k) << h.linear.x(), h.linear.y(), h.angular.z();
    if (plant.hasSensor()) {
      const Wrench6 w = plant.sensorWrench(q, v);
      out_.wrench.row(k) << w[0], w[1], w[5];
    }
    if (rates_) {  // the free SR: a planar root, v = q̇ (III.31's q_D and its rates)
      plant.acceleration(t, q, v, qdd_);
      velocity_.row(k).head<3>() = v.head<3>();
      acceleration_.row(k).head<3>() = qdd_.head<3>();
      for (std::size_t j = 0; j < joint_v_.size(); ++j) {
        velocity_(k, 3 + static_cast<Eigen::Index>(j)) = v[joint_v_[j]];
        acceleration_(k, 3 + static_cast<Eigen::Index>(j)) = qdd_[joint_v_[j]];
      }
    }
  }

  SrTrajectory finish() {
    const auto n = static_cast<Eigen::Index>(out_.t.size());
    out_.pose.conservativeResize(n, Eigen::NoChange);
    out_.joints.conservativeResize(n, Eigen::NoChange);
    out_.momentum.conservativeResize(n, Eigen::NoChange);
    if (out_.wrench.size()) out_.wrench.conservativeResize(n, Eigen::NoChange);
    return std::move(out_);
  }

  // III.31's q_D on the platform axes and SR joints, with the free run's rates.
  std::shared_ptr<ReferenceTrajectory> reference(const PlanarCampaign& c, const SrTrajectory& run) const {
    auto ref = std::make_shared<ReferenceTrajectory>();
    ref->period = c.control_period;
    ref->coordinates.assign(c.platform_joints.begin(), c.platform_joints.end());
    ref->coordinates.insert(ref->coordinates.end(), c.sr_joints.begin(), c.sr_joints.end());
    const auto n = static_cast<Eigen::Index>(run.t.size());
    ref->q.resize(n, run.pose.cols() + run.joints.cols());
    ref->q << run.pose, run.joints;
    ref->v = velocity_.topRows(n);
    ref->a = acceleration_.topRows(n);
    return ref;
  }

 private:
  Model model_;
  Data data_;
  bool rates_;
  int base_ = 0;
  std::vector<int> joint_q_, joint_v_;
  double previous_psi_ = 0.0;
  SrTrajectory out_;
  MatrixX velocity_, acceleration_;
  VectorX qdd_ = VectorX::Zero(model_.nv());
};

PlantDescription withMsr(const PlanarCampaign& c, PlantDescription d) {
  d.model = withScaledBodies(d.model, c.msr_bodies, c.msr_scale);
  return d;
}

// The non-uniform model error (msr2): MT2, and HIL-ASR-MT2's lab model.
PlantDescription withMsr2(const PlanarCampaign& c, PlantDescription d) {
  d.model = withBodyErrors(d.model, c.msr2);
  return d;
}

// A free-floating run keeps its rates for HIL; `reference` receives them.
SrTrajectory simulate(const PlanarCampaign& c, const ExcitationSet& set, PlanarRun run,
                      const std::shared_ptr<const ReferenceTrajectory>& hil_reference = {},
                      std::shared_ptr<ReferenceTrajectory>* rates_out = nullptr) {
  const bool free = isFreeFloating(run), hil = isHil(run);
  PlantDescription description = free ? c.space_robot : c.testbed;
  if (run == PlanarRun::MT) description = withMsr(c, std::move(description));
  if (run == PlanarRun::MT2) description = withMsr2(c, std::move(description));
  RunSpec spec;
  spec.inputs = inputSpecs(description, set, !hil);
  spec.simulation.duration = c.duration;
  spec.simulation.control_period = c.control_period;
  spec.simulation.integrator = c.integrator;
  spec.simulation.on_limit = SimulationSpec::OnLimit::Warn;  // every run completes; the report warns
  InstrumentsDescription instruments = idealInstruments(description);
  if (!free) {
    instruments.wrench = c.sensor;
    instruments.seed = c.sensor_seed;
  }
  Simulation sim(description, spec, std::move(instruments));
  const ControlContext context = sim.controlContext();
  if (!hil && !set.targets.empty())
    sim.addController(makeController(jointServoSpec(set.targets, c.servo_kp, c.servo_kd), context));
  if (hil) {
    if (!hil_reference) throw std::invalid_argument("campaign: a HIL run needs its reference");
    // The lab's model of the testbed: the ASR, or the MSR it believes in (docs/glossary.md).
    PlantDescription lab = run == PlanarRun::HilMt    ? withMsr(c, c.testbed)
                           : run == PlanarRun::HilMt2 ? withMsr2(c, c.testbed)
                                                      : c.testbed;
    sim.addController(makeController(computedTorqueSpec(std::move(lab), hil_reference, c.hil), context));
  }
  if (run == PlanarRun::Ff || run == PlanarRun::FfCom || run == PlanarRun::Ff2) {
    ForceFeedbackConfig ff = run == PlanarRun::Ff2 ? c.ff2 : c.ff;
    if (run == PlanarRun::FfCom) ff.com = c.com;
    sim.addController(makeController(forceFeedbackSpec(std::move(ff)), context));
  }
  const long ticks = std::lround(c.duration / c.control_period) + 1;
  Plant probe(description);  // the recorder's own plant: the loop's is busy
  SrRecorder recorder(c, probe, free, ticks);
  const RunSummary summary = sim.run([&](double t) {
    probe.setInput(sim.plant().input());
    recorder.record(t, probe, sim.q(), sim.v());
  });
  SrTrajectory out = recorder.finish();
  out.limit_events = summary.limit_events;
  if (free && rates_out) *rates_out = recorder.reference(c, out);
  return out;
}

}  // namespace

SrTrajectory runPlanar(const PlanarCampaign& campaign, const ExcitationSet& set, PlanarRun run) {
  if (!isHil(run)) return simulate(campaign, set, run);
  std::shared_ptr<ReferenceTrajectory> reference;  // III.31: from the model's free-floating run
  const PlanarRun model = run == PlanarRun::HilAt   ? PlanarRun::AT
                          : run == PlanarRun::HilMt ? PlanarRun::MT
                                                    : PlanarRun::MT2;
  simulate(campaign, set, model, {}, &reference);
  return simulate(campaign, set, run, reference);
}

CampaignOutcome runPlanarCampaign(const PlanarCampaign& campaign, int jobs, std::span<const int> keep,
                                  const std::function<void(int, int)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  const int total = static_cast<int>(campaign.sets.size());
  CampaignOutcome outcome;
  outcome.sets.resize(campaign.sets.size());
  const auto run_set = [&](int i) {
    const ExcitationSet& set = campaign.sets[static_cast<std::size_t>(i)];
    SetOutcome& o = outcome.sets[static_cast<std::size_t>(i)];
    std::shared_ptr<ReferenceTrajectory> at_rates, mt_rates, mt2_rates;
    const SrTrajectory at = simulate(campaign, set, PlanarRun::AT, {}, &at_rates);
    const SrTrajectory mt = simulate(campaign, set, PlanarRun::MT, {}, &mt_rates);
    std::vector<SrTrajectory> runs{at, mt, simulate(campaign, set, PlanarRun::HilAt, at_rates),
                                   simulate(campaign, set, PlanarRun::HilMt, mt_rates)};
    for (PlanarRun r : {PlanarRun::Ff, PlanarRun::FfCom, PlanarRun::Ff2})
      runs.push_back(simulate(campaign, set, r));
    runs.push_back(simulate(campaign, set, PlanarRun::MT2, {}, &mt2_rates));  // kPlanarRuns' order
    runs.push_back(simulate(campaign, set, PlanarRun::HilMt2, mt2_rates));
    for (std::size_t k = 0; k < kComparedRuns.size(); ++k) {
      const SrTrajectory& run = runs[static_cast<std::size_t>(
          std::find(kPlanarRuns.begin(), kPlanarRuns.end(), kComparedRuns[k]) - kPlanarRuns.begin())];
      o.metrics[k] = compare(run, at);
      o.quality[k] = emulationQuality(run, at, !isHil(kComparedRuns[k]));
    }
    for (std::size_t k = 0; k < runs.size(); ++k)
      for (const LimitEvent& e : runs[k].limit_events)
        o.warnings.push_back(std::string(runKey(kPlanarRuns[k])) + ": " + e.summary());
    o.simulated = static_cast<double>(runs.size()) * campaign.duration;
    if (std::find(keep.begin(), keep.end(), set.number) != keep.end()) o.runs = std::move(runs);
  };
  const auto set_name = [&](int i) {
    const ExcitationSet& set = campaign.sets[static_cast<std::size_t>(i)];
    return "set " + std::to_string(set.number) + " '" + set.name + "'";
  };
  runSetsInParallel(total, jobs, run_set, set_name, progress);
  for (const SetOutcome& s : outcome.sets) outcome.simulated += s.simulated;
  outcome.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace freefloat
