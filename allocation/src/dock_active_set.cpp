#include "modopt/allocation/dock_active_set.hpp"

#include "active_set.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace modopt::allocation {

DockActiveSetAllocator::DockActiveSetAllocator(const ForceLimits& limits, const Options& options, DockConstraints docks)
    : limits_(limits), options_(options), docks_(std::move(docks)),
      box_(std::make_unique<ActiveSetAllocator>(limits, options)) {}

DockActiveSetAllocator::~DockActiveSetAllocator() = default;

void DockActiveSetAllocator::set_matrix(const Matrix6X& a) {
  box_->set_matrix(a);  // checks the shape
  docks_.set_matrix(a);
  a_ = a;
  const Eigen::Index nx = a.cols(), rows = docks_.rows().rows();
  e_ = a.transpose();
  c_.setZero(nx, 2 * nx + rows);
  c_.leftCols(nx).setIdentity();
  c_.middleCols(nx, nx) = -Eigen::MatrixXd::Identity(nx, nx);
  c_.rightCols(rows) = -docks_.rows().transpose();
  c_bounds_.resize(2 * nx + rows);
  for (Eigen::Index i = 0; i < nx; i += 2) {
    c_bounds_[i] = -limits_.fy_max, c_bounds_[i + 1] = limits_.fz_min;
    c_bounds_[nx + i] = -limits_.fy_max, c_bounds_[nx + i + 1] = -limits_.fz_max;
  }
  solver_.set_problem(Eigen::MatrixXd::Identity(nx, nx), 6, c_.cols());  // a fresh warm start
  dual_.x.resize(nx), dual_.equality_multipliers.resize(6), dual_.inequality_multipliers.resize(c_.cols());
  dual_.certificate_equalities.resize(6), dual_.certificate_inequalities.resize(c_.cols());  // no allocation in solve
  zero_.setZero(nx);
}

void DockActiveSetAllocator::solve(const Vector6& w, Result& out) {
  if (a_.cols() == 0) throw std::logic_error("active-set allocator: set_matrix() was not called");
  used_dual_ = false;
  out.dock_utilisation = 0, out.worst_dock = -1;
  box_->solve(w, out);                           // throws for a wrench that is not finite
  if (out.status != Outcome::completed) return;  // the box alone cannot: its certificate holds here too
  docks_.bounds(omega_, h_);
  if (docks_.worst_slack(out.forces, h_) > 0) {
    used_dual_ = true;
    c_bounds_.tail(h_.size()) = -h_;
    solver_.solve(zero_, e_, w, c_, c_bounds_, options_.max_iterations, options_.warm_start, dual_);
    out.iterations += dual_.iterations;
    if (dual_.status != Outcome::completed) {
      // The certificate is of the rows, which are tighter than the exact utilisation: say so, and
      // what the box distribution (still in out.forces) reaches exactly.
      out.message = dual_.status == Outcome::infeasible
                        ? "no distribution in the box keeps every dock within utilisation " +
                              format_number(docks_.utilisation_max()) +
                              " as the dock rows bound it (each shear circle by the regular " +
                              std::to_string(DockConstraints::kShearFacets) + "-gon inside it, up to " +
                              format_number(1 / std::cos(M_PI / DockConstraints::kShearFacets)) +
                              " times the exact utilisation; the box distribution's is " +
                              format_number(docks_.peak_utilisation(out.forces, omega_)) +
                              ") (Farkas certificate: " + dual_.message + ")"
                        : "dock-aware allocation: " + dual_.message;
      out.status = dual_.status;
      out.forces.setConstant(std::numeric_limits<double>::quiet_NaN());
      out.objective = out.residual = std::numeric_limits<double>::infinity();
      return;
    }
    out.forces = dual_.x;
    out.objective = 0.5 * out.forces.squaredNorm();
    out.residual = (a_ * out.forces - w).norm();
    const double limit = residual_limit(options_, limits_, a_, w, out.forces);
    if ((a_ * out.forces - w).cwiseAbs().maxCoeff() > limit) {
      out.status = Outcome::solver_failure;
      out.message = "dock-aware allocation: the wrench residual exceeds its limit " + format_number(limit);
      return;
    }
  }
  out.dock_utilisation = docks_.peak_utilisation(out.forces, omega_, &out.worst_dock);
}

}  // namespace modopt::allocation
