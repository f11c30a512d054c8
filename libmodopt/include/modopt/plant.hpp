#pragma once
// Plant of paper Sec. II: the structure's rigid-body dynamics driven by the module thrusts, plus
// each quadrotor's roll about its module x-axis, I_x φ̈_i = M_xi. Rotor forces come from the
// held module commands (F_i*, φ_i*) through the onboard roll PD and the mixer, saturated to
// [0, f_max]; the thrust of module i acts along R_Mi (0, −sin φ_i, cos φ_i).
//
// State y (13 + 2n): p (3, world), v (3, world), q (4, w x y z: S -> W), Ω (3, in S),
// then (φ_i, φ̇_i) per module. Quadratures: effort ∫‖u‖₂ and ∫‖p − p*‖² dt.
#include "modopt/config.hpp"
#include "modopt/controller.hpp"
#include "modopt/module_control.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <Eigen/Core>
#include <vector>

namespace modopt {

constexpr int kRigidStates = 13;

// A module's held command: the allocated force in M_i (N) and the roll set point φ_i* (rad),
// with the sine and cosine of φ_i* that the plant evaluates rolls about. Only the two factories
// build one, so the sine and cosine always belong to the set point.
class ModuleCommand {
 public:
  ModuleCommand() = default;  // no force, zero roll
  // φ* = desired_roll(fy, fz); its sine and cosine from (−Fy, Fz)/‖F‖ unless φ* is clamped.
  static ModuleCommand for_force(double fy, double fz, double roll_limit_rad);
  // Any set point, independent of the force (open-loop use, tests).
  static ModuleCommand with_roll(double fy, double fz, double roll);
  double fy() const { return fy_; }
  double fz() const { return fz_; }
  double roll() const { return roll_; }
  double sin_roll() const { return sin_roll_; }
  double cos_roll() const { return cos_roll_; }

 private:
  double fy_ = 0, fz_ = 0, roll_ = 0, sin_roll_ = 0, cos_roll_ = 1;
};

class Plant {
 public:
  Plant(const Structure& s, const Config& k, const RollGains& roll_gains, const Trajectory* reference);

  void set_config(const Config& k);
  int state_size() const { return kRigidStates + 2 * n_; }
  static constexpr int quadrature_size() { return 2; }
  // Held commands (zero-order hold between control updates).
  std::vector<ModuleCommand>& commands() { return commands_; }

  void rhs(double t, const double* y, double* ydot) const;
  void quadratures(double t, const double* y, double* qdot) const;
  void rhs_and_quadratures(double t, const double* y, double* ydot, double* qdot) const;
  // Sparsity of ∂f/∂y in compressed columns: the rigid block is dense (13x13), module i's two
  // columns touch v̇, Ω̇ and its own two rows.
  void jacobian_pattern(std::vector<int>& colptr, std::vector<int>& rowind) const;
  // Values in pattern order (analytic for module columns, finite differences for the rigid block).
  void jacobian_values(double t, const double* y, double* values) const;

  // Rotors commanded outside [0, f_max] at state y, over all modules.
  int saturated_rotors(const double* y) const;

  // One hold period [t, t + h] by the split scheme: while no rotor saturates, each roll loop is
  // linear with a constant set point, so (φ_i − φ_i*, φ̇_i) advances exactly by exp(A τ); the
  // module forces are then known functions of time, the rigid body takes `substeps` RK4 steps
  // driven by them at each step's start, middle and end, and the effort and error quadratures use
  // the same nodes (Simpson). Returns false, with y and q untouched, when a rotor saturates or a
  // roll error exceeds 0.25 rad at a node; the caller then integrates the period with the full RHS.
  bool advance_split(double t, double h, int substeps, double* y, double* q);

 private:
  struct ModuleForce {
    Eigen::Vector3d force;   // in S
    double roll_accel;       // φ̈
    double rotor_norm2;      // Σ_j f_ij²
  };
  ModuleForce module_force(int i, double roll, double roll_rate) const;
  // Onboard roll PD and mixer of module i at (φ, φ̇), with sin φ and cos φ given.
  MixResult mix(int i, double roll, double roll_rate, double sin_roll, double cos_roll) const;
  void rigid_rhs(const double* y, const Eigen::Vector3d& f, const Eigen::Vector3d& m, double* out) const;
  void sum_forces(const double* y, Eigen::Vector3d& f, Eigen::Vector3d& m) const;
  struct NodeSums {
    Eigen::Vector3d force, moment;  // in S
    double u_norm = 0;              // ‖u‖₂ over all rotors
    bool ok = false;                // false: a rotor saturates or a roll error is large
  };
  // Split scheme (plant_split.cpp): the sums with every roll error at propagator · e_start.
  NodeSums split_node(const Eigen::Matrix2d& propagator) const;
  Eigen::Vector3d reference_position(double t) const;  // p*(t); zero without a reference
  // ‖p − p*‖² of the rigid state for p* = reference; zero without a reference.
  double error_rate(const Eigen::Vector3d& reference, const double* rigid) const;

  const Structure& s_;
  Config k_;
  RollGains gains_;
  const Trajectory* reference_;
  int n_;
  Eigen::Matrix3d inertia_inv_;
  std::vector<ModuleCommand> commands_;
  // Split scheme: roll-error propagators for the cached substep length, and flat per-module
  // arrays (geometry per configuration, commands and roll errors per period) so that the node
  // loop stays free of branches and small objects.
  struct SplitWorkspace {
    double h = -1;
    Eigen::Matrix2d half, full;
    std::vector<double> e0, e1, sin_ref, cos_ref, fy, fz, px, py, kx, ky;
  } split_;
};

// Rigid-body part of y as controller input (normalises q).
RigidBodyState rigid_state(const double* y);
void set_rigid_state(const RigidBodyState& x, double* y);

}  // namespace modopt
