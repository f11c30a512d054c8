// The roll set points' dispatch by level (roll_set_points.hpp); each level's kernel is defined
// in its node_sweep_LEVEL.cpp, built with that level's flags.
#include "roll_set_points.hpp"

#include <stdexcept>

namespace modopt::simulation::kernels {

using RollSetPoints = void(int, const double*, const double*, double, double*, double*, double*, int*);
RollSetPoints roll_set_points_portable, roll_set_points_avx2, roll_set_points_avx512;

void roll_set_points(SimdLevel level, int count, const double* fy, const double* fz, double roll_limit_rad,
                     double* roll, double* sin_roll, double* cos_roll, int* exact) {
  switch (level) {  // supported(level) was checked where the level was chosen
    case SimdLevel::scalar: throw std::logic_error("roll set points: the scalar level has no kernel");
    case SimdLevel::portable:
      return roll_set_points_portable(count, fy, fz, roll_limit_rad, roll, sin_roll, cos_roll, exact);
    case SimdLevel::avx2: return roll_set_points_avx2(count, fy, fz, roll_limit_rad, roll, sin_roll, cos_roll, exact);
    case SimdLevel::avx512:
      return roll_set_points_avx512(count, fy, fz, roll_limit_rad, roll, sin_roll, cos_roll, exact);
  }
}

}  // namespace modopt::simulation::kernels
