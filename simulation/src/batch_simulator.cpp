#include "modopt/simulation/batch_simulator.hpp"

#include "closed_loop_run.hpp"
#include "control_grid.hpp"

namespace modopt::simulation {

BatchSimulator::BatchSimulator(const Structure& s, const Trajectory& trajectory, const Options& options)
    : s_(s), trajectory_(trajectory), options_(options) {
  options_.validate();
  control_steps_for(trajectory.duration_s(), options_.control_rate_hz);
  together_ =
      options_.integrator.scheme == Scheme::split && kernels::default_simd_level() != kernels::SimdLevel::scalar;
  for (int l = 0; l < lanes(); ++l) lanes_.push_back(std::make_unique<ClosedLoopRun>(s, trajectory, options_));
}

BatchSimulator::~BatchSimulator() = default;

int BatchSimulator::lanes() { return kernels::kLanes; }

std::vector<Result> BatchSimulator::run(const std::vector<Config>& ks, double effort_bound,
                                        std::vector<std::vector<double>>* effort_curves) {
  const std::size_t count = ks.size();
  std::vector<Result> results(count);
  if (effort_curves) effort_curves->assign(count, {});
  // Per lane: the index of its configuration, or count when it has none.
  std::vector<std::size_t> item(lanes_.size(), count);
  std::size_t next = 0;
  std::vector<ClosedLoopRun*> holding;
  std::vector<SplitStepper*> steppers;
  std::vector<double*> states, quadratures;
  for (;;) {
    // Every lane at a control update of a run, or idle once the configurations are taken.
    holding.clear();
    for (std::size_t l = 0; l < lanes_.size(); ++l) {
      ClosedLoopRun& lane = *lanes_[l];
      for (;;) {
        if (item[l] == count) {
          if (next == count) break;
          item[l] = next++;
          lane.start(ks[item[l]], effort_bound, nullptr, effort_curves ? &(*effort_curves)[item[l]] : nullptr);
        }
        if (lane.update()) {
          holding.push_back(&lane);
          break;
        }
        results[item[l]] = lane.result();
        item[l] = count;
      }
    }
    if (holding.empty()) return results;
    for (ClosedLoopRun* lane : holding) lane->begin_hold();
    // A lone lane sweeps its own nodes as the kernel's lanes: one kernel call per period, not
    // one per node with the other lanes idle (which doubled the CPU of batches of one).
    if (together_ && holding.size() > 1) {
      const int used = static_cast<int>(holding.size());
      steppers.clear(), states.clear(), quadratures.clear();
      for (ClosedLoopRun* lane : holding)
        steppers.push_back(lane->split()), states.push_back(lane->state()), quadratures.push_back(lane->quadratures());
      bool taken[kernels::kLanes];
      SplitStepper::advance_together(steppers.data(), used, states.data(), quadratures.data(), taken);
      for (int l = 0; l < used; ++l) holding[l]->end_hold(taken[l]);
    } else {
      for (ClosedLoopRun* lane : holding) lane->sweep_nodes(), lane->end_hold();
    }
    for (std::size_t l = 0; l < lanes_.size(); ++l)
      if (item[l] != count && lanes_[l]->finished()) results[item[l]] = lanes_[l]->result(), item[l] = count;
  }
}

}  // namespace modopt::simulation
