// BoxQp3's fast path: the QP's solution when no bound is active (box_qp3.hpp).
#include "box_qp3.hpp"

#include "modopt/allocation/box_interior_ops.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace modopt::allocation {

void BoxQp3::set_interior() {
  const Eigen::Matrix3d gram = b_ * b_.transpose();
  const Eigen::LLT<Eigen::Matrix3d> llt(gram);
  // A singular BBᵀ (a rank-deficient S(k)) leaves every solve to the exact solver; a nearly
  // singular one is caught by the residual test of solve_interior.
  has_interior_ = llt.info() == Eigen::Success && llt.matrixLLT().diagonal().minCoeff() > 0;
  if (has_interior_) gram_inverse_ = llt.solve(Eigen::Matrix3d::Identity());
}

InteriorPart BoxQp3::interior_part(double rel_tol) const {
  InteriorPart p;
  p.columns = static_cast<int>(b_.cols());
  p.b = b_.data();
  p.gram_inverse = has_interior_ ? gram_inverse_.data() : nullptr;
  p.lo = lo_, p.hi = hi_;
  p.residual_tol = rel_tol * std::sqrt(static_cast<double>(b_.cols()) + 1.0);  // as solve's
  return p;
}

bool BoxQp3::take_interior(const InteriorFound& found) {
  if (!found.accepted) return false;
  const long s = found.stride;
  const double* from = found.x;
  for (double *to = x_.data(), *end = to + x_.size(); to != end; ++to, from += s) *to = *from;
  take_warm_start(found);
  return true;
}

bool BoxQp3::solve_interior(const Eigen::Vector3d& w, double wrench_scale, double residual_tol) {
  if (!has_interior_) return false;
  const double* b = b_.data();
  double lambda[3];
  const double failed = detail::box_interior_ops<double>(
      gram_inverse_.data(), w.data(), static_cast<int>(b_.cols()), lo_, hi_, wrench_scale, residual_tol,
      [b](int i, double& b0, double& b1, double& b2) { b0 = b[3 * i], b1 = b[3 * i + 1], b2 = b[3 * i + 2]; },
      [this](int i, double x) { x_[i] = x; }, lambda);
  if (failed != 0) return false;
  lambda_ = Eigen::Vector3d(lambda[0], lambda[1], lambda[2]);
  return true;
}

}  // namespace modopt::allocation
