#pragma once
// The processes of one `modopt search`: this one alone, or the ranks of an MPI job (mpiexec,
// srun). Rank 0 leads: it runs the search, writes the results file and prints, with the other
// ranks' threads as its search::RemoteWorkers; the other ranks evaluate what it hands out and
// print nothing. search_world_mpi.cpp (modopt::distributed's life cycle) or search_world_local.cpp
// is built, as MODOPT_MPI says.
#include "modopt/search/remote.hpp"

#include <functional>

namespace modopt::cli {

// setup(ranks_on_node) runs on every process (it throws for bad input) and returns what that
// process evaluates with; ranks_on_node processes of the job share this machine's cores.
// lead(remote) runs the search on the leading process, remote being null when it runs alone.
void run_search_world(const std::function<search::WorkerTask(int)>& setup,
                      const std::function<void(search::RemoteWorkers*)>& lead);

}  // namespace modopt::cli
