#define BOOST_TEST_MODULE regression
#include <boost/test/unit_test.hpp>

// The README's headline results (data/reference/headline.json) pinned to stated tolerances:
// the exhaustive optimum of each paper form (its effort by simulation; rect-2x5 also by a full
// exhaustive search), SubGroup's configuration, effort and gap, and guided reaching the optimum.
#include "modopt/search/search.hpp"
#include "test_support.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

using namespace modopt;

namespace {

const nlohmann::json& reference() {
  static const nlohmann::json j = nlohmann::json::parse(std::ifstream(test::data_path("reference/headline.json")));
  return j;
}

search::Result search_with(const Structure& s, const search::Evaluator& ev, search::Method m) {
  search::Options o;
  o.method = m;
  o.threads = 2;
  return search::run_search(s, ev, o);
}

}  // namespace

BOOST_AUTO_TEST_CASE(headline_results_are_unchanged) {
  const double rel = reference()["effort_rel_tol"], gap_tol = reference()["gap_abs_tol_percent"];
  const auto trajectory = load_trajectory(reference()["trajectory"]);
  for (const auto& f : reference()["forms"]) {
    const std::string name = f["form"];
    const Structure s(load_form(test::data_path(name)), ModuleParams{});
    const auto ev = search::make_simulate_evaluator(s, *trajectory, simulation::Options{});
    const double optimum = f["optimum_effort"];
    simulation::Simulator sim(s, *trajectory, simulation::Options{});
    const auto flight = sim.run(parse_config(f["optimum"], s.size()));
    BOOST_REQUIRE_MESSAGE(flight.completed(), name << ": " << flight.reason);
    BOOST_TEST(std::abs(flight.effort_n_s - optimum) <= rel * optimum, name << " optimum effort " << flight.effort_n_s);

    const auto sg = search_with(s, *ev, search::Method::subgroup);
    if (f["subgroup"].is_null()) {
      BOOST_TEST(sg.best_config.empty(), name << ": SubGroup now finds " << sg.best_config);
    } else {
      BOOST_TEST(sg.best_config == f["subgroup"].get<std::string>(), name);
      BOOST_TEST(std::abs(sg.best_effort - f["subgroup_effort"].get<double>()) <= rel * optimum, name);
      const double gap = 100 * (sg.best_effort - optimum) / optimum;
      BOOST_TEST(std::abs(gap - f["subgroup_gap_percent"].get<double>()) <= gap_tol, name << " gap " << gap);
    }
    const auto guided = search_with(s, *ev, search::Method::guided);
    BOOST_TEST(guided.best_config == f["optimum"].get<std::string>(), name);
  }
}

BOOST_AUTO_TEST_CASE(exhaustive_search_finds_the_pinned_optimum) {
  const auto& f = reference()["forms"][0];
  const Structure s(load_form(test::data_path(f["form"])), ModuleParams{});
  const auto trajectory = load_trajectory(reference()["trajectory"]);
  const auto ev = search::make_simulate_evaluator(s, *trajectory, simulation::Options{});
  const auto ex = search_with(s, *ev, search::Method::exhaustive);
  BOOST_TEST(ex.best_config == f["optimum"].get<std::string>());
  const double optimum = f["optimum_effort"];
  BOOST_TEST(std::abs(ex.best_effort - optimum) <= reference()["effort_rel_tol"].get<double>() * optimum);
}
