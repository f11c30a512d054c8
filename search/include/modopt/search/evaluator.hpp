#pragma once
// Evaluators give a configuration's cost for the searches (paper Sec. IV):
//   simulate:   closed-loop effort ∫‖u‖dt along a trajectory (failure: infeasible, diverged, ...)
//   wrench-set: Σ_j ‖u(W_j)‖ of the static allocation of a list of task wrenches.
// An evaluator is cloned per thread; each clone owns its workspace. An evaluator borrows its
// structure and trajectory: they must outlive it.
#include "modopt/allocation/allocator.hpp"
#include "modopt/outcome.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/static_feasibility.hpp"
#include "modopt/structure.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace modopt::search {

// A run's summary plus its running effort after each step (for exact bound pruning).
struct Evaluation : RunSummary {
  std::vector<double> curve;
  double step = 0;  // time per curve entry
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::unique_ptr<Evaluator> clone() const = 0;
  // Exact description of the task and of every setting that changes a result (full precision,
  // files by content hash), to stamp and check result files.
  virtual std::string signature() const = 0;
  // Stops early once the running effort exceeds `bound` (outcome stopped_at_bound).
  virtual Evaluation evaluate(const Config& k, double bound) = 0;
  // How many configurations the engine hands evaluate_batch at once (1: one at a time).
  virtual int batch_size() const { return 1; }
  // evaluate(ks[i], bound) for every i, in order; evaluators that run configurations together
  // (the batched simulator) override it.
  virtual std::vector<Evaluation> evaluate_batch(const std::vector<Config>& ks, double bound);
  // Configurations as they come instead of in batches: take(k, bound, id) gives the next one
  // (false: none now), done(id, evaluation) receives each evaluation as it ends, in any order;
  // returns once take gives none and every configuration taken is done. The default evaluates
  // them one at a time; evaluators that refill a lane as soon as its run ends (the batched
  // simulator) say streams(), and the engine then streams exhaustive search through them.
  using TakeItem = std::function<bool(Config& k, double& bound, std::uint64_t& id)>;
  using ItemDone = std::function<void(std::uint64_t id, Evaluation&& evaluation)>;
  virtual bool streams() const { return false; }
  virtual void evaluate_stream(const TakeItem& take, const ItemDone& done);
  // Cheap static estimate of the effort (lower first; +inf when a sampled wrench is infeasible).
  virtual double surrogate(const Config& k) = 0;
  // A closed-loop estimate of the effort, dearer than the surrogate and cheaper than evaluate:
  // the same flight with the controller at 100 Hz and coarser RK4 steps (+inf when that flight
  // does not complete). It sees what the static surrogate cannot, such as a structure that
  // leans into the acceleration and so needs less lateral force. Default: the surrogate (for a
  // wrench set it is the effort itself).
  virtual double preview(const Config& k) { return surrogate(k); }
  // preview(ks[i]) for every i, in order; the simulate evaluator runs them in lockstep (as
  // evaluate_batch), with the same values.
  virtual std::vector<double> preview_batch(const std::vector<Config>& ks);
  // A cheaper flight than the preview, for guided's broad sample (docs/guided.md, fifth part):
  // the preview with one rigid-body step per period. Only evaluators that fly have one (a wrench
  // set's preview is already its effort).
  virtual bool has_coarse_preview() const { return false; }
  struct CoarsePreview {
    double effort = std::numeric_limits<double>::infinity();  // +inf unless that flight completes
    double flown = 0;  // the fraction of the task's duration it reached, which its cost scales with
  };
  // The coarse previews of ks, in order, in lockstep where the flights are; empty without one.
  virtual std::vector<CoarsePreview> coarse_preview_batch(const std::vector<Config>&) { return {}; }
  // The task's demand beyond the static bounds of the best configuration
  // (modopt/static_feasibility.hpp): why no configuration can fly it, in numbers.
  virtual std::vector<StaticShortfall> static_shortfalls() const { return {}; }
};

// The configurations of each lockstep batch the engine hands out (exhaustive search) run in
// lockstep (simulation::BatchSimulator), with the same rows as one at a time; MODOPT_BATCH=off
// runs them one at a time, on (or unset) batched. Throws std::invalid_argument naming any other
// value.
std::unique_ptr<Evaluator> make_simulate_evaluator(const Structure& s, const Trajectory& trajectory,
                                                   const simulation::Options& options);
// Wrenches in S, one (fx, fy, fz, mx, my, mz) each.
std::unique_ptr<Evaluator> make_wrench_set_evaluator(const Structure& s, std::vector<Vector6> wrenches,
                                                     allocation::Backend allocator, std::string task_name,
                                                     const allocation::Options& options = {});
// CSV with 6 numeric columns, an optional header line; throws std::invalid_argument naming the line.
std::vector<Vector6> load_wrench_set(const std::string& path);

}  // namespace modopt::search
