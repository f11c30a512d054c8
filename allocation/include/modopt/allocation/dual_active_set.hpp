#pragma once
// A dense strictly convex QP with equality and general inequality constraints, solved exactly by
// the dual active-set method of Goldfarb and Idnani (Math. Programming 27, 1983):
//   minimise ½ xᵀ G x + gᵀ x   subject to   Eᵀ x = e,   Cᵀ x ≥ c
// (constraints are the columns of E and C). It starts from the unconstrained minimum, so it
// needs no feasible start, and each iteration adds the most violated constraint or drops one
// whose multiplier would turn negative. Infeasibility is proven, not timed out: the last
// constraint is then a nonnegative combination of the active ones with the opposite sense, and
// `certificate` holds those multipliers (a Farkas direction). For the allocation of eq. (6) with
// dock limits (docs/dock_loads.md), where the box of BoxQp3 is not enough.
#include "modopt/outcome.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace modopt::allocation {

struct DualActiveSetResult {
  Outcome status = Outcome::not_run;  // completed, infeasible or iteration_limit
  Eigen::VectorXd x;                  // the minimiser (completed)
  Eigen::VectorXd equality_multipliers, inequality_multipliers;  // λ (free), μ ≥ 0: Gx + g = Eλ + Cμ
  double objective = 0;
  int iterations = 0;
  // infeasible: μ ≥ 0 over the inequalities and λ over the equalities with Eλ + Cμ = 0 and
  // eᵀλ + cᵀμ > 0 (no x can satisfy them all).
  Eigen::VectorXd certificate_equalities, certificate_inequalities;
  std::string message;
};

// Throws std::invalid_argument when the sizes disagree or G is not positive definite.
DualActiveSetResult solve_dual_active_set(const Eigen::MatrixXd& G, const Eigen::VectorXd& g, const Eigen::MatrixXd& E,
                                          const Eigen::VectorXd& e, const Eigen::MatrixXd& C, const Eigen::VectorXd& c,
                                          int max_iterations = 1000);

}  // namespace modopt::allocation
