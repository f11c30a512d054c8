#pragma once
// The active-set backend's fast path as data (Allocator::interior_path), so that a caller can
// take it for many configurations at once, as the batched simulator's SIMD lanes do: eq. (6)
// splits into two 3-row box QPs (active_set.hpp), and each part's minimum-norm solution
// x = Bᵀλ, λ = (BBᵀ)⁻¹w, is the answer when it lies in the box and its residual is within the
// tolerance (box_qp3.hpp). A caller that has taken the fast path hands what it found back
// through Allocator::solve_forces_found and gets solve_forces's result bit for bit, provided it
// does BoxQp3::solve_interior's operations in its order.
namespace modopt::allocation {

struct InteriorPart {
  int columns = 0;                       // n
  const double* b = nullptr;             // B, 3 x n, column-major
  const double* gram_inverse = nullptr;  // (BBᵀ)⁻¹, 3 x 3 column-major; null when BBᵀ is singular (no fast path)
  double lo = 0, hi = 0;                 // the box of every x_i
  double residual_tol = 0;  // accepted: ‖w − Bx‖∞ ≤ residual_tol · max(‖W*‖∞, ‖|B| |x|‖∞)
};

// Part 0 is vertical (Fz, Mx, My: rows 2, 3, 4 of W*, the Fz of each module), part 1 lateral
// (Fx, Fy, Mz: rows 0, 1, 5, the Fy of each module). solve_forces solves the vertical first.
struct InteriorPath {
  static constexpr int kVerticalRows[3] = {2, 3, 4};
  static constexpr int kLateralRows[3] = {0, 1, 5};
  InteriorPart part[2];
};

// What a caller's fast path found for one part of a wrench, read where the caller keeps it
// (x_i at x[i · stride], λ_r at lambda[r · stride]: a lane or wrench of its lane layout), so
// that it need not gather them first.
struct InteriorFound {
  bool accepted = false;           // x lies in the box and the residual test holds
  const double* x = nullptr;       // n values, when accepted
  const double* lambda = nullptr;  // λ, 3 values, when accepted
  long stride = 1;
};

}  // namespace modopt::allocation
