// The node sweep at the portable level (flags in simulation/CMakeLists.txt).
#include "node_sweep_body.hpp"

namespace modopt::simulation::kernels {
void node_sweep_portable(const NodeSweepInput& in, NodeSweepOutput& out) { node_sweep_body<2>(in, out); }
}  // namespace modopt::simulation::kernels
