#include "modopt/distributed/search_world.hpp"

#include "join_watchdog.hpp"
#include "modopt/distributed/coordinator.hpp"
#include "modopt/distributed/session.hpp"
#include "modopt/distributed/worker_rank.hpp"
#include "modopt/output_file.hpp"

#include <unistd.h>
#include <csignal>
#include <exception>
#include <optional>
#include <string_view>

namespace modopt::distributed {
namespace {

// The front end's words for what to do next (run_search_world), set before the handler is.
std::string_view termination_next_step;

// mpiexec and srun end a job whose rank died by sending SIGTERM to the others: rank 0 says what
// that means for the results file before it goes (write(2) only: async-signal-safe).
void explain_termination(int signal) {
  static const char text[] =
      "\nmodopt search: ended by SIGTERM (mpiexec and srun end the job so when a rank dies, or when it is "
      "cancelled). Every row written so far is in the results file";
  [[maybe_unused]] ssize_t n = ::write(STDERR_FILENO, text, sizeof text - 1);
  n = ::write(STDERR_FILENO, termination_next_step.data(), termination_next_step.size());
  n = ::write(STDERR_FILENO, "\n", 1);
  remove_temporary_files();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

void run_search_world(const std::function<search::WorkerTask(int)>& setup,
                      const std::function<void(search::RemoteWorkers*)>& lead, std::string_view next_step) {
  std::optional<Session> session_holder;
  {
    JoinWatchdog watchdog;
    session_holder.emplace();  // returns once every rank has initialised MPI (a collective)
  }
  const Session& session = *session_holder;
  const auto set_up_here = [&] { return setup(session.ranks_on_node()); };
  if (session.size() == 1) {
    set_up_here();
    lead(nullptr);
    return;
  }
  if (session.rank() > 0) {
    serve_rank(set_up_here);
    return;
  }
  search::WorkerTask task;
  std::exception_ptr failure;
  try {
    task = set_up_here();
  } catch (...) {
    failure = std::current_exception();
  }
  Coordinator coordinator(session, failure ? nullptr : &task);
  if (failure) std::rethrow_exception(failure);  // the coordinator's destructor releases the ranks
  coordinator.check();
  termination_next_step = next_step;
  std::signal(SIGTERM, explain_termination);
  lead(&coordinator);
  coordinator.shutdown();
}

}  // namespace modopt::distributed
