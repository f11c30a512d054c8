// The kernels at the avx2 level (flags in simulation/CMakeLists.txt): the node sweep and the
// rigid body's hold period.
#include "rigid_body_body.hpp"

namespace modopt::simulation::kernels {
void node_sweep_avx2(const NodeSweepInput& in, NodeSweepOutput& out) { node_sweep_body<4>(in, out); }
void rigid_period_avx2(const RigidBodyConstants& body, const RigidPeriodInput& in, double* rigid, double* effort,
                       double* error) {
  rigid_period_body<4>(body, in, rigid, effort, error);
}
}  // namespace modopt::simulation::kernels
