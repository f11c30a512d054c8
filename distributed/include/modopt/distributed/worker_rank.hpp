#pragma once
// The life of a rank other than 0 in a distributed search: it sets up its own structure and
// evaluator from the same command line, says hello (with its threads and stamp, or its setup
// error), then evaluates the chunks rank 0 hands out on its threads, always asking for the next
// chunk while one is still queued, until rank 0 ends the job. It prints nothing. MPI must be
// running (a Session).
#include "modopt/search/remote.hpp"

#include <functional>

namespace modopt::distributed {

void serve_rank(const std::function<search::WorkerTask()>& setup);

}  // namespace modopt::distributed
