#define BOOST_TEST_MODULE forms
#include <boost/test/unit_test.hpp>

#include "modopt/form.hpp"
#include "test_support.hpp"

#include <filesystem>
#include <fstream>

using namespace modopt;
using test::error_of;

BOOST_AUTO_TEST_CASE(specs_build_the_expected_shapes) {
  BOOST_TEST(form_from_spec("line:4").size() == 4);
  BOOST_TEST(form_from_spec("rect:2x5").size() == 10);
  BOOST_TEST(form_from_spec("square:6").size() == 36);
  BOOST_TEST(form_from_spec("ring:6").size() == 20);
  BOOST_TEST(form_from_spec("corner:3").size() == 3);
  for (const char* spec : {"line:4", "rect:2x5", "square:6", "ring:6", "corner:5"})
    BOOST_CHECK_NO_THROW(validate_form(form_from_spec(spec)));
}

BOOST_AUTO_TEST_CASE(picture_axes_and_numbering) {
  // Top line is the highest row; modules numbered row by row from the top-left.
  const Form f = form_from_picture("#.\n##\n", "pic");
  BOOST_TEST(f.size() == 3);
  BOOST_TEST((f.cells[0] == Cell{0, 1}));
  BOOST_TEST((f.cells[1] == Cell{0, 0}));
  BOOST_TEST((f.cells[2] == Cell{1, 0}));
  BOOST_TEST(error_of([] { form_from_picture("spacing: 0.1\n###\n", "pic"); }) ==
             "pic: line 1: unknown header 'spacing' (known: name, spacing_m)");
  const Form named = form_from_picture("name: tee\nspacing_m: 0.2\n###\n.#.\n", "pic");
  BOOST_TEST(named.name == "tee");
  BOOST_TEST(named.spacing_m.value_or(0) == 0.2);
}

BOOST_AUTO_TEST_CASE(json_forms) {
  const Form f = form_from_json(R"({"name":"x","spacing_m":0.1,"cells":[[0,0],[1,0],[1,1]]})", "j");
  BOOST_TEST(f.size() == 3);
  BOOST_TEST(f.spacing_m.value_or(0) == 0.1);
  BOOST_TEST((f.cells[2] == Cell{1, 1}));
}

BOOST_AUTO_TEST_CASE(bad_forms_are_named) {
  auto json = [](const std::string& t) { return [t] { validate_form(form_from_json(t, "f.json")); }; };
  BOOST_TEST(test::contains(error_of(json(R"({"cells":[]})")), "no modules"));
  BOOST_TEST(test::contains(error_of(json(R"({"cells":[[0,0],[0,0]]})")), "share the cell"));
  BOOST_TEST(test::contains(error_of(json(R"({"cells":[[0,0],[0.5,0]]})")), "not an integer"));
  BOOST_TEST(test::contains(error_of(json(R"({"cells":[[0,0],[1e400,0]]})")), "number overflow"));
  BOOST_TEST(test::contains(error_of(json(R"({"cells":[[0,0],[2,0]]})")), "not one edge-connected"));
  BOOST_TEST(test::contains(error_of(json(R"({"cells":[[0,0],[1,1]]})")), "not one edge-connected"));
  BOOST_TEST(test::contains(error_of(json(R"({"cels":[[0,0]]})")), "unknown field \"cels\""));
  BOOST_TEST(test::contains(error_of(json(R"({"cells":[[0,"1"]]})")), "must be an integer"));
  BOOST_TEST(test::contains(error_of(json(R"({"cells":[[0,0]],"spacing_m":-1})")), "spacing_m"));
  BOOST_TEST(test::contains(error_of(json("{\"cells\": [[0,0]")), "malformed JSON"));
  BOOST_TEST(test::contains(error_of([] { load_form("/nonexistent/form.json"); }), "cannot read"));
  BOOST_TEST(test::contains(error_of([] { form_from_picture("#x#\n", "p"); }), "'x'"));
  for (const char* spec : {"rect:0x3", "line:-1", "line:abc", "square:100000", "rect:3", "blob:3", "corner:4"})
    BOOST_TEST(error_of([spec] { load_form(spec); }) != "(no error)", spec);
}

// A form's spacing_m replaces the module parameter: load_form holds it to that parameter's range
// with the message a Structure gave (test_cli.cpp: `modopt form` refuses it as rank does).
BOOST_AUTO_TEST_CASE(a_forms_spacing_is_held_to_the_parameters_range_when_read) {
  const std::string path = test::scratch_path("spacing-5mm.txt");
  std::ofstream(path) << "name: sp\nspacing_m: 0.005\n###\n";
  const std::string message =
      "form 'sp': its spacing_m must lie in [0.01, 10], got 0.005 (a form's spacing_m replaces the module parameter)";
  BOOST_TEST(error_of([&] { load_form(path); }) == message);
  BOOST_TEST(error_of([] { validate_form(form_from_json(R"({"cells":[[0,0]],"spacing_m":10.5})", "f.json")); }) ==
             "form 'f.json': its spacing_m must lie in [0.01, 10], got 10.5 (a form's spacing_m replaces the module "
             "parameter)");
  for (const double edge : {0.01, 10.0}) {
    std::ofstream(path) << "spacing_m: " << edge << "\n###\n";
    BOOST_TEST(load_form(path).spacing_m.value_or(0) == edge);
  }
}

BOOST_AUTO_TEST_CASE(actuation_limits) {
  BOOST_TEST(never_fully_actuated(form_from_spec("line:7")));
  BOOST_TEST(never_fully_actuated(form_from_spec("rect:2x1")));
  BOOST_TEST(is_collinear(form_from_json(R"({"cells":[[3,0],[3,1],[3,2]]})", "col")));
  BOOST_TEST(!never_fully_actuated(form_from_spec("corner:3")));
  BOOST_TEST(!never_fully_actuated(form_from_spec("rect:2x5")));
}

BOOST_AUTO_TEST_CASE(every_shipped_form_loads) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::data_path("forms"))) {
    if (!entry.is_regular_file()) continue;
    BOOST_CHECK_NO_THROW(load_form(entry.path().string()));
    ++count;
  }
  BOOST_TEST(count >= 7);
  BOOST_TEST(load_form(test::data_path("forms/square-64.json")).size() == 64);
  BOOST_TEST(load_form(test::data_path("forms/cross-20-asym.txt")).size() == 20);
  BOOST_TEST(load_form(test::data_path("forms/cross-12.txt")).size() == 12);
  BOOST_TEST(load_form(test::data_path("forms/ring-20.txt")).size() == 20);
}
