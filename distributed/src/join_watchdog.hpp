#pragma once
// A rank that never joins (an MPMD launch whose other program is not `modopt search`, or a rank
// that printed --help) leaves MPI_Init and the collective after it waiting forever. Unless every
// rank has joined within MODOPT_MPI_JOIN_SECONDS (default 120) of the watchdog's construction,
// this rank ends the job; destroying the watchdog says that it joined.
#include <condition_variable>
#include <mutex>
#include <thread>

namespace modopt::distributed {

class JoinWatchdog {
 public:
  JoinWatchdog();
  ~JoinWatchdog();
  JoinWatchdog(const JoinWatchdog&) = delete;
  JoinWatchdog& operator=(const JoinWatchdog&) = delete;

 private:
  void watch();
  const double seconds_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool joined_ = false;
  std::thread thread_;
};

}  // namespace modopt::distributed
