// The node sweep at the avx512 level (flags in simulation/CMakeLists.txt).
#include "node_sweep_body.hpp"

namespace modopt::simulation::kernels {
void node_sweep_avx512(const NodeSweepInput& in, NodeSweepOutput& out) { node_sweep_body<8>(in, out); }
}  // namespace modopt::simulation::kernels
