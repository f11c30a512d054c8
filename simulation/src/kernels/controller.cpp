// The controller kernel's dispatch by level (controller.hpp); each level's kernel is defined in
// its lanes_LEVEL.cpp, built with that level's flags.
#include "controller.hpp"

#include <stdexcept>

namespace modopt::simulation::kernels {

void controller_portable(const ControllerInput&, ControllerOutput&);
void controller_avx2(const ControllerInput&, ControllerOutput&);
void controller_avx512(const ControllerInput&, ControllerOutput&);

void controller(SimdLevel level, const ControllerInput& in, ControllerOutput& out) {
  switch (level) {  // supported(level) was checked where the level was chosen
    case SimdLevel::scalar: throw std::logic_error("controller: the scalar level has no kernel");
    case SimdLevel::portable: return controller_portable(in, out);
    case SimdLevel::avx2: return controller_avx2(in, out);
    case SimdLevel::avx512: return controller_avx512(in, out);
  }
}

}  // namespace modopt::simulation::kernels
