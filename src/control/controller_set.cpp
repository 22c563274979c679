#include "freefloat/control/controller_set.hpp"

#include <algorithm>
#include <stdexcept>

namespace freefloat {

void ControllerSet::add(std::unique_ptr<Controller> controller) {
  const int n = static_cast<int>(inputs_.size());
  for (int out : controller->outputs()) {
    if (out < 0 || out >= n) throw std::invalid_argument("run: a controller output is not an input");
    if (!controller->additive())
      for (const auto& other : controllers_)
        if (!other->additive())
          for (int taken : other->outputs())
            if (taken == out)
              throw std::invalid_argument("run: two controllers command input " + inputs_[out]);
  }
  command_.resize(std::max(command_.size(), controller->outputs().size()));
  controllers_.push_back(std::move(controller));
}

void ControllerSet::reset() {
  for (const auto& c : controllers_) c->reset();
}

bool ControllerSet::commands(int input) const {
  return std::any_of(controllers_.begin(), controllers_.end(), [&](const auto& c) {
    const std::span<const int> out = c->outputs();
    return std::find(out.begin(), out.end(), input) != out.end();
  });
}

void ControllerSet::update(const Measurement& m, std::span<double> inputs) {
  for (const bool additive : {false, true})
    for (const auto& c : controllers_) {
      if (c->additive() != additive) continue;
      const std::span<const int> out = c->outputs();
      const std::span<double> command(command_.data(), out.size());
      c->update(m, command);
      for (std::size_t k = 0; k < out.size(); ++k)
        inputs[out[k]] = additive ? inputs[out[k]] + command[k] : command[k];
    }
}

}  // namespace freefloat
