#pragma once
// A dense strictly convex QP with equality and general inequality constraints, solved exactly by
// the dual active-set method of Goldfarb and Idnani (Math. Programming 27, 1983):
//   minimise ½ xᵀ G x + gᵀ x   subject to   Eᵀ x = e,   Cᵀ x ≥ c
// (constraints are the columns of E and C). It starts from the unconstrained minimum, so it
// needs no feasible start, and each iteration adds the most violated constraint or drops one
// whose multiplier would turn negative. Infeasibility is proven, not timed out: the last
// constraint is then a nonnegative combination of the active ones with the opposite sense, and
// `certificate` holds those multipliers (a Farkas direction). For the allocation of eq. (6) with
// dock limits (docs/dock_loads.md), where the box of BoxQp3 is not enough (DockActiveSetAllocator).
#include "modopt/outcome.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace modopt::allocation {

struct DualActiveSetResult {
  Outcome status = Outcome::not_run;                             // completed, infeasible or iteration_limit
  Eigen::VectorXd x;                                             // the minimiser (completed)
  Eigen::VectorXd equality_multipliers, inequality_multipliers;  // λ (free), μ ≥ 0: Gx + g = Eλ + Cμ
  double objective = 0;
  int iterations = 0;
  // infeasible: μ ≥ 0 over the inequalities and λ over the equalities with Eλ + Cμ = 0 and
  // eᵀλ + cᵀμ > 0 (no x can satisfy them all).
  Eigen::VectorXd certificate_equalities, certificate_inequalities;
  std::string message;
};

// The solver as a workspace: `set_problem` factors G and sizes everything once; `solve` then
// allocates nothing on success (only a failure's message), however often it is called. With
// `warm_start`, a solve first adds (when violated) the inequalities active at the previous
// solution since set_problem (a new problem starts cold, so that its answers do not depend on
// the problems before it), in their order, before the most violated ones: any violated constraint may enter a
// dual active-set iteration, so the answer is the same, only reached in fewer iterations when
// consecutive problems are alike (control steps).
class DualActiveSet {
 public:
  // Throws std::invalid_argument when G is not square and positive definite.
  void set_problem(const Eigen::MatrixXd& G, Eigen::Index equalities, Eigen::Index inequalities);
  // G from set_problem; throws std::invalid_argument when the sizes disagree.
  void solve(const Eigen::VectorXd& g, const Eigen::MatrixXd& E, const Eigen::VectorXd& e, const Eigen::MatrixXd& C,
             const Eigen::VectorXd& c, int max_iterations, bool warm_start, DualActiveSetResult& out);

 private:
  void finish(Outcome status, const Eigen::VectorXd& g, DualActiveSetResult& out);
  bool add(Eigen::Index id);  // appends the constraint whose d = Jᵀ n is in d_
  void drop(int k);
  void directions(const Eigen::Ref<const Eigen::VectorXd>& normal);

  Eigen::Index n_ = 0, p_ = 0, m_ = 0;
  Eigen::MatrixXd g_, j0_;  // G and its factor L⁻ᵀ (J J ᵀ = G⁻¹)
  Eigen::MatrixXd j_, r_;   // J with Jᵀ N = [R; 0] for the active normals N, kept by Givens rotations
  int q_ = 0;
  std::vector<Eigen::Index> active_, previous_;  // ids: 0..p-1 equalities, p + j inequality j
  std::vector<char> is_active_;
  Eigen::VectorXd x_, u_, d_, z_, r_dir_, gx_, norms_;  // norms_: of the columns of C, when needed (-1: not yet)
};

// One solve with a fresh workspace (tests and one-off problems). Throws std::invalid_argument when
// the sizes disagree or G is not positive definite.
DualActiveSetResult solve_dual_active_set(const Eigen::MatrixXd& G, const Eigen::VectorXd& g, const Eigen::MatrixXd& E,
                                          const Eigen::VectorXd& e, const Eigen::MatrixXd& C, const Eigen::VectorXd& c,
                                          int max_iterations = 1000);

}  // namespace modopt::allocation
