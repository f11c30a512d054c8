#define BOOST_TEST_MODULE parsers
#include <boost/test/unit_test.hpp>

#include "modopt/config.hpp"
#include "modopt/form.hpp"
#include "modopt/parameter_file.hpp"
#include "modopt/sampled_trajectory.hpp"
#include "modopt/search/evaluator.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/structure.hpp"
#include "modopt/text_input.hpp"
#include "modopt/trajectory_file.hpp"
#include "modopt/wrench_text.hpp"
#include "test_support.hpp"

#include <atomic>
#include <climits>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace modopt;
namespace fs = std::filesystem;

using test::error_of;

namespace {

// A fresh scratch directory per test case, removed at its end.
struct Scratch {
  fs::path dir;
  Scratch() : dir(test::scratch_path("parsers")) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
};

Form json_form(const std::string& text) {
  Form f = form_from_json(text, "f.json");
  validate_form(f);
  return f;
}

std::string trajectory_error(const std::string& json) {
  return error_of([&] { trajectory_from_json(json, "t.json"); });
}

}  // namespace

BOOST_AUTO_TEST_CASE(numbers_are_plain_decimal) {
  for (const char* ok : {"1.5", "-2", "+3", ".5", "5.", "1e-3", "2E+2", "0"})
    BOOST_TEST(error_of([ok] { parse_number(ok, "x"); }) == "(no error)", ok);
  BOOST_TEST(parse_number("2E+2", "x") == 200.0);
  BOOST_TEST(parse_number(".5", "x") == 0.5);
  for (const char* bad : {"1.5x", "0x10", "1e", "1e+", "inf", "nan", "-inf", " 1", "1 ", "", "+", ".", "--1", "1,5"})
    BOOST_TEST(test::contains(error_of([bad] { parse_number(bad, "x"); }), "is not a finite decimal number"), bad);
  BOOST_TEST(test::contains(error_of([] { parse_number("1e400", "x"); }), "out of range"));
}

BOOST_AUTO_TEST_CASE(duplicate_json_keys_are_refused_by_name) {
  BOOST_TEST(test::contains(error_of([] { form_from_json(R"({"cells":[[0,0],[1,0]],"cells":[[0,0]]})", "f.json"); }),
                            "f.json: duplicate key \"cells\""));
  BOOST_TEST(test::contains(trajectory_error(R"({"type":"hover","duration_s":1,"duration_s":2})"),
                            "t.json: duplicate key \"duration_s\""));
  BOOST_TEST(test::contains(error_of([] { parameters_from_json(R"({"controller":{"kp":1,"kp":2}})", "p.json"); }),
                            "p.json: duplicate key \"kp\""));
  // Equal keys in different objects are not duplicates.
  BOOST_TEST(error_of([] { parameters_from_json(R"({"controller":{"kp":9},"roll":{"kp":9000}})", "p.json"); }) ==
             "(no error)");
  const std::string deep = "{\"cells\":" + std::string(100, '[') + std::string(100, ']') + "}";
  BOOST_TEST(test::contains(error_of([&] { form_from_json(deep, "f.json"); }), "nested deeper than"));
}

BOOST_AUTO_TEST_CASE(coordinates_are_integers_within_the_limit) {
  for (const char* c : {"4294967297", "18446744073709551615", "-9223372036854775808", "1000001", "-1000001"})
    BOOST_TEST(
        test::contains(error_of([c] { json_form(std::string("{\"cells\":[[") + c + ",0]]}"); }), "within ±1000000"), c);
  // A float is refused with its value and the range unless it is an integer within the range.
  for (const auto& [c, shown] : std::vector<std::pair<std::string, std::string>>{
           {"1e30", "1e+30"}, {"1e10", "10000000000.0"}, {"1000001.0", "1000001.0"}, {"1.5", "1.5"}, {"-0.5", "-0.5"}})
    BOOST_TEST(test::contains(error_of([c = c] { json_form("{\"cells\":[[" + c + ",0]]}"); }),
                              "coordinate '" + shown + "' is not an integer grid index within ±1000000"),
               c);
  // One a script wrote as a float for an integer is that integer.
  BOOST_TEST(
      (json_form(R"({"cells":[[1.0,2.0],[0.0,2],[-0.0,3.0]]})").cells == std::vector<Cell>{{1, 2}, {0, 2}, {0, 3}}));
  BOOST_TEST((json_form(R"({"cells":[[1e6,-1000000.0]]})").cells[0] == Cell{kMaxCoordinate, -kMaxCoordinate}));
  BOOST_TEST((json_form(R"({"cells":[[1000000,-1000000]]})").cells[0] == Cell{kMaxCoordinate, -kMaxCoordinate}));
  // Forms built in code and pictures are held to the same limit.
  Form far{"far", {{INT_MIN, 0}}, std::nullopt};
  BOOST_TEST(test::contains(error_of([&] { validate_form(far); }), "within ±1000000"));
  const std::string wide = std::string(kMaxCoordinate + 1, '.') + "#\n";
  BOOST_TEST(test::contains(error_of([&] { form_from_picture(wide, "p.txt"); }), "p.txt: line 1"));
}

BOOST_AUTO_TEST_CASE(picture_numbers_and_headers_are_strict) {
  for (const char* spacing : {"1.5x", "0x10", "1e", "inf"})
    BOOST_TEST(
        test::contains(error_of([spacing] { form_from_picture(std::string("spacing_m: ") + spacing + "\n##\n", "p"); }),
                       "p: line 1: spacing_m"),
        spacing);
  BOOST_TEST(test::contains(error_of([] { form_from_picture("name: a\nname: b\n##\n", "p"); }), "p: line 2"));
  // The line number counts the header lines.
  BOOST_TEST(test::contains(error_of([] { form_from_picture("name: a\n##\n#x\n", "p"); }), "p: line 3 has 'x'"));
  BOOST_TEST(test::contains(error_of([] { form_from_picture("#\x01\n", "p"); }), "'\\x01'"));
}

BOOST_AUTO_TEST_CASE(crlf_reads_like_lf) {
  const std::string lf = "name: tee\nspacing_m: 0.2\n###\n.#.\n\n";
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const Form a = form_from_picture(lf, "p"), b = form_from_picture(crlf, "p");
  BOOST_TEST(a.name == b.name);
  BOOST_TEST((a.spacing_m == b.spacing_m));
  BOOST_TEST(form_signature(a) == form_signature(b));
  const std::string csv = "fx,fy,fz,mx,my,mz\n1,2,3,4,5,6\n0.5,0,2.5,0,0,-1\n";
  std::string csv_crlf;
  for (char c : csv) csv_crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const auto x = wrench_set_from_csv(csv, "w.csv"), y = wrench_set_from_csv(csv_crlf, "w.csv");
  BOOST_TEST(x.size() == 2u);
  BOOST_TEST(y.size() == 2u);
  BOOST_TEST((x[1] == y[1]));
}

// Spreadsheets write a UTF-8 byte order mark before CSV text; it is not content.
BOOST_AUTO_TEST_CASE(a_byte_order_mark_is_not_content) {
  Scratch s;
  const std::string bom = "\xEF\xBB\xBF";
  BOOST_TEST(read_text_file(s.write("b.txt", bom + "abc"), "file") == "abc");
  BOOST_TEST(read_text_file(s.write("m.txt", "a" + bom), "file") == "a" + bom);  // only a leading one
  const auto ws = search::load_wrench_set(s.write("w.csv", bom + "fx,fy,fz,mx,my,mz\r\n0,0,2.3544,0,0,0\r\n"));
  BOOST_TEST(ws.size() == 1u);
  BOOST_TEST(ws[0][2] == 2.3544);
  BOOST_TEST(load_form(s.write("p.txt", bom + "###\n.#.\n")).cells.size() == 4u);
  BOOST_TEST(load_trajectory(s.write("t.csv", bom + "t,x,y,z\n0,0,0,0\n1,0.1,0,0\n"))->duration_s() == 1.0);
}

// A file is read by what its name says (in any case), and by its content when the name says nothing.
BOOST_AUTO_TEST_CASE(files_are_read_by_suffix_in_any_case_or_by_content) {
  Scratch s;
  const std::string samples = "t,x,y,z\n0,0,0,0\n2,0.1,0,0\n";
  for (const char* name : {"run.CSV", "run.txt", "run"})
    BOOST_TEST(load_trajectory(s.write(name, samples))->duration_s() == 2.0, name);
  BOOST_TEST(load_trajectory(s.write("h.JSON", R"({"type":"hover","duration_s":3})"))->duration_s() == 3.0);
  BOOST_TEST(load_trajectory(s.write("h.txt", R"( {"type":"hover","duration_s":3})"))->duration_s() == 3.0);
  BOOST_TEST(load_form(s.write("f.JSON", R"({"cells":[[0,0],[1,0]]})")).cells.size() == 2u);
  BOOST_TEST(load_form(s.write("f.txt", R"({"cells":[[0,0],[1,0],[2,0]]})")).cells.size() == 3u);
}

// A task that ends within one control period would be allocated only at t = 0, so it "completed"
// in every configuration whatever it asked after that (0.9 m in 4 ms).
BOOST_AUTO_TEST_CASE(tasks_within_one_control_period_are_refused) {
  Scratch s;
  const auto dash =
      load_trajectory(s.write("dash.json", R"({"type":"waypoints","points":[[0,0,0],[0.9,0,0]],"times_s":[0,0.004]})"));
  const Structure structure(load_form("rect:2x3"), ModuleParams{});
  simulation::Options o;
  const std::string error = error_of([&] { search::make_simulate_evaluator(structure, *dash, o); });
  BOOST_TEST(
      test::contains(error, "the trajectory lasts 0.004 s, not more than one control period (0.005 s at 200 Hz)"),
      error);
  BOOST_TEST(test::contains(
      error_of([&] { simulation::require_task_spans_a_control_period(*load_trajectory("hover:0.005"), o); }),
      "not more than one control period"));
  BOOST_TEST(error_of([&] { simulation::require_task_spans_a_control_period(*load_trajectory("hover:0.0075"), o); }) ==
             "(no error)");
  o.control_rate_hz = 1000;  // a faster controller acts within it
  BOOST_TEST(error_of([&] { search::make_simulate_evaluator(structure, *dash, o); }) == "(no error)");
  const auto cli = test::run_cli("simulate --form rect:2x3 --config 010101 --trajectory hover:0.004");
  BOOST_TEST(cli.exit_code == 2, cli.out);
  BOOST_TEST(test::contains(cli.out, "not more than one control period"), cli.out);
}

BOOST_AUTO_TEST_CASE(wrench_strings_have_six_plain_numbers) {
  const Vector6 w = parse_wrench("1, 2 ,3,4,5,-6e-1");
  BOOST_TEST(w[1] == 2.0);
  BOOST_TEST(w[5] == -0.6);
  BOOST_TEST(test::contains(error_of([] { parse_wrench("1,2,3,4,5,6,"); }), "got 7 fields"));
  BOOST_TEST(test::contains(error_of([] { parse_wrench("1,2,3,4,5"); }), "got 5 fields"));
  BOOST_TEST(test::contains(error_of([] { parse_wrench("0x10,0,0,0,0,0"); }), "Fx: '0x10' is not a finite"));
  BOOST_TEST(test::contains(error_of([] { parse_wrench("1,2,3,4,5,nan"); }), "Mz: 'nan'"));
  BOOST_TEST(test::contains(error_of([] { parse_wrench("1,,3,4,5,6"); }), "Fy: ''"));
  const auto r = test::run_cli("allocate --form rect:2x5 --config 0000000000 --wrench 1,2,3,4,5,6,");
  BOOST_TEST(r.exit_code != 0);
  BOOST_TEST(test::contains(r.out, "got 7 fields"), r.out);
}

BOOST_AUTO_TEST_CASE(wrench_csv_header_is_names_only) {
  BOOST_TEST(wrench_set_from_csv("# task\nfx, fy, fz, mx, my, mz\n\n1,2,3,4,5,6\n", "w.csv").size() == 1u);
  BOOST_TEST(test::contains(error_of([] { wrench_set_from_csv("inf,1,2,3,4,5\n1,2,3,4,5,6\n", "w.csv"); }),
                            "w.csv:1: Fx: 'inf'"));
  BOOST_TEST(test::contains(error_of([] { wrench_set_from_csv("nan,nan,nan,nan,nan,nan\n1,2,3,4,5,6\n", "w.csv"); }),
                            "w.csv:1:"));
  BOOST_TEST(test::contains(error_of([] { wrench_set_from_csv("1,2,3,4,5,6\nfx,fy,fz,mx,my,mz\n", "w.csv"); }),
                            "w.csv:2: Fx: 'fx'"));
  BOOST_TEST(test::contains(error_of([] { wrench_set_from_csv("1,2,3,4,5,6,\n", "w.csv"); }), "w.csv:1:"));
  BOOST_TEST(test::contains(error_of([] { wrench_set_from_csv("fx,fy,fz,mx,my,mz\n", "w.csv"); }), "no wrenches"));
}

// A header names the columns: reordered, the rows are read by name (not silently as fx,fy,fz,...),
// and a header that is not the six components once each is refused.
BOOST_AUTO_TEST_CASE(wrench_csv_header_orders_the_columns) {
  const auto in_order = wrench_set_from_csv("fx,fy,fz,mx,my,mz\n1,2,3,4,5,6\n", "w.csv");
  const auto reordered = wrench_set_from_csv("Mz, fz,FX,my,fy,mx\n6,3,1,5,2,4\n", "w.csv");
  BOOST_TEST_REQUIRE(reordered.size() == 1u);
  BOOST_TEST((reordered[0] == in_order[0]), reordered[0].transpose());
  BOOST_TEST(test::contains(error_of([] { wrench_set_from_csv("fz,fx,fy,mx,my,f\n1,2,3,4,5,6\n", "w.csv"); }),
                            "w.csv:1: unknown column 'f' (known: fx, fy, fz, mx, my, mz)"));
  BOOST_TEST(test::contains(error_of([] { wrench_set_from_csv("fx,fy,fz,mx,my,fx\n1,2,3,4,5,6\n", "w.csv"); }),
                            "w.csv:1: column 'fx' appears twice"));
  BOOST_TEST(test::contains(error_of([] { wrench_set_from_csv("# t\na,b,c,d,e,f\n1,2,3,4,5,6\n", "w.csv"); }),
                            "w.csv:2: unknown column 'a'"));
}

BOOST_AUTO_TEST_CASE(files_are_read_up_to_a_limit) {
  Scratch s;
  const std::string small = s.write("small.txt", "0123456789abc");
  BOOST_TEST(read_text_file(small, "file", 13) == "0123456789abc");
  BOOST_TEST(test::contains(error_of([&] { read_text_file(small, "file", 12); }), "larger than the limit of 12 bytes"));
  // Endless devices stop at the documented limit.
  BOOST_TEST(test::contains(error_of([] { load_form("/dev/zero"); }), "larger than the limit of 16 MiB"));
  BOOST_TEST(test::contains(error_of([] { load_trajectory("/dev/urandom"); }), "larger than the limit of 16 MiB"));
  BOOST_TEST(test::contains(error_of([] { load_parameter_file("/dev/zero"); }), "parameter file '/dev/zero'"));
  BOOST_TEST(test::contains(error_of([] { search::load_wrench_set("/dev/zero"); }), "wrench file '/dev/zero'"));
}

BOOST_AUTO_TEST_CASE(a_fifo_neither_hangs_nor_grows_without_bound) {
  Scratch s;
  const std::string fifo = (s.dir / "endless.txt").string();
  BOOST_REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // Without a writer the FIFO reads as empty instead of blocking.
  BOOST_TEST(test::contains(error_of([&] { load_form(fifo); }), "has no modules"));
  // With a writer that never stops, reading stops at the limit. O_RDWR opens without a reader.
  const int fd = ::open(fifo.c_str(), O_RDWR | O_NONBLOCK);
  BOOST_REQUIRE(fd >= 0);
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    const std::string chunk(4096, '.');
    while (!stop)
      if (::write(fd, chunk.data(), chunk.size()) < 0) std::this_thread::yield();
  });
  const std::string error = error_of([&] { load_form(fifo); });
  stop = true;
  writer.join();
  ::close(fd);
  BOOST_TEST(test::contains(error, "larger than the limit of 16 MiB"), error);
}

// A process substitution (<(cat form.json)) is a pipe that a command may read more than once
// (design reads its task once per form); a drained pipe holds nothing, so it must not read empty.
BOOST_AUTO_TEST_CASE(a_pipe_read_again_gives_its_text_again) {
  int ends[2];
  BOOST_REQUIRE(::pipe(ends) == 0);
  const std::string text = R"({"cells": [[0, 0], [1, 0], [2, 0]]})";
  BOOST_REQUIRE(::write(ends[1], text.data(), text.size()) == static_cast<::ssize_t>(text.size()));
  ::close(ends[1]);
  const std::string path = "/dev/fd/" + std::to_string(ends[0]);
  BOOST_TEST(read_text_file(path, "form file") == text);
  BOOST_TEST(load_form(path).size() == 3u);
  ::close(ends[0]);
  // Design's workers read their task at once: each of them gets the text, none a drained pipe.
  BOOST_REQUIRE(::pipe(ends) == 0);
  BOOST_REQUIRE(::write(ends[1], text.data(), text.size()) == static_cast<::ssize_t>(text.size()));
  ::close(ends[1]);
  const std::string shared = "/dev/fd/" + std::to_string(ends[0]);
  std::vector<std::string> read(8);
  std::vector<std::thread> readers;
  for (std::string& out : read) readers.emplace_back([&] { out = read_text_file(shared, "form file"); });
  for (std::thread& t : readers) t.join();
  for (const std::string& out : read) BOOST_TEST(out == text);
  ::close(ends[0]);
}

BOOST_AUTO_TEST_CASE(messages_say_what_is_wrong_with_a_path) {
  Scratch s;
  fs::create_directories(s.dir / "form.json");
  BOOST_TEST(test::contains(error_of([&] { load_form((s.dir / "form.json").string()); }), "is a directory"));
  BOOST_TEST(test::contains(error_of([&] { load_form((s.dir / "none.txt").string()); }), "does not exist"));
  BOOST_TEST(test::contains(error_of([] { load_trajectory("missing.json"); }),
                            "cannot read trajectory file 'missing.json': it does not exist"));
  BOOST_TEST(test::contains(error_of([] { load_trajectory("trajectories/missing"); }), "does not exist"));
  BOOST_TEST(test::contains(error_of([] { load_trajectory("lisajous"); }), "known: lissajous"));
  BOOST_TEST(test::contains(error_of([&] { load_trajectory(s.dir.string()); }), "is a directory"));
}

BOOST_AUTO_TEST_CASE(trajectory_durations_are_bounded) {
  for (const char* bad :
       {"hover:0", "hover:-1", "hover:1e300", "hover:100001", "lissajous:0x10", "helix:1e", "yaw:inf", "hover:"})
    BOOST_TEST(error_of([bad] { load_trajectory(bad); }) != "(no error)", bad);
  BOOST_TEST(test::contains(error_of([] { load_trajectory("hover:1e300"); }), "exceeds the limit of 100000 s"));
  BOOST_TEST(load_trajectory("hover:100000")->duration_s() == kMaxTrajectoryDurationS);
  BOOST_TEST(test::contains(trajectory_error(R"({"type":"hover","duration_s":1e6})"),
                            "t.json: duration_s 1e+06 exceeds the limit"));
  BOOST_TEST(test::contains(trajectory_error(R"({"type":"hover","duration_s":0})"), "t.json: duration_s"));
  // Parameters whose samples overflow are refused up front.
  BOOST_TEST(test::contains(
      trajectory_error(R"({"type":"lissajous","amplitude_m":[1e200,0,0],"frequency_rad_s":[1e200,1,1]})"),
      "t.json: the lissajous parameters overflow"));
  // Found by fuzz_trajectory_json: a zero amplitude times an infinite ω² is NaN.
  BOOST_TEST(
      test::contains(trajectory_error(R"({"type":"lissajous","amplitude_m":[0,0,0],"frequency_rad_s":[1e200,1,1]})"),
                     "t.json: the lissajous parameters overflow"));
  BOOST_TEST(
      test::contains(trajectory_error(R"({"type":"yaw","frequency_rad_s":1e305,"duration_s":1e4})"), "overflow"));
  BOOST_TEST(test::contains(trajectory_error(R"({"type":"helix","radius_m":-1})"), "t.json: radius_m"));
}

BOOST_AUTO_TEST_CASE(a_forms_spacing_is_the_structures_module_spacing) {
  // The stamp's module line and Python's Structure.params come from params(): a form's own
  // spacing must be there too, not the parameter it replaced.
  const Structure s(form_from_picture("spacing_m: 0.2\n##.\n.##\n", "pic.txt"), ModuleParams{});
  BOOST_TEST(s.params().spacing_m == 0.2);
  BOOST_TEST(s.spacing_m() == 0.2);
  BOOST_TEST((s.positions()[1] - s.positions()[0]).norm() == 0.2, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(test::contains(s.params().describe(), "spacing_m=0.2"), s.params().describe());
  BOOST_TEST(Structure(form_from_spec("rect:2x2"), ModuleParams{}).params().spacing_m == ModuleParams{}.spacing_m);
}

BOOST_AUTO_TEST_CASE(far_modules_are_refused) {
  // A form's spacing_m replaces the module parameter and is held to its range (115 is millimetres
  // typed as metres).
  for (const char* spacing : {"1e300", "115", "1e-300"}) {
    const Form f =
        form_from_json(std::string(R"({"cells":[[0,0],[1,0],[2,0]],"spacing_m":)") + spacing + "}", "f.json");
    const std::string error = error_of([&] { Structure(f, ModuleParams{}); });
    BOOST_TEST(test::contains(error, "its spacing_m must lie in [0.01, 10], got"), error);
    BOOST_TEST(test::contains(error, "replaces the module parameter"), error);
  }
  const Form picture = form_from_picture("spacing_m: 115\n###\n.#.\n", "mm.txt");
  BOOST_TEST(test::contains(error_of([&] { Structure(picture, ModuleParams{}); }), "got 115"));
  BOOST_TEST(
      Structure(form_from_json(R"({"cells":[[0,0],[1,0]],"spacing_m":10})", "f.json"), ModuleParams{}).spacing_m() ==
      10.0);
  // Within the range a form can still reach past the distance limit: 2010 modules 10 m apart.
  ModuleParams wide;
  wide.spacing_m = 10;
  const std::string error = error_of([&] { Structure(form_from_spec("line:2010"), wide); });
  BOOST_TEST(test::contains(error, "m from the centre of mass with spacing_m 10"), error);
  BOOST_TEST(test::contains(error, "the limit is 10000 m"), error);
  BOOST_TEST(error_of([] { Structure(form_from_spec("line:3"), ModuleParams{}); }) == "(no error)");
  ModuleParams heavy;
  heavy.inertia_kg_m2.setConstant(1e308);  // far outside the physical range
  BOOST_TEST(test::contains(error_of([&] { Structure(form_from_spec("line:3"), heavy); }),
                            "inertia_kg_m2 must lie in [1e-10, 1000], got 1e+308"));
}

BOOST_AUTO_TEST_CASE(parameter_files_hold_module_parameters_and_gains) {
  const ParameterSet p = parameters_from_json(
      R"({"mass_kg": 0.05, "inertia_kg_m2": [1e-5, 2e-5, 3e-5], "spacing_m": 0.12,
          "controller": {"kp": 12, "komega": 4}, "roll": {"kd": 200}})",
      "p.json");
  BOOST_TEST(p.module.mass_kg == 0.05);
  BOOST_TEST(p.module.inertia_kg_m2[2] == 3e-5);
  BOOST_TEST(p.module.spacing_m == 0.12);
  BOOST_TEST(p.module.gravity_m_s2 == ModuleParams{}.gravity_m_s2);
  BOOST_TEST(p.controller.kp == 12.0);
  BOOST_TEST(p.controller.kd == ControllerGains{}.kd);
  BOOST_TEST(p.controller.komega == 4.0);
  BOOST_TEST(p.roll.kd == 200.0);
  BOOST_TEST(p.roll.kp == RollGains{}.kp);
  const std::pair<const char*, const char*> cases[] = {
      {R"({"mas_kg": 1})", "p.json: unknown parameter \"mas_kg\" (allowed: mass_kg, inertia_kg_m2, "},
      {R"({"controller": {"kq": 1}})",
       "p.json: \"controller\": unknown parameter \"kq\" (allowed: kp, kd, kr, komega)"},
      {R"({"roll": {"kp": -1}})", "p.json: roll.kp must lie in (0, inf), got -1"},
      {R"({"controller": {"kd": 0}})", "p.json: controller.kd must lie in (0, inf), got 0"},
      {R"({"mass_kg": -1})", "p.json: mass_kg must lie in [0.001, 1000], got -1"},
      {R"({"roll_limit_rad": 2})", "p.json: roll_limit_rad must lie in [0.001, 1.5533430342749535], got 2"},
      {R"({"rotor_force_max_n": 1e12})", "p.json: rotor_force_max_n must lie in [0.001, 100000], got 1000000000000"},
      {R"({"gravity_m_s2": 0})", "p.json: gravity_m_s2 must lie in [0.1, 100], got 0"},
      {R"({"inertia_kg_m2": [1e-5, 1e9, 1e-5]})", "p.json: inertia_kg_m2 must lie in [1e-10, 1000], got 1000000000"},
      {R"({"mass_kg": true})", "p.json: \"mass_kg\" must be a number, got 'true'"},
      {R"({"inertia_kg_m2": {"a": 1, "b": 2, "c": 3}})", "\"inertia_kg_m2\" must be a list of 3 numbers"},
      {R"({"mass_kg": "1"})", "p.json: \"mass_kg\" must be a number"},
      {R"({"inertia_kg_m2": [1, 2]})", "\"inertia_kg_m2\" must be a list of 3 numbers"},
      {R"({"controller": 5})", "p.json: \"controller\" must be a JSON object"},
      {R"({"mass_kg": 1e400})", "p.json: malformed JSON"},
      {R"([1, 2])", "p.json: a parameter file is a JSON object"},
  };
  for (const auto& [text, message] : cases)
    BOOST_TEST(test::contains(error_of([text = text] { parameters_from_json(text, "p.json"); }), message), text);
  BOOST_TEST(test::contains(error_of([] { load_parameter_file("/nonexistent/p.json"); }), "does not exist"));
}

BOOST_AUTO_TEST_CASE(bit_strings_and_indices_are_checked) {
  BOOST_TEST(error_of([] { require_config_size(Config(9, 0), 10); }) ==
             "configuration has 9 bits but the form has 10 modules");
  BOOST_TEST(test::contains(error_of([] { parse_config("01\r", 3); }), "bit 2 is '\\x0d'"));
  BOOST_TEST(test::contains(error_of([] { parse_config("", -1); }), "the form has -1 modules"));
  BOOST_TEST(test::contains(error_of([] { config_from_index(0, -1); }), "cannot be enumerated"));
  BOOST_TEST(test::contains(error_of([] { config_from_index(8, 3); }), "not below 2^3"));
  BOOST_TEST(test::contains(error_of([] { config_index(Config(63, 1)); }), "63 modules cannot be enumerated"));
  BOOST_TEST(config_index(config_from_index((std::uint64_t{1} << 62) - 1, 62)) == (std::uint64_t{1} << 62) - 1);
  const std::string long_bits(1000, '2');
  BOOST_TEST(error_of([&] { parse_config(long_bits, 1000); }).size() < 200u);
}

BOOST_AUTO_TEST_CASE(rank_all_enumeration_is_bounded) {
  const auto r = test::run_cli("rank --form line:3 --all --max-modules 64");
  BOOST_TEST(r.exit_code != 0);
  BOOST_TEST(test::contains(r.out, "--max-modules 64 exceeds the limit of 20"), r.out);
  BOOST_TEST(test::run_cli("rank --form line:3 --all --max-modules 20").exit_code == 0);
}

// A lissajous phase beyond 2π is reduced at parse time with the sine and cosine of the phase as
// given: at 1e16 the reference stood still (ω t + φ rounded to φ) while its velocity moved, and
// a flight completed 39 cm off. The reduced task is the given one to rounding: sin(ω t + φ) by
// the angle-addition formula from libm's exact sin φ and cos φ.
BOOST_AUTO_TEST_CASE(lissajous_phases_are_reduced_and_keep_the_motion) {
  for (const double phase : {7.5, -40.0, 1e16, 1e308}) {
    const std::string json = R"({"type":"lissajous","amplitude_m":[1,1,1],"frequency_rad_s":[1,2,1],"phase_rad":[)" +
                             format_number(phase) + R"(,0,0],"duration_s":1})";
    const auto t = trajectory_from_json(json, "t.json");
    for (const double time : {0.0, 0.3, 0.77, 1.0}) {
      const TrajectoryPoint p = t->sample(time);
      // The task starts at the origin: x = sin(t + φ) − sin φ.
      const double x = std::sin(time) * std::cos(phase) + std::cos(time) * std::sin(phase) - std::sin(phase);
      const double vx = std::cos(time) * std::cos(phase) - std::sin(time) * std::sin(phase);
      BOOST_TEST(std::abs(p.position.x() - x) <= 1e-14, phase << " at " << time);
      BOOST_TEST(std::abs(p.velocity.x() - vx) <= 1e-14, phase << " at " << time);
    }
  }
}

// Positions and angles beyond 1e9 (m or rad), where a double resolves less than a micrometre, are
// refused naming the field, for every kind that takes them: amplitude 1e308 flew into a
// non-finite state instead (integrator-failure).
BOOST_AUTO_TEST_CASE(positions_beyond_reach_are_refused_naming_the_field) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"type":"lissajous","amplitude_m":[1,1e308,1],"frequency_rad_s":[1e-300,1,1]})", "amplitude_m[1] = 1e+308"},
      {R"({"type":"lissajous","amplitude_m":[2e9,1,1]})", "amplitude_m[0] = 2e+09 is beyond 1e+09"},
      {R"({"type":"hover","position_m":[0,0,-5e9]})", "position_m[2] = -5e+09"},
      {R"({"type":"helix","radius_m":1e10,"frequency_rad_s":1e-6})", "radius_m = 1e+10"},
      {R"({"type":"helix","climb_m_s":1e6,"duration_s":2000})", "climb_m_s x duration_s = 2e+09"},
      {R"({"type":"yaw","amplitude_rad":1e12,"frequency_rad_s":1e-9})", "amplitude_rad = 1e+12"},
      {R"({"type":"waypoints","points":[[0,0,0],[3e9,0,0]],"speed_m_s":1e6})", "point 2 = 3e+09"},
      {R"({"type":"waypoints","points":[[0,0,0],[1,0,0]],"times_s":[0,1],"yaw_rad":[0,1e10]})", "yaw_rad = 1e+10"}};
  for (const auto& [json, field] : cases) BOOST_TEST(test::contains(trajectory_error(json), field), json);
  BOOST_TEST(test::contains(error_of([] { sampled_trajectory_from_csv("t,x,y,z\n0,0,0,0\n1,0,2e9,0\n", "s.csv"); }),
                            "s.csv: column y = 2e+09"));
  BOOST_TEST(trajectory_error(R"({"type":"hover","position_m":[1e9,0,0]})") == "(no error)");
}
