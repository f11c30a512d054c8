#pragma once
// Evaluators give a configuration's cost for the searches (paper Sec. IV):
//   simulate:   closed-loop effort ∫‖u‖dt along a trajectory (failure: infeasible, diverged, ...)
//   wrench-set: Σ_j ‖u(W_j)‖ of the static allocation of a list of task wrenches.
// An evaluator is cloned per thread; each clone owns its workspace.
#include "modopt/simulation/simulator.hpp"
#include "modopt/structure.hpp"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace modopt::search {

enum class RowStatus { evaluated, infeasible, diverged, integrator_failure, pruned_singular, pruned_bound };
const char* to_string(RowStatus s);
RowStatus parse_row_status(const std::string& s);

struct Evaluation {
  RowStatus status = RowStatus::evaluated;
  double effort = std::numeric_limits<double>::infinity();  // running effort reached (final when evaluated)
  double time_reached_s = 0;   // simulated time, or number of wrenches, reached
  long steps = 0;              // control steps simulated (wrenches allocated)
  std::vector<double> curve;   // running effort after each step (for exact bound pruning)
  double step = 0;             // time per curve entry
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::unique_ptr<Evaluator> clone() const = 0;
  // Canonical description of the task, to stamp and check result files.
  virtual std::string signature() const = 0;
  // Stops early once the running effort exceeds `bound` (status pruned_bound).
  virtual Evaluation evaluate(const Config& k, double bound) = 0;
  // Cheap ordering key for branch and bound (lower first; +inf when clearly infeasible).
  virtual double surrogate(const Config& k) = 0;
};

std::unique_ptr<Evaluator> make_simulate_evaluator(const Structure& s, const Trajectory& trajectory,
                                                   const simulation::Options& options);
// Wrenches in S, one (fx, fy, fz, mx, my, mz) each.
std::unique_ptr<Evaluator> make_wrench_set_evaluator(const Structure& s, std::vector<Vector6> wrenches,
                                                     const std::string& allocator, std::string task_name);
// CSV with 6 numeric columns, an optional header line; throws std::invalid_argument naming the line.
std::vector<Vector6> load_wrench_set(const std::string& path);

}  // namespace modopt::search
