#pragma once
// sin and cos of a module roll φ = φ* + e close to its set point φ* (paper Sec. III-C), from the
// command's sin φ* and cos φ* and the Taylor series of the roll error e, so that the plant's
// inner loops (every right-hand side evaluation and every split node, for every module) make no
// trigonometric call. Public because the split scheme (simulation/) evaluates its nodes with it.
#include "modopt/module_control.hpp"

#include <cmath>

namespace modopt::detail {

// Beyond this roll error the series below is not used (the split scheme falls back instead).
constexpr double kMaxRollError = 0.25;  // rad

// sin e (to e¹³) and cos e (to e¹⁴): for |e| ≤ 0.25 the remainders are below 1e-21, so the
// result is as exact as std::sin and std::cos. Returns whether |e| ≤ kMaxRollError.
inline bool sincos_about(double sin_ref, double cos_ref, double e, double& sn, double& cs) {
  constexpr double s[6] = {-1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880, -1.0 / 39916800, 1.0 / 6227020800};
  constexpr double c[7] = {-1.0 / 2,       1.0 / 24,        -1.0 / 720,        1.0 / 40320,
                           -1.0 / 3628800, 1.0 / 479001600, -1.0 / 87178291200};
  const double e2 = e * e;
  const double se = e * (1 + e2 * (s[0] + e2 * (s[1] + e2 * (s[2] + e2 * (s[3] + e2 * (s[4] + e2 * s[5]))))));
  const double ce = 1 + e2 * (c[0] + e2 * (c[1] + e2 * (c[2] + e2 * (c[3] + e2 * (c[4] + e2 * (c[5] + e2 * c[6]))))));
  sn = sin_ref * ce + cos_ref * se;
  cs = cos_ref * ce - sin_ref * se;
  return std::abs(e) <= kMaxRollError;
}

// sin and cos of `roll` for a module holding command `c`: the series when roll is near the set
// point, else (a NaN error too) the library functions, without the series first.
inline void roll_sincos(const ModuleCommand& c, double roll, double& sn, double& cs) {
  const double e = roll - c.roll();
  if (std::abs(e) <= kMaxRollError) sincos_about(c.sin_roll(), c.cos_roll(), e, sn, cs);
  else sn = std::sin(roll), cs = std::cos(roll);
}

}  // namespace modopt::detail
