#pragma once
// Physical parameters of one module and the structure controller gains (docs/conventions.md).
// All values are SI; every field is listed once in visit() (fields.hpp), overridable and checked
// by validate().
#include "modopt/dock_params.hpp"
#include "modopt/fields.hpp"

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

namespace modopt {

struct ModuleParams {
  double mass_kg = 0.040;                                          // module with cage
  Eigen::Vector3d inertia_kg_m2{2.3951e-5, 2.3951e-5, 3.2347e-5};  // diagonal, module frame
  double roll_inertia_kg_m2 = 1.395e-5;                            // quadrotor about its roll axis
  double spacing_m = 0.115;                                        // grid pitch = cage side
  double rotor_offset_m = 0.0325;                                  // lateral rotor offset d from the roll axis
  double rotor_force_max_n = 0.149;                                // per rotor
  double roll_limit_rad = 0.7853981633974483;                      // ±45°
  double gravity_m_s2 = 9.81;
  DockParams dock;  // the magnets between cages

  template <class V>
  void visit(V& v) {
    // Physical ranges, inclusive: wide enough for any flying module from a 1 g micro-robot to a
    // 1 t drone (the defaults are a 40 g module). Outside them the numbers stop describing a
    // structure that flies (a rotor limit of 1e12 N, zero gravity, a roll limit where the thrust
    // no longer points up).
    v(field(mass_kg, "mass_kg", "kg", "mass of one module with its cage", Range::closed(1e-3, 1e3)));
    v(field(inertia_kg_m2, "inertia_kg_m2", "kg m^2",
            "diagonal inertia (Ixx, Iyy, Izz) of one module about the structure's axes, whatever its k_i (Sec. II)",
            Range::closed(1e-10, 1e3)));
    v(field(roll_inertia_kg_m2, "roll_inertia_kg_m2", "kg m^2", "inertia of a quadrotor about its roll axis",
            Range::closed(1e-10, 1e2)));
    v(field(spacing_m, "spacing_m", "m", "grid pitch, the side of a cage", Range::closed(1e-2, 10)));
    v(field(rotor_offset_m, "rotor_offset_m", "m", "lateral offset d of a rotor from the roll axis",
            Range::closed(1e-3, 5)));
    v(field(rotor_force_max_n, "rotor_force_max_n", "N", "largest force of one rotor", Range::closed(1e-3, 1e5)));
    v(field(roll_limit_rad, "roll_limit_rad", "rad", "largest roll of a module (the thrust must keep pointing up)",
            Range::closed(1e-3, 89 * M_PI / 180)));
    v(field(gravity_m_s2, "gravity_m_s2", "m/s^2", "gravitational acceleration", Range::closed(0.1, 100)));
    // Stamped only when changed: the files written before the docks were modelled imply the defaults.
    v(group(dock, "dock", "the magnets that hold docked cages together (docs/dock_loads.md)",
            /*stamped=*/!dock.is_default()));
  }

  // Box bounds of eq. (6) derived from the rotor limit (docs/conventions.md).
  double fz_max_n() const { return 4.0 * rotor_force_max_n; }
  double fy_max_n() const;

  // Throws std::invalid_argument naming the first field outside its range.
  void validate() const { check_ranges(*this); }
  // Every field at full precision ("mass_kg=0.040000000000000001 ..."), to stamp result files.
  std::string describe() const;
};

// Acceleration-level gains of eq. (1)-(2); the moment gains are multiplied by I_S.
struct ControllerGains {
  double kp = 10.0;     // 1/s^2
  double kd = 5.0;      // 1/s
  double kr = 5.0;      // 1/s^2
  double komega = 3.0;  // 1/s
  template <class V>
  void visit(V& v) {
    v(field(kp, "kp", "1/s^2", "position gain Kp of eq. (1)", Range::positive()));
    v(field(kd, "kd", "1/s", "velocity gain Kd of eq. (1)", Range::positive()));
    v(field(kr, "kr", "1/s^2", "attitude gain KR of eq. (2), times I_S", Range::positive()));
    v(field(komega, "komega", "1/s", "angular-velocity gain KOmega of eq. (2), times I_S", Range::positive()));
  }
  void validate() const { check_ranges(*this); }
};

// Throws std::invalid_argument("<name> must be ...") unless value is finite and > 0.
void require_positive(double value, const std::string& name);
// A number as messages print it: %g, six significant digits ("1e+300", "0.149", "inf").
std::string format_number(double x);
// "a, b, c": the known names that an "unknown ..." error lists.
std::string join_names(const std::vector<std::string>& names);

}  // namespace modopt
