// The rigid-body kernel's dispatch by level (rigid_body.hpp); each level's kernel is defined in
// its node_sweep_LEVEL.cpp, built with that level's flags.
#include "rigid_body.hpp"

#include <stdexcept>

namespace modopt::simulation::kernels {

void rigid_period_portable(const RigidBodyConstants&, const RigidPeriodInput&, double*, double*, double*);
void rigid_period_avx2(const RigidBodyConstants&, const RigidPeriodInput&, double*, double*, double*);
void rigid_period_avx512(const RigidBodyConstants&, const RigidPeriodInput&, double*, double*, double*);

void rigid_period(SimdLevel level, const RigidBodyConstants& body, const RigidPeriodInput& in, double* rigid,
                  double* effort, double* error) {
  switch (level) {  // supported(level) was checked where the level was chosen
    case SimdLevel::scalar: throw std::logic_error("rigid body: the scalar level has no kernel");
    case SimdLevel::portable: return rigid_period_portable(body, in, rigid, effort, error);
    case SimdLevel::avx2: return rigid_period_avx2(body, in, rigid, effort, error);
    case SimdLevel::avx512: return rigid_period_avx512(body, in, rigid, effort, error);
  }
}

}  // namespace modopt::simulation::kernels
