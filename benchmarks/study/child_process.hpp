#pragma once
// A command run to completion, for studies that measure whole processes (the modopt binary,
// under mpiexec or alone): its stdout, exit code, wall time, and the peak resident memory of the
// largest process in its tree (ru_maxrss of wait4, which covers the children it waited for).
#include <string>
#include <vector>

namespace modopt::study {

struct ChildResult {
  int exit_code = -1;  // -1 when ended by a signal
  std::string out;
  double wall_s = 0;
  double peak_rss_mb = 0;
};

// argv[0] is looked up on PATH; stderr is inherited. Throws std::runtime_error if it cannot start.
ChildResult run_child(const std::vector<std::string>& argv);

}  // namespace modopt::study
