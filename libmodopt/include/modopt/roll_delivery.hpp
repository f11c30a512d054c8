#pragma once
// What the modules deliver of an allocated distribution (eq. 6): each module rolls to
// desired_roll, clamped to the roll limit, and pushes its thrust along that roll, so a module
// whose force leans past the limit (the box of eq. 6 allows it) delivers thrust (−sin φ*, cos φ*),
// not its force. The allocation is not changed by the clamp (docs/conventions.md): this says what
// the wrench becomes. `modopt allocate` and Python's modopt.allocate report it alike.
#include "modopt/structure.hpp"

#include <Eigen/Core>
#include <vector>

namespace modopt {

struct RollDelivery {
  Eigen::VectorXd roll, thrust;  // per module: φ_i* (rad) and the thrust along it (N)
  std::vector<int> clamped;      // modules whose roll the limit clamps
  Eigen::VectorXd forces;        // (Fy_i, Fz_i) delivered
  Vector6 wrench, shortfall;     // A x delivered, and the asked wrench minus it
};

// a: A(k); forces: the allocation x; asked: the wrench it was solved for.
RollDelivery deliver_with_roll_limit(const Matrix6X& a, const Eigen::VectorXd& forces, const Vector6& asked,
                                     double roll_limit_rad);

}  // namespace modopt
