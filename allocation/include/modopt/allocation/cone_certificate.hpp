#pragma once
// A proof that the cone of ipopt-cone cannot produce a wrench. The cone's set per module,
// ‖F_i‖ ≤ T and |Fy_i| ≤ tan φ_max Fz_i, lies inside the polyhedron
//   |Fy_i| ≤ tan φ_max Fz_i,   Fz_i ≤ T,   |Fy_i| ≤ T sin φ_max
// (its linear part and the box around the thrust circle), so a Farkas certificate that no x in the
// polyhedron meets A x = W* is one for the cone. The box of eq. (6) contains neither: a wrench
// that leans the modules past the roll limit fits the box and not the cone.
#include "modopt/allocation/allocator.hpp"
#include "modopt/allocation/dual_active_set.hpp"

namespace modopt::allocation {

// min ½‖x‖² over that polyhedron with A x = w, by the dual active-set method: infeasible with
// its certificate, or completed (then the polyhedron, though perhaps not the cone, has a point).
// A wrench below 1 N is solved in units of its size, so the verdict does not depend on its scale.
DualActiveSetResult solve_cone_polyhedron(const Matrix6X& a, const Vector6& w, const ForceLimits& limits,
                                          int max_iterations);

}  // namespace modopt::allocation
