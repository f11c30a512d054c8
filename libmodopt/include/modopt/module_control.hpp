#pragma once
// Module level of the controller (paper Sec. III-C and III-D): from an allocated module force
// F_i* = (Fy, Fz) in M_i to the held command with its desired roll φ_i*, the thrust along the
// current roll, the onboard roll PD, the rotor forces of eq. (7),
//   f_ij = F_i/4 + M_xi/(4 y_ij),  y_ij = (+d, +d, −d, −d),  saturated to [0, f_max],
// and the direction R_Mi (0, −sin φ_i, cos φ_i) of the thrust in S. Each law is written once,
// here: the plant's right-hand side, its Jacobian and the split scheme's nodes all use these
// helpers (inline, because they run for every module at every evaluation).
// The roll PD is the quadrotor's onboard loop; its gains are acceleration-level (rad/s² per rad).
#include "modopt/params.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>

namespace modopt {

// Roll loop: ω_n = 120 rad/s (19 Hz), critically damped. The structure's attitude loop
// (KR = 5, KΩ = 3) has ω ≈ 2.2 rad/s and the position loop ≈ 3.2 rad/s; the paper's controller
// assumes instantaneous lateral forces, and the roll lag (≈ 2/ω_n = 17 ms) is what remains of
// that assumption: on `lissajous` (lateral jerk up to 8 m/s³) it costs ≈ 8 mm RMS of tracking,
// against 23 mm at ω_n = 40 rad/s. 19 Hz is within a Crazyflie-class attitude bandwidth.
struct RollGains {
  double kp = 14400.0;  // 1/s²
  double kd = 240.0;    // 1/s
  template <class V>
  void visit(V& v) {
    v(field(kp, "kp", "1/s^2", "onboard roll PD: proportional gain", Range::positive()));
    v(field(kd, "kd", "1/s", "onboard roll PD: derivative gain", Range::positive()));
  }
  void validate() const { check_ranges(*this); }
};

// Desired roll φ* = atan2(−Fy, Fz), clamped to ±roll_limit_rad; the atan2 is
// reproducible_atan2, so that φ* has the same bits on every CPU and in the batched kernels.
double desired_roll(double fy, double fz, double roll_limit_rad);

// A module's held command: the allocated force in M_i (N) and the roll set point φ_i* (rad),
// with the sine and cosine of φ_i* that the plant evaluates rolls about. Only the factories
// build one, so the sine and cosine always belong to the set point.
class ModuleCommand {
 public:
  ModuleCommand() = default;  // no force, zero roll
  // φ* = desired_roll(fy, fz); its sine and cosine from (−Fy, Fz)/‖F‖ unless φ* is clamped.
  static ModuleCommand for_force(double fy, double fz, double roll_limit_rad);
  // Any set point, independent of the force (open-loop use, tests); std::sin and std::cos of it
  // (what for_force takes for a clamped or zero force).
  static ModuleCommand with_roll(double fy, double fz, double roll);
  // for_force's command from its set point computed elsewhere: the simulation's lane kernel
  // (roll_set_point_ops of reproducible_atan2_body.hpp) where it returned true.
  static ModuleCommand from_set_point(double fy, double fz, double roll, double sin_roll, double cos_roll) {
    ModuleCommand c;
    c.fy_ = fy, c.fz_ = fz, c.roll_ = roll, c.sin_roll_ = sin_roll, c.cos_roll_ = cos_roll;
    return c;
  }
  double fy() const { return fy_; }
  double fz() const { return fz_; }
  double roll() const { return roll_; }
  double sin_roll() const { return sin_roll_; }
  double cos_roll() const { return cos_roll_; }

 private:
  double fy_ = 0, fz_ = 0, roll_ = 0, sin_roll_ = 0, cos_roll_ = 1;
};

// Thrust along the current roll φ, F_i* · (0, −sin φ, cos φ), from sin φ and cos φ.
inline double thrust_along(double fy, double fz, double sin_roll, double cos_roll) {
  return -fy * sin_roll + fz * cos_roll;
}
// The same from φ itself.
double thrust_along_roll(double fy, double fz, double roll);

// Roll acceleration the onboard PD commands at roll error e = φ − φ*: kp (φ* − φ) − kd φ̇.
// The moment is I_x times it.
inline double roll_acceleration(const RollGains& g, double roll_error, double roll_rate) {
  return -(g.kp * roll_error + g.kd * roll_rate);
}

using RotorForces = Eigen::Vector4d;

// Thrust Σ_j f_ij and roll moment Σ_j y_ij f_ij that four rotor forces produce.
inline double rotor_thrust(const RotorForces& f) { return f.sum(); }
inline double rotor_roll_moment(const RotorForces& f, double rotor_offset_m) {
  return rotor_offset_m * (f[0] + f[1] - f[2] - f[3]);
}

// The mixer's output for all four rotors.
struct MixResult {
  RotorForces commanded;  // before saturation
  RotorForces applied;    // after saturation
  int saturated = 0;      // rotors clipped
  double thrust() const { return rotor_thrust(applied); }
  // Actual roll moment Σ y_j f_j after saturation.
  double roll_moment(double rotor_offset_m) const { return rotor_roll_moment(applied, rotor_offset_m); }
};

// Eq. (7) before saturation: every rotor carries F/4, the rotors at y = +d (0 and 1) plus and
// those at y = −d (2 and 3) minus M_x/(4d).
struct RotorPair {
  double quarter_thrust, spread;  // F/4 and M_x/(4d), N
  double plus() const { return quarter_thrust + spread; }
  double minus() const { return quarter_thrust - spread; }
  double norm2() const { return 4 * (quarter_thrust * quarter_thrust + spread * spread); }  // Σ_j f_ij²
};
inline RotorForces rotor_forces(const RotorPair& f) { return {f.plus(), f.plus(), f.minus(), f.minus()}; }

// A pair after saturation, the rotor forces (plus, plus, minus, minus): what the plant's
// right-hand side takes of MixResult::applied, without the Vector4d. Each sum has
// MixResult's bits: Eigen adds a Vector4d as (f0 + f2) + (f1 + f3) (SSE2 packets) or
// (f0 + f1) + (f2 + f3), both 2 (plus + minus) exactly; the roll moment keeps rotor_roll_moment's order.
struct SaturatedPair {
  double plus, minus;
  double thrust() const {
    const double half = plus + minus;
    return half + half;
  }
  double roll_moment(double rotor_offset_m) const { return rotor_offset_m * (plus + plus - minus - minus); }
  double norm2() const {  // Σ_j f_ij², as applied.squaredNorm()
    const double half = plus * plus + minus * minus;
    return half + half;
  }
};

// Eq. (7) and the saturation for one module's rotors.
class RotorMixer {
 public:
  explicit RotorMixer(const ModuleParams& p)
      : offset_(p.rotor_offset_m), inertia_per_arm_(p.roll_inertia_kg_m2 / (4 * p.rotor_offset_m)),
        force_max_(p.rotor_force_max_n) {}
  // For thrust F and the roll moment M_x = I_x · roll_accel, so that M_x/(4d) is one product
  // (the split scheme's node loop runs this). Linear in both, so it also maps derivatives.
  RotorPair command(double thrust, double roll_accel) const { return {thrust / 4, inertia_per_arm_ * roll_accel}; }
  // Saturation to [0, f_max]; within_limits(f) is saturate(f) == f without the clamp.
  double saturate(double rotor_force) const { return std::clamp(rotor_force, 0.0, force_max_); }
  bool within_limits(double rotor_force) const { return rotor_force >= 0 && rotor_force <= force_max_; }
  SaturatedPair saturate(const RotorPair& f) const { return {saturate(f.plus()), saturate(f.minus())}; }
  MixResult mix(double thrust, double roll_accel) const {
    MixResult m;
    m.commanded = rotor_forces(command(thrust, roll_accel));
    for (int j = 0; j < 4; ++j) {
      m.applied[j] = saturate(m.commanded[j]);
      m.saturated += m.applied[j] != m.commanded[j];
    }
    return m;
  }
  double rotor_offset_m() const { return offset_; }
  double inertia_per_arm() const { return inertia_per_arm_; }
  double force_max() const { return force_max_; }

 private:
  double offset_, inertia_per_arm_, force_max_;  // d, I_x/(4d), f_max
};

// The mixer for a roll moment M_x.
inline MixResult mix_rotors(double thrust, double roll_moment, const ModuleParams& p) {
  return RotorMixer(p).mix(thrust, roll_moment / p.roll_inertia_kg_m2);
}

// In-plane part of R_Mi (0, −1, 0) in S, the way a positive roll tilts module i's thrust:
// k = 0 gives (0, −1), k = 1 (R_Mi = Rz(π/2)) gives (1, 0).
struct ThrustAxis {
  double x, y;
};
inline ThrustAxis thrust_axis(std::uint8_t k) { return k ? ThrustAxis{1.0, 0.0} : ThrustAxis{0.0, -1.0}; }

// Thrust direction R_Mi (0, −sin φ, cos φ) in S. Its derivative in φ is
// thrust_direction(axis, cos φ, −sin φ).
inline Eigen::Vector3d thrust_direction(ThrustAxis axis, double sin_roll, double cos_roll) {
  return {axis.x * sin_roll, axis.y * sin_roll, cos_roll};
}

}  // namespace modopt
