// BoxQp3 on a face of the reachable set (box_qp3.hpp): when the free columns do not span R³, the
// residual's part v in the null space of their Gram matrix is what the regularised step follows,
// amplified by 1/μ, mixed with the Newton step on the free columns. Just outside a face (a wrench
// 1e-11 to 1e-6 relative outside) the line search took 19 times that mixed step, the next
// step came back, and λ drifted along v without end: the iteration limit, where the mix itself was
// no certificate (rect:2x3 000111, adversarial finding 4). v alone is the face's normal, and a
// Farkas direction of the box image whenever no force at a bound turns back along it: σ(v) < vᵀw.
#include "box_qp3.hpp"

#include <Eigen/Eigenvalues>

namespace modopt::allocation {
namespace {
// Eigenvectors of the free Gram matrix whose eigenvalue is below this fraction of the largest are
// its null space. Any v is safe: the test on it is exact; this one is the direction 1/μ amplifies.
constexpr double kNullEigenvalue = 1e-9;
}  // namespace

bool BoxQp3::free_null_certifies(const Eigen::Matrix3d& h, const Eigen::Vector3d& r, const Eigen::Vector3d& w,
                                 double farkas_tol) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(h);
  const double largest = eigen.eigenvalues()[2];
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
    if (eigen.eigenvalues()[k] <= kNullEigenvalue * largest)
      v += eigen.eigenvectors().col(k) * eigen.eigenvectors().col(k).dot(r);
  v -= unreachable(v);  // B's own null space has its own certificate (the caller's)
  return v != Eigen::Vector3d::Zero() && is_farkas_direction(v, w, farkas_tol);
}

}  // namespace modopt::allocation
