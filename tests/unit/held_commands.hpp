#pragma once
// Module commands in the lane layout that BatchSimulator holds them in (LaneCommands): value v
// of module i for lane l at [i * kLanes + l], for the tests that call
// SplitStepper::advance_together directly.
#include "modopt/plant.hpp"
#include "split_stepper.hpp"

#include <vector>

namespace modopt::test {

class HeldCommands {
 public:
  // Every value `leftover` until a lane holds commands (the lanes without a stepper).
  HeldCommands(int modules, double leftover = 0.0) {
    for (auto& v : values_) v.assign(modules * simulation::kernels::kLanes, leftover);
  }
  std::vector<double>& values(int v) { return values_[v]; }
  void hold(int lane, const std::vector<ModuleCommand>& commands) {
    for (std::size_t i = 0; i < commands.size(); ++i) {
      const ModuleCommand& c = commands[i];
      const double values[5] = {c.fy(), c.fz(), c.roll(), c.sin_roll(), c.cos_roll()};
      for (int v = 0; v < 5; ++v) values_[v][i * simulation::kernels::kLanes + lane] = values[v];
    }
  }
  simulation::SplitStepper::LaneCommandArrays arrays() const {
    return {values_[0].data(), values_[1].data(), values_[2].data(), values_[3].data(), values_[4].data()};
  }

 private:
  std::vector<double> values_[5];  // fy, fz, roll, sin_roll, cos_roll
};

}  // namespace modopt::test
