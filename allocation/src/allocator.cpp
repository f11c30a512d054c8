#include "modopt/allocation/allocator.hpp"

#include "active_set.hpp"
#include "ipopt_backend.hpp"
#include "modopt/allocation/dock_active_set.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace modopt::allocation {

ForceLimits ForceLimits::from(const ModuleParams& p) {
  ForceLimits l;
  l.fy_max = p.fy_max_n();
  l.fz_min = 0.0;
  l.fz_max = p.fz_max_n();
  l.thrust_max = p.fz_max_n();
  l.tan_roll_max = std::tan(p.roll_limit_rad);
  return l;
}

void ForceLimits::validate() const {
  require_positive(fy_max, "fy_max");
  require_positive(fz_max, "fz_max");
  require_positive(thrust_max, "thrust_max");
  require_positive(tan_roll_max, "tan_roll_max");
  if (!std::isfinite(fz_min) || fz_min < 0 || fz_min >= fz_max)
    throw std::invalid_argument("fz_min must lie in [0, fz_max)");
}

double residual_floor(const ForceLimits& limits, const Matrix6X& a) {
  // One rounding unit of the structure's largest thrust (every module at its limit). Below it a
  // residual is the rounding of forces, not a wrench unmet: relative to a zero wrench alone the
  // limit was 0, and Ipopt's distribution of it, 1.1e-16 N off on rect:2x3, failed. It lies far
  // below any weight the structure lifts (a limit of 2.9e-15 N on rect:2x3, which weighs 2.35 N).
  const double capacity = static_cast<double>(a.cols() / 2) * std::max(limits.fz_max, limits.thrust_max);
  return std::numeric_limits<double>::epsilon() * capacity;
}

double residual_limit(const Options& o, const ForceLimits& limits, const Matrix6X& a, const Vector6& w,
                      const Eigen::VectorXd& x) {
  const double terms = (a.cwiseAbs() * x.cwiseAbs()).maxCoeff();
  return std::max(o.tolerance * std::max(w.cwiseAbs().maxCoeff(), terms), residual_floor(limits, a)) *
         std::sqrt(static_cast<double>(a.cols()) + 1.0);
}

const char* to_string(Backend b) {
  switch (b) {
    case Backend::active_set: return "active-set";
    case Backend::ipopt: return "ipopt";
    case Backend::ipopt_cone: return "ipopt-cone";
  }
  return "?";
}

std::vector<std::string> backend_names() {
  return {to_string(Backend::active_set), to_string(Backend::ipopt), to_string(Backend::ipopt_cone)};
}

Backend parse_backend(const std::string& name) {
  for (Backend b : {Backend::active_set, Backend::ipopt, Backend::ipopt_cone})
    if (name == to_string(b)) return b;
  throw std::invalid_argument("unknown allocator '" + name + "' (known: " + join_names(backend_names()) + ")");
}

std::unique_ptr<Allocator> make_allocator(Backend backend, const ForceLimits& limits, const Options& options,
                                          const DockModel& docks) {
  limits.validate();
  options.validate();
  std::optional<DockConstraints> constraints;
  if (options.dock_utilisation_max) {
    if (!docks.structure) throw std::invalid_argument("dock_utilisation_max needs the structure whose docks it limits");
    constraints.emplace(*docks.structure, docks.params, *options.dock_utilisation_max);
  }
  if (backend == Backend::active_set)
    return constraints ? std::unique_ptr<Allocator>(
                             std::make_unique<DockActiveSetAllocator>(limits, options, std::move(*constraints)))
                       : std::make_unique<ActiveSetAllocator>(limits, options);
  return make_ipopt_allocator(limits, options, backend == Backend::ipopt_cone, std::move(constraints));
}

void Allocator::solve_forces_found(const Vector6&, const InteriorFound[2], Result&) {
  throw std::logic_error("allocator " + name() + " has no fast path");
}

void Allocator::take_found(const Vector6&, const InteriorFound[2], Result&) {
  throw std::logic_error("allocator " + name() + " has no fast path");
}

void min_norm_solve(const Matrix6X& a, const Vector6& wrench, Eigen::VectorXd& x) {
  const Eigen::Matrix<double, 6, 6> g = a * a.transpose();
  x.noalias() = a.transpose() * g.ldlt().solve(wrench);
}

}  // namespace modopt::allocation
