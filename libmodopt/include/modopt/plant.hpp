#pragma once
// Plant of paper Sec. II: the structure's rigid-body dynamics driven by the module thrusts, plus
// each quadrotor's roll about its module x-axis, I_x φ̈_i = M_xi. Rotor forces come from the
// held module commands (F_i*, φ_i*) through the onboard roll PD and the mixer of eq. (7),
// saturated to [0, f_max]; the thrust of module i acts along R_Mi (0, −sin φ_i, cos φ_i)
// (module_control.hpp). Quadratures: effort ∫‖u‖₂ and ∫‖p − p*‖² dt.
// The plant is the model and its held inputs; integrators (integrators/, and the split scheme
// of simulation/) advance its state.
#include "modopt/config.hpp"
#include "modopt/controller.hpp"
#include "modopt/module_control.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <Eigen/Core>
#include <vector>

namespace modopt {

// What eq. (7) asks of the rotors at one instant.
struct RotorUse {
  int saturated = 0;        // rotors commanded outside [0, f_max]
  double peak_force_n = 0;  // the largest commanded rotor force, before saturation
};

// The plant's state y, 13 + 2n values: p (3, world), v (3, world), q (4, w x y z: S -> W),
// Ω (3, in S), then (φ_i, φ̇_i) for each module i.
constexpr int kRigidStates = 13;
namespace state {
constexpr int kPosition = 0, kVelocity = 3, kAttitude = 6, kAngularVelocity = 10;
constexpr int roll(int module) { return kRigidStates + 2 * module; }
constexpr int roll_rate(int module) { return roll(module) + 1; }
constexpr int size(int modules) { return roll(modules); }
}  // namespace state

// Rigid-body part of y as controller input (normalises q).
RigidBodyState rigid_state(const double* y);
void set_rigid_state(const RigidBodyState& x, double* y);

// Where module i sits in S and which way its thrust tilts, for the configuration set.
struct ModuleGeometry {
  double x, y;      // r_i in S (z = 0), m
  ThrustAxis axis;  // from k_i
};
// r_i × F in S for r_i = (x, y, 0).
inline Eigen::Vector3d moment_about_centre(const ModuleGeometry& g, const Eigen::Vector3d& f) {
  return {g.y * f.z(), -g.x * f.z(), g.x * f.y() - g.y * f.x()};
}

class Plant {
 public:
  // The plant borrows s and reference: both must outlive it, so temporaries are refused (the
  // deleted overloads). Without a reference the error quadrature is zero.
  Plant(const Structure& s, const Config& k, const RollGains& roll_gains);
  Plant(const Structure& s, const Config& k, const RollGains& roll_gains, const Trajectory& reference);
  Plant(Structure&&, const Config&, const RollGains&) = delete;
  Plant(Structure&&, const Config&, const RollGains&, const Trajectory&) = delete;
  Plant(const Structure&, const Config&, const RollGains&, Trajectory&&) = delete;

  void set_config(const Config& k);
  int modules() const { return n_; }
  int state_size() const { return state::size(n_); }
  static constexpr int quadrature_size() { return 2; }
  const Structure& structure() const { return s_; }
  const RollGains& roll_gains() const { return gains_; }
  const RotorMixer& mixer() const { return mixer_; }
  const std::vector<ModuleGeometry>& geometry() const { return geometry_; }
  // Held commands (zero-order hold between control updates).
  std::vector<ModuleCommand>& commands() { return commands_; }
  const std::vector<ModuleCommand>& commands() const { return commands_; }

  void rhs(double t, const double* y, double* ydot) const;
  void quadratures(double t, const double* y, double* qdot) const;
  void rhs_and_quadratures(double t, const double* y, double* ydot, double* qdot) const;
  // The same with p*(t) given, as reference_position(t) returned it (PlantOde keeps the last).
  void rhs_and_quadratures(const Eigen::Vector3d& reference, const double* y, double* ydot, double* qdot) const;
  // Sparsity of ∂f/∂y in compressed columns: the rigid block is dense (13x13), module i's two
  // columns touch v̇, Ω̇ and its own two rows.
  void jacobian_pattern(std::vector<int>& colptr, std::vector<int>& rowind) const;
  // Values in pattern order (analytic for module columns, finite differences for the rigid block).
  void jacobian_values(double t, const double* y, double* values) const;

  // Over all modules at state y: the rotors commanded outside [0, f_max] and the largest
  // commanded rotor force (the run's margins, docs/results.md).
  RotorUse rotor_use(const double* y) const;

  // Sec. II: the 13 rigid-state derivatives of y under the module force and moment sums in S.
  void rigid_rhs(const double* y, const Eigen::Vector3d& force, const Eigen::Vector3d& moment, double* rigid_dot) const;
  Eigen::Vector3d reference_position(double t) const;  // p*(t); zero without a reference
  bool has_reference() const { return reference_ != nullptr; }
  // ‖p − p*‖² for the rigid states of y and p* = reference; zero without a reference.
  double error_rate(const Eigen::Vector3d& reference, const double* y) const;

 private:
  Plant(const Structure& s, const Config& k, const RollGains& roll_gains, const Trajectory* reference);
  struct ModuleForce {
    Eigen::Vector3d force;  // in S
    double roll_accel;      // φ̈
    double rotor_norm2;     // Σ_j f_ij²
  };
  ModuleForce module_force(int i, double roll, double roll_rate) const;
  // Roll PD and mixer of module i at (φ, φ̇), with sin φ and cos φ given.
  MixResult mix(int i, double roll, double roll_rate, double sin_roll, double cos_roll) const;
  struct ModuleSums {
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();  // in S
    double rotor_norm2 = 0;                                                             // over all rotors
  };
  // The sums over the modules at state y; writes the roll rows of ydot when given.
  ModuleSums module_sums(const double* y, double* ydot) const;

  const Structure& s_;
  Config k_;
  RollGains gains_;
  RotorMixer mixer_;
  const Trajectory* reference_;
  int n_;
  Eigen::Matrix3d inertia_inv_;
  std::vector<ModuleGeometry> geometry_;
  std::vector<ModuleCommand> commands_;
};

}  // namespace modopt
