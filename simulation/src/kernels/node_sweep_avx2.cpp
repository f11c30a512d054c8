// The kernels at the avx2 level (flags in simulation/CMakeLists.txt): the node sweep and the
// rigid body's hold period, the allocation's fast path and the roll set points.
#include "box_interior_body.hpp"
#include "rigid_body_body.hpp"
#include "roll_set_points_body.hpp"

namespace modopt::simulation::kernels {
void node_sweep_avx2(const NodeSweepInput& in, NodeSweepOutput& out) { node_sweep_body<4>(in, out); }
void rigid_period_avx2(const RigidBodyConstants& body, const RigidPeriodInput& in, double* rigid, double* effort,
                       double* error) {
  rigid_period_body<4>(body, in, rigid, effort, error);
}
void box_interior_avx2(const BoxInteriorInput& in, double* x, double* lambda, int* accepted) {
  box_interior_body<4>(in, x, lambda, accepted);
}
void roll_set_points_avx2(int count, const double* fy, const double* fz, double roll_limit_rad, double* roll,
                          double* sin_roll, double* cos_roll, int* exact) {
  roll_set_points_body<4>(count, fy, fz, roll_limit_rad, roll, sin_roll, cos_roll, exact);
}
}  // namespace modopt::simulation::kernels
