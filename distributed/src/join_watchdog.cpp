#include "join_watchdog.hpp"

#include "modopt/threads.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace modopt::distributed {
namespace {

double join_seconds() {  // 120 unless the variable holds a number of seconds in (0, 1e6]
  const char* text = std::getenv("MODOPT_MPI_JOIN_SECONDS");
  if (!text) return 120;
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  return end != text && !*end && seconds > 0 && seconds <= 1e6 ? seconds : 120;
}

}  // namespace

JoinWatchdog::JoinWatchdog() : seconds_(join_seconds()), thread_(start_thread([this] { watch(); })) {}

JoinWatchdog::~JoinWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    joined_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void JoinWatchdog::watch() {
  std::unique_lock<std::mutex> lock(mu_);
  if (cv_.wait_for(lock, std::chrono::duration<double>(seconds_), [this] { return joined_; })) return;
  std::fprintf(stderr,
               "modopt: error: not every rank of the MPI job joined the search within %g s "
               "(does every rank run the same modopt search?)\n",
               seconds_);
  std::_Exit(2);  // MPI cannot be left cleanly from here; mpiexec then ends the other ranks
}

}  // namespace modopt::distributed
