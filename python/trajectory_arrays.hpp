#pragma once
// A trajectory given to Python as arrays (docs/trajectories.md).
#include "convert.hpp"

#include <memory>

namespace modopt::python {

// A dict of arrays {"t": (N,), "p": (N, 3), optional "v", "a": (N, 3), "yaw": (N,)}: the
// sampled trajectory of the same CSV.
bool is_trajectory_arrays(py::handle value);
std::unique_ptr<Trajectory> trajectory_from_arrays(py::handle value);

}  // namespace modopt::python
