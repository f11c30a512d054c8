#include "modopt/simulation/batch_simulator.hpp"

#include "closed_loop_run.hpp"
#include "control_grid.hpp"
#include "lane_allocation.hpp"
#include "lane_commands.hpp"
#include "lane_controller.hpp"

#include <algorithm>

namespace modopt::simulation {

BatchSimulator::BatchSimulator(const Structure& s, const Trajectory& trajectory, const Options& options)
    : s_(s), trajectory_(trajectory), options_(options) {
  options_.validate();
  control_steps_for(trajectory.duration_s(), options_.control_rate_hz);
  together_ =
      options_.integrator.scheme == Scheme::split && kernels::default_simd_level() != kernels::SimdLevel::scalar;
  for (int l = 0; l < lanes(); ++l) lanes_.push_back(std::make_unique<ClosedLoopRun>(s, trajectory, options_));
  // The allocations together when the backend has a fast path (active-set without dock limits)
  // and no one times them per run.
  if (together_ && !options_.time_phases && lanes_[0]->allocator().interior_path())
    allocation_ = std::make_unique<LaneAllocation>(s.size(), kernels::default_simd_level());
  if (together_) controller_ = std::make_unique<LaneController>(s, options_.gains, kernels::default_simd_level());
  if (together_)
    commands_ = std::make_unique<LaneCommands>(s.size(), s.params().roll_limit_rad, kernels::default_simd_level());
}

BatchSimulator::~BatchSimulator() = default;

int BatchSimulator::lanes() { return kernels::kLanes; }

std::vector<Result> BatchSimulator::run(const std::vector<Config>& ks, double effort_bound,
                                        std::vector<std::vector<double>>* effort_curves) {
  std::vector<Result> results(ks.size());
  if (effort_curves) effort_curves->assign(ks.size(), {});
  std::size_t next = 0;
  run_stream(
      [&](Item& item) {
        if (next == ks.size()) return false;
        item.id = next, item.config = ks[next++], item.effort_bound = effort_bound;
        return true;
      },
      [&](std::uint64_t id, const Result& r, std::vector<double>& curve) {
        results[id] = r;
        if (effort_curves) (*effort_curves)[id] = std::move(curve);
      },
      effort_curves != nullptr);
  return results;
}

void BatchSimulator::run_stream(const Take& take, const Done& done, bool effort_curves) {
  // Per lane: whether it runs a configuration, and the caller's id of it.
  bool busy[kernels::kLanes] = {};
  std::uint64_t id[kernels::kLanes] = {};
  Item item;
  curves_.resize(lanes_.size());
  auto conclude = [&](int l) {
    busy[l] = false;
    done(id[l], lanes_[l]->result(), curves_[l]);
  };
  std::vector<int> pending, restarting, controlled, asking, commanded, ready;
  std::vector<ClosedLoopRun*> runs, holding;
  for (auto& lane : lanes_) runs.push_back(lane.get());
  std::vector<SplitStepper*> steppers;
  std::vector<double*> states, quadratures;
  for (;;) {
    // Every lane at a control update of a run, or idle while take gives none. A lane whose run
    // ends at an update takes the next configuration and updates again.
    pending.clear(), ready.clear();
    for (int l = 0; l < kernels::kLanes; ++l) pending.push_back(l);
    while (!pending.empty()) {
      asking.clear(), controlled.clear();
      for (int l : pending) {
        ClosedLoopRun& lane = *lanes_[l];
        for (;;) {
          // A run's first update is the lane's own: one that ends there (an infeasible hover)
          // takes the next configuration at once, before the lanes after it, which keeps the
          // lanes fuller.
          bool first = false;
          if (!busy[l]) {
            if (!take(item)) break;
            busy[l] = true, id[l] = item.id;
            curves_[l].clear();
            lane.start(item.config, item.effort_bound, nullptr, effort_curves ? &curves_[l] : nullptr);
            if (allocation_) allocation_->load(l, lane.allocator().interior_path());
            if (controller_) controller_->set_loaded(l, false);
            first = true;
          }
          if (first ? lane.update() : controller_ ? lane.begin_update() : lane.update_to_allocation()) {
            (first ? ready : controller_ ? controlled : asking).push_back(l);
            if (first && commands_) commands_->hold(l, lane.commands());
            break;
          }
          conclude(l);
        }
      }
      // A lane whose run diverges at the controller's tracking check takes the next
      // configuration in the next round.
      restarting.clear();
      if (controller_ && !controlled.empty()) {
        bool going_on[kernels::kLanes];
        controller_->update(runs.data(), controlled, going_on);
        for (int l : controlled) {
          if (going_on[l]) {
            asking.push_back(l);
            continue;
          }
          conclude(l);
          restarting.push_back(l);
        }
      }
      if (allocation_) allocation_->allocate(runs.data(), asking);
      else
        for (int l : asking) lanes_[l]->allocate();
      commanded.clear();
      if (commands_) {
        for (int l : asking)
          if (lanes_[l]->allocation().status == Outcome::completed) commanded.push_back(l);
        commands_->set(runs.data(), commanded, allocation_.get());
        for (int l : commanded)
          if (lanes_[l]->reads_commands()) commands_->write_back(l, lanes_[l]->commands());
      }
      pending.swap(restarting);
      for (int l : asking) {
        const bool has_commands = commands_ && lanes_[l]->allocation().status == Outcome::completed;
        if (has_commands ? lanes_[l]->update_from_commands() : lanes_[l]->update_from_allocation()) {
          ready.push_back(l);
          continue;
        }
        conclude(l);
        pending.push_back(l);
      }
    }
    std::sort(ready.begin(), ready.end());
    holding.clear();
    for (int l : ready) holding.push_back(runs[l]);
    if (holding.empty()) return;
    // A lone lane sweeps its own nodes as the kernel's lanes: one kernel call per period, not
    // one per node with the other lanes idle (which doubled the CPU of batches of one).
    // The lanes' commands stay in LaneCommands unless the scalar path reads them: a lone lane's
    // period, or one the split scheme declines.
    const bool together = together_ && holding.size() > 1;
    if (commands_ && !together)
      for (int l : ready) commands_->write_back(l, lanes_[l]->commands());
    // A lone lane advances its run's state itself: from the lanes, where the last period left it.
    const SplitStepper::LaneStates lane_states = controller_ ? controller_->lane_states() : SplitStepper::LaneStates{};
    if (controller_ && !together)
      for (int l : ready)
        if (lane_states.loaded[l]) lane_states.write_state(l, s_.size(), lanes_[l]->state());
    for (ClosedLoopRun* lane : holding) lane->begin_hold(together);
    if (together) {
      const int used = static_cast<int>(holding.size());
      steppers.clear(), states.clear(), quadratures.clear();
      for (ClosedLoopRun* lane : holding)
        steppers.push_back(lane->split()), states.push_back(lane->state()), quadratures.push_back(lane->quadratures());
      bool taken[kernels::kLanes], finite[kernels::kLanes], whole[kernels::kLanes];
      double peak_roll[kernels::kLanes];
      for (int k = 0; k < used; ++k) whole[k] = holding[k]->reads_state();
      SplitStepper::LaneStates kept = lane_states;
      kept.whole = whole, kept.peak_roll = peak_roll;
      SplitStepper::advance_together(steppers.data(), ready.data(), used, commands_->arrays(), states.data(),
                                     quadratures.data(), taken, finite, &kept);
      for (int k = 0; k < used; ++k) {
        controller_->set_loaded(ready[k], taken[k]);  // a declined period's fallback advances state() alone
        if (!taken[k]) commands_->write_back(ready[k], holding[k]->commands());
        holding[k]->end_hold(taken[k], finite[k], taken[k] && !whole[k] ? &peak_roll[k] : nullptr);
      }
    } else {
      for (ClosedLoopRun* lane : holding) lane->sweep_nodes(), lane->end_hold();
      if (controller_)
        for (int l : ready) controller_->set_loaded(l, false);
    }
    for (int l = 0; l < kernels::kLanes; ++l)
      if (busy[l] && lanes_[l]->finished()) conclude(l);
  }
}

}  // namespace modopt::simulation
