#pragma once
// Several configurations' closed-loop runs in lockstep: up to lanes() runs at once, each at its
// own control step, whose split-scheme node sweeps are the lanes of one SIMD kernel call per
// node (lanes that are configurations; the Simulator's kernel sweeps the nodes of one run), whose
// rigid bodies advance over the period as one more, whose tracking checks and desired wrenches
// are one per update (lane_controller.hpp), whose allocations' fast paths are one call per part
// (lane_allocation.hpp) and whose module commands one more (lane_commands.hpp). A lane whose run
// ends takes the next configuration, from the batch (run) or from the caller as it comes
// (run_stream), so that no lane idles while there are configurations left.
// Everything else of a step (the tracking check's acos, the allocation's exact solver, the
// full-RHS fallback of a period that saturates, each run's bookkeeping) runs per lane by the
// Simulator's own code, so every result is the Simulator's bit for bit.
#include "modopt/simulation/simulator.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace modopt::simulation {

class ClosedLoopRun;
class LaneAllocation;
class LaneCommands;
class LaneController;

class BatchSimulator {
 public:
  // As Simulator: borrows the structure and trajectory. The node sweeps are batched for the
  // split scheme at a SIMD level other than scalar (kernels::default_simd_level()); otherwise
  // the lanes sweep their own nodes, with the same results.
  BatchSimulator(const Structure& s, const Trajectory& trajectory, const Options& options);
  BatchSimulator(Structure&&, const Trajectory&, const Options&) = delete;
  BatchSimulator(const Structure&, Trajectory&&, const Options&) = delete;
  ~BatchSimulator();
  static int lanes();
  // results[i] = Simulator::run(ks[i], effort_bound, nullptr, curves ? &(*curves)[i] : nullptr)
  // for every i (wall_time_s is the lane's, which shares the time with the other lanes).
  std::vector<Result> run(const std::vector<Config>& ks, double effort_bound = std::numeric_limits<double>::infinity(),
                          std::vector<std::vector<double>>* effort_curves = nullptr);
  // A configuration of run_stream, with the caller's name for it.
  struct Item {
    std::uint64_t id = 0;
    Config config;
    double effort_bound = std::numeric_limits<double>::infinity();
  };
  using Take = std::function<bool(Item&)>;
  // done(id, result, effort curve): the curve is the run's (empty without effort_curves), and the
  // caller may move it away.
  using Done = std::function<void(std::uint64_t, const Result&, std::vector<double>&)>;
  // Runs configurations as they come: a free lane asks take for the next one at each control
  // step (false: none now), and done gets each result as its run ends, in any order. Returns once
  // every lane is free and take gives none. Each result is Simulator::run's, as in run.
  void run_stream(const Take& take, const Done& done, bool effort_curves);
  const Options& options() const { return options_; }

 private:
  const Structure& s_;
  const Trajectory& trajectory_;
  Options options_;
  bool together_;  // the node sweeps of the lanes as one kernel call
  std::vector<std::unique_ptr<ClosedLoopRun>> lanes_;
  std::vector<std::vector<double>> curves_;     // per lane, its run's effort curve
  std::unique_ptr<LaneAllocation> allocation_;  // the lanes' allocations as one kernel call per part, or null
  std::unique_ptr<LaneCommands> commands_;      // the lanes' module commands as one kernel call, or null
  std::unique_ptr<LaneController> controller_;  // the lanes' tracking checks and wrenches as one kernel call, or null
};

}  // namespace modopt::simulation
