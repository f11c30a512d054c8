#pragma once
// A command run to completion, for studies that measure whole processes (the modopt binary,
// under mpiexec or alone): its stdout, exit code, wall time, and the peak resident memory of the
// largest process in its tree (ru_maxrss of wait4, which covers the children it waited for).
#include <stdexcept>
#include <string>
#include <vector>

namespace modopt::study {

struct ChildResult {
  int exit_code = -1;  // -1 when ended by a signal
  std::string out;
  double wall_s = 0;
  double peak_rss_mb = 0;
};

// SIGINT or SIGTERM reached the study: the running child got the same signal and was waited for.
struct Interrupted : std::runtime_error {
  int signal;
  explicit Interrupted(int sig);
};

// argv[0] is looked up on PATH; stderr is inherited. Throws std::runtime_error if it cannot start.
// From the first call on, SIGINT and SIGTERM are passed on to the running child (mpiexec passes
// them to its ranks), and the call throws Interrupted once the child is gone, so no child outlives
// the study and the caller can clean up before it dies of the signal.
ChildResult run_child(const std::vector<std::string>& argv);
// Throws Interrupted when such a signal came since the first run_child, while no child ran (the
// study's own work between children and after the last one).
void throw_if_interrupted();

}  // namespace modopt::study
