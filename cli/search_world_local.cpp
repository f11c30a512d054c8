// A build without MPI: every `modopt search` runs alone.
#include "search_world.hpp"

namespace modopt::cli {

void run_search_world(const std::function<search::WorkerTask(int)>& setup,
                      const std::function<void(search::RemoteWorkers*)>& lead) {
  setup(1);
  lead(nullptr);
}

}  // namespace modopt::cli
