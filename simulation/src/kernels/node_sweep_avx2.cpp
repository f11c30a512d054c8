// The kernels at the avx2 level (flags in simulation/CMakeLists.txt): the node sweep and the
// rigid body's right-hand side.
#include "rigid_body_body.hpp"

namespace modopt::simulation::kernels {
void node_sweep_avx2(const NodeSweepInput& in, NodeSweepOutput& out) { node_sweep_body<4>(in, out); }
void rigid_rhs_avx2(const RigidBodyConstants& body, const double* y, const double* force, const double* moment,
                  double* out) {
  rigid_rhs_body<4>(body, y, force, moment, out);
}
}  // namespace modopt::simulation::kernels
