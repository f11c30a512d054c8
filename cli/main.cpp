// modopt command line: inspect structures, allocate forces, simulate and search configurations.
// Exit codes: 0 success; 1 a negative outcome (infeasible, diverged, no configuration found);
// 2 bad input or usage; 3 an I/O or internal failure. With --json, a failure that prevents the
// normal output prints {"error": {"kind": ..., "message": ...}, "exit_code": N} on stdout.
// Ctrl-C, SIGTERM and SIGHUP end the process by the signal (shell status 128 + N) once the
// temporary files are removed (output_file.hpp), with nothing on stdout.
#include "commands.hpp"
#include "common.hpp"
#include "modopt/errors.hpp"
#include "modopt/output_file.hpp"

#include <cstring>
#include <exception>
#include <iostream>
#include <mutex>
#include <new>

namespace {

enum ExitCode { kSuccess = 0, kNegativeOutcome = 1, kBadInput = 2, kFailure = 3 };

int fail(bool json, ExitCode code, const char* kind, const std::string& message) {
  std::cerr << "modopt: " << (code == kNegativeOutcome ? "" : "error: ") << message << '\n';
  if (json && code != kNegativeOutcome)  // a negative outcome has printed its own JSON result
    std::cout << nlohmann::json{{"error", {{"kind", kind}, {"message", message}}}, {"exit_code", code}}.dump(2) << '\n';
  return code;
}

// glibc unwinds its own cleanup frames (pthread_once, under std::call_once) with libgcc_s, which
// it dlopens when the first exception crosses one. Under ulimit -v that first exception, a search
// thread's bad_alloc, found no memory for the dlopen, and glibc aborted ("libgcc_s.so.1 must be
// installed for unwinding to work") in 1 of 10-40 designs at 10-11 threads. One exception through
// call_once here, before any thread starts, loads it while memory is plenty.
void load_the_unwinder() {
  std::once_flag once;
  try {
    std::call_once(once, [] { throw 0; });
  } catch (int) {
  }
}

}  // namespace

int main(int argc, char** argv) {
  load_the_unwinder();
  modopt::remove_temporary_files_on_termination();  // Ctrl-C leaves no hidden half-written file
  bool json = false;
  for (int i = 1; i < argc; ++i) json = json || std::strcmp(argv[i], "--json") == 0;
  CLI::App app{
      "modopt: structure configurations for flying modular robots (Gabrich et al., IROS 2021)\n"
      "exit codes: 0 success, 1 negative outcome (infeasible, none found), 2 bad input, 3 I/O or internal failure; "
      "Ctrl-C ends it by the signal (130), a results file keeping every row written"};
  // At most one here, at least one after parsing: CLI11 checks requirements before unknown
  // options, so that `modopt --bogus` would say "A subcommand is required", not name --bogus.
  app.require_subcommand(0, 1);
  modopt::cli::register_form(app);
  modopt::cli::register_rank(app);
  modopt::cli::register_subgroups(app);
  modopt::cli::register_draw(app);
  modopt::cli::register_allocate(app);
  modopt::cli::register_simulate(app);
  modopt::cli::register_search(app);
  modopt::cli::register_loads(app);
  modopt::cli::register_design(app);
  int code = kSuccess;
  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) throw CLI::RequiredError::Subcommand(1);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    code = fail(json, kBadInput, "usage", std::string(e.what()) + " (see --help)");
  } catch (const modopt::cli::NegativeOutcome& e) {
    code = fail(json, kNegativeOutcome, "outcome", e.what());
  } catch (const modopt::FileExistsError& e) {
    code = fail(json, kBadInput, "bad-input",
                std::string(e.what()) + ": pass --overwrite to replace it" +
                    (e.resumable ? " or --resume to continue it" : ""));
  } catch (const std::invalid_argument& e) {
    code = fail(json, kBadInput, "bad-input", e.what());
  } catch (const modopt::IoError& e) {
    code = fail(json, kFailure, "io", e.what());
  } catch (const std::bad_alloc&) {
    code = fail(json, kFailure, "internal", "out of memory");
  } catch (const std::exception& e) {
    code = fail(json, kFailure, "internal", e.what());
  }
  std::cout.flush();
  if (code == kSuccess && !std::cout) return fail(false, kFailure, "io", "writing to stdout failed");
  return code;
}
