// The node sweep at the avx2 level (flags in simulation/CMakeLists.txt).
#include "node_sweep_body.hpp"

namespace modopt::simulation::kernels {
void node_sweep_avx2(const NodeSweepInput& in, NodeSweepOutput& out) { node_sweep_body<4>(in, out); }
}  // namespace modopt::simulation::kernels
