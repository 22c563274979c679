#pragma once
// The WARNING lines of a campaign's report: a run that crossed a limit (a joint on its end
// stop, the sensor past its overload, a drive held at its rail) completed, but it is not a
// valid emulation from the time the message names; the report says so for every such run.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "text_file.hpp"

namespace freefloat::experiment_detail {

/// One set's warnings ("RUN: message", as SetOutcome::warnings holds them).
struct SetWarnings {
  int number = 0;
  std::string name;
  const std::vector<std::string>* warnings = nullptr;
};

/// "WARNING: set N (name), RUN: at t = ... s: SIGNAL = ... is past its LIMIT ...", a line each.
inline void writeWarnings(TextFile& md, const std::vector<SetWarnings>& sets) {
  for (const SetWarnings& s : sets)
    for (const std::string& w : *s.warnings)
      md << "\nWARNING: set " << s.number << " (" << s.name << "), " << w << "\n";
}

/// The same for summary.json: [{"set": N, "name": ..., "message": ...}].
inline nlohmann::ordered_json warningsJson(const std::vector<SetWarnings>& sets) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const SetWarnings& s : sets)
    for (const std::string& w : *s.warnings)
      out.push_back({{"set", s.number}, {"name", s.name}, {"message", w}});
  return out;
}

}  // namespace freefloat::experiment_detail
