#include "freefloat/control/controller.hpp"

#include <algorithm>
#include <stdexcept>

namespace freefloat {

namespace {

int indexOf(const std::vector<std::string>& names, const std::string& name, const char* what) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument(std::string("no ") + what + " '" + name +
                                "' (the plant has: " + (known.empty() ? "none" : known) + ")");
  }
  return static_cast<int>(it - names.begin());
}

}  // namespace

int ControlContext::input(const std::string& name) const { return indexOf(inputs, name, "input"); }

int ControlContext::encoder(const std::string& joint) const { return indexOf(encoders, joint, "encoder on"); }

}  // namespace freefloat
