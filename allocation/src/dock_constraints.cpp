#include "modopt/allocation/dock_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace modopt::allocation {
namespace {

// The rows sit this far inside the limit (relative), more than the dual active set's violation
// tolerance, so that a distribution it accepts never exceeds the limit it reports as met.
constexpr double kMargin = 1e-7;

Eigen::Matrix<double, 6, 1> spin_monomials(const Eigen::Vector3d& w) {
  Eigen::Matrix<double, 6, 1> m;
  m << w.x() * w.x(), w.y() * w.y(), w.z() * w.z(), w.x() * w.y(), w.x() * w.z(), w.y() * w.z();
  return m;
}

Eigen::VectorXd stacked(const std::vector<Vector6>& wrenches) {
  Eigen::VectorXd out(6 * wrenches.size());
  for (std::size_t e = 0; e < wrenches.size(); ++e) out.segment<6>(6 * e) = wrenches[e];
  return out;
}

}  // namespace

DockConstraints::DockConstraints(const Structure& s, const DockParams& params, double utilisation_max)
    : params_(params), magnets_(magnet_force_maps(s.spacing_m(), params)), utilisation_max_(utilisation_max),
      n_(s.size()) {
  if (!(utilisation_max > 0) || !std::isfinite(utilisation_max))
    throw std::invalid_argument("dock_utilisation_max must lie in (0, inf), got " + std::to_string(utilisation_max));
  const DockLoadMap map(s, params);
  docks_ = static_cast<int>(map.docks().size());
  const int e = docks_;
  // Module loads are linear in the thrusts plus quadratic in ω (no cross terms): one response per
  // thrust component and per monomial of ω, through the exact pipeline of dock_loads.hpp.
  wrench_of_force_.resize(6 * e, 3 * n_);
  std::vector<Eigen::Vector3d> forces(n_, Eigen::Vector3d::Zero());
  for (int i = 0; i < n_; ++i)
    for (int axis = 0; axis < 3; ++axis) {
      forces[i][axis] = 1;
      wrench_of_force_.col(3 * i + axis) = stacked(map.dock_wrenches(module_loads(s, forces, Eigen::Vector3d::Zero())));
      forces[i][axis] = 0;
    }
  const auto spin = [&](const Eigen::Vector3d& w) { return stacked(map.dock_wrenches(module_loads(s, forces, w))); };
  wrench_of_spin_.resize(6 * e, 6);
  for (int a = 0; a < 3; ++a) wrench_of_spin_.col(a) = spin(Eigen::Vector3d::Unit(a));
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int k = 0; k < 3; ++k)
    wrench_of_spin_.col(3 + k) = spin(Eigen::Vector3d::Unit(pairs[k][0]) + Eigen::Vector3d::Unit(pairs[k][1])) -
                                 wrench_of_spin_.col(pairs[k][0]) - wrench_of_spin_.col(pairs[k][1]);
  // Per magnet and facet u_k: (f_n/P if counted) + u_k·(f_t, f_z)/(cos(π/K) μ P).
  piece_of_wrench_.resize(kRowsPerDock, 6);
  const double pull = params.magnet_pull_n, shear = std::cos(M_PI / kShearFacets) * params.magnet_friction * pull;
  int row = 0;
  for (const Eigen::Matrix<double, 3, 6>& magnet : magnets_)
    for (const bool with_pull : {false, true})
      for (int k = 0; k < kShearFacets; ++k, ++row) {
        const double angle = 2 * M_PI * k / kShearFacets;
        piece_of_wrench_.row(row) = (std::cos(angle) * magnet.row(1) + std::sin(angle) * magnet.row(2)) / shear;
        if (with_pull) piece_of_wrench_.row(row) += magnet.row(0) / pull;
      }
  wrenches_.resize(6 * e);
}

void DockConstraints::set_matrix(const Matrix6X& a) {
  if (a.rows() != 6 || a.cols() != 2 * n_)
    throw std::invalid_argument("dock constraints: allocation matrix must be 6 x " + std::to_string(2 * n_));
  wrench_of_x_.resize(wrench_of_force_.rows(), 2 * n_);
  for (int i = 0; i < n_; ++i)  // module i's thrust in S = (force rows of its two columns) (Fy_i, Fz_i)
    wrench_of_x_.middleCols(2 * i, 2).noalias() = wrench_of_force_.middleCols(3 * i, 3) * a.block(0, 2 * i, 3, 2);
  rows_.resize(static_cast<Eigen::Index>(docks()) * kRowsPerDock, 2 * n_);
  for (int e = 0; e < docks(); ++e)
    rows_.middleRows(e * kRowsPerDock, kRowsPerDock).noalias() = piece_of_wrench_ * wrench_of_x_.middleRows(6 * e, 6);
}

void DockConstraints::bounds(const Eigen::Vector3d& angular_velocity, Eigen::VectorXd& h) const {
  wrenches_.noalias() = wrench_of_spin_ * spin_monomials(angular_velocity);
  h.resize(rows_.rows());
  for (int e = 0; e < docks(); ++e) {
    auto part = h.segment(e * kRowsPerDock, kRowsPerDock);
    part.noalias() = -piece_of_wrench_ * wrenches_.segment<6>(6 * e);
    part.array() += utilisation_max_ * (1 - kMargin);
  }
}

double DockConstraints::worst_slack(const Eigen::VectorXd& x, const Eigen::VectorXd& h) const {
  wrenches_.noalias() = wrench_of_x_ * x;
  double worst = -std::numeric_limits<double>::infinity();
  for (int e = 0; e < docks(); ++e)
    for (int r = 0; r < kRowsPerDock; ++r)
      worst = std::max(worst, piece_of_wrench_.row(r).dot(wrenches_.segment<6>(6 * e)) - h[e * kRowsPerDock + r]);
  return worst;
}

double DockConstraints::peak_utilisation(const Eigen::VectorXd& x, const Eigen::Vector3d& angular_velocity,
                                         int* dock) const {
  if (x.size() != wrench_of_x_.cols()) throw std::invalid_argument("dock constraints: set_matrix() was not called");
  wrenches_.noalias() = wrench_of_x_ * x;
  wrenches_.noalias() += wrench_of_spin_ * spin_monomials(angular_velocity);
  double peak = 0;
  int worst = -1;
  for (int e = 0; e < docks(); ++e) {
    const double u = dock_utilisation(wrenches_.segment<6>(6 * e), magnets_, params_);
    if (u > peak || worst < 0) peak = u, worst = e;
  }
  if (dock) *dock = worst;
  return peak;
}

}  // namespace modopt::allocation
