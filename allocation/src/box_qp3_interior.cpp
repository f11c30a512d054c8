// BoxQp3's fast path: the QP's solution when no bound is active (box_qp3.hpp).
#include "box_qp3.hpp"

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
  std::copy(found.x, found.x + x_.size(), x_.data());
  lambda_ = Eigen::Vector3d(found.lambda[0], found.lambda[1], found.lambda[2]);
  return true;
}

bool BoxQp3::solve_interior(const Eigen::Vector3d& w, double wrench_scale, double residual_tol) {
  if (!has_interior_) return false;
  const Eigen::Vector3d lambda = gram_inverse_ * w;
  Eigen::Vector3d r = w, terms = Eigen::Vector3d::Zero();
  bool inside = true;
  for (Eigen::Index i = 0; i < b_.cols(); ++i) {
    const auto bi = b_.col(i);
    const double x = bi.dot(lambda);
    x_[i] = x;
    inside &= x >= lo_ && x <= hi_;
    r.noalias() -= x * bi;
    terms.noalias() += std::abs(x) * bi.cwiseAbs();
  }
  // The exact solver's acceptance test (box_qp3.hpp), so both paths accept the same residuals.
  if (!inside || !(r.cwiseAbs().maxCoeff() <= residual_tol * std::max(wrench_scale, terms.maxCoeff()))) return false;
  lambda_ = lambda;
  return true;
}

}  // namespace modopt::allocation
