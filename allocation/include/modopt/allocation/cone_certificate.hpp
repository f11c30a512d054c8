#pragma once
// A proof that the cone of ipopt-cone cannot produce a wrench. The cone's set per module,
// ‖F_i‖ ≤ T and |Fy_i| ≤ tan φ_max Fz_i, lies inside the polyhedron
//   |Fy_i| ≤ tan φ_max Fz_i,   Fz_i ≤ T,   |Fy_i| ≤ T sin φ_max
// (its linear part and the box around the thrust circle), and inside the half-planes tangent to
// the thrust circle, sin θ Fy_i + cos θ Fz_i ≤ T, at any angle θ, so a Farkas certificate that no
// x in the polyhedron and such cuts meets A x = W* is one for the cone. The box of eq. (6)
// contains neither: a wrench that leans the modules past the roll limit fits the box and not the
// cone, and one that needs a module's thrust past T at an angle fits the polyhedron and not the
// cone.
#include "modopt/allocation/allocator.hpp"
#include "modopt/allocation/dual_active_set.hpp"

#include <vector>

namespace modopt::allocation {

struct TangentCut {
  int module = 0;
  double angle_rad = 0;  // θ: the half-plane sin θ Fy + cos θ Fz ≤ T of that module
};

// min ½‖x‖² over that polyhedron and the cuts with A x = w, by the dual active-set method:
// infeasible with its certificate, or completed (then the polyhedron, though perhaps not the
// cone, has a point). The inequality columns: five per module (tan φ Fz − Fy, tan φ Fz + Fy,
// −Fz + T, −Fy + T sin φ, Fy + T sin φ, each ≥ 0), then one per cut (T − sin θ Fy − cos θ Fz ≥ 0).
// A wrench below 1 N is solved in units of its size, so the verdict does not depend on its scale.
DualActiveSetResult solve_cone_polyhedron(const Matrix6X& a, const Vector6& w, const ForceLimits& limits,
                                          int max_iterations, const std::vector<TangentCut>& cuts = {});

// Cutting planes: the polyhedron alone, then, while its minimiser puts a module's force outside
// the thrust circle, a tangent cut at that force's angle for each such module, at most 64 rounds.
// result is infeasible (a certificate for the cone, over the polyhedron and `cuts`), or completed
// with in_cone when the minimiser lies in the cone to 1e-9 of T (then it is the cone's minimiser:
// the wrench is reachable), or completed without in_cone when the rounds ran out.
struct ConeProof {
  DualActiveSetResult result;
  std::vector<TangentCut> cuts;
  bool in_cone = false;
};
ConeProof prove_outside_cone(const Matrix6X& a, const Vector6& w, const ForceLimits& limits, int max_iterations);

}  // namespace modopt::allocation
