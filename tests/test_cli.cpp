#define BOOST_TEST_MODULE cli
#include <boost/test/unit_test.hpp>

#include "test_support.hpp"

#include <nlohmann/json.hpp>

using modopt::test::contains;
using modopt::test::data_path;
using modopt::test::run_cli;

namespace {
nlohmann::json json_of(const std::string& args) {
  const auto r = run_cli(args);
  BOOST_REQUIRE_MESSAGE(r.exit_code == 0, args + " -> " + r.out);
  return nlohmann::json::parse(r.out);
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
      {"frobnicate", "subcommand is required"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = run_cli(args);
    BOOST_TEST(r.exit_code != 0, args);
    BOOST_TEST(contains(r.out, message), args << " -> " << r.out);
  }
}

BOOST_AUTO_TEST_CASE(every_subcommand_has_help) {
  for (const char* sub : {"form", "rank", "subgroups", "allocate", "simulate", "search"}) {
    const auto r = run_cli(std::string(sub) + " --help");
    BOOST_TEST(r.exit_code == 0);
    BOOST_TEST(contains(r.out, "--form"));
  }
}
