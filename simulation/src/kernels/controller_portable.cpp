// The controller kernel at the portable level (flags in simulation/CMakeLists.txt).
#include "controller_body.hpp"

namespace modopt::simulation::kernels {
void controller_portable(const ControllerInput& in, ControllerOutput& out) { controller_body<2>(in, out); }
}  // namespace modopt::simulation::kernels
