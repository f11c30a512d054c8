#pragma once
// Helpers shared by the test suites: data paths and running the modopt command line.
#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <sys/wait.h>

namespace modopt::test {

inline std::string data_path(const std::string& relative) { return std::string(MODOPT_DATA_DIR) + "/" + relative; }

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

// Runs `modopt ARGS` through the shell, capturing stdout and stderr.
inline CommandResult run_cli(const std::string& args) {
  const std::string cmd = std::string(MODOPT_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("popen failed");
  CommandResult r;
  std::array<char, 4096> buf;
  std::size_t got;
  while ((got = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), got);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace modopt::test
