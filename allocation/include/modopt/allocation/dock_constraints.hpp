#pragma once
// The dock limits of eq. (6) as linear inequalities G x ≤ h(ω) on the allocation variables x
// (docs/dock_loads.md, "Dock-aware allocation"). The module loads are affine in the module forces
// for a given angular velocity ω, and the dock wrenches linear in the loads (DockLoadMap), so
// each magnet's force (n, t, z) is affine in x. A magnet's utilisation max(f_n, 0)/P + ‖(f_t,
// f_z)‖/(μP) is a max of linear pieces once the shear norm is replaced by the regular polygon of
// kShearFacets sides around its circle (‖s‖ ≤ max_k u_k·s / cos(π/K)): 2K rows per magnet, and
// every x they admit keeps every dock's exact utilisation ≤ the limit (conservative in shear by
// at most 1/cos(π/K)). G depends on the configuration (set_matrix), h on ω only.
#include "modopt/dock_loads.hpp"
#include "modopt/structure.hpp"

#include <Eigen/Core>

namespace modopt::allocation {

class DockConstraints {
 public:
  static constexpr int kShearFacets = 8;
  static constexpr int kRowsPerDock = 4 * 2 * kShearFacets;

  // Throws std::invalid_argument for bad DockParams or a limit outside (0, inf).
  DockConstraints(const Structure& s, const DockParams& params, double utilisation_max);
  // The rows for the configuration whose allocation matrix is `a` (6 x 2n): module i's thrust in
  // S is the force part of its two columns times (Fy_i, Fz_i).
  void set_matrix(const Matrix6X& a);
  const Eigen::MatrixXd& rows() const { return rows_; }  // G, (docks · kRowsPerDock) x 2n
  // h(ω) for the angular velocity ω in S (rad/s); `h` is resized once.
  void bounds(const Eigen::Vector3d& angular_velocity, Eigen::VectorXd& h) const;
  int docks() const { return docks_; }
  double utilisation_max() const { return utilisation_max_; }
  // max over the rows of G x − h, through the dock wrenches (6 per dock instead of the rows); no allocation.
  double worst_slack(const Eigen::VectorXd& x, const Eigen::VectorXd& h) const;
  // The exact (not polygonal) largest dock utilisation of x at ω, and which dock; no allocation.
  double peak_utilisation(const Eigen::VectorXd& x, const Eigen::Vector3d& angular_velocity, int* dock = nullptr) const;

 private:
  DockParams params_;
  MagnetForceMaps magnets_;  // magnet_force_maps, once
  double utilisation_max_;
  int docks_;
  int n_;
  Eigen::MatrixXd wrench_of_force_;  // 6·docks x 3n: dock wrenches (dock frames) of module thrusts in S
  Eigen::MatrixXd wrench_of_spin_;  // 6·docks x 6: of the monomials of ω (ω_x², ω_y², ω_z², ω_xω_y, ω_xω_z, ω_yω_z)
  Eigen::MatrixXd piece_of_wrench_;  // kRowsPerDock x 6: the linear pieces of one dock's utilisation
  Eigen::MatrixXd wrench_of_x_;      // 6·docks x 2n for the configuration
  Eigen::MatrixXd rows_;
  mutable Eigen::VectorXd wrenches_;  // 6·docks, the workspace of bounds and peak_utilisation
};

}  // namespace modopt::allocation
