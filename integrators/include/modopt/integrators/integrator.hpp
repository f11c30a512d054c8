#pragma once
// Time integration of an ODE y' = f(t, y) with quadratures q' = g(t, y), behind one interface:
// CVODE (Adams or BDF; dense or KLU sparse linear solver using the system's Jacobian pattern)
// and a fixed-step classical RK4. The simulation integrates the plant of paper Sec. II with
// them, the control effort ∫‖u‖₂dt being one of the quadratures. SUNDIALS types and return
// codes never leave cvode_integrator.cpp; a failure is an Outcome with a message.
#include "modopt/fields.hpp"
#include "modopt/outcome.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace modopt::integrators {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  virtual int quadrature_size() const { return 0; }
  virtual void rhs(double t, const double* y, double* ydot) = 0;
  virtual void quadratures(double, const double*, double*) {}
  // Both at once; systems whose quadratures reuse the right-hand side's work override this.
  virtual void rhs_and_quadratures(double t, const double* y, double* ydot, double* qdot) {
    rhs(t, y, ydot);
    quadratures(t, y, qdot);
  }
  // Compressed-column sparsity of ∂f/∂y and the values in that order.
  virtual void jacobian_pattern(std::vector<int>& colptr, std::vector<int>& rowind) const = 0;
  virtual void jacobian_values(double t, const double* y, double* values) = 0;
};

enum class Kind { rk4, cvode };
enum class Method { adams, bdf };
enum class LinearSolver { automatic, dense, klu };

constexpr double kMinRk4Step = 1e-6;  // s
// The steps RK4 takes over an interval with steps of at most h: whole and equal, one when the
// interval is shorter (a rounding's worth above a multiple of h is not one more).
long rk4_steps(double interval, double h);
// CVODE's tolerances (docs/parameters.md): tighter than these, the error tests meet the rounding
// of states of order 1 (rtol 1e-13 is the tightest the references use); looser, the steps jump
// the control period's transients and an effort is off by percents (rtol 1e308: 3.5 %).
constexpr double kTightestRelTol = 1e-13, kTightestAbsTol = 1e-15, kLoosestTol = 1e-3;

// kind, method, linear_solver and adams_fixed_point are set by the simulation's scheme
// (simulation/scheme.hpp); visit() lists the settings a user gives.
// The default is RK4 at h = 1.25 ms: on the plant, with the input jumping at every 200 Hz
// control update, CVODE restarts at order 1 each period and costs 10-40x more for the same
// effort (see tests/unit/test_simulation.cpp and bench_simulation).
struct Options {
  Kind kind = Kind::rk4;
  Method method = Method::adams;
  LinearSolver linear_solver = LinearSolver::automatic;
  int klu_from_states = 80;              // automatic: KLU from this many states on (dense below)
  bool adams_fixed_point = false;        // Adams with functional iteration (no Jacobian) instead of Newton
  std::optional<double> initial_step_s;  // unset: CVODE estimates it after every reset
  double rel_tol = 1e-8;
  double abs_tol = 1e-10;
  double rk4_step_s = 1.25e-3;  // the longest step (an interval shorter than it is one step); >= kMinRk4Step
  long max_steps = 100000;      // per advance() call
  template <class V>
  void visit(V& v) {
    v(field(rel_tol, "rel_tol", "", "cvode: relative tolerance", Range::closed(kTightestRelTol, kLoosestTol)));
    v(field(abs_tol, "abs_tol", "", "cvode: absolute tolerance", Range::closed(kTightestAbsTol, kLoosestTol)));
    v(field(rk4_step_s, "rk4_step_s", "s", "rk4: the longest step (split: in periods where a rotor saturates)",
            Range::closed_open(kMinRk4Step, std::numeric_limits<double>::infinity())));
    v(field(initial_step_s, "initial_step_s", "s", "cvode: first step after each reset (unset: estimated)",
            Range::positive()));
    v(field(max_steps, "max_steps", "", "cvode: steps per control period before it fails", Range::closed(1, 1e12)));
    v(field(klu_from_states, "klu_from_states", "", "cvode-bdf: the KLU sparse solver from this many states on",
            Range::closed(1, 1e9)));
  }
  void validate() const { check_ranges(*this); }
  // e.g. "cvode-adams-dense rtol=1e-08 atol=1e-10 initial_step_s=unset max_steps=100000", every
  // setting the kind uses at full precision (stamps).
  std::string describe() const;
};

struct Stats {
  long steps = 0;
  long rhs_evals = 0;
  long jacobian_evals = 0;
  long error_test_failures = 0;
  long convergence_failures = 0;
  Stats& operator+=(const Stats& o) {
    steps += o.steps, rhs_evals += o.rhs_evals, jacobian_evals += o.jacobian_evals;
    error_test_failures += o.error_test_failures, convergence_failures += o.convergence_failures;
    return *this;
  }
  // The counts since `earlier` (stats are cumulative totals).
  Stats since(const Stats& earlier) const {
    return {steps - earlier.steps, rhs_evals - earlier.rhs_evals, jacobian_evals - earlier.jacobian_evals,
            error_test_failures - earlier.error_test_failures, convergence_failures - earlier.convergence_failures};
  }
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Restarts at (t0, y0, q0); used at every control update, where the input jumps.
  virtual void reset(double t0, const double* y0, const double* q0) = 0;
  // Integrates to t_out, writing y and q: Outcome::completed, or Outcome::integrator_failure
  // (a failed step, a non-finite state or derivative) with message() the reason.
  virtual Outcome advance(double t_out, double* y, double* q) = 0;
  virtual const std::string& message() const = 0;
  virtual Stats stats() const = 0;
};

// Throws std::invalid_argument for bad options, std::runtime_error when SUNDIALS cannot build
// the solver. The integrator keeps a reference to system.
std::unique_ptr<Integrator> make_integrator(OdeSystem& system, const Options& options);

}  // namespace modopt::integrators
