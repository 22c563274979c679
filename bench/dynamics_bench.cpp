// freefloat's ABA, CRBA and RNEA timed beside MuJoCo 2.2.2 on the same trees (MuJoCo gets an
// MJCF twin of each freefloat Model), after a printed cross-check that both engines compute
// the same M, q̈ and inverse dynamics. What is timed and why: docs/benchmarks.md.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "bench_models.hpp"
#include "freefloat/multibody/aba.hpp"
#include "freefloat/multibody/configuration.hpp"
#include "freefloat/multibody/crba.hpp"
#include "freefloat/multibody/passive_forces.hpp"
#include "freefloat/multibody/rnea.hpp"
#include "freefloat/multibody/sample_models.hpp"
#include "mujoco_twin.hpp"

namespace ff = freefloat;
namespace fb = freefloat::bench;

namespace {

// ---------------------------------------------------------------------------------------------
// State

/// A fixed pseudo-random state: q in the joint limits, v, τ and q̈ uniform in [−1, 1].
struct State {
  ff::VectorX q, v, tau, a;
};

State randomState(const ff::Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](int n) {
    ff::VectorX x(n);
    for (int k = 0; k < n; ++k) x[k] = u(rng);
    return x;
  };
  State s;
  s.q = ff::randomConfiguration(model, rng);
  s.v = vec(model.nv());
  s.tau = vec(model.nv());
  s.a = vec(model.nv());
  return s;
}

// ---------------------------------------------------------------------------------------------
// Cross-check

double relativeDifference(const ff::MatrixX& ours, const ff::MatrixX& theirs) {
  const double scale = theirs.cwiseAbs().maxCoeff();
  return (ours - theirs).cwiseAbs().maxCoeff() / (scale > 0.0 ? scale : 1.0);
}

/// Prints max|freefloat − MuJoCo| / max|MuJoCo| for M, q̈ and τ_inverse (and the passive
/// forces) at a fixed state. `model` must be armature-only (rotorsAsArmature) for the two to
/// describe the same physics.
void crossCheck(const std::string& label, const ff::Model& model) {
  try {
    const fb::MjModelPtr m = fb::mujocoTwin(model);
    const fb::MjDataPtr d(mj_makeData(m.get()));
    ff::Data data(model);
    const State s = randomState(model, 7);
    const int nv = model.nv();

    ff::VectorX passive(nv);
    ff::passiveJointForces(model, s.q, s.v, passive);

    // Forward: M and q̈ for the applied τ (MuJoCo adds its passive forces itself).
    fb::setMujocoState(model, s.q, s.v, m.get(), d.get());
    Eigen::Map<ff::VectorX>(d->qfrc_applied, nv) = fb::toMujocoForce(model, s.q, s.tau);
    mj_forward(m.get(), d.get());
    ff::MatrixX M_mj(nv, nv);  // symmetric: row- or column-major alike
    mj_fullM(m.get(), M_mj.data(), d->qM);
    const ff::VectorX qacc_mj = Eigen::Map<const ff::VectorX>(d->qacc, nv);
    const ff::VectorX passive_mj = Eigen::Map<const ff::VectorX>(d->qfrc_passive, nv);

    const ff::MatrixX M_ff = fb::toMujocoMassMatrix(model, s.q, ff::crba(model, data, s.q));
    const ff::VectorX tau_total = s.tau + passive;
    const ff::VectorX qacc_ff =
        fb::toMujocoAcceleration(model, s.q, s.v, ff::aba(model, data, s.q, s.v, tau_total));

    // Inverse: τ for a given q̈; MuJoCo's qfrc_inverse has its passive forces taken out.
    Eigen::Map<ff::VectorX>(d->qacc, nv) = fb::toMujocoAcceleration(model, s.q, s.v, s.a);
    mj_inverse(m.get(), d.get());
    const ff::VectorX inv_mj = Eigen::Map<const ff::VectorX>(d->qfrc_inverse, nv);
    const ff::VectorX inv_ff = fb::toMujocoForce(model, s.q, ff::rnea(model, data, s.q, s.v, s.a) - passive);

    int warnings = 0;
    for (int w = 0; w < mjNWARNING; ++w) warnings += d->warning[w].number;
    std::printf("  %-34s nv %3d  M %8.1e  qacc %8.1e  qfrc_inverse %8.1e  qfrc_passive %8.1e%s\n",
                label.c_str(), nv, relativeDifference(M_ff, M_mj), relativeDifference(qacc_ff, qacc_mj),
                relativeDifference(inv_ff, inv_mj), relativeDifference(passive, passive_mj),
                warnings ? "  (MuJoCo warned)" : "");
  } catch (const std::exception& e) {
    std::printf("  %-34s FAILED: %s\n", label.c_str(), e.what());
  }
}

// ---------------------------------------------------------------------------------------------
// Benchmarks

/// One benchmarked tree: the model as built (exact rotors), its armature-only variant when
/// the rotors make a difference, the state, and MuJoCo's twin (of the armature variant).
struct Case {
  std::string key;
  std::string source;
  ff::Model exact;
  std::optional<ff::Model> armature;
  State state;
  fb::MjModelPtr mj;

  [[nodiscard]] const ff::Model& sameAsMujoco() const { return armature ? *armature : exact; }
};

std::deque<Case> g_cases;  // stable addresses: the registered lambdas point into it

void setJointCounter(benchmark::State& st, int joints) {
  // Inverted iteration-invariant rate: seconds per call per joint (shown with an n suffix).
  st.counters["ns_per_joint"] =
      benchmark::Counter(joints, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class Fn>
void registerOne(const std::string& name, int joints, Fn fn) {
  benchmark::RegisterBenchmark(name.c_str(), [joints, fn](benchmark::State& st) {
    fn(st);
    setJointCounter(st, joints);
  })->Unit(benchmark::kNanosecond);
}

void registerFreefloat(const std::string& prefix, const ff::Model& model, const State& s, bool with_ne0) {
  const ff::Model* m = &model;
  const State* x = &s;
  registerOne(prefix + "/aba", model.njoints(), [m, x](benchmark::State& st) {
    ff::Data data(*m);
    for (auto _ : st) {
      benchmark::DoNotOptimize(ff::aba(*m, data, x->q, x->v, x->tau).data());
      benchmark::ClobberMemory();
    }
  });
  registerOne(prefix + "/crba", model.njoints(), [m, x](benchmark::State& st) {
    ff::Data data(*m);
    for (auto _ : st) {
      benchmark::DoNotOptimize(ff::crba(*m, data, x->q).data());
      benchmark::ClobberMemory();
    }
  });
  registerOne(prefix + "/rnea", model.njoints(), [m, x](benchmark::State& st) {
    ff::Data data(*m);
    for (auto _ : st) {
      benchmark::DoNotOptimize(ff::rnea(*m, data, x->q, x->v, x->a).data());
      benchmark::ClobberMemory();
    }
  });
  if (!with_ne0) return;
  registerOne(prefix + "/massMatrixByNe0Columns", model.njoints(), [m, x](benchmark::State& st) {
    ff::Data data(*m);
    for (auto _ : st) {
      benchmark::DoNotOptimize(ff::massMatrixByNe0Columns(*m, data, x->q).data());
      benchmark::ClobberMemory();
    }
  });
}

/// mjData at the case's state: qpos, qvel, qfrc_applied = τ, qacc = a (converted).
fb::MjDataPtr mujocoData(const Case& c) {
  fb::MjDataPtr d(mj_makeData(c.mj.get()));
  const ff::Model& model = c.sameAsMujoco();
  const State& s = c.state;
  fb::setMujocoState(model, s.q, s.v, c.mj.get(), d.get());
  Eigen::Map<ff::VectorX>(d->qfrc_applied, model.nv()) = fb::toMujocoForce(model, s.q, s.tau);
  Eigen::Map<ff::VectorX>(d->qacc, model.nv()) = fb::toMujocoAcceleration(model, s.q, s.v, s.a);
  return d;
}

void registerMujoco(const std::string& prefix, const Case& c, bool with_from_q) {
  const Case* cp = &c;
  const int joints = c.exact.njoints();
  registerOne(prefix + "/mj_forward", joints, [cp](benchmark::State& st) {
    const fb::MjDataPtr d = mujocoData(*cp);
    for (auto _ : st) {
      mj_forward(cp->mj.get(), d.get());
      benchmark::DoNotOptimize(d->qacc);
      benchmark::ClobberMemory();
    }
  });
  // The mass-matrix stage only: kinematics, com frames and cdof are made once outside,
  // as mj_crb needs them; each call then redoes the composite inertias and the dense copy.
  registerOne(prefix + "/mj_crb_fullM", joints, [cp](benchmark::State& st) {
    const mjModel* m = cp->mj.get();
    const fb::MjDataPtr d = mujocoData(*cp);
    mj_fwdPosition(m, d.get());
    std::vector<mjtNum> M(static_cast<std::size_t>(m->nv * m->nv));
    for (auto _ : st) {
      mj_crb(m, d.get());
      mj_fullM(m, M.data(), d->qM);
      benchmark::DoNotOptimize(M.data());
      benchmark::ClobberMemory();
    }
  });
  if (with_from_q) {
    // Like-for-like with freefloat's crba, which starts from q: add the two stages it needs.
    registerOne(prefix + "/mj_kin_com_crb_fullM", joints, [cp](benchmark::State& st) {
      const mjModel* m = cp->mj.get();
      const fb::MjDataPtr d = mujocoData(*cp);
      std::vector<mjtNum> M(static_cast<std::size_t>(m->nv * m->nv));
      for (auto _ : st) {
        mj_kinematics(m, d.get());
        mj_comPos(m, d.get());
        mj_crb(m, d.get());
        mj_fullM(m, M.data(), d->qM);
        benchmark::DoNotOptimize(M.data());
        benchmark::ClobberMemory();
      }
    });
  }
  registerOne(prefix + "/mj_inverse", joints, [cp](benchmark::State& st) {
    const fb::MjDataPtr d = mujocoData(*cp);
    for (auto _ : st) {
      mj_inverse(cp->mj.get(), d.get());
      benchmark::DoNotOptimize(d->qfrc_inverse);
      benchmark::ClobberMemory();
    }
  });
}

Case& addCase(std::string key, std::string source, ff::Model model, unsigned seed) {
  g_cases.push_back(Case{std::move(key), std::move(source), std::move(model), std::nullopt, {}, nullptr});
  Case& c = g_cases.back();
  if (c.exact.hasRotors()) c.armature = fb::rotorsAsArmature(c.exact);
  c.state = randomState(c.exact, seed);
  try {
    c.mj = fb::mujocoTwin(c.sameAsMujoco());
  } catch (const std::exception& e) {
    // MuJoCo 2.2.2's tinyxml2 refuses element nesting deeper than 100: long chains.
    std::string why = e.what();
    std::replace(why.begin(), why.end(), '\n', ' ');
    c.source += "; no MuJoCo twin: " + why;
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
// Results

/// The console reporter, showing medians and CVs only, that also keeps every median (CPU time,
/// ns) for the ratio tables. With a single repetition the one run stands for the median.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  using benchmark::ConsoleReporter::ConsoleReporter;

  void ReportRuns(const std::vector<Run>& runs) override {
    std::vector<Run> shown;
    for (const Run& r : runs) {
      const std::string& name = r.run_name.function_name;
      if (r.error_occurred) {
        shown.push_back(r);
      } else if (r.run_type == Run::RT_Iteration) {
        single_[name] = nanoseconds(r);
        shown.push_back(r);
      } else if (r.aggregate_name == "median") {
        median_[name] = nanoseconds(r);
        shown.push_back(r);
      } else if (r.aggregate_name == "cv") {
        cv_[name] = r.cpu_accumulated_time;  // a fraction (kPercentage): not per iteration
        shown.push_back(r);
      }
    }
    if (!shown.empty()) benchmark::ConsoleReporter::ReportRuns(shown);
  }

  [[nodiscard]] std::optional<double> median(const std::string& name) const {
    if (auto it = median_.find(name); it != median_.end()) return it->second;
    if (auto it = single_.find(name); it != single_.end()) return it->second;
    return std::nullopt;
  }
  [[nodiscard]] const std::map<std::string, double>& cvs() const { return cv_; }

 private:
  static double nanoseconds(const Run& r) {
    return r.GetAdjustedCPUTime() * 1e9 / benchmark::GetTimeUnitMultiplier(r.time_unit);
  }
  std::map<std::string, double> median_, single_, cv_;
};

std::string cell(std::optional<double> x, const char* fmt = "%10.0f") {
  if (!x) return "       n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, *x);
  return buf;
}

std::optional<double> ratio(std::optional<double> a, std::optional<double> b) {
  if (!a || !b || *b <= 0.0) return std::nullopt;
  return *a / *b;
}

struct Target {
  const char* key;
  const char* op;
  double max_ratio;
};
// Pinocchio's best (clang) against mj_forward / mj_crb+fullM / mj_inverse (docs/benchmarks.md, peer timings).
constexpr Target kTargets[] = {{"spatial19", "aba", 0.52},
                               {"spatial19", "crba", 0.39},
                               {"spatial19", "rnea", 0.22},
                               {"spatial12_free", "aba", 0.60}};

void printRatios(const MedianReporter& rep, int repetitions) {
  std::printf("\n== freefloat / MuJoCo, medians of %d repetition(s), CPU time per call (ns) ==\n",
              repetitions);
  std::printf(
      "'armature' = rotors folded into armature, MuJoCo's physics; 'exact' = freefloat's rotor model.\n");
  std::printf("%-15s %-28s %10s %10s %10s %8s %8s  %s\n", "model", "freefloat / MuJoCo", "ff exact",
              "ff armat.", "MuJoCo", "exact", "armat.", "target (armature)");
  struct Op {
    const char* ff;
    const char* mj;
  };
  const Op ops[] = {{"aba", "mj_forward"},
                    {"crba", "mj_crb_fullM"},
                    {"crba", "mj_kin_com_crb_fullM"},
                    {"rnea", "mj_inverse"}};
  for (const Case& c : g_cases) {
    if (c.key.rfind("chain", 0) == 0) continue;
    for (const Op& op : ops) {
      const auto exact = rep.median(c.key + "/freefloat/" + op.ff);
      const auto arm = c.armature ? rep.median(c.key + "/freefloat_armature/" + op.ff) : exact;
      const auto mj = rep.median(c.key + "/mujoco/" + op.mj);
      if (!exact && !mj) continue;
      std::string target;
      for (const Target& t : kTargets) {
        if (c.key == t.key && std::strcmp(op.ff, t.op) == 0) {
          const auto r = ratio(arm, mj);
          char buf[64];
          std::snprintf(buf, sizeof buf, "<= %.2f %s", t.max_ratio,
                        !r                  ? "n/a"
                        : *r <= t.max_ratio ? "met"
                                            : "MISSED");
          target = buf;
        }
      }
      const std::string label = std::string(op.ff) + " / " + op.mj;
      std::printf("%-15s %-28s %s %s %s %s %s  %s\n", c.key.c_str(), label.c_str(), cell(exact).c_str(),
                  cell(arm).c_str(), cell(mj).c_str(), cell(ratio(exact, mj), "%8.3f").c_str(),
                  cell(ratio(arm, mj), "%8.3f").c_str(), target.c_str());
    }
  }

  std::printf(
      "The crba target was set against the peers' 'mj_crb + mj_fullM' (2781 ns on spatial19), which matches\n"
      "mj_kin_com_crb_fullM here (from q, as freefloat's crba); mj_crb_fullM starts from ready "
      "kinematics.\n");

  std::printf("\n== random chains (revolute, no rotors): medians, ns per call and per joint ==\n");
  std::printf("%6s %10s %8s %10s %8s %10s %8s %10s %10s %10s %8s %8s %8s\n", "joints", "aba", "/joint",
              "crba", "/joint", "rnea", "/joint", "mj_fwd", "mj_crbM", "mj_inv", "aba/fwd", "crba/M",
              "rnea/inv");
  std::map<int, double> aba_per_joint;
  for (const Case& c : g_cases) {
    if (c.key.rfind("chain", 0) != 0) continue;
    const int n = c.exact.njoints();
    const auto per = [n](std::optional<double> t) {
      return t ? std::optional<double>(*t / n) : std::nullopt;
    };
    const auto aba = rep.median(c.key + "/freefloat/aba"), crba = rep.median(c.key + "/freefloat/crba"),
               rnea = rep.median(c.key + "/freefloat/rnea"), fwd = rep.median(c.key + "/mujoco/mj_forward"),
               crbM = rep.median(c.key + "/mujoco/mj_crb_fullM"),
               inv = rep.median(c.key + "/mujoco/mj_inverse");
    if (!aba && !crba && !rnea && !fwd) continue;  // filtered out
    if (aba) aba_per_joint[n] = *aba / n;
    std::printf("%6d %s %s %s %s %s %s %s %s %s %s %s %s\n", n, cell(aba).c_str(),
                cell(per(aba), "%8.1f").c_str(), cell(crba).c_str(), cell(per(crba), "%8.1f").c_str(),
                cell(rnea).c_str(), cell(per(rnea), "%8.1f").c_str(), cell(fwd).c_str(), cell(crbM).c_str(),
                cell(inv).c_str(), cell(ratio(aba, fwd), "%8.3f").c_str(),
                cell(ratio(crba, crbM), "%8.3f").c_str(), cell(ratio(rnea, inv), "%8.3f").c_str());
  }
  if (aba_per_joint.count(10) && aba_per_joint.count(200)) {
    const double r = aba_per_joint[200] / aba_per_joint[10];
    std::printf(
        "ABA ns/joint: %.1f at 10 joints, %.1f at 200 joints, ratio 200/10 = %.3f (flat within 25%%: %s)\n",
        aba_per_joint[10], aba_per_joint[200], r, std::abs(r - 1.0) <= 0.25 ? "yes" : "NO");
  }

  if (!rep.cvs().empty()) {
    const auto worst = std::max_element(rep.cvs().begin(), rep.cvs().end(),
                                        [](const auto& a, const auto& b) { return a.second < b.second; });
    std::vector<double> all;
    for (const auto& [name, cv] : rep.cvs()) all.push_back(cv);
    std::sort(all.begin(), all.end());
    std::printf("\nNoise: coefficient of variation over repetitions, median %.1f%%, worst %.1f%% (%s)\n",
                100.0 * all[all.size() / 2], 100.0 * worst->second, worst->first.c_str());
  }
}

int repetitionsFromArgs(const std::vector<char*>& args) {
  int reps = 1;
  for (const char* a : args)
    if (std::strncmp(a, "--benchmark_repetitions=", 24) == 0)
      reps = static_cast<int>(std::strtol(a + 24, nullptr, 10));
  return reps;
}

}  // namespace

int main(int argc, char** argv) {
  // Defaults first, so that the same flags given on the command line win.
  std::vector<char*> args{argv[0]};
  // Many short repetitions, shuffled across all benchmarks: this machine kind switches between
  // a fast and a slow state every few tens of seconds, and each median should see both alike.
  static char reps[] = "--benchmark_repetitions=10";
  static char min_time[] = "--benchmark_min_time=0.2";
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  static char aggregates[] = "--benchmark_display_aggregates_only=true";
  args.insert(args.end(), {reps, min_time, interleave, aggregates});
  bool cross_check_only = false;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--cross_check_only") == 0)
      cross_check_only = true;
    else
      args.push_back(argv[k]);
  }
  const int repetitions = repetitionsFromArgs(args);  // before Initialize strips the flags
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;

  std::printf("freefloat_bench: MuJoCo %s, freefloat from %s\n", mj_versionString(), FREEFLOAT_SOURCE_DIR);
  mju_user_warning = [](const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); };

  // The benchmark models, and where each came from.
  fb::LoadedModel spatial = fb::spatialTestbed(), sr_free = fb::spaceRobotSpatial(),
                  planar = fb::planarTestbed();
  addCase("spatial19", spatial.source, std::move(spatial.model), 19);
  addCase("spatial12_free", sr_free.source, std::move(sr_free.model), 12);
  addCase("planar11", planar.source, std::move(planar.model), 11);
  for (const int joints : {5, 10, 20, 50, 100, 200})
    addCase("chain" + std::to_string(joints), "randomChain(" + std::to_string(joints) + ")",
            ff::randomChain(joints), static_cast<unsigned>(joints));
  std::printf("Models:\n");
  for (const Case& c : g_cases)
    std::printf("  %-15s nq %3d nv %3d rotors %-3s  %s\n", c.key.c_str(), c.exact.nq(), c.exact.nv(),
                c.exact.hasRotors() ? "yes" : "no", c.source.c_str());

  std::printf(
      "\nCross-check, max|freefloat - MuJoCo| / max|MuJoCo| at a pseudo-random state (armature-only "
      "models):\n");
  for (const Case& c : g_cases)
    if (c.mj) crossCheck(c.key, c.sameAsMujoco());
  fb::LoadedModel sr_planar = fb::spaceRobotPlanar();
  crossCheck("space_robot_planar (planar root)", fb::rotorsAsArmature(sr_planar.model));
  crossCheck("randomTree (all joint kinds)", fb::rotorsAsArmature(ff::randomTree({})));
  std::printf("\n");
  std::fflush(stdout);
  if (cross_check_only) return 0;

  for (const Case& c : g_cases) {
    const bool main_model = c.key.rfind("chain", 0) != 0;
    registerFreefloat(c.key + "/freefloat", c.exact, c.state, main_model);
    if (c.armature) registerFreefloat(c.key + "/freefloat_armature", *c.armature, c.state, false);
    if (c.mj) registerMujoco(c.key + "/mujoco", c, main_model);
  }

  MedianReporter reporter(isatty(STDOUT_FILENO) ? benchmark::ConsoleReporter::OO_Defaults
                                                : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printRatios(reporter, repetitions);
  benchmark::Shutdown();
  return 0;
}
