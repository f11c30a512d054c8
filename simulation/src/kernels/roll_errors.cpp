// The roll errors kernel's dispatch by level (roll_errors.hpp); each level's kernel is defined
// in its lanes_LEVEL.cpp, built with that level's flags.
#include "roll_errors.hpp"

#include <stdexcept>

namespace modopt::simulation::kernels {

using RollErrors = void(const RollErrorsInput&, double*, double*, double*);
RollErrors roll_errors_portable, roll_errors_avx2, roll_errors_avx512;

void roll_errors(SimdLevel level, const RollErrorsInput& in, double* errors, double* roll_end, double* zeros) {
  switch (level) {  // supported(level) was checked where the level was chosen
    case SimdLevel::scalar: throw std::logic_error("roll errors: the scalar level has no kernel");
    case SimdLevel::portable: return roll_errors_portable(in, errors, roll_end, zeros);
    case SimdLevel::avx2: return roll_errors_avx2(in, errors, roll_end, zeros);
    case SimdLevel::avx512: return roll_errors_avx512(in, errors, roll_end, zeros);
  }
}

}  // namespace modopt::simulation::kernels
