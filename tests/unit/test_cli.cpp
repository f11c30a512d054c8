#define BOOST_TEST_MODULE cli
#include <boost/test/unit_test.hpp>

#include "test_support.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

using modopt::test::contains;
using modopt::test::data_path;
using modopt::test::run_cli;
using modopt::test::run_shell;
using modopt::test::scratch_path;

namespace {
nlohmann::json json_of(const std::string& args) {
  const auto r = run_cli(args);
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, args + " -> " + r.out);
  return nlohmann::json::parse(r.out);
}

// Each case (the arguments after `prefix`, and part of the message) is a usage error: exit 2.
void expect_usage_errors(const std::string& prefix, const std::vector<std::pair<std::string, std::string>>& cases) {
  for (const auto& [args, message] : cases) {
    const auto r = run_cli(prefix + args);
    BOOST_TEST(r.exit_code == 2, args);
    BOOST_TEST(contains(r.out, message), args << " -> " << r.out);
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(rank_all_reproduces_fig3) {
  const auto j = json_of("rank --form " + data_path("forms/corner-3.json") + " --all --json");
  BOOST_TEST(j["singular_count"].get<int>() == 4);
  BOOST_TEST(j["full_rank_count"].get<int>() == 4);
  BOOST_TEST(j["configurations"].size() == 8u);
  for (const auto& rec : j["configurations"]) {
    for (const char* key : {"rank", "singular", "singular_values", "condition_number", "tolerance", "lost", "config"})
      BOOST_TEST(rec.contains(key), key);
    if (rec["config"] == "000") BOOST_TEST(rec["lost"][0].get<std::string>() == "cannot produce Fx");
  }
}

BOOST_AUTO_TEST_CASE(subgroups_json) {
  const auto j = json_of("subgroups --form " + data_path("forms/rect-2x5.txt") + " --json");
  BOOST_TEST(j["subgroup_configurations"].get<int>() == 36);
  BOOST_TEST(j["exhaustive_configurations"].get<int>() == 1024);
  BOOST_TEST(j["subgroups"].size() == 3u);
  const auto big = json_of("subgroups --form square:16 --json");
  BOOST_TEST(big["exhaustive_configurations"].get<std::string>() == "2^256");
}

BOOST_AUTO_TEST_CASE(form_prints_indices) {
  const auto r = run_cli("form --form rect:2x2");
  BOOST_TEST(r.exit_code == 0);
  BOOST_TEST(contains(r.out, " 0 1\n 2 3\n"));
  const auto line = run_cli("form --form line:5");
  BOOST_TEST(contains(line.out, "never fully actuated"));
}

BOOST_AUTO_TEST_CASE(bad_input_fails_with_a_message) {
  const std::pair<const char*, const char*> cases[] = {
      {"form --form rect:0x3", "sizes must be at least 1"},
      {"form --form line:-1", "not a positive integer"},
      {"form --form /nonexistent.json", "cannot read"},
      {"rank --form corner:3 --config 01", "has 2 bits"},
      {"rank --form corner:3 --config 0a1", "expected 0 or 1"},
      {"rank --form corner:3", "--config BITS or --all"},
      {"rank --form square:5 --all", "--max-modules"},
      {"rank --form corner:3 --all --rank-tol nan", "tolerance"},
      {"subgroups", "--form is required"},
      {"frobnicate", "not expected: frobnicate"},  // named, as an unknown option is
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_cli(args);
    BOOST_TEST(r.exit_code != 0, args);
    BOOST_TEST(contains(r.out, message), args << " -> " << r.out);
  }
}

// An unknown option is named (exit 2), not reported as a missing subcommand: CLI11 checks the
// required subcommand before the unknown arguments, so that `modopt --bogus` said only that.
BOOST_AUTO_TEST_CASE(an_unknown_option_before_the_subcommand_is_named) {
  for (const char* args : {"--bogus", "--json --bogus", "--bogus form --form rect:2x2"}) {
    const auto r = run_cli(args);
    BOOST_TEST(r.exit_code == 2, args);
    BOOST_TEST(contains(r.out, "not expected: --bogus"), args << " -> " << r.out);
  }
  const auto none = run_cli("");
  BOOST_TEST(none.exit_code == 2);
  BOOST_TEST(contains(none.out, "A subcommand is required"), none.out);
}

// A form's spacing out of the module parameter's range is refused by `form` as by `rank`.
BOOST_AUTO_TEST_CASE(form_refuses_a_spacing_rank_refuses) {
  const std::string path = scratch_path("spacing-5mm-cli.txt");
  std::ofstream(path) << "name: sp\nspacing_m: 0.005\n###\n";
  for (const std::string& command : {"form --form " + path, "rank --form " + path + " --config 000"}) {
    const auto r = run_cli(command);
    BOOST_TEST(r.exit_code == 2, command);
    BOOST_TEST(contains(r.out, "form 'sp': its spacing_m must lie in [0.01, 10], got 0.005"),
               command << " -> " << r.out);
  }
}

BOOST_AUTO_TEST_CASE(every_subcommand_has_help) {
  for (const char* sub : {"form", "rank", "subgroups", "allocate", "simulate", "search"}) {
    const auto r = run_cli(std::string(sub) + " --help");
    BOOST_TEST(r.exit_code == 0);
    BOOST_TEST(contains(r.out, "--form"));
  }
}

// --params' help says how it combines with --experiment only where the command takes one.
BOOST_AUTO_TEST_CASE(params_help_mentions_experiment_only_where_there_is_one) {
  for (const std::string sub : {"rank", "allocate", "draw", "loads", "design", "subgroups", "search", "simulate"}) {
    const auto r = run_cli(sub + " --help");
    BOOST_TEST(r.exit_code == 0, sub);
    const bool takes_experiment = sub == "search" || sub == "simulate";
    BOOST_TEST(contains(r.out, "--experiment") == takes_experiment, sub);
    BOOST_TEST(contains(r.out, "over an --experiment a file changes only what it names") == takes_experiment, sub);
  }
}

// Exit codes: 0 success, 1 negative outcome, 2 bad input or usage, 3 I/O or internal failure.
BOOST_AUTO_TEST_CASE(exit_codes_tell_outcomes_from_errors) {
  const std::pair<const char*, int> cases[] = {
      {"form --form rect:2x2", 0},
      {"allocate --form rect:2x5 --config 0000000000 --wrench 0.1,0,3.9,0,0,0", 1},  // no Fx: infeasible
      {"simulate --form rect:2x5 --config 0000000000 --trajectory lissajous:1", 1},
      {"form --form nope:3", 2},
      {"rank --form corner:3 --config 01", 2},
      {"search --form rect:2x3 --frobnicate", 2},
      {"form --form rect:2x2 > /dev/full", 3},
  };
  for (const auto& [args, code] : cases) {
    const auto r = run_cli(args);
    BOOST_TEST(r.exit_code == code, args << " -> " << r.exit_code << ": " << r.out);
  }
}

// An integrator option that the chosen scheme does not use is refused, not silently dropped; one
// that it uses takes effect (an RK4 step h gives ceil(period / h) steps per control period).
BOOST_AUTO_TEST_CASE(integrator_options_apply_to_their_schemes_only) {
  const std::string flight = "simulate --form rect:2x5 --config 0000000000 --trajectory hover:0.1 ";
  expect_usage_errors(flight,
                      {
                          {"--rtol 1e-3", "rel_tol is not used by integrator split"},
                          {"--atol 1e-6 --integrator rk4", "abs_tol is not used by integrator rk4"},
                          {"--rk4-step 1e-4 --integrator cvode-klu", "rk4_step_s is not used by integrator cvode-klu"},
                          {"--split-substeps 4 --integrator cvode", "split_substeps is not used by integrator cvode"},
                      });
  const auto rk4 = json_of(flight + "--integrator rk4 --rk4-step 1e-4 --json");
  BOOST_TEST(rk4["control_steps"].get<long>() == 20);  // 0.1 s at 200 Hz
  BOOST_TEST(rk4["integrator_steps"].get<long>() == 20 * 50);
  const auto split = json_of(flight + "--rk4-step 1e-4 --split-substeps 3 --json");
  BOOST_TEST(split["integrator"].get<std::string>() == "split substeps=3 (rk4 h=0.0001 where rotors saturate)");
  BOOST_TEST(split["integrator_steps"].get<long>() == 20 * 3);  // no rotor saturates while hovering
  const auto cvode = json_of(flight + "--integrator cvode-dense --rtol 1e-6 --atol 1e-9 --json");
  BOOST_TEST(cvode["integrator"].get<std::string>() ==
             "cvode-adams-dense rtol=9.9999999999999995e-07 atol=1.0000000000000001e-09 "
             "initial_step_s=unset max_steps=100000");
}

// Options that would change nothing, or contradict each other, are usage errors (exit 2).
BOOST_AUTO_TEST_CASE(search_refuses_options_that_would_do_nothing) {
  const std::string search = "search --form rect:2x3 --method subgroup --quiet ";
  const std::string wrenches = "--wrenches " + data_path("wrenches/lateral-and-yaw.csv") + " ";
  expect_usage_errors(search, {
                                  {wrenches + "--trajectory hover:1", "--trajectory is not used by a wrench-set task"},
                                  {wrenches + "--integrator rk4", "--integrator is not used by a wrench-set task"},
                                  {wrenches + "--rate 100", "--rate is not used by a wrench-set task"},
                                  {"--out x.csv --resume --overwrite", "excludes"},
                                  {"--overwrite", "requires --out"},
                                  {"--resume", "requires --out"},
                                  {"--out ''", "--out needs a file name"},
                                  {"--trajectory hover:1 --integrator rk4 --rk4-step 1e-9",
                                   "rk4_step_s must lie in [1e-06, inf), got 1e-09"},
                              });
}

BOOST_AUTO_TEST_CASE(json_errors_are_an_object_on_stdout) {
  const auto r = run_shell("\"$MODOPT\" rank --form nope:3 --config 0 --json 2>/dev/null");
  BOOST_TEST(r.exit_code == 2);
  const auto j = nlohmann::json::parse(r.out);
  BOOST_TEST(j["exit_code"].get<int>() == 2);
  BOOST_TEST(j["error"]["kind"].get<std::string>() == "bad-input");
  BOOST_TEST(contains(j["error"]["message"].get<std::string>(), "unknown form spec kind 'nope'"));
}

BOOST_AUTO_TEST_CASE(simulate_out_refuses_an_existing_file_and_detects_write_errors) {
  const std::string path = modopt::test::scratch_path("series.csv");
  std::remove(path.c_str());
  const std::string sim = "simulate --form rect:2x5 --config 1000110001 --trajectory lissajous:0.5 --out " + path;
  BOOST_TEST(run_cli(sim).exit_code == 0);
  const auto again = run_cli(sim);
  BOOST_TEST(again.exit_code == 2);
  BOOST_TEST(contains(again.out, "--overwrite"));
  BOOST_TEST(run_cli(sim + " --overwrite").exit_code == 0);
  // A file size limit stands in for a full disk: the file that was there stays whole, and no
  // temporary file is left beside it.
  const auto before = run_shell("cksum < " + path).out;
  const auto full = run_shell("ulimit -f 4; trap \"\" XFSZ; \"$MODOPT\" " + sim + " --overwrite");
  BOOST_TEST(full.exit_code == 3, full.out);
  BOOST_TEST(contains(full.out, "failed (nothing was replaced)"), full.out);
  BOOST_TEST(contains(full.out, std::strerror(EFBIG)), full.out);  // why, as a full disk's ENOSPC would say
  BOOST_TEST(run_shell("cksum < " + path).out == before);
  BOOST_TEST(run_shell("ls -a " + modopt::test::scratch_path("") + " | grep -c '^.series.csv.'").out == "0\n");
  std::remove(path.c_str());
}

// What is at an --out path is checked before anything is written: a FIFO without a reader would
// block forever, a dangling link is named as one, a missing directory gives the OS reason.
BOOST_AUTO_TEST_CASE(out_paths_that_are_not_files_are_refused) {
  const std::string fifo = modopt::test::scratch_path("out.fifo"), link = modopt::test::scratch_path("dangling.csv");
  run_shell("rm -f " + fifo + " " + link + "; mkfifo " + fifo + "; ln -s nowhere/x.csv " + link);
  const std::string sim = "simulate --form rect:2x5 --config 1000110001 --trajectory hover:0.1 --out ";
  const std::string search = "search --form rect:2x3 --trajectory hover:0.1 --method subgroup --quiet --out ";
  const std::pair<std::string, std::string> cases[] = {
      {sim + fifo + " --overwrite", "is a FIFO, not a regular file"},
      {"draw --form rect:2x5 --overwrite --out " + fifo, "is a FIFO, not a regular file"},
      {search + fifo + " --overwrite", "is a FIFO, not a regular file"},
      {search + link, "is a dangling symbolic link (to 'nowhere/x.csv'), not a regular file"},
      {sim + link, "is a dangling symbolic link (to 'nowhere/x.csv')"},
      {sim + "/nonexistent-dir/run.csv", "cannot write '/nonexistent-dir/run.csv': No such file or directory"},
      {"draw --form rect:2x5 --out /nonexistent-dir/d.svg", "No such file or directory"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_shell("timeout 20 \"$MODOPT\" " + args);
    BOOST_TEST(r.exit_code == 2, args << " -> " << r.exit_code << ": " << r.out);
    BOOST_TEST(contains(r.out, message), args << " -> " << r.out);
  }
  std::remove(fifo.c_str());
  std::remove(link.c_str());
}

// A read-only file system is the storage failing (exit 3), not bad input; a private mount
// namespace gives one (skipped where unshare is not allowed).
BOOST_AUTO_TEST_CASE(read_only_file_system_is_an_io_failure) {
  const std::string dir = modopt::test::scratch_path("read-only");
  run_shell("mkdir -p " + dir);
  if (run_shell("unshare -m true").exit_code != 0) return;
  const std::string mount =
      "unshare -m bash -c '\''mount -t tmpfs -o ro none " + dir + " && exec \"$0\" \"$@\"'\'' \"$MODOPT\" ";
  for (const std::string& args :
       {"search --form rect:2x3 --trajectory hover:0.1 --method subgroup --quiet --out " + dir + "/r.csv",
        "simulate --form rect:2x5 --config 1000110001 --trajectory hover:0.1 --out " + dir + "/s.csv",
        "draw --form rect:2x5 --out " + dir + "/d.svg"}) {
    const auto r = run_shell(mount + args);
    BOOST_TEST(r.exit_code == 3, args << " -> " << r.exit_code << ": " << r.out);
    BOOST_TEST(contains(r.out, "Read-only file system"), args << " -> " << r.out);
  }
}

// A write error on --out ends the search with exit code 3; the rows written stay, and --resume
// completes the same search.
BOOST_AUTO_TEST_CASE(search_out_write_error_keeps_rows_and_resumes) {
  const std::string path = modopt::test::scratch_path("search_full_disk.csv");
  std::remove(path.c_str());
  const std::string search =
      "search --form rect:2x3 --trajectory lissajous:1 --method exhaustive --quiet --out " + path;
  const auto cut = run_shell("ulimit -f 2; trap \"\" XFSZ; \"$MODOPT\" " + search);
  BOOST_TEST(cut.exit_code == 3, cut.out);
  BOOST_TEST(contains(cut.out, "writing results file failed"));
  const auto resumed = run_cli(search + " --resume --json");
  BOOST_REQUIRE_MESSAGE(resumed.exit_code == 0, resumed.out);
  const auto whole = run_cli("search --form rect:2x3 --trajectory lissajous:1 --method exhaustive --quiet --json");
  BOOST_TEST(nlohmann::json::parse(resumed.out)["best_config"] == nlohmann::json::parse(whole.out)["best_config"]);
  BOOST_TEST(nlohmann::json::parse(resumed.out)["best_effort"] == nlohmann::json::parse(whole.out)["best_effort"]);
  std::remove(path.c_str());
}

// Before Ipopt calls were serialised this crashed (SIGSEGV, double free inside MUMPS).
BOOST_AUTO_TEST_CASE(ipopt_search_on_two_threads_matches_one_thread) {
  const std::string search = "search --form rect:2x3 --wrenches " + data_path("wrenches/lateral-and-yaw.csv") +
                             " --allocator ipopt --method exhaustive --quiet --json --threads ";
  const auto one = json_of(search + "1"), two = json_of(search + "2");
  BOOST_TEST(one["best_config"] == two["best_config"]);
  BOOST_TEST(one["best_effort"] == two["best_effort"]);
  BOOST_TEST(one["configurations_simulated"].get<int>() == 64);
}

// --params carries the gains as well as the module: a softer position loop changes the flight.
BOOST_AUTO_TEST_CASE(params_file_sets_module_and_gains) {
  const std::string path = modopt::test::scratch_path("soft_gains.json");
  std::ofstream(path) << R"({"mass_kg": 0.04, "controller": {"kp": 4, "kd": 3}, "roll": {"kp": 10000, "kd": 200}})";
  const std::string sim = "simulate --form rect:2x5 --config 1000110001 --trajectory lissajous:1 --json";
  const auto base = json_of(sim), soft = json_of(sim + " --params " + path);
  BOOST_TEST(base["rms_position_error_m"].get<double>() < soft["rms_position_error_m"].get<double>());
  std::ofstream(path) << R"({"controller": {"kp": 4, "kp": 5}})";
  const auto dup = run_cli(sim + " --params " + path);
  BOOST_TEST(dup.exit_code == 2);
  BOOST_TEST(contains(dup.out, "kp"), dup.out);
}

// --print-experiment writes the effective experiment; --experiment reads it back to the same
// search: the results stamps are byte-identical, and an option given on the command line
// overrides the file's setting.
BOOST_AUTO_TEST_CASE(an_experiment_file_round_trips_to_the_same_stamp) {
  const std::string exp = scratch_path("round-trip.json"), a = scratch_path("round-trip-a.csv"),
                    b = scratch_path("round-trip-b.csv"), c = scratch_path("round-trip-c.csv");
  const std::string flags =
      "--form rect:2x3 --method exhaustive-bound --trajectory hover:0.2 --integrator cvode-bdf "
      "--rtol 1e-7 --rate 150 --rank-tol 1e-8 --quiet";
  BOOST_TEST(run_cli("search " + flags + " --print-experiment > " + exp).exit_code == 0);
  BOOST_TEST(run_cli("search " + flags + " --out " + a + " --overwrite").exit_code == 0);
  BOOST_TEST(run_cli("search --experiment " + exp + " --out " + b + " --overwrite --quiet").exit_code == 0);
  const auto stamp = [](const std::string& path) { return run_shell("sed -n '1,/^bits,/p' " + path).out; };
  BOOST_TEST(contains(stamp(a),
                      "cvode-bdf-auto rtol=9.9999999999999995e-08 atol=1e-10 initial_step_s=unset "
                      "max_steps=100000 klu_from_states=80"));
  BOOST_TEST(stamp(a) == stamp(b));
  BOOST_TEST(run_shell("diff <(cut -d, -f1-7 " + a + ") <(cut -d, -f1-7 " + b + ")").exit_code == 0);
  // A command-line option overrides the file; the file's other settings stay.
  BOOST_TEST(
      run_cli("search --experiment " + exp + " --method exhaustive --out " + c + " --overwrite --quiet").exit_code ==
      0);
  BOOST_TEST(contains(stamp(c), "# method: exhaustive rank_tol=1e-08"));
  BOOST_TEST(contains(stamp(c), "rate_hz=150"));
  // The printed experiment of the file is the file.
  BOOST_TEST(
      run_shell("diff " + exp + " <(\"$MODOPT\" search --experiment " + exp + " --print-experiment)").exit_code == 0);
  expect_usage_errors("search ", {
                                     {"--method exhaustive", "--form is required (or an --experiment file's \"form\")"},
                                     {"--experiment /nonexistent.json", "/nonexistent.json"},
                                 });
  const std::string bad = scratch_path("bad-experiment.json");
  run_shell("echo '{\"simulation\": {\"gains\": {\"kq\": 1}}}' > " + bad);
  expect_usage_errors("search ", {{"--experiment " + bad,
                                   "\"simulation\": \"gains\": unknown setting \"kq\" (allowed: kp, kd, kr, komega)"}});
}

BOOST_AUTO_TEST_CASE(simulate_reads_an_experiment_file_too) {
  const std::string exp = scratch_path("simulate.json");
  const std::string flags = "--form rect:2x5 --config 0100000110 --trajectory hover:0.2 --integrator rk4";
  BOOST_TEST(run_cli("simulate " + flags + " --print-experiment > " + exp).exit_code == 0);
  const auto direct = json_of("simulate " + flags + " --json"),
             file = json_of("simulate --experiment " + exp + " --json");
  BOOST_TEST(direct["effort_n_s"].get<double>() == file["effort_n_s"].get<double>());
  BOOST_TEST(direct["integrator"] == file["integrator"]);
}

// One rule everywhere: no effort unless the run completed; what a stopped run spent is its
// partial effort. A script taking the least effort can then never pick a failure.
BOOST_AUTO_TEST_CASE(failed_runs_carry_no_effort) {
  for (const std::string& run :
       {"simulate --form " + data_path("forms/l-10.txt") + " --config 0100000100",
        std::string("simulate --form rect:2x5 --config 0000000000 --trajectory lissajous:1")}) {
    const auto r = run_cli(run + " --json");
    BOOST_TEST(r.exit_code == 1, run);
    const auto j = nlohmann::json::parse(r.out.substr(0, r.out.rfind('}') + 1));
    BOOST_TEST(j["outcome"].get<std::string>() != "completed");
    BOOST_TEST(j["effort_n_s"].is_null(), run << ": " << j["effort_n_s"]);
    BOOST_TEST(j["partial_effort_n_s"].get<double>() >= 0.0);
    BOOST_TEST(contains(run_cli(run).out, "effort            none (the run did not complete); partial effort "));
  }
  const auto done = json_of("simulate --form rect:2x5 --config 1000110001 --trajectory hover:0.5 --json");
  BOOST_TEST(done["effort_n_s"].get<double>() == done["partial_effort_n_s"].get<double>());
}

// Every input file is read once, so a pipe works as one: search read --params, --payload and
// --experiment a second time after the search (for the effort's accuracy) and failed on the empty
// pipe ("malformed JSON"), losing the answer.
BOOST_AUTO_TEST_CASE(search_reads_its_files_once_so_pipes_work) {
  const std::string params = modopt::test::scratch_path("pipe_params.json");
  std::ofstream(params) << R"({"mass_kg": 0.05})";
  const std::string search = "search --form rect:2x2 --trajectory hover:0.1 --quiet --method exhaustive --json ";
  const auto from_file = json_of(search + "--params " + params);
  for (const std::string& pipe : std::vector<std::string>{
           "--params <(cat " + params + ")", "--experiment <(echo '{\"module\": {\"mass_kg\": 0.05}}')",
           "--params " + params + " --payload <(echo '[{\"mass_kg\": 1e-9, \"cell\": [0, 0]}]')"}) {
    const auto j = json_of(search + pipe);
    BOOST_TEST(j["best_config"] == from_file["best_config"], pipe);
    BOOST_TEST(std::abs(j["best_effort"].get<double>() / from_file["best_effort"].get<double>() - 1) < 1e-6, pipe);
  }
}

// Numbers in messages are printed %g-like: 1e300 is "1e+300", not 301 digits.
BOOST_AUTO_TEST_CASE(numbers_in_messages_are_short) {
  const std::string sim = "simulate --form rect:2x5 --config 1000110001 --trajectory hover:0.1 ";
  expect_usage_errors(sim, {
                               {"--rate 1e300", "simulation.control_rate_hz must lie in (0, 100000], got 1e+300"},
                               {"--rate -1", "simulation.control_rate_hz must lie in (0, 100000], got -1"},
                           });
  expect_usage_errors("rank --form corner:3 --all ", {{"--rank-tol 1e300", "got 1e+300"}});
  // CLI::PositiveNumber printed "not in range 0.000000 to " and the 309 digits of DBL_MAX.
  expect_usage_errors("search --form rect:2x2 --trajectory hover:0.1 --quiet ",
                      {{"--top 0", "--top: Value 0 not in range 1 to 2147483647"}});
}

// A second search of this process on the same results file is told so; another process's lock
// (flock(1) holds it while modopt runs) is named as another process's.
BOOST_AUTO_TEST_CASE(a_held_results_file_names_its_holder) {
  const std::string path = modopt::test::scratch_path("held.csv");
  std::remove(path.c_str());
  const auto r = run_shell("flock -n " + path +
                           " \"$MODOPT\" search --form rect:2x3 --trajectory hover:0.1 --quiet --resume --out " + path);
  BOOST_TEST(r.exit_code == 2, r.out);
  BOOST_TEST(contains(r.out, "is being written by another process (it holds the lock)"), r.out);
  std::remove(path.c_str());
}

// Every command that writes an --out file takes the lock a search's results file holds: a file
// another process is writing (flock(1) holds it, as a running search would) is not replaced.
BOOST_AUTO_TEST_CASE(no_out_file_replaces_a_held_file) {
  const std::string path = scratch_path("held_by_search.csv");
  for (const char* command : {"simulate --form rect:2x3 --config 001110 --trajectory hover:0.1",
                              "loads --form rect:2x3 --config 001110 "
                              "--trajectory hover:0.1",
                              "draw --form rect:2x3", "search --form rect:2x3 --trajectory hover:0.1 --quiet",
                              "design --modules 3 --method exact --trajectory hover:0.1"}) {
    { std::ofstream(path) << "rows of a running search\n"; }
    const auto r =
        run_shell("flock -n " + path + " \"$MODOPT\" " + std::string(command) + " --out " + path + " --overwrite");
    BOOST_TEST(r.exit_code == 2, command << " -> " << r.out);
    BOOST_TEST(contains(r.out, "is being written by another process (it holds the lock)"), command << " -> " << r.out);
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    BOOST_TEST(first == "rows of a running search", command);
  }
  std::remove(path.c_str());
}

BOOST_AUTO_TEST_CASE(draw_overwrite_needs_out) {
  expect_usage_errors("draw --form rect:2x5 ", {{"--overwrite", "--overwrite requires --out"}});
}

// On a terminal, the progress line ends when the search stops: guided stops below its upper
// bound of rows, and its result used to land on the progress line (script(1) gives a terminal).
BOOST_AUTO_TEST_CASE(the_result_starts_its_own_line_after_the_progress_meter) {
  const auto r = run_shell("script -qec \"'$MODOPT' search --form " + data_path("forms/t-10.txt") +
                           " --method guided --trajectory lissajous:0.5 --threads 1\" /dev/null");
  BOOST_TEST(r.exit_code == 0, r.out);
  const std::size_t result = r.out.find("guided ");
  BOOST_REQUIRE(result != std::string::npos);
  BOOST_TEST((result == 0 || r.out[result - 1] == '\n'), r.out);  // the terminal turns \n into \r\n
  BOOST_TEST(contains(r.out, "best"), r.out);                     // the meter did draw
}

// Subgroup and guided keep every row they resume; a configuration written twice (an appended,
// worse copy of the best row) is refused, naming the rows, instead of the last copy winning.
BOOST_AUTO_TEST_CASE(resume_refuses_a_repeated_configuration) {
  const std::string path = modopt::test::scratch_path("repeated.csv");
  for (const char* method : {"subgroup", "guided"}) {
    std::remove(path.c_str());
    const std::string search =
        std::string("search --form rect:2x3 --trajectory hover:0.2 --quiet --method ") + method + " --out " + path;
    BOOST_REQUIRE(run_cli(search).exit_code == 0);
    // The first row again, completed with a larger effort.
    run_shell("grep -v '^#' " + path + " | sed -n 2p | awk -F, -v OFS=, '{$5 = $5 * 2; print}' >> " + path);
    const auto r = run_cli(search + " --resume");
    BOOST_TEST(r.exit_code == 2, method << ": " << r.out);
    BOOST_TEST(contains(r.out, "cannot resume: resumed row "), method << ": " << r.out);
    BOOST_TEST(contains(r.out, "of resumed row 1 (a search writes each configuration once)"), method << ": " << r.out);
  }
  std::remove(path.c_str());
}

// A wrench-set task's results hold other quantities under the flight's column names; its stamp
// says which, and a failing row names the wrench by its data row in the file: with the rows
// reversed, the same configuration fails on the same wrench, numbered from the other end.
BOOST_AUTO_TEST_CASE(wrench_set_stamp_names_what_its_columns_hold) {
  std::map<std::string, std::string> reasons[2];
  const char* files[2] = {"wrenches/lateral-and-yaw.csv", "wrenches/lateral-and-yaw-reversed.csv"};
  for (int f = 0; f < 2; ++f) {
    const std::string path = scratch_path("wrench-columns.csv");
    std::remove(path.c_str());
    const auto r = run_cli("search --form rect:2x3 --method exhaustive --quiet --wrenches " + data_path(files[f]) +
                           " --out " + path);
    BOOST_TEST(r.exit_code == 0, r.out);
    const std::string file = run_shell("cat " + path).out;
    BOOST_TEST(contains(file, " columns=effort_n_s:sum_of_static_u_n,time_reached_s:wrenches_allocated "));
    for (const std::string& row : {run_shell("grep -o '^[01]*,[0-9]*,infeasible,\"wrench [0-9]' " + path).out})
      for (std::size_t at = 0, end; (end = row.find('\n', at)) != std::string::npos; at = end + 1) {
        const std::string line = row.substr(at, end - at);
        reasons[f][line.substr(0, line.find(','))] = line.substr(line.size() - 1);
      }
    std::remove(path.c_str());
  }
  BOOST_TEST(reasons[0].size() >= 2u);
  BOOST_TEST(reasons[0].size() == reasons[1].size());
  for (const auto& [bits, wrench] : reasons[0])
    BOOST_TEST(std::stoi(reasons[1][bits]) == 6 - std::stoi(wrench), bits);  // 5 rows
}

// The box of eq. (6) lets every module of rect:2x3 lean 46.2 deg; the module clamps its roll to
// 45 deg and pushes its thrust along it. `allocate` says which modules are clamped and what they
// deliver, computed here again from the forces it prints (adversarial finding 2).
BOOST_AUTO_TEST_CASE(allocate_names_the_modules_the_roll_limit_clamps) {
  const std::string args = "allocate --form rect:2x3 --config 000000 --wrench 0,2.5,2.4,0,0,0";
  const auto j = json_of(args + " --json");
  BOOST_TEST(j["status"] == "completed");
  BOOST_TEST_REQUIRE(j.contains("roll_limit"));
  const auto& limit = j["roll_limit"];
  BOOST_TEST(limit["clamped_modules"] == nlohmann::json({0, 1, 2, 3, 4, 5}));
  const double phi = M_PI / 4;  // the clamped roll φ* = −45 deg: Fy > 0 rolls the thrust towards −φ
  double fy = 0, fz = 0;
  for (const auto& f : j["forces"]) {
    const double thrust = f[0].get<double>() * std::sin(phi) + f[1].get<double>() * std::cos(phi);
    fy += thrust * std::sin(phi), fz += thrust * std::cos(phi);
  }
  BOOST_TEST(limit["delivered_wrench"][1].get<double>() == fy, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(limit["delivered_wrench"][2].get<double>() == fz, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(limit["shortfall"][1].get<double>() == 2.5 - fy, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(limit["shortfall"][2].get<double>() == 2.4 - fz, boost::test_tools::tolerance(1e-9));
  const auto text = run_cli(args);
  BOOST_TEST(contains(text.out, "-45.00  clamped\n"), text.out);
  BOOST_TEST(contains(text.out, "6 of 6 modules clamped (0 1 2 3 4 5)"), text.out);
  BOOST_TEST(contains(text.out, "delivered wrench 0,2.45,2.45,"), text.out);  // 6 (0.41667 + 0.4) / 2
  // Within the limit nothing is clamped, and the text has no such lines.
  const auto upright = json_of("allocate --form rect:2x3 --config 000000 --wrench 0,2.3,2.4,0,0,0 --json");
  BOOST_TEST(upright["roll_limit"]["clamped_modules"].empty());
  BOOST_TEST(upright["roll_limit"]["shortfall_norm"].get<double>() < 1e-12);
  BOOST_TEST(!contains(run_cli("allocate --form rect:2x3 --config 000000 --wrench 0,2.3,2.4,0,0,0").out, "clamped"));
  // The cone of ipopt-cone cannot produce the leaning wrench, and proves it.
  const auto cone = run_cli(args + " --allocator ipopt-cone");
  BOOST_TEST(cone.exit_code == 1);
  BOOST_TEST(contains(cone.out, "allocator ipopt-cone: infeasible"), cone.out);
}

namespace {
// `command` (a search or a design, its --out last) refuses to resume a file whose payload's
// presence differs, in both directions, saying so; it names itself as `self` ("this search").
void expect_payload_presence_named(const std::string& command, const std::string& self) {
  const std::string loaded = scratch_path("payload_rows.csv"), unloaded = scratch_path("unloaded_rows.csv");
  const std::string payload = " --payload '[{\"mass_kg\": 0.01, \"cell\": [0, 0]}]'";
  BOOST_REQUIRE(run_cli(command + loaded + " --overwrite" + payload).exit_code == 0);
  BOOST_REQUIRE(run_cli(command + unloaded + " --overwrite").exit_code == 0);
  const auto without = run_cli(command + loaded + " --resume");
  BOOST_TEST(without.exit_code == 2);
  BOOST_TEST(contains(without.out, "was written with a payload (mass_kg=0.01 cell=0,0"), without.out);
  BOOST_TEST(contains(without.out, "); " + self + " carries none"), without.out);
  const auto with = run_cli(command + unloaded + " --resume" + payload);
  BOOST_TEST(with.exit_code == 2);
  BOOST_TEST(contains(with.out, "was written without a payload; " + self + " carries one (mass_kg=0.01"), with.out);
  std::remove(loaded.c_str());
  std::remove(unloaded.c_str());
}
}  // namespace

// A results file written with a payload does not resume a search without one, nor the reverse,
// and the refusal says so (adversarial finding 4); one mass not in a list is refused as such
// (finding 5).
BOOST_AUTO_TEST_CASE(resume_names_a_payload_mismatch_and_a_payload_must_be_a_list) {
  expect_payload_presence_named("search --form rect:2x2 --trajectory hover:0.2 --method exhaustive --quiet --out ",
                                "this search");

  const auto object = run_cli(
      "simulate --form rect:2x3 --config 001110 --trajectory hover --payload '{\"mass_kg\": 0.03, \"cell\": [0, 0]}'");
  BOOST_TEST(object.exit_code == 2);
  BOOST_TEST(contains(object.out, "a payload is a JSON list of masses"), object.out);
  BOOST_TEST(contains(object.out, "; got an object"), object.out);
  BOOST_TEST(!contains(object.out, "does not exist"), object.out);
}

// A payload that differs on --resume is quoted as the user wrote it: the stamp keeps every digit
// (0.03 is 0.029999999999999999 there), the message the shortest text of the same double.
BOOST_AUTO_TEST_CASE(a_payload_mismatch_on_resume_quotes_the_masses_as_written) {
  const std::string csv = scratch_path("payload_mismatch.csv");
  const std::string search = "search --form rect:2x2 --trajectory hover:0.2 --method exhaustive --quiet --out " + csv;
  BOOST_REQUIRE(run_cli(search + " --overwrite --payload '[{\"mass_kg\": 0.03, \"cell\": [0, 0]}]'").exit_code == 0);
  const auto other = run_cli(search + " --resume --payload '[{\"mass_kg\": 0.07, \"cell\": [1, 0]}]'");
  BOOST_TEST(other.exit_code == 2);
  BOOST_TEST(contains(other.out,
                      "was written for a different payload: mass_kg: file 0.03, this search 0.07; cell: "
                      "file 0,0, this search 1,0 (file: mass_kg=0.03 cell=0,0"),
             other.out);
  BOOST_TEST(contains(other.out, "; this search: mass_kg=0.07 cell=1,0"), other.out);
  BOOST_TEST(!contains(other.out, "99999"), other.out);
  const auto none = run_cli(search + " --resume");
  BOOST_TEST(contains(none.out, "was written with a payload (mass_kg=0.03 cell=0,0"), none.out);
}

// A refused resume leads with the settings that differ, not only the two whole stamp lines.
BOOST_AUTO_TEST_CASE(a_refused_resume_names_the_settings_that_differ) {
  const std::string csv = scratch_path("settings_differ.csv");
  const std::string search = "search --form rect:2x2 --trajectory hover:0.2 --method exhaustive --quiet --out " + csv;
  BOOST_REQUIRE(run_cli(search + " --overwrite").exit_code == 0);
  for (const auto& [option, said] : std::vector<std::pair<std::string, std::string>>{
           {"--rate 201", "different task: rate_hz: file 200, this search 201 (file: simulate hover"},
           {"--dock-loads",
            "different task: docks.loads: file none, this search 1; docks.limit: file none, this search unset (file:"},
           {"--split-substeps 3", "different task: integrator.substeps: file 2, this search 3 (file:"},
           {"--allocator ipopt", "different task: allocator: file active-set, this search ipopt (file:"},
           {"--params <(echo '{\"mass_kg\": 0.05}')", "different module: mass_kg: file 0.04, this search 0.05 (file:"},
           {"--rank-tol 0.5", "different method: rank_tol: file 1e-09, this search 0.5 (file: exhaustive"}}) {
    const auto r = run_cli(search + " --resume " + option);
    BOOST_TEST(r.exit_code == 2, option);
    BOOST_TEST(contains(r.out, said), option << " -> " << r.out);
  }
  std::remove(csv.c_str());
}

// design says plainly when only the payload's presence differs, as search does; it said the file
// had "no 'task' stamp line where expected", as if it were cut.
BOOST_AUTO_TEST_CASE(design_resume_names_a_payload_mismatch) {
  expect_payload_presence_named("design --modules 3 --method exact --trajectory hover:0.2 --out ", "this design");
}
