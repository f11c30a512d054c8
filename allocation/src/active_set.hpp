#pragma once
// The dedicated exact backend ("active-set"). A(k) decouples by construction (docs/conventions.md):
// the Fy columns touch only (Fx, Fy, Mz) and the Fz columns only (Fz, Mx, My), so eq. (6) splits
// into two independent 3-row box QPs, each solved exactly by BoxQp3.
#include "box_qp3.hpp"

namespace modopt::allocation {

class ActiveSetAllocator final : public Allocator {
 public:
  ActiveSetAllocator(const ForceLimits& limits, const Options& options) : limits_(limits), options_(options) {}
  std::string name() const override { return to_string(Backend::active_set); }
  void set_matrix(const Matrix6X& a) override;
  void solve(const Vector6& wrench, Result& out) override;
  void solve_forces(const Vector6& wrench, Result& out) override;  // objective and residual NaN
  const InteriorPath* interior_path() const override { return &interior_; }
  void solve_forces_found(const Vector6& wrench, const InteriorFound found[2], Result& out) override;
  void take_found(const Vector6& wrench, const InteriorFound found[2], Result& out) override;

 private:
  // The forces of both parts' x into out, as a completed solve.
  void write_forces(const double* lateral, const double* vertical, Result& out) const;
  // out as a completed solve, but for its forces.
  static void set_completed(Result& out);
  // solve_forces, with what a caller's fast path found (solve_forces_found) or without (null).
  void solve_parts(const Vector6& wrench, const InteriorFound* found, Result& out);
  ForceLimits limits_;
  Options options_;
  Matrix6X a_;
  BoxQp3 lateral_, vertical_;
  InteriorPath interior_;  // of the matrix of set_matrix
};

}  // namespace modopt::allocation
