// The controller kernel at the avx2 level (flags in simulation/CMakeLists.txt).
#include "controller_body.hpp"

namespace modopt::simulation::kernels {
void controller_avx2(const ControllerInput& in, ControllerOutput& out) { controller_body<4>(in, out); }
}  // namespace modopt::simulation::kernels
