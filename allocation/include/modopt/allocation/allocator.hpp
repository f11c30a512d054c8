#pragma once
// Module force distribution, the QP of eq. (6):
//     min ½‖x‖²   s.t.  A(k) x = W*,   F_min ≤ x ≤ F_max
// with x = (Fy_0, Fz_0, ..., Fy_{n-1}, Fz_{n-1}) and A(k) the 6x2n allocation matrix.
// Every backend sits behind Allocator; backends are chosen by `Backend` and their solver types
// never appear here. Outcomes use the one vocabulary of modopt/outcome.hpp: `completed` (a
// distribution within `Options::tolerance`), `infeasible` only with a certificate (a Farkas
// direction of the box), `iteration_limit`, or `solver_failure`. "ipopt-cone" solves the same objective under the
// physical per-module limits (‖F_i‖ ≤ 4 f_max, |Fy_i| ≤ tan(φ_max) Fz_i) instead of the box.
#include "modopt/allocation/interior_path.hpp"
#include "modopt/dock_loads.hpp"
#include "modopt/outcome.hpp"
#include "modopt/params.hpp"
#include "modopt/structure.hpp"

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace modopt::allocation {

// Per-module limits, newtons; identical for every module.
struct ForceLimits {
  double fy_max = 0;  // box: |Fy_i| ≤ fy_max
  double fz_min = 0;  // box: fz_min ≤ Fz_i ≤ fz_max
  double fz_max = 0;
  double thrust_max = 0;    // cone: ‖F_i‖ ≤ thrust_max
  double tan_roll_max = 0;  // cone: |Fy_i| ≤ tan_roll_max · Fz_i
  static ForceLimits from(const ModuleParams& p);
  void validate() const;
};

enum class Backend { active_set, ipopt, ipopt_cone };
const char* to_string(Backend b);  // "active-set", "ipopt", "ipopt-cone"
// Throws std::invalid_argument for an unknown name, listing the known ones.
Backend parse_backend(const std::string& name);
std::vector<std::string> backend_names();
constexpr Backend kDefaultBackend = Backend::active_set;

struct Result {
  Outcome status = Outcome::not_run;
  Eigen::VectorXd forces;  // 2n, module order (Fy_i, Fz_i)
  double objective = 0;    // ½‖x‖²
  double residual = 0;     // ‖A x − W*‖₂
  int iterations = 0;
  std::string message;  // why, when not solved
  // With dock limits (Options::dock_utilisation_max): the exact largest dock utilisation of
  // `forces` (dock_utilisation, not the polygon of the constraints), and that dock; else 0 and -1.
  double dock_utilisation = 0;
  int worst_dock = -1;
};

// Settings that change an answer are all here, and all in describe() (the results stamp).
struct Options {
  // One meaning for every backend: a distribution is accepted when
  //   ‖A x − W*‖∞ ≤ max(tolerance · max(‖W*‖∞, ‖|A| |x|‖∞), ε · n F_max) · √(2n + 1)
  // (residual_limit): relative to the wrench asked for and to the terms of A x, never to the
  // force limits but for the floor ε n F_max (ε the double's rounding unit, n F_max the largest
  // thrust), which accepts a zero or subnormal wrench. The active-set solver iterates to it (in
  // each of its two 3-row parts, with the terms of that part: stricter); Ipopt gets it as its
  // `tol` and its answer is then checked against it.
  double tolerance = 1e-12;
  int max_iterations = 200;
  bool warm_start = true;
  double ipopt_mu_target = 1e-14;  // Ipopt's final barrier parameter (accuracy against the bounds)
  bool verbose = false;            // solver output on stdout (Ipopt); does not change an answer
  // Dock-aware allocation: every dock's utilisation ≤ this (docs/dock_loads.md), as linear
  // inequalities added to eq. (6) by every backend. Unset (the default): the paper's eq. (6), and
  // the field is left out of the stamp so that earlier results files still resume.
  std::optional<double> dock_utilisation_max;
  template <class V>
  void visit(V& v) {
    // Ranges in which every backend flies: on formL along lissajous a tolerance of 5e-16 (Ipopt's
    // tol at a few rounding units) failed both Ipopt backends at t = 0 and 1e-15 flew; an
    // ipopt_mu_target of 2e-7 failed ipopt-cone at t = 0 and 9.9e-8 flew. Each range ends a
    // factor 10 or more inside.
    v(field(tolerance, "tolerance", "", "relative wrench residual a distribution is accepted within",
            Range::closed_open(1e-14, 1e-2)));
    v(field(max_iterations, "max_iterations", "", "iterations of one solve", Range::closed(1, 100000)));
    v(field(warm_start, "warm_start", "", "start each solve from the previous active set"));
    v(field(ipopt_mu_target, "ipopt_mu_target", "", "Ipopt's final barrier parameter", Range::open(0.0, 1e-8)));
    v(field(dock_utilisation_max, "dock_utilisation_max", "",
            "dock-aware allocation: every dock's utilisation at most this (unset: no dock limit)", Range::positive(),
            /*stamped=*/dock_utilisation_max.has_value()));
    v(field(verbose, "verbose", "", "Ipopt's output on stdout", Range::any(), /*stamped=*/false));
  }
  void validate() const { check_ranges(*this); }
  std::string describe() const { return describe_fields(*this); }  // every field that changes an answer
};

// ε n F_max: the rounding of the structure's largest thrust under `limits`, A being 6 x 2n.
double residual_floor(const ForceLimits& limits, const Matrix6X& a);
// The residual bound of Options::tolerance for A (6 x 2n), W* and the forces x (2n), floored at
// the rounding of the structure's largest thrust under `limits`.
double residual_limit(const Options& options, const ForceLimits& limits, const Matrix6X& a, const Vector6& wrench,
                      const Eigen::VectorXd& x);

class Allocator {
 public:
  virtual ~Allocator() = default;
  virtual std::string name() const = 0;
  // Sets the configuration's allocation matrix (6 x 2n); resets any warm start.
  virtual void set_matrix(const Matrix6X& a) = 0;
  // Solves for W*; `out` is reused across calls (no allocation once sized).
  virtual void solve(const Vector6& wrench, Result& out) = 0;
  // solve for a caller that reads only the distribution (status, forces, message, dock
  // utilisation), such as the simulation's step loop: a backend may then leave objective and
  // residual unset, which costs it a 6 x 2n product per solve. The forces are solve's, bit for bit.
  virtual void solve_forces(const Vector6& wrench, Result& out) { solve(wrench, out); }
  // Which limits the backend enforces ("box" or "cone").
  virtual bool uses_cone() const { return false; }
  // The structure's angular velocity ω in S (rad/s) for the solves that follow: with dock limits
  // the centripetal part of the dock loads depends on it (module_loads); the caller (the
  // simulator, at each control update) knows the state, the allocator does not. Without dock
  // limits it changes nothing.
  virtual void set_angular_velocity(const Eigen::Vector3d& angular_velocity) { (void)angular_velocity; }
  // The fast path as data (interior_path.hpp) for the matrix of set_matrix, or null when the
  // backend has none (only active-set without dock limits has one). Valid until set_matrix.
  virtual const InteriorPath* interior_path() const { return nullptr; }
  // solve_forces, and the warm start it leaves, bit for bit, for a caller that has taken
  // interior_path's fast path for both parts of `wrench` (found[p] for part p): an accepted part
  // is taken as found, a refused one goes to the exact solver without the fast path again. Only
  // with interior_path.
  virtual void solve_forces_found(const Vector6& wrench, const InteriorFound found[2], Result& out);
  // solve_forces_found where the fast path accepted both parts, for a caller that keeps the forces
  // where found points (the batched simulator's lanes): the warm start and out's status,
  // iterations and message as solve_forces_found leaves them, but out.forces is not written. A
  // wrench that is not finite throws, as in solve_forces. Only with interior_path.
  virtual void take_found(const Vector6& wrench, const InteriorFound found[2], Result& out);
};

// What dock limits need: the structure (positions, mass, inertia; it must outlive the allocator)
// and its docks' magnets.
struct DockModel {
  const Structure* structure = nullptr;
  DockParams params;
};

// active-set: the dedicated exact solver (the default); ipopt: the box through Ipopt (MUMPS);
// ipopt-cone: the physical cone through Ipopt. With Options::dock_utilisation_max each adds the
// dock limits of `docks` (DockConstraints): active-set through the dual active-set method, the
// Ipopt backends as linear constraints of the NLP. Throws std::invalid_argument on bad limits or
// options, or a dock limit without a structure.
std::unique_ptr<Allocator> make_allocator(Backend backend, const ForceLimits& limits, const Options& options = {},
                                          const DockModel& docks = {});

// Unconstrained minimum-norm solve x = Aᵀ(AAᵀ)⁻¹w (the speed floor; ignores bounds).
void min_norm_solve(const Matrix6X& a, const Vector6& wrench, Eigen::VectorXd& x);

}  // namespace modopt::allocation
