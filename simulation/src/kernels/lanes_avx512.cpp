// The lanes' controller and roll errors kernels at the avx512 level (flags in
// simulation/CMakeLists.txt).
#include "controller_body.hpp"
#include "roll_errors_body.hpp"

namespace modopt::simulation::kernels {
void controller_avx512(const ControllerInput& in, ControllerOutput& out) { controller_body<8>(in, out); }
void roll_errors_avx512(const RollErrorsInput& in, double* errors, double* roll_end, double* zeros) {
  roll_errors_body<8>(in, errors, roll_end, zeros);
}
}  // namespace modopt::simulation::kernels
