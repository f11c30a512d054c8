// An --experiment file with the command line over it: --params changes what it names, a wrench
// set refuses a trajectory, a setting the task does not use is refused unless at its default,
// and relative paths are the file's.
#define BOOST_TEST_MODULE cli_experiment
#include <boost/test/unit_test.hpp>

#include "test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

using modopt::test::contains;
using modopt::test::data_path;
using modopt::test::run_cli;
using modopt::test::run_shell;
using modopt::test::scratch_path;

namespace {

// A file of the scratch directory holding text.
std::string scratch_file(const std::string& name, const std::string& text) {
  const std::string path = scratch_path(name);
  std::ofstream(path) << text;
  return path;
}

nlohmann::json printed(const std::string& args) {
  const auto r = run_cli(args + " --print-experiment");
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, args + " -> " + r.out);
  return nlohmann::json::parse(r.out);
}

void expect_usage_error(const std::string& args, const std::string& message) {
  const auto r = run_cli(args);
  BOOST_TEST(r.exit_code == 2, args << " -> " << r.out);
  BOOST_TEST(contains(r.out, message), args << " -> " << r.out);
}

}  // namespace

// A --params file overrides by name; a preset is a complete set and replaces them all.
BOOST_AUTO_TEST_CASE(params_over_an_experiment_change_only_what_they_name) {
  const std::string exp = scratch_file(
      "params-over.json",
      R"({"form": "rect:2x3", "config": "010101", "module": {"mass_kg": 0.05}, "simulation": {"gains": {"kp": 12}}})");
  const std::string over = scratch_file("params-over-p.json", R"({"rotor_force_max_n": 0.2, "roll": {"kd": 200}})");
  const auto j = printed("simulate --experiment " + exp + " --params " + over);
  BOOST_TEST(j["module"]["mass_kg"].get<double>() == 0.05);
  BOOST_TEST(j["simulation"]["gains"]["kp"].get<double>() == 12.0);
  BOOST_TEST(j["module"]["rotor_force_max_n"].get<double>() == 0.2);
  BOOST_TEST(j["simulation"]["roll_gains"]["kd"].get<double>() == 200.0);
  BOOST_TEST(j["simulation"]["roll_gains"]["kp"].get<double>() == 14400.0);  // the default, not named
  const auto preset = printed("simulate --experiment " + exp + " --params paper");
  BOOST_TEST(preset["module"]["mass_kg"].get<double>() == 0.33);
  BOOST_TEST(preset["simulation"]["gains"]["kp"].get<double>() == 10.0);
  BOOST_TEST(preset["module"]["spacing_m"].get<double>() == 0.6);
}

// A trajectory is flown, a wrench set allocated: given both, neither is silently dropped.
BOOST_AUTO_TEST_CASE(a_wrench_set_experiment_refuses_a_trajectory) {
  const std::string wrenches = data_path("wrenches/lateral-and-yaw.csv");
  const std::string exp = scratch_file("wrench-task.json", R"({"form": "rect:2x3", "wrenches": ")" + wrenches + "\"}");
  expect_usage_error("search --experiment " + exp + " --trajectory hover --quiet",
                     "--trajectory is not used by a wrench-set task (the --experiment file's \"wrenches\")");
  expect_usage_error("search --experiment " + exp + " --integrator rk4 --quiet",
                     "--integrator is not used by a wrench-set task");
  expect_usage_error("simulate --experiment " + exp + " --config 010101",
                     "simulate flies a trajectory; the --experiment file's \"wrenches\" is a wrench-set task");
  const std::string both = scratch_file("wrench-and-trajectory.json", R"({"form": "rect:2x3", "trajectory": "hover",
                                        "wrenches": ")" + wrenches + "\"}");
  expect_usage_error("search --experiment " + both + " --quiet",
                     "trajectory 'hover' is not used by a wrench-set task (wrenches)");
  BOOST_TEST(run_cli("search --experiment " + exp + " --allocator active-set --quiet").exit_code == 0);
}

// A setting changed from its default that the task never uses is refused, as the flags are.
BOOST_AUTO_TEST_CASE(experiment_settings_the_task_does_not_use_are_refused) {
  const std::string wrenches = data_path("wrenches/lateral-and-yaw.csv");
  const std::pair<std::string, std::string> cases[] = {
      {R"({"form": "rect:2x3", "config": "010101", "simulation": {"integrator": "cvode", "split_substeps": 3}})",
       "simulation.split_substeps is not used by integrator cvode; it applies to split"},
      {R"({"form": "rect:2x3", "config": "010101", "simulation": {"integrator": "split", "rel_tol": 1e-3}})",
       "simulation.rel_tol is not used by integrator split; it applies to the cvode integrators"},
      {R"({"form": "rect:2x3", "config": "010101", "simulation": {"integrator": "rk4", "klu_from_states": 9}})",
       "simulation.klu_from_states is not used by integrator rk4"},
      {R"({"form": "rect:2x3", "wrenches": ")" + wrenches + R"(", "simulation": {"dock_limit": 1e-6}})",
       "simulation.dock_limit is not used by a wrench-set task (wrenches)"},
      {R"({"form": "rect:2x3", "wrenches": ")" + wrenches + R"(", "simulation": {"gains": {"kp": 3}}})",
       "simulation.gains.kp is not used by a wrench-set task (wrenches)"},
  };
  for (const auto& [text, message] : cases) {
    const std::string exp = scratch_file("unused-setting.json", text);
    for (const char* command : {"simulate", "search"}) {
      if (std::string(command) == "simulate" && contains(text, "wrenches")) continue;
      expect_usage_error(std::string(command) + " --experiment " + exp, message);
    }
  }
  // At its default a setting changes nothing and is taken: the file says what --print-experiment wrote.
  const std::string at_default = scratch_file("unused-at-default.json",
                                              R"({"form": "rect:2x3", "config": "010101", "trajectory": "hover:0.1",
          "simulation": {"integrator": "cvode", "split_substeps": 2, "rk4_step_s": 0.00125}})");
  BOOST_TEST(run_cli("simulate --experiment " + at_default).exit_code == 0);
  const std::string wrench_default =
      scratch_file("wrench-at-default.json",
                   R"({"form": "rect:2x3", "trajectory": "lissajous", "wrenches": ")" + wrenches +
                       R"(", "simulation": {"allocation": {"max_iterations": 300}, "control_rate_hz": 200}})");
  BOOST_TEST(run_cli("search --experiment " + wrench_default + " --quiet").exit_code == 0);
}

// The options given over a file are validated with it, once: an option can make the file's
// settings consistent, and an inconsistent merge is still refused.
BOOST_AUTO_TEST_CASE(an_experiment_is_validated_with_the_options_over_it) {
  const std::string tolerance = scratch_file(
      "over-rel-tol.json", R"({"form": "rect:2x3", "trajectory": "hover:0.1", "simulation": {"rel_tol": 1e-6}})");
  const auto cvode = printed("search --experiment " + tolerance + " --integrator cvode");
  BOOST_TEST(cvode["simulation"]["integrator"].get<std::string>() == "cvode");
  BOOST_TEST(cvode["simulation"]["rel_tol"].get<double>() == 1e-6);
  BOOST_TEST(
      run_cli("search --experiment " + tolerance + " --integrator cvode --method exhaustive --quiet").exit_code == 0);
  BOOST_TEST(run_cli("simulate --experiment " + tolerance + " --integrator cvode --config 010101").exit_code == 0);
  expect_usage_error("search --experiment " + tolerance + " --quiet",
                     "simulation.rel_tol is not used by integrator split; it applies to the cvode integrators");
  const std::string cvode_file =
      scratch_file("over-cvode.json", R"({"form": "rect:2x3", "config": "010101", "trajectory": "hover:0.1",
                             "simulation": {"integrator": "cvode", "rel_tol": 1e-6}})");
  expect_usage_error("simulate --experiment " + cvode_file + " --integrator split",
                     "simulation.rel_tol is not used by integrator split");
  // A search setting too: a file's budget is guided's once --method says guided.
  const std::string budget = scratch_file("over-budget.json", R"({"form": "rect:2x3", "search": {"budget": 10}})");
  BOOST_TEST(printed("search --experiment " + budget + " --method guided")["search"]["budget"].get<long>() == 10);
  expect_usage_error("search --experiment " + budget + " --quiet",
                     "budget applies to guided and guided-rank, not subgroup");
}

// A search considers the configurations of its method: a file's config (what simulate flies)
// would be silently dropped, so it is refused; simulate takes it.
BOOST_AUTO_TEST_CASE(a_search_refuses_an_experiments_config) {
  const std::string exp =
      scratch_file("search-config.json", R"({"form": "rect:2x3", "config": "001110", "trajectory": "hover:0.1"})");
  for (const std::string& flags : {std::string(" --quiet"), std::string(" --print-experiment")})
    expect_usage_error("search --experiment " + exp + flags,
                       "config '001110' is not used by search: a search considers the configurations of its method");
  BOOST_TEST(run_cli("simulate --experiment " + exp).exit_code == 0);
}

// Without "threads" in the file a search runs on the cores, as without a file; the file's and
// --threads take precedence in that order.
BOOST_AUTO_TEST_CASE(a_search_runs_on_the_cores_unless_the_file_says_otherwise) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::string plain = scratch_file("threads-unset.json", R"({"form": "rect:2x3", "trajectory": "hover:0.1"})");
  const std::string one =
      scratch_file("threads-one.json", R"({"form": "rect:2x3", "trajectory": "hover:0.1", "search": {"threads": 1}})");
  BOOST_TEST(printed("search --form rect:2x3")["search"]["threads"].get<int>() == cores);
  BOOST_TEST(printed("search --experiment " + plain)["search"]["threads"].get<int>() == cores);
  BOOST_TEST(printed("search --experiment " + one)["search"]["threads"].get<int>() == 1);
  BOOST_TEST(printed("search --experiment " + one + " --threads 3")["search"]["threads"].get<int>() == 3);
  const auto run = run_cli("search --experiment " + plain + " --method exhaustive --quiet --json");
  BOOST_REQUIRE_MESSAGE(run.exit_code == 0, run.out);
  BOOST_TEST(nlohmann::json::parse(run.out)["threads"].get<int>() == cores);
}

// An integrator's setting it does not use: given on the command line it is refused even at its
// default (it was typed to do something); in a file only once it differs from the default, since
// --print-experiment writes every default.
BOOST_AUTO_TEST_CASE(an_unused_setting_at_its_default_is_refused_on_the_command_line_only) {
  expect_usage_error("search --form rect:2x3 --trajectory hover:0.1 --integrator split --rtol 1e-8 --quiet",
                     "rel_tol is not used by integrator split");
  const std::string at_default = scratch_file(
      "split-rel-tol-default.json",
      R"({"form": "rect:2x3", "trajectory": "hover:0.1", "simulation": {"integrator": "split", "rel_tol": 1e-8}})");
  BOOST_TEST(run_cli("search --experiment " + at_default + " --quiet").exit_code == 0);
}

// Every field at its default, as --print-experiment writes it, loads back to the same experiment:
// for each subcommand that has it, a flight and a wrench set.
BOOST_AUTO_TEST_CASE(a_printed_experiment_loads_back_for_every_subcommand) {
  const std::string wrenches = data_path("wrenches/lateral-and-yaw.csv");
  for (const std::string& flags :
       {std::string("search --form rect:2x3 --trajectory hover:0.2 --integrator cvode-bdf --rtol 1e-7"),
        "search --form rect:2x3 --wrenches " + wrenches + " --method guided --budget 0",
        std::string("search --form rect:2x3 --integrator split --split-substeps 3 --dock-limit 0.5"),
        std::string("simulate --form rect:2x3 --config 010101 --integrator rk4 --rk4-step 0.001"),
        std::string("simulate --form rect:2x3 --config 010101 --params crazyflie-modquad --dock-loads")}) {
    const std::string command = flags.substr(0, flags.find(' '));
    const std::string exp = scratch_path("printed-" + command + ".json");
    BOOST_TEST(run_cli(flags + " --print-experiment > " + exp).exit_code == 0, flags);
    const auto again =
        run_shell("diff " + exp + " <(\"$MODOPT\" " + command + " --experiment " + exp + " --print-experiment)");
    BOOST_TEST(again.exit_code == 0, flags << ": " << again.out);
  }
}

// One mass not in a list, inside an experiment file, gets the payload reader's refusal that
// --payload gives ("a payload is a JSON list of masses ...; got an object"), naming the file, not
// the generic reader's "must be a string"; --print-experiment refuses it alike.
BOOST_AUTO_TEST_CASE(a_payload_object_in_an_experiment_file_is_refused_as_a_payload) {
  const std::string mass = R"({"mass_kg": 0.03, "cell": [0, 0]})";
  const std::string exp = scratch_file("payload-object.json",
                                       R"({"form": "rect:2x2", "trajectory": "hover:0.1", "payload": )" + mass + "}");
  const auto given = run_cli("simulate --form rect:2x2 --trajectory hover:0.1 --config 0000 --payload '" + mass + "'");
  BOOST_REQUIRE(given.exit_code == 2);
  const std::string refusal = given.out.substr(given.out.find("payload: a payload is"));
  BOOST_TEST(contains(refusal, "a payload is a JSON list of masses"), refusal);
  for (const std::string& command : {"simulate --config 0000", "search --quiet --print-experiment"}) {
    const auto r = run_cli(command + " --experiment " + exp);
    BOOST_TEST(r.exit_code == 2, command);
    BOOST_TEST(contains(r.out, exp + ": " + refusal), command << ": " << r.out);
    BOOST_TEST(!contains(r.out, "must be a string"), r.out);
  }
}

// A relative file path in an experiment file is the file's directory's; a spec, a trajectory
// name or a payload list is no path and stays as written. --print-experiment writes paths absolute.
BOOST_AUTO_TEST_CASE(relative_paths_of_an_experiment_file_are_the_files) {
  const std::string dir = scratch_path("relative-experiment");
  std::filesystem::create_directories(dir + "/sub");
  scratch_file("relative-experiment/sub/tee.txt", "###\n.#.\n");
  scratch_file("relative-experiment/sub/w.csv", "0.1,0,1,0,0,0\n");
  scratch_file("relative-experiment/sub/hold.json", R"({"type": "hover", "position_m": [0, 0, 1], "duration_s": 0.1})");
  scratch_file("relative-experiment/payload.json", R"([{"mass_kg": 0.01, "cell": [1, 0]}])");
  const std::string flight = scratch_file(
      "relative-experiment/flight.json",
      R"({"form": "sub/tee.txt", "trajectory": "sub/hold.json", "payload": "payload.json", "config": "0101"})");
  const std::string wrench_set =
      scratch_file("relative-experiment/wrench-set.json", R"({"form": "sub/tee.txt", "wrenches": "sub/w.csv"})");
  const auto from_root = run_shell("cd / && \"$MODOPT\" simulate --experiment " + flight);
  BOOST_TEST(from_root.exit_code == 0, from_root.out);
  const auto wrenches_from_root = run_shell("cd / && \"$MODOPT\" search --experiment " + wrench_set + " --quiet");
  BOOST_TEST(wrenches_from_root.exit_code == 0, wrenches_from_root.out);
  // Read relative to the current directory, and printed absolute, that file still loads anywhere.
  const auto relative = run_shell("cd " + dir + " && \"$MODOPT\" simulate --experiment flight.json --print-experiment");
  BOOST_REQUIRE_MESSAGE(relative.exit_code == 0, relative.out);
  const auto j = nlohmann::json::parse(relative.out);
  BOOST_TEST(j["form"].get<std::string>() == dir + "/sub/tee.txt");
  BOOST_TEST(j["trajectory"].get<std::string>() == dir + "/sub/hold.json");
  BOOST_TEST(j["payload"].get<std::string>() == dir + "/payload.json");
  // Names and specs are no paths, a payload list is no path, even where a directory is given.
  const std::string specs = scratch_file(
      "relative-experiment/specs.json",
      R"({"form": "rect:2x2", "trajectory": "hover:0.1", "payload": [{"mass_kg": 0.01, "cell": [0, 0]}]})");
  const auto s =
      nlohmann::json::parse(run_shell("cd / && \"$MODOPT\" search --experiment " + specs + " --print-experiment").out);
  BOOST_TEST(s["form"].get<std::string>() == "rect:2x2");
  BOOST_TEST(s["trajectory"].get<std::string>() == "hover:0.1");
  BOOST_TEST(s["payload"].is_array());
  // A relative path given on the command line is the current directory's, printed absolute.
  const auto cli = run_shell("cd " + dir +
                             "/sub && \"$MODOPT\" search --form tee.txt --wrenches w.csv "
                             "--print-experiment");
  BOOST_REQUIRE_MESSAGE(cli.exit_code == 0, cli.out);
  const auto c = nlohmann::json::parse(cli.out);
  BOOST_TEST(c["form"].get<std::string>() == dir + "/sub/tee.txt");
  BOOST_TEST(c["wrenches"].get<std::string>() == dir + "/sub/w.csv");
  // A missing relative file is named by the path it was looked for at.
  const std::string missing = scratch_file("relative-experiment/missing.json", R"({"form": "nowhere.txt"})");
  const auto m = run_shell("cd / && \"$MODOPT\" search --experiment " + missing + " --quiet");
  BOOST_TEST(m.exit_code == 2);
  BOOST_TEST(contains(m.out, dir + "/nowhere.txt"), m.out);
}

// --print-experiment refuses what the run refuses, with the run's message: it printed each of
// these (exit 0), and the printed file was then refused by --experiment.
BOOST_AUTO_TEST_CASE(print_experiment_refuses_what_the_run_refuses) {
  const std::string missing = scratch_path("no-such-file.json");
  const std::string off_form = R"( --payload '[{"mass_kg": 0.01, "cell": [5, 5]}]')";
  for (const std::string& command : {"search --trajectory hover:0.1 --quiet", "simulate --trajectory hover:0.1"}) {
    for (const std::string& args : {" --form rect:2x3" + off_form, " --form rect:2x3 --payload " + missing,
                                    " --form " + missing, " --form rect:2x3 --trajectory " + missing}) {
      const auto run = run_cli(command + args + (command[1] == 'i' ? " --config 001110" : ""));
      const auto print = run_cli(command + args + " --print-experiment");
      BOOST_TEST(run.exit_code == 2, command + args << " -> " << run.out);
      BOOST_TEST(print.exit_code == 2, command + args << " -> " << print.out);
      BOOST_TEST(print.out == run.out, command + args);
    }
  }
  expect_usage_error("search --form rect:2x3 --wrenches " + missing + " --print-experiment", missing);
  expect_usage_error("search --form line:41 --method exhaustive --print-experiment", "is refused (limit 40 modules");
}

// The form's own spacing_m replaces the parameter in the run and its stamp; --print-experiment
// wrote the parameter's (0.15 where the run flew 0.2).
BOOST_AUTO_TEST_CASE(print_experiment_writes_the_spacing_the_run_uses) {
  const std::string form = scratch_file("spaced-form.txt", "spacing_m: 0.2\n###\n#..\n");
  const std::string params = scratch_file("spaced-params.json", R"({"spacing_m": 0.15})");
  for (const std::string& command : {"search", "simulate"})
    BOOST_TEST(printed(command + " --form " + form + " --params " + params)["module"]["spacing_m"].get<double>() ==
               0.2);
  const auto j = nlohmann::json::parse(
      run_cli("search --quiet --json --trajectory hover:0.1 --form " + form + " --params " + params).out);
  BOOST_TEST(contains(j["stamp"]["module"].get<std::string>(), "spacing_m=0.2"));
}

// A dock limit implies the dock loads: with and without --dock-loads one experiment, one stamp,
// and either resumes the other's file.
BOOST_AUTO_TEST_CASE(a_dock_limit_with_or_without_dock_loads_is_one_experiment) {
  const std::string search = "search --form rect:2x3 --trajectory hover:0.2 --method exhaustive --quiet ";
  const std::string path = scratch_path("dock-limit.csv");
  std::remove(path.c_str());
  BOOST_REQUIRE(run_cli(search + "--dock-limit 0.3 --out " + path).exit_code == 0);
  const auto resumed = run_cli(search + "--dock-limit 0.3 --dock-loads --resume --out " + path);
  BOOST_TEST(resumed.exit_code == 0, resumed.out);
  BOOST_TEST(printed(search + "--dock-limit 0.3")["simulation"]["dock_loads"].get<bool>());
  const auto a = nlohmann::json::parse(run_cli(search + "--dock-limit 0.3 --json").out);
  const auto b = nlohmann::json::parse(run_cli(search + "--dock-limit 0.3 --dock-loads --json").out);
  BOOST_TEST(a["stamp"] == b["stamp"]);
  BOOST_TEST(contains(a["task"].get<std::string>(), "docks=(loads=1 limit=0.29999999999999999)"));
  // A file written before, whose limit alone was stamped loads=0, resumes: the rows are the same.
  const std::string older = scratch_path("dock-limit-older.csv");
  BOOST_REQUIRE(
      run_shell("sed 's/docks=(loads=1 limit=/docks=(loads=0 limit=/; 30,$d' " + path + " > " + older).exit_code == 0);
  const auto old_resumed = run_cli(search + "--dock-limit 0.3 --resume --out " + older);
  BOOST_TEST(old_resumed.exit_code == 0, old_resumed.out);
  BOOST_TEST(run_shell("diff <(grep -v '^#' " + path + " | cut -d, -f1-11 | sort) <(grep -v '^#' " + older +
                       " | cut -d, -f1-11 | sort)")
                 .exit_code == 0);
  std::remove(older.c_str());
  std::remove(path.c_str());
}

// search --json carries the stamp of its results file, so two searches of different experiments
// differ in it; simulate --json names the trajectory with its duration, and the payload.
BOOST_AUTO_TEST_CASE(json_results_identify_their_experiment) {
  const std::string search = "search --form rect:2x3 --trajectory hover:0.2 --method exhaustive --quiet --json ";
  const std::string path = scratch_path("identity.csv");
  std::remove(path.c_str());
  const std::string payload = R"( --payload '[{"mass_kg": 0.01, "cell": [0, 0]}]')";
  const auto j = nlohmann::json::parse(run_cli(search + payload + " --out " + path).out);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the magic line
  for (const std::string key : {"form", "modules", "spacing_m", "module", "payload", "task", "method"}) {
    std::getline(in, line);
    BOOST_TEST(line == "# " + key + ": " + j["stamp"][key].get<std::string>());
  }
  const auto heavier = nlohmann::json::parse(run_cli(search + "--params <(echo '{\"mass_kg\": 0.05}')").out);
  BOOST_TEST(heavier["stamp"]["module"] != j["stamp"]["module"]);
  BOOST_TEST(!heavier["stamp"].contains("payload"));
  const std::string sim = "simulate --form rect:2x3 --config 001110 --json --trajectory ";
  const auto two = nlohmann::json::parse(run_cli(sim + "lissajous:2" + payload).out);
  const auto whole = nlohmann::json::parse(run_cli(sim + "lissajous").out);
  BOOST_TEST(two["trajectory_duration_s"].get<double>() == 2.0);
  BOOST_TEST(whole["trajectory_duration_s"].get<double>() == 2 * M_PI, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(two["stamp"]["trajectory"] != whole["stamp"]["trajectory"]);
  BOOST_TEST(contains(two["stamp"]["payload"].get<std::string>(), "mass_kg=0.01"));
  BOOST_TEST(!whole["stamp"].contains("payload"));
  std::remove(path.c_str());
}
