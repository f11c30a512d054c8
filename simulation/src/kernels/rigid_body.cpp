// The rigid-body kernels' dispatch by level (rigid_body.hpp); each level's kernel is defined in
// its node_sweep_LEVEL.cpp, built with that level's flags.
#include "rigid_body.hpp"

#include <stdexcept>

namespace modopt::simulation::kernels {

void rigid_rhs_portable(const RigidBodyConstants&, const double*, const double*, const double*, double*);
void rigid_rhs_avx2(const RigidBodyConstants&, const double*, const double*, const double*, double*);
void rigid_rhs_avx512(const RigidBodyConstants&, const double*, const double*, const double*, double*);

void rigid_rhs(SimdLevel level, const RigidBodyConstants& body, const double* y, const double* force,
               const double* moment, double* out) {
  switch (level) {  // supported(level) was checked where the level was chosen
    case SimdLevel::scalar: throw std::logic_error("rigid body: the scalar level has no kernel");
    case SimdLevel::portable: return rigid_rhs_portable(body, y, force, moment, out);
    case SimdLevel::avx2: return rigid_rhs_avx2(body, y, force, moment, out);
    case SimdLevel::avx512: return rigid_rhs_avx512(body, y, force, moment, out);
  }
}

}  // namespace modopt::simulation::kernels
