#pragma once
// The dedicated backend with dock limits ("active-set" when Options::dock_utilisation_max is set):
//   min ½‖x‖²  s.t.  A x = W*,  the box of eq. (6),  G x ≤ h(ω)  (DockConstraints).
// The box allocation (ActiveSetAllocator) comes first: when it keeps every dock within the limit
// it is the answer, unchanged (the box optimum is then optimal for the smaller set); otherwise
// the full QP goes to the dual active-set method (Goldfarb–Idnani), warm started from the active
// set of the previous solve, which proves infeasibility with a Farkas certificate.
#include "modopt/allocation/allocator.hpp"
#include "modopt/allocation/dock_constraints.hpp"
#include "modopt/allocation/dual_active_set.hpp"

#include <memory>

namespace modopt::allocation {

class DockActiveSetAllocator final : public Allocator {
 public:
  DockActiveSetAllocator(const ForceLimits& limits, const Options& options, DockConstraints docks);
  ~DockActiveSetAllocator() override;
  std::string name() const override { return to_string(Backend::active_set); }
  void set_matrix(const Matrix6X& a) override;
  void set_angular_velocity(const Eigen::Vector3d& w) override { omega_ = w; }
  void solve(const Vector6& wrench, Result& out) override;

  // The QP of the last dual solve as Eᵀx = e, Cᵀx ≥ c (E = Aᵀ; C = [I, −I, −Gᵀ], the box's lower
  // and upper ends, then the docks), and its result (multipliers, or the certificate when
  // infeasible). `used_dual` tells whether the last solve needed it.
  const Eigen::MatrixXd& equality_normals() const { return e_; }
  const Eigen::MatrixXd& inequality_normals() const { return c_; }
  const Eigen::VectorXd& inequality_bounds() const { return c_bounds_; }
  const DualActiveSetResult& dual() const { return dual_; }
  bool used_dual() const { return used_dual_; }
  const DockConstraints& docks() const { return docks_; }

 private:
  ForceLimits limits_;
  Options options_;
  DockConstraints docks_;
  std::unique_ptr<Allocator> box_;
  Matrix6X a_;
  Eigen::Vector3d omega_ = Eigen::Vector3d::Zero();
  DualActiveSet solver_;
  Eigen::MatrixXd e_, c_;
  Eigen::VectorXd c_bounds_, h_, zero_;
  DualActiveSetResult dual_;
  bool used_dual_ = false;
};

}  // namespace modopt::allocation
