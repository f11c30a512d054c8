#pragma once
// The module commands' roll set points (ModuleCommand::for_force) for many modules at once, one
// SIMD lane each: φ* = clamp(atan2(−Fy, Fz), ±limit) by reproducible_atan2, and its sine and
// cosine (−Fy, Fz)/‖F‖. The operations are roll_set_point_ops (reproducible_atan2_body.hpp),
// the scalar engine's own, so each element is for_force's bit for bit on every level. Same
// conventions as node_sweep.hpp: plain arrays, no library call, one translation unit per level.
#include "node_sweep.hpp"

namespace modopt::simulation::kernels {

// For element e < count of fy and fz (any modules of any runs): roll[e], sin_roll[e],
// cos_roll[e] and exact[e] = 1 where sin_roll and cos_roll are the roll's (‖F‖ > 0 and the roll
// not clamped), else 0: there the caller takes std::sin and std::cos of the roll, as for_force
// does. Every array holds count rounded up to a multiple of kLanes elements (the last ones
// anything). level must be supported() and not scalar.
void roll_set_points(SimdLevel level, int count, const double* fy, const double* fz, double roll_limit_rad,
                     double* roll, double* sin_roll, double* cos_roll, int* exact);

}  // namespace modopt::simulation::kernels
