#pragma once
// The controllers of one control loop, ticked in the one order the run loop and the control
// station share: those that replace their inputs' commands first, then the additive ones
// (Controller::additive), each group in the order added.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "freefloat/control/controller.hpp"

namespace freefloat {

class ControllerSet {
 public:
  ControllerSet() = default;
  /// `inputs`: the loop's input names, u order (what an error names).
  explicit ControllerSet(std::vector<std::string> inputs) : inputs_(std::move(inputs)) {}

  /// Throws std::invalid_argument for an output that is not an input, or for an input that two
  /// controllers that are not additive command.
  void add(std::unique_ptr<Controller> controller);
  void reset();

  /// One tick: every controller reads `m`; its commands replace, or add to, the values in
  /// `inputs` (u order: what the inputs get otherwise, their excitation). No allocation. What a
  /// controller throws passes through.
  void update(const Measurement& m, std::span<double> inputs);

  [[nodiscard]] int size() const { return static_cast<int>(controllers_.size()); }
  [[nodiscard]] bool empty() const { return controllers_.empty(); }
  [[nodiscard]] const Controller& operator[](int k) const { return *controllers_[k]; }
  /// Whether some controller commands input k.
  [[nodiscard]] bool commands(int input) const;

 private:
  std::vector<std::string> inputs_;
  std::vector<std::unique_ptr<Controller>> controllers_;
  std::vector<double> command_;  // the largest controller's outputs: update() never allocates
};

}  // namespace freefloat
