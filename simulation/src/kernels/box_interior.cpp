// The allocation fast path's dispatch by level (box_interior.hpp); each level's kernel is
// defined in its node_sweep_LEVEL.cpp, built with that level's flags.
#include "box_interior.hpp"

#include <stdexcept>

namespace modopt::simulation::kernels {

void box_interior_portable(const BoxInteriorInput&, double*, double*, int*);
void box_interior_avx2(const BoxInteriorInput&, double*, double*, int*);
void box_interior_avx512(const BoxInteriorInput&, double*, double*, int*);

void box_interior(SimdLevel level, const BoxInteriorInput& in, double* x, double* lambda, int* accepted) {
  switch (level) {  // supported(level) was checked where the level was chosen
    case SimdLevel::scalar: throw std::logic_error("allocation fast path: the scalar level has no kernel");
    case SimdLevel::portable: return box_interior_portable(in, x, lambda, accepted);
    case SimdLevel::avx2: return box_interior_avx2(in, x, lambda, accepted);
    case SimdLevel::avx512: return box_interior_avx512(in, x, lambda, accepted);
  }
}

}  // namespace modopt::simulation::kernels
