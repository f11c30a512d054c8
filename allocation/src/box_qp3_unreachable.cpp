// BoxQp3's unreachable directions: the null space of BBᵀ, where no force has a component
// (box_qp3.hpp).
#include "box_qp3.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

namespace modopt::allocation {
namespace {
// Rows of BBᵀ whose cross product is below this fraction of their norms' product are parallel.
constexpr double kParallel = 1e-12;

// v scaled so that its largest component is ±1: a coordinate axis stays exact.
Eigen::Vector3d unit_max(const Eigen::Vector3d& v) {
  Eigen::Index k = 0;
  v.cwiseAbs().maxCoeff(&k);
  return v / std::abs(v[k]);
}
}  // namespace

void BoxQp3::set_unreachable() {
  const Eigen::Matrix3d gram = b_ * b_.transpose();
  double best = 0, largest = 0;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d ga = gram.row(a);
    if (ga.norm() > largest) largest = ga.norm(), row_ = ga;
    for (int b = a + 1; b < 3; ++b) {
      const Eigen::Vector3d gb = gram.row(b);
      const Eigen::Vector3d normal = ga.cross(gb);
      const double size = normal.norm();
      if (size > kParallel * ga.norm() * gb.norm() && size > best) best = size, normal_ = normal;
    }
  }
  // Three independent rows leave nothing unreachable; two leave their normal; one its complement.
  const bool independent = std::abs(gram.determinant()) > kParallel * best * largest;
  rank_ = best == 0 ? (largest == 0 ? 0 : 1) : (independent ? 3 : 2);
  if (rank_ == 2) normal_ = unit_max(normal_);
  if (rank_ == 1) row_ = unit_max(row_);
}

Eigen::Vector3d BoxQp3::unreachable(const Eigen::Vector3d& r) const {
  switch (rank_) {
    case 3: return Eigen::Vector3d::Zero();
    case 2: return normal_ * (normal_.dot(r) / normal_.squaredNorm());
    case 1: return r - row_ * (row_.dot(r) / row_.squaredNorm());
    default: return r;
  }
}

}  // namespace modopt::allocation
