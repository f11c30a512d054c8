#pragma once
// The active-set allocation's fast path (allocation/src/box_qp3_interior.cpp) for kLanes lanes
// at once, one SIMD lane each, the lanes being configurations of one structure
// (BatchSimulator): λ = (BBᵀ)⁻¹w, x = Bᵀλ, and whether x lies in the box [lo, hi] with its
// residual w − Bx within the solver's tolerance. Each lane is bit-identical to
// BoxQp3::solve_interior (Eigen's operations in Eigen's order); a lane whose test fails is left
// to the exact solver. Same conventions as node_sweep.hpp: plain arrays, no library call, one
// translation unit per level.
#include "node_sweep.hpp"

namespace modopt::simulation::kernels {

// One 3-row part of the allocation (allocation::InteriorPart) in every lane. Idle lanes may
// hold anything finite.
struct BoxInteriorInput {
  int columns = 0;
  const double* b = nullptr;             // B(r, i) of lane l at [(3 i + r) kLanes + l]
  const double* gram_inverse = nullptr;  // (BBᵀ)⁻¹(r, c) at [(3 c + r) kLanes + l]
  const double* w = nullptr;             // w_r at [r kLanes + l]
  const double* scale = nullptr;         // per lane: the largest |component| of the whole wrench
  double lo = 0, hi = 0;                 // the box, shared by the lanes
  double residual_tol = 0;               // tolerance · √(columns + 1)
};

// Per lane l: x_i at x[i kLanes + l], λ_r at lambda[r kLanes + l], and accepted[l] = 1 when x
// lies in the box and the residual test holds (what solve_interior returns), else 0. level must
// be supported() and not scalar.
void box_interior(SimdLevel level, const BoxInteriorInput& in, double* x, double* lambda, int* accepted);

}  // namespace modopt::simulation::kernels
