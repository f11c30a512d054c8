#include "child_process.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace modopt::study {
namespace {

volatile std::sig_atomic_t g_signal = 0;
volatile pid_t g_child = 0;

void pass_on(int sig) {
  g_signal = sig;
  if (g_child > 0) ::kill(g_child, sig);
}

void install_pass_on() {
  static const bool installed = [] {
    struct sigaction sa {};
    sa.sa_handler = pass_on;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, nullptr);
    ::sigaction(SIGTERM, &sa, nullptr);
    return true;
  }();
  (void)installed;
}

}  // namespace

void throw_if_interrupted() {
  if (g_signal) throw Interrupted(g_signal);
}

Interrupted::Interrupted(int sig)
    : std::runtime_error(std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM")), signal(sig) {}

ChildResult run_child(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  install_pass_on();
  throw_if_interrupted();
  int out[2];
  if (::pipe(out) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    ::close(out[0]);
    ::close(out[1]);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  g_child = pid;
  ::close(out[1]);
  ChildResult r;
  char buf[4096];
  for (ssize_t got; (got = ::read(out[0], buf, sizeof buf)) != 0;) {
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) break;
    r.out.append(buf, static_cast<std::size_t>(got));
  }
  ::close(out[0]);
  int status = 0;
  struct rusage usage {};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  g_child = 0;
  throw_if_interrupted();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.peak_rss_mb = usage.ru_maxrss / 1024.0;  // Linux: kilobytes
  if (r.exit_code == 127) throw std::runtime_error("cannot run " + argv[0]);
  return r;
}

}  // namespace modopt::study
