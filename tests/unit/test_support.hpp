#pragma once
// Helpers shared by the test suites: data paths and running the modopt command line.
#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace modopt::test {

inline std::string data_path(const std::string& relative) { return std::string(MODOPT_DATA_DIR) + "/" + relative; }

// A file in this build's scratch directory (created on first use), so that two builds' test
// runs never share files.
inline std::string scratch_path(const std::string& name) {
  std::filesystem::create_directories(MODOPT_SCRATCH_DIR);
  return std::string(MODOPT_SCRATCH_DIR) + "/" + name;
}

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

// Runs a bash command line, capturing stdout and stderr; "$MODOPT" in it is the modopt binary.
inline CommandResult run_shell(const std::string& command) {
  std::string quoted;  // inside '...': each ' becomes '\''
  for (char c : command) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  const std::string cmd = "MODOPT='" + std::string(MODOPT_CLI) + "' bash -c '" + quoted + "' 2>&1";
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

// Runs `modopt ARGS` through the shell, capturing stdout and stderr.
inline CommandResult run_cli(const std::string& args) { return run_shell("\"$MODOPT\" " + args); }

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// The message of the std::invalid_argument that f throws, or "(no error)" when it returns.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace modopt::test
