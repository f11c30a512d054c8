#pragma once
// The life cycle of one `modopt search` on the ranks of an MPI job (mpiexec, srun), or alone when
// no launcher started the process. Rank 0 leads: it runs the search, writes the results file and
// prints, with the other ranks' threads as its search::RemoteWorkers; the other ranks evaluate
// what it hands out and print nothing.
#include "modopt/search/remote.hpp"

#include <functional>
#include <string_view>

namespace modopt::distributed {

// setup(ranks_on_node) runs on every process (it throws for bad input) and returns what that
// process evaluates with; ranks_on_node processes of the job share this machine's cores.
// lead(remote) runs the search on the leading process, remote being null when it runs alone.
// A rank that does not join in time ends the job (join_watchdog.hpp), and rank 0 explains a
// SIGTERM from the launcher: every row written stays in the results file, then next_step, the
// front end's words for continuing it (": the same command with --resume ..."), which must
// outlive the call.
void run_search_world(const std::function<search::WorkerTask(int ranks_on_node)>& setup,
                      const std::function<void(search::RemoteWorkers* remote)>& lead, std::string_view next_step);

}  // namespace modopt::distributed
