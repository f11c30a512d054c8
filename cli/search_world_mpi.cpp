// A build with MPI: under mpiexec or srun the ranks share the search (modopt::distributed).
#include "search_world.hpp"

#include "modopt/distributed/search_world.hpp"

namespace modopt::cli {

void run_search_world(const std::function<search::WorkerTask(int)>& setup,
                      const std::function<void(search::RemoteWorkers*)>& lead) {
  distributed::run_search_world(setup, lead,
                                ": the same command with --resume, on any number of ranks, completes the search.");
}

}  // namespace modopt::cli
