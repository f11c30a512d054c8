#pragma once
// Module force distribution, the QP of eq. (6):
//     min ½‖x‖²   s.t.  A(k) x = W*,   F_min ≤ x ≤ F_max
// with x = (Fy_0, Fz_0, ..., Fy_{n-1}, Fz_{n-1}) and A(k) the 6x2n allocation matrix.
// Every backend sits behind Allocator; backends are chosen by name and their solver types never
// appear here. "ipopt-cone" solves the same objective under the physical per-module limits
// (‖F_i‖ ≤ 4 f_max, |Fy_i| ≤ tan(φ_max) Fz_i) instead of the box.
#include "modopt/params.hpp"
#include "modopt/structure.hpp"

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace modopt::allocation {

// Per-module limits, newtons; identical for every module.
struct ForceLimits {
  double fy_max = 0;   // box: |Fy_i| ≤ fy_max
  double fz_min = 0;   // box: fz_min ≤ Fz_i ≤ fz_max
  double fz_max = 0;
  double thrust_max = 0;    // cone: ‖F_i‖ ≤ thrust_max
  double tan_roll_max = 0;  // cone: |Fy_i| ≤ tan_roll_max · Fz_i
  static ForceLimits from(const ModuleParams& p);
  void validate() const;
};

enum class Status { solved, infeasible, failed };
const char* to_string(Status s);

struct Result {
  Status status = Status::failed;
  Eigen::VectorXd forces;  // 2n, module order (Fy_i, Fz_i)
  double objective = 0;    // ½‖x‖²
  double residual = 0;     // ‖A x − W*‖₂
  int iterations = 0;
  double solve_time_s = 0;
  std::string message;     // why, when not solved
};

struct Options {
  double tolerance = 1e-12;  // relative to the wrench and bound scale
  int max_iterations = 200;
  bool warm_start = true;
  bool verbose = false;      // solver output on stdout (Ipopt)
  void validate() const;
};

class Allocator {
 public:
  virtual ~Allocator() = default;
  virtual std::string name() const = 0;
  // Sets the configuration's allocation matrix (6 x 2n); resets any warm start.
  virtual void set_matrix(const Matrix6X& a) = 0;
  // Solves for W*; `out` is reused across calls (no allocation once sized).
  virtual void solve(const Vector6& wrench, Result& out) = 0;
  // Which limits the backend enforces ("box" or "cone").
  virtual bool uses_cone() const { return false; }
};

// Names: "active-set" (dedicated exact solver, the default), "ipopt", "ipopt-cone".
std::vector<std::string> allocator_names();
const char* default_allocator();
// Throws std::invalid_argument for an unknown backend name, listing the known ones.
void check_allocator_name(const std::string& name);
// Throws std::invalid_argument for an unknown name, listing the known ones.
std::unique_ptr<Allocator> make_allocator(const std::string& name, const ForceLimits& limits,
                                          const Options& options = {});

// Unconstrained minimum-norm solve x = Aᵀ(AAᵀ)⁻¹w (the speed floor; ignores bounds).
void min_norm_solve(const Matrix6X& a, const Vector6& wrench, Eigen::VectorXd& x);

}  // namespace modopt::allocation
