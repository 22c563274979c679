// The Monte Carlo file (docs/montecarlo.md): the campaign it varies, how many runs, which sets
// and emulations, and the distributions of the drawn keys.
#include <algorithm>
#include <fstream>
#include <sstream>

#include "campaign_file.hpp"
#include "freefloat/experiment/monte_carlo.hpp"
#include "freefloat/io/config_reader.hpp"

namespace freefloat {

namespace {

// "a.b.c[2]" as map keys and an index.
DrawnKey parseKey(const ConfigReader& r) {
  DrawnKey k{.path = r.string(), .keys = {}, .index = {}};
  std::string path = k.path;
  if (const auto open = path.find('['); open != std::string::npos) {
    const auto close = path.find(']', open);
    const std::string digits = close == std::string::npos ? "" : path.substr(open + 1, close - open - 1);
    if (close != path.size() - 1 || digits.empty() ||
        !std::all_of(digits.begin(), digits.end(), [](char ch) { return ch >= '0' && ch <= '9'; }) ||
        digits.size() > 6)
      throw r.error("has a malformed index", "KEY.PATH or KEY.PATH[i], i a list element from 0");
    k.index = std::stoul(digits);
    path.resize(open);
  }
  std::stringstream s(path);
  for (std::string part; std::getline(s, part, '.');) {
    if (part.empty()) throw r.error("has an empty key", "KEY.PATH or KEY.PATH[i]");
    k.keys.push_back(part);
  }
  if (k.keys.empty()) throw r.error("is empty", "KEY.PATH or KEY.PATH[i]");
  return k;
}

// The drawn key's node in the campaign: it must hold a number (its nominal value) already, so
// that a typo is an error here and not a new key the campaign ignores or rejects later.
void checkKey(const ConfigNode& root, const DrawnKey& k, const ConfigReader& r, const std::string& campaign) {
  const ConfigNode* node = &root;
  for (const std::string& key : k.keys) {
    node = node->isMap() ? node->find(key) : nullptr;
    if (node == nullptr || node->kind == ConfigNode::Kind::Null)
      throw r.error("is not a key of the campaign (" + campaign + ")",
                    "a key with a nominal value in the campaign file or under `overrides`");
  }
  if (k.index) {
    if (node->kind != ConfigNode::Kind::Sequence || *k.index >= node->items.size())
      throw r.error("indexes past the list's end, or not a list, in the campaign",
                    "an element of a list of the campaign file or of `overrides`");
    node = &node->items[*k.index];
  }
  if (!node->isScalar())
    throw r.error("is not a number in the campaign", "a key holding one number (or KEY[i] of a list)");
  static_cast<void>(ConfigReader(*node, k.path).number());  // the nominal value reads as a number
}

Distribution readDistribution(const ConfigReader& v) {
  Distribution d;
  int kinds = 0;
  if (auto n = v.optional("normal")) {
    n->expectKeys({"mean", "std"});
    d = {.kind = Distribution::Kind::Normal, .a = n->at("mean").number(), .b = n->at("std").positive("")};
    ++kinds;
  }
  if (auto u = v.optional("uniform")) {
    u->expectKeys({"min", "max"});
    d = {.kind = Distribution::Kind::Uniform, .a = u->at("min").number(), .b = u->at("max").number()};
    if (!(d.b > d.a)) throw u->at("max").error("is not above min", "max > min");
    ++kinds;
  }
  if (auto l = v.optional("lognormal")) {
    l->expectKeys({"median", "sigma"});
    d = {.kind = Distribution::Kind::LogNormal,
         .a = l->at("median").positive(""),
         .b = l->at("sigma").positive("(of ln x)")};
    ++kinds;
  }
  if (kinds != 1)
    throw v.error(kinds == 0 ? "has no distribution" : "has more than one distribution",
                  "one of normal: {mean, std}, uniform: {min, max}, lognormal: {median, sigma}");
  if (auto lo = v.optional("min")) d.lower = lo->number();
  if (auto hi = v.optional("max")) d.upper = hi->number();
  if (!(d.upper > d.lower)) throw v.at("max").error("is not above min", "a truncation max > min");
  // Below this the truncation is the distribution: the file should say what it means.
  constexpr double kMinMass = 1e-3;
  if (d.mass() < kMinMass)
    throw v.error("truncates " + d.describe() + " to a probability below 0.1 %",
                  "min and max where the distribution has its mass");
  return d;
}

// What each emulation reports: the campaign's errors, then the fractions of the reference's
// own motion (dimensionless).
template <std::size_t N>
void setValues(MonteCarlo& mc, const std::array<const char*, N>& errors,
               const std::array<const char*, N>& units, std::initializer_list<const char*> fractions) {
  mc.value_keys.assign(errors.begin(), errors.end());
  mc.value_units.assign(units.begin(), units.end());
  mc.errors = N;
  mc.value_keys.insert(mc.value_keys.end(), fractions.begin(), fractions.end());
  mc.value_units.resize(mc.value_keys.size(), "1");
}

std::uint64_t textHash(const std::filesystem::path& file, std::uint64_t h) {
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return mix64(h ^ nameHash(text));
}

}  // namespace

MonteCarlo loadMonteCarlo(const std::filesystem::path& file, std::span<const std::string> overrides) {
  ConfigNode root = loadConfigFile(file);
  for (const std::string& o : overrides) applyOverride(root, o);
  const ConfigReader r(root, "");
  r.expectKeys({"name", "campaign", "overrides", "runs", "seed", "sets", "emulations", "variables"});
  MonteCarlo mc;
  mc.file = file;
  mc.name = r.has("name") ? r.at("name").string() : file.stem().string();
  mc.campaign_file = r.at("campaign").existingFilePath();
  mc.campaign_root = loadConfigFile(mc.campaign_file);
  if (auto o = r.optional("overrides")) {
    if (!o->node().isMap()) throw o->error("is not a map", "campaign keys and values merged over its file");
    mergeConfig(mc.campaign_root, o->node());
  }
  // The campaign's kind, from its file: the spatial one is the one with the FF-TJ law.
  const bool spatial = ConfigReader(mc.campaign_root, "").has("ff_tj");
  mc.kind = spatial ? MonteCarloKind::Spatial : MonteCarloKind::Planar;
  // Interpreted once here, so that a bad campaign is reported before anything runs; the runs
  // interpret their own copies.
  std::vector<ExcitationSet> sets;
  if (spatial) {
    SpatialCampaign nominal = interpretSpatialCampaign(mc.campaign_root, mc.campaign_file);
    mc.duration = nominal.duration;
    sets = std::move(nominal.sets);
    mc.reference = runKey(SpatialRun::Free);
    setValues(mc, kSpatialMetricKeys, kSpatialMetricUnits, {"pos_frac", "euler_frac", "joint_frac"});
  } else {
    PlanarCampaign nominal = interpretPlanarCampaign(mc.campaign_root, mc.campaign_file);
    mc.duration = nominal.duration;
    sets = std::move(nominal.sets);
    mc.reference = runKey(PlanarRun::AT);
    setValues(mc, kMetricKeys, kMetricUnits, {"dr_frac", "dpsi_frac", "dtheta_frac"});
  }
  mc.runs = static_cast<int>(r.at("runs").number(1, 1e7, "runs"));
  if (r.at("runs").number() != mc.runs) throw r.at("runs").error("is not a whole number", "a count >= 1");
  if (auto s = r.optional("seed")) mc.seed = experiment_detail::wholeNumber(*s);

  const int nsets = static_cast<int>(sets.size());
  if (auto s = r.optional("sets")) {
    if (s->node().isScalar() && s->string() == "all") {
      for (const ExcitationSet& set : sets) mc.sets.push_back(set.number);
    } else {
      for (const ConfigReader& item : s->items()) {
        const double n = item.number(1, nsets, "set number");
        if (n != std::floor(n)) throw item.error("is not a whole number", "a set number");
        mc.sets.push_back(static_cast<int>(n));
      }
    }
  }
  if (mc.sets.empty()) throw r.at("sets").error("lists no set", "`all` or a list of set numbers");

  mc.simulations_per_run = 1;
  for (const ConfigReader& item : r.at("emulations").items()) {
    const std::string key = item.string();
    if (spatial ? key != "FF-TJ" && key != "FF-OS" : !planarRun(key))
      throw item.error(
          "is not an emulation of the " + std::string(spatial ? "spatial" : "planar") + " campaign",
          spatial ? "FF-TJ or FF-OS"
                  : "one of HIL-ASR-AT, HIL-ASR-MT, HIL-ASR-MT2, FF-ASR, FF-COM-ASR, FF2-ASR");
    if (std::find(mc.emulations.begin(), mc.emulations.end(), key) != mc.emulations.end())
      throw item.error("is listed twice", "each emulation once");
    mc.emulations.push_back(key);
    mc.simulations_per_run += key.starts_with("HIL") ? 2 : 1;  // a HIL run tracks its model's free run
  }
  if (mc.emulations.empty()) throw r.at("emulations").error("lists none", "at least one emulation");

  std::vector<std::string> paths;
  if (auto vars = r.optional("variables")) {
    for (const std::string& name : vars->keys()) {
      const ConfigReader v = vars->at(name);
      v.expectKeys({"keys", "normal", "uniform", "lognormal", "min", "max", "shared", "whole", "unit"});
      MonteCarloVariable var{.name = name, .keys = {}, .distribution = readDistribution(v)};
      for (const ConfigReader& k : v.at("keys").items()) {
        DrawnKey key = parseKey(k);
        checkKey(mc.campaign_root, key, k, mc.campaign_file.string());
        if (std::find(paths.begin(), paths.end(), key.path) != paths.end())
          throw k.error("is drawn twice", "each key in one variable");
        paths.push_back(key.path);
        var.keys.push_back(std::move(key));
      }
      if (var.keys.empty()) throw v.at("keys").error("lists none", "the campaign keys drawn");
      if (auto s = v.optional("shared")) var.shared = s->choice({"true", "false"}) == "true";
      if (auto w = v.optional("whole")) var.whole = w->choice({"true", "false"}) == "true";
      if (auto u = v.optional("unit")) {
        var.unit = u->string();
        if (var.unit.empty() || var.unit.find_first_of(",[] \"") != std::string::npos)
          throw u->error("is not a unit as a CSV header writes it", "SI, dots for spaces: m, rad, N, kg.m^2");
      }
      mc.variables.push_back(std::move(var));
    }
  }

  std::uint64_t h = textHash(file, nameHash("freefloat montecarlo"));
  h = textHash(mc.campaign_file, h);
  for (const std::string& o : overrides) h = mix64(h ^ nameHash(o));
  mc.fingerprint = h;

  // Every run's campaign must read: the extremes of each distribution are tried on the
  // nominal file now, not found by run 700 of 1000.
  for (const double u : {1e-6, 1.0 - 1e-6}) {
    MonteCarloDraw probe = drawRun(mc, 1);
    std::size_t k = 0;
    for (const MonteCarloVariable& var : mc.variables)
      for (std::size_t j = 0; j < var.keys.size(); ++j, ++k) {
        const double x = var.distribution.quantile(u);
        probe.values[k] = var.whole ? std::round(x) : x;
      }
    try {
      checkRunCampaign(mc, probe);
    } catch (const std::exception& e) {
      throw r.at("variables")
          .error(std::string("make a campaign that does not read at their ") + (u < 0.5 ? "lower" : "upper") +
                     " end: " + e.what(),
                 "distributions whose values the campaign accepts");
    }
  }
  return mc;
}

}  // namespace freefloat
