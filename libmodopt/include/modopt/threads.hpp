#pragma once
// Starting worker threads. std::thread reports a failed creation as std::system_error with the
// bare OS text ("Resource temporarily unavailable"). The usual cause is a limit of the process:
// every thread's stack counts against its memory limit (ulimit -v), and every thread against its
// limit of processes (ulimit -u). start_thread throws ThreadStartError, whose message names them.
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <utility>

namespace modopt {

class ThreadStartError : public std::runtime_error {
 public:
  explicit ThreadStartError(const std::string& what) : std::runtime_error(what) {}
};

// "cannot start a thread (<OS reason>): ..." with the memory, stack and process limits in force.
std::string thread_start_message(const std::system_error& error);

template <class F>
std::thread start_thread(F&& f) {
  try {
    return std::thread(std::forward<F>(f));
  } catch (const std::system_error& e) {
    throw ThreadStartError(thread_start_message(e));
  }
}

}  // namespace modopt
