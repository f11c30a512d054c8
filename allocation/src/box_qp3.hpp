#pragma once
// Exact solver for   min ½‖x‖²  s.t.  B x = w,  lo ≤ x_i ≤ hi,   B ∈ R^{3×n}.
// Primal-dual active set, i.e. semismooth Newton on the dual: x(λ) = clip(Bᵀλ, lo, hi), and
// λ solves B x(λ) = w. Each iteration is O(n) (a 3x3 system over the free columns) with an exact
// line search on the convex dual; λ is kept between solves as the warm start. A Newton direction
// d with σ(d) < wᵀd (σ the support function of the box image B·[lo,hi]^n) is a Farkas
// certificate that w cannot be produced, so infeasibility is exact, never a NaN or a violation.
// A rank-deficient B (modules on a line: no Mx; one orientation: no Fx) has directions of w no x
// can produce. Their part of the residual is kept out of the Newton step (regularised, it was
// amplified by 1/μ and held the reachable part from converging), and is itself the certificate:
// once the reachable part meets the tolerance, what is left is infeasible.
// All storage is sized in set(); solve() allocates nothing.
// Fast path (box_qp3_interior.cpp): the minimum-norm solution x = Bᵀ(BBᵀ)⁻¹w solves the QP
// whenever it lies in the box, which along a trajectory is nearly every solve; solve() takes it
// when it does and its residual is within the tolerance, and runs the exact solver otherwise.
#include "modopt/allocation/allocator.hpp"
#include "modopt/allocation/interior_path.hpp"

#include <Eigen/Core>

namespace modopt::allocation {

class BoxQp3 {
 public:
  void set(const Eigen::Matrix<double, 3, Eigen::Dynamic>& b, double lo, double hi);
  void reset_warm_start() { lambda_.setZero(); }
  // Returns completed, infeasible (a Farkas certificate) or iteration_limit; x() holds the
  // forces when completed. w is part of a wrench whose largest component is wrench_scale; the
  // residual is accepted within max(rel_tol · max(wrench_scale, ‖|B| |x|‖∞), floor) · √(n + 1),
  // floor the rounding of the n forces at their larger bound (set()).
  // `found`, when given, is what the caller's fast path found for w (interior_path.hpp), taken
  // instead of solve_interior's.
  Outcome solve(const Eigen::Vector3d& w, double wrench_scale, double rel_tol, int max_iterations, int& iterations,
                const InteriorFound* found = nullptr);
  const Eigen::VectorXd& x() const { return x_; }
  // solve's warm start after its fast path accepted `found`, for a caller that keeps found's x:
  // x() is then not the solution until the next solve.
  void take_warm_start(const InteriorFound& found) {
    const long s = found.stride;
    lambda_ = Eigen::Vector3d(found.lambda[0], found.lambda[s], found.lambda[2 * s]);
  }
  // The fast path as data (interior_path.hpp), with the residual tolerance for rel_tol.
  InteriorPart interior_part(double rel_tol) const;

 private:
  double clip(double s) const { return s < lo_ ? lo_ : (s > hi_ ? hi_ : s); }
  // φ'(t) for the line search: dᵀ(B x(λ + t d) − w) = Σ g_i clip(s_i + t g_i) − dᵀw.
  double slope(double t, double dtw) const;
  // (BBᵀ)⁻¹ when BBᵀ is positive definite (then has_interior_), for the fast path.
  void set_interior();
  // The directions of w that no x produces (the null space of BBᵀ), for unreachable().
  void set_unreachable();
  // The part of r along those directions; exactly r's components where B has a zero row.
  Eigen::Vector3d unreachable(const Eigen::Vector3d& r) const;
  // True when the part of r that the free columns (Gram matrix h, singular) cannot change is a
  // Farkas direction: no force at a bound turns back along it (box_qp3_face.cpp).
  bool free_null_certifies(const Eigen::Matrix3d& h, const Eigen::Vector3d& r, const Eigen::Vector3d& w,
                           double farkas_tol);
  // σ(d) − wᵀd < −farkas_tol ‖d‖₁ over the box image: no x reaches w (a Farkas direction). Leaves
  // Bᵀd in g_, which the line search along d reads.
  bool is_farkas_direction(const Eigen::Vector3d& d, const Eigen::Vector3d& w, double farkas_tol);
  // The fast path: true with x_ and the warm start λ = (BBᵀ)⁻¹w when x(λ) = Bᵀλ lies in the
  // box and B x − w is within tol; false, with the warm start untouched, otherwise.
  bool solve_interior(const Eigen::Vector3d& w, double wrench_scale, double residual_tol);
  // solve_interior's effect from what a caller found: x_ and λ when accepted.
  bool take_interior(const InteriorFound& found);

  Eigen::Matrix<double, 3, Eigen::Dynamic> b_;
  double lo_ = 0, hi_ = 0, col_scale_ = 1, resolution_floor_ = 0;
  Eigen::Vector3d lambda_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d gram_inverse_;
  bool has_interior_ = false;
  // null(BBᵀ): rank 3 none; rank 2 the one vector normal_; rank ≤ 1 the complement of row_ (zero
  // for B = 0). Each scaled so that its largest component is ±1, which makes e_j exact.
  int rank_ = 3;
  Eigen::Vector3d normal_ = Eigen::Vector3d::Zero(), row_ = Eigen::Vector3d::Zero();
  Eigen::VectorXd s_, x_, g_;
};

}  // namespace modopt::allocation
