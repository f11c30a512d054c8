#include "modopt/integrators/integrator.hpp"

#include "cvode_integrator.hpp"
#include "rk4_integrator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace modopt::integrators {

void Options::validate() const {
  if (!(std::isfinite(rel_tol) && rel_tol > 0)) throw std::invalid_argument("integrator rel_tol must be positive");
  if (!(std::isfinite(abs_tol) && abs_tol > 0)) throw std::invalid_argument("integrator abs_tol must be positive");
  if (!(std::isfinite(rk4_step_s) && rk4_step_s > 0)) throw std::invalid_argument("rk4 step must be positive");
  if (max_steps < 1) throw std::invalid_argument("integrator max_steps must be at least 1");
  if (split_substeps < 1 || split_substeps > 1000) throw std::invalid_argument("split substeps must lie in [1, 1000]");
}

std::string Options::describe() const {
  std::ostringstream out;
  if (kind == Kind::rk4) {
    out << "rk4 h=" << rk4_step_s;
  } else if (kind == Kind::split) {
    out << "split substeps=" << split_substeps << " (rk4 h=" << rk4_step_s << " where rotors saturate)";
  } else {
    out << "cvode-" << (method == Method::adams ? "adams" : "bdf") << '-'
        << (adams_fixed_point && method == Method::adams ? "fixedpoint"
            : linear_solver == LinearSolver::dense     ? "dense"
            : linear_solver == LinearSolver::klu       ? "klu"
                                                       : "auto")
        << " rtol=" << rel_tol << " atol=" << abs_tol;
  }
  return out.str();
}

Options parse_integrator(const std::string& name) {
  Options o;
  if (name == "split") return o;
  if (name == "rk4") {
    o.kind = Kind::rk4;
    return o;
  }
  o.kind = Kind::cvode;
  if (name == "cvode") o.adams_fixed_point = true;
  else if (name == "cvode-bdf") o.method = Method::bdf;
  else if (name == "cvode-dense") o.linear_solver = LinearSolver::dense;
  else if (name == "cvode-klu") o.linear_solver = LinearSolver::klu;
  else throw std::invalid_argument("unknown integrator '" + name + "' (known: split, rk4, cvode, cvode-bdf, cvode-dense, cvode-klu)");
  return o;
}

std::unique_ptr<Integrator> make_integrator(OdeSystem& system, const Options& options) {
  options.validate();
  if (options.kind == Kind::rk4) return std::make_unique<Rk4Integrator>(system, options);
  if (options.kind == Kind::split)
    throw std::invalid_argument("the split integrator needs the plant; the simulator builds it");
  return make_cvode_integrator(system, options);
}

}  // namespace modopt::integrators
