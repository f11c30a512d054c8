#pragma once
// Physical parameters of one module and the structure controller gains (docs/conventions.md).
// All values are SI; every field is overridable and checked by validate().
#include <Eigen/Core>
#include <string>
#include <vector>

namespace modopt {

struct ModuleParams {
  double mass_kg = 0.040;                                    // module with cage
  Eigen::Vector3d inertia_kg_m2{2.3951e-5, 2.3951e-5, 3.2347e-5};  // diagonal, module frame
  double roll_inertia_kg_m2 = 1.395e-5;                      // quadrotor about its roll axis
  double spacing_m = 0.115;                                  // grid pitch = cage side
  double rotor_offset_m = 0.0325;                            // lateral rotor offset d from the roll axis
  double rotor_force_max_n = 0.149;                          // per rotor
  double roll_limit_rad = 0.7853981633974483;                // ±45°
  double gravity_m_s2 = 9.81;

  // Box bounds of eq. (6) derived from the rotor limit (docs/conventions.md).
  double fz_max_n() const { return 4.0 * rotor_force_max_n; }
  double fy_max_n() const;

  // Throws std::invalid_argument naming the first field outside its physical range, and the range.
  void validate() const;
  // Every field at full precision ("mass_kg=0.040000000000000001 ..."), to stamp result files.
  std::string describe() const;
};

// Acceleration-level gains of eq. (1)-(2); the moment gains are multiplied by I_S.
struct ControllerGains {
  double kp = 10.0;      // 1/s^2
  double kd = 5.0;       // 1/s
  double kr = 5.0;       // 1/s^2
  double komega = 3.0;   // 1/s
  void validate() const;
};

// Throws std::invalid_argument("<name> must be ...") unless value is finite and > 0.
void require_positive(double value, const std::string& name);
// A number as messages print it: %g, six significant digits ("1e+300", "0.149", "inf").
std::string format_number(double x);
// "a, b, c": the known names that an "unknown ..." error lists.
std::string join_names(const std::vector<std::string>& names);

}  // namespace modopt
