#include "freefloat/experiment/excitation_sets.hpp"

#include <algorithm>

#include "freefloat/io/excitation_reader.hpp"
#include "freefloat/io/script_reader.hpp"

namespace freefloat {

namespace {

std::string unknownName(const std::string& what, const std::string& name,
                        std::span<const std::string> known) {
  const auto suggestion = didYouMean(name, known);
  return "no " + what + " '" + name + "' on the SR" +
         (suggestion ? " (did you mean '" + *suggestion + "'?)" : "");
}

}  // namespace

std::vector<ExcitationSet> loadExcitationSets(const std::filesystem::path& file,
                                              std::span<const std::string> inputs,
                                              std::span<const std::string> joints, std::uint64_t seed) {
  const ConfigNode root = file.extension() == ".lua" ? generateSets(file, seed) : loadConfigFile(file);
  const ConfigReader top(root, "");
  top.expectKeys({"sets"});
  std::vector<ExcitationSet> sets;
  std::vector<std::string> names;
  for (const ConfigReader& r : top.at("sets").items()) {
    r.expectKeys({"name", "group", "omega", "inputs", "targets"});
    ExcitationSet s;
    s.number = static_cast<int>(sets.size()) + 1;
    s.name = r.at("name").string();
    if (std::find(names.begin(), names.end(), s.name) != names.end())
      throw r.at("name").error("repeats set name '" + s.name + "'", "a name of its own");
    names.push_back(s.name);
    if (auto g = r.optional("group")) s.group = g->string();
    if (auto w = r.optional("omega")) s.omega = w->nonNegative("rad/s");
    if (auto in = r.optional("inputs")) {
      for (const std::string& name : in->keys()) {
        const ConfigReader e = in->at(name);
        if (std::find(inputs.begin(), inputs.end(), name) == inputs.end())
          throw e.error(unknownName("input", name, inputs));
        s.inputs.push_back({name, readExcitation(e)});
      }
    }
    if (auto t = r.optional("targets")) {
      for (const std::string& joint : t->keys()) {
        const ConfigReader e = t->at(joint);
        if (std::find(joints.begin(), joints.end(), joint) == joints.end())
          throw e.error(unknownName("driven joint", joint, joints));
        const auto excited = std::find_if(s.inputs.begin(), s.inputs.end(),
                                          [&](const InputExcitation& x) { return x.input == "V:" + joint; });
        if (excited != s.inputs.end())
          throw e.error("targets joint '" + joint + "', whose input V:" + joint + " the set also excites",
                        "either a target or an excitation per joint");
        s.targets.push_back({joint, e.number()});
      }
    }
    if (s.inputs.empty() && s.targets.empty())
      throw r.error("excites nothing", "`inputs` or `targets` with at least one entry");
    sets.push_back(std::move(s));
  }
  if (sets.empty()) throw top.at("sets").error("is empty", "at least one set");
  return sets;
}

}  // namespace freefloat
