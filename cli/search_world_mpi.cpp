// A build with MPI: under mpiexec or srun the ranks share the search (modopt::distributed).
#include "search_world.hpp"

#include "modopt/distributed/coordinator.hpp"
#include "modopt/distributed/session.hpp"
#include "modopt/distributed/worker_rank.hpp"
#include "modopt/threads.hpp"

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <unistd.h>

namespace modopt::cli {
namespace {

// mpiexec and srun end a job whose rank died by sending SIGTERM to the others: rank 0 says what
// that means for the results file before it goes.
void explain_termination(int signal) {
  static const char text[] =
      "\nmodopt search: ended by SIGTERM (mpiexec and srun end the job so when a rank dies, or when it is "
      "cancelled). Every row written so far is in the results file: the same command with --resume, on any "
      "number of ranks, completes the search.\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, text, sizeof text - 1);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// A rank that never joins (an MPMD launch whose other program is not `modopt search`, or a rank
// that printed --help) leaves MPI_Init and the collective after it waiting forever. Unless every
// rank has joined within MODOPT_MPI_JOIN_SECONDS (default 120), this rank ends the job.
class JoinWatchdog {
 public:
  JoinWatchdog() : seconds_(join_seconds()), thread_(start_thread([this] { watch(); })) {}
  ~JoinWatchdog() {  // joined
    {
      std::lock_guard<std::mutex> lock(mu_);
      joined_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  static double join_seconds() {  // 120 unless the variable holds a number of seconds in (0, 1e6]
    const char* text = std::getenv("MODOPT_MPI_JOIN_SECONDS");
    if (!text) return 120;
    char* end = nullptr;
    const double seconds = std::strtod(text, &end);
    return end != text && !*end && seconds > 0 && seconds <= 1e6 ? seconds : 120;
  }
  void watch() {
    std::unique_lock<std::mutex> lock(mu_);
    if (cv_.wait_for(lock, std::chrono::duration<double>(seconds_), [this] { return joined_; })) return;
    std::fprintf(stderr, "modopt: error: not every rank of the MPI job joined the search within %g s "
                         "(does every rank run the same modopt search?)\n", seconds_);
    std::_Exit(2);  // MPI cannot be left cleanly from here; mpiexec then ends the other ranks
  }
  const double seconds_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool joined_ = false;
  std::thread thread_;
};

}  // namespace

void run_search_world(const std::function<search::WorkerTask(int)>& setup,
                      const std::function<void(search::RemoteWorkers*)>& lead) {
  std::optional<distributed::Session> session_holder;
  {
    JoinWatchdog watchdog;
    session_holder.emplace();  // returns once every rank has initialised MPI (a collective)
  }
  const distributed::Session& session = *session_holder;
  const auto set_up_here = [&] { return setup(session.ranks_on_node()); };
  if (session.size() == 1) {
    set_up_here();
    lead(nullptr);
    return;
  }
  if (session.rank() > 0) {
    distributed::serve_rank(set_up_here);
    return;
  }
  search::WorkerTask task;
  std::exception_ptr failure;
  try {
    task = set_up_here();
  } catch (...) {
    failure = std::current_exception();
  }
  distributed::Coordinator coordinator(session, failure ? nullptr : &task);
  if (failure) std::rethrow_exception(failure);  // the coordinator's destructor releases the ranks
  coordinator.check();
  std::signal(SIGTERM, explain_termination);
  lead(&coordinator);
  coordinator.shutdown();
}

}  // namespace modopt::cli
