#pragma once
// Module level of the controller (paper Sec. III-C and III-D): from an allocated module force
// F_i* = (Fy, Fz) in M_i to a thrust along the current roll, a desired roll, the roll PD and
// the rotor forces of eq. (7): f_ij = F_i/4 + M_xi/(4 y_ij), y_ij = (+d, +d, −d, −d).
// The roll PD is the quadrotor's onboard loop; its gains are acceleration-level (rad/s² per rad).
#include "modopt/params.hpp"

#include <Eigen/Core>

namespace modopt {

// Roll loop: ω_n = 120 rad/s (19 Hz), critically damped. The structure's attitude loop
// (KR = 5, KΩ = 3) has ω ≈ 2.2 rad/s and the position loop ≈ 3.2 rad/s; the paper's controller
// assumes instantaneous lateral forces, and the roll lag (≈ 2/ω_n = 17 ms) is what remains of
// that assumption: on `lissajous` (lateral jerk up to 8 m/s³) it costs ≈ 8 mm RMS of tracking,
// against 23 mm at ω_n = 40 rad/s. 19 Hz is within a Crazyflie-class attitude bandwidth.
struct RollGains {
  double kp = 14400.0;  // 1/s²
  double kd = 240.0;    // 1/s
  void validate() const;
};

using RotorForces = Eigen::Vector4d;

// Desired roll φ* = atan2(−Fy, Fz), clamped to ±roll_limit_rad.
double desired_roll(double fy, double fz, double roll_limit_rad);
// Thrust along the current roll: F_i* · (0, −sin φ, cos φ).
double thrust_along_roll(double fy, double fz, double roll);
// Roll moment of the PD: I_x (kp (φ* − φ) − kd φ̇).
double roll_moment(const ModuleParams& p, const RollGains& g, double roll_desired, double roll, double roll_rate);

// Mixer of eq. (7) and its saturation to [0, f_max].
struct MixResult {
  RotorForces commanded;   // before saturation
  RotorForces applied;     // after saturation
  int saturated = 0;       // rotors clipped
  double thrust() const { return applied.sum(); }
  // Actual roll moment Σ y_j f_j after saturation.
  double roll_moment(double rotor_offset_m) const {
    return rotor_offset_m * (applied[0] + applied[1] - applied[2] - applied[3]);
  }
};
MixResult mix_rotors(double thrust, double roll_moment, const ModuleParams& p);

}  // namespace modopt
