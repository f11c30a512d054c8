#include "modopt/threads.hpp"

#include <sys/resource.h>

namespace modopt {
namespace {

// "ulimit -v 200000 KiB", or "ulimit -v unlimited".
std::string limit_text(int resource, const char* option, long unit) {
  rlimit limit{};
  if (getrlimit(resource, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
    return std::string("ulimit ") + option + " unlimited";
  return std::string("ulimit ") + option + " " + std::to_string(limit.rlim_cur / unit) + (unit > 1 ? " KiB" : "");
}

}  // namespace

std::string thread_start_message(const std::system_error& error) {
  return "cannot start a thread (" + error.code().message() + "): the process's memory limit (" +
         limit_text(RLIMIT_AS, "-v", 1024) + "), which every thread's stack (" + limit_text(RLIMIT_STACK, "-s", 1024) +
         ") counts against, or its limit of processes (" + limit_text(RLIMIT_NPROC, "-u", 1) +
         ") is too low; use fewer threads or raise the limit";
}

}  // namespace modopt
