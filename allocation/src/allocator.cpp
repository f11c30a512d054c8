#include "modopt/allocation/allocator.hpp"

#include "active_set.hpp"
#include "ipopt_backend.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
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

void Options::validate() const {
  require_positive(tolerance, "allocation tolerance");
  if (max_iterations < 1) throw std::invalid_argument("allocation max_iterations must be at least 1");
}

const char* to_string(Status s) {
  switch (s) {
    case Status::solved: return "solved";
    case Status::infeasible: return "infeasible";
    case Status::failed: return "failed";
  }
  return "?";
}

std::vector<std::string> allocator_names() { return {"active-set", "ipopt", "ipopt-cone"}; }
const char* default_allocator() { return "active-set"; }

void check_allocator_name(const std::string& name) {
  const auto names = allocator_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  throw std::invalid_argument("unknown allocator '" + name + "' (known: " + join_names(names) + ")");
}

std::unique_ptr<Allocator> make_allocator(const std::string& name, const ForceLimits& limits,
                                          const Options& options) {
  check_allocator_name(name);
  limits.validate();
  options.validate();
  if (name == "active-set") return std::make_unique<ActiveSetAllocator>(limits, options);
  return make_ipopt_allocator(limits, options, name == "ipopt-cone");
}

void min_norm_solve(const Matrix6X& a, const Vector6& wrench, Eigen::VectorXd& x) {
  const Eigen::Matrix<double, 6, 6> g = a * a.transpose();
  x.noalias() = a.transpose() * g.ldlt().solve(wrench);
}

}  // namespace modopt::allocation
