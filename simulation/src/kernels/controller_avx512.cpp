// The controller kernel at the avx512 level (flags in simulation/CMakeLists.txt).
#include "controller_body.hpp"

namespace modopt::simulation::kernels {
void controller_avx512(const ControllerInput& in, ControllerOutput& out) { controller_body<8>(in, out); }
}  // namespace modopt::simulation::kernels
