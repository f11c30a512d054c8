#define BOOST_TEST_MODULE design_local
#include <boost/test/unit_test.hpp>

#include "modopt/design/design.hpp"
#include "modopt/design/local_search.hpp"
#include "modopt/polyomino.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <set>

using namespace modopt;
using modopt::test::contains;
using modopt::test::error_of;

namespace {

std::set<std::string> texts(const std::vector<std::vector<Cell>>& forms) {
  std::set<std::string> t;
  for (const auto& f : forms) t.insert(design::cells_text(f));
  return t;
}

// Independent oracle of a move: q, at some translation, shares all but one cell with p.
bool one_move_apart(const std::vector<Cell>& p, const std::vector<Cell>& q) {
  const int n = static_cast<int>(p.size());
  for (int dc = -n; dc <= n; ++dc)
    for (int dr = -n; dr <= n; ++dr) {
      int shared = 0;
      for (const Cell& c : q) shared += std::count(p.begin(), p.end(), Cell{c.col + dc, c.row + dr});
      if (shared == n - 1) return true;
    }
  return false;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_neighbours_are_the_polyominoes_one_move_away_each_once) {
  for (int n : {3, 4, 5}) {
    std::vector<std::vector<Cell>> all;
    for_each_fixed_polyomino(n, std::nullopt, [&](const std::vector<Cell>& cells) { all.push_back(cells); });
    for (const auto& p : all) {
      const auto around = design::neighbour_forms(p);
      BOOST_TEST(texts(around).size() == around.size());  // no duplicates
      std::set<std::string> expected;
      for (const auto& q : all)
        if (q != p && one_move_apart(p, q)) expected.insert(design::cells_text(q));
      BOOST_TEST(texts(around) == expected, boost::test_tools::per_element());
      for (const auto& q : around) {
        BOOST_TEST(design::edge_connected(q));
        BOOST_TEST((design::at_origin(q) == q));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(the_starts_are_the_row_filled_shapes_at_the_origin) {
  const auto starts = design::start_shapes(6);  // rows 1, 2, 3, 6 (4 and 5 rows hold 6 in fewer)
  BOOST_TEST(starts.size() == 4u);
  BOOST_TEST(texts(starts).count("0:0 1:0 2:0 3:0 4:0 5:0") == 1u);
  BOOST_TEST(texts(starts).count("0:1 1:1 2:1 0:0 1:0 2:0") == 1u);
  BOOST_TEST(texts(starts).count("0:2 1:2 0:1 1:1 0:0 1:0") == 1u);
  for (const auto& s : design::start_shapes(11)) {
    BOOST_TEST(s.size() == 11u);
    BOOST_TEST(design::edge_connected(s));
  }
}

// Local mode on a size exact mode affords: every form visited is a connected polyomino that meets
// the constraints, visited once; the result is never worse than the best start's score, and never
// better than exact mode's optimum.
BOOST_AUTO_TEST_CASE(local_mode_visits_connected_forms_once_and_improves_on_its_start) {
  experiment::Experiment task;
  task.trajectory = "lissajous:2";
  task.search.threads = 2;
  design::Options o;
  o.modules = 5;
  o.mode = design::Mode::local;
  o.local_budget = 40;
  o.constraints.required_cells = {{0, 0}};
  const design::Summary local = design::run_design(task, o);
  BOOST_TEST(local.forms_screened == local.forms_candidate);
  BOOST_TEST(local.forms_screened <= 40);
  BOOST_TEST(local.forms_screened > static_cast<long>(design::start_shapes(5).size()));
  BOOST_TEST(!local.local_stop_reason.empty());
  std::set<std::string> seen;
  for (const design::Design& d : local.ranked) {
    BOOST_TEST(seen.insert(design::cells_text(d.cells)).second);
    BOOST_TEST(design::edge_connected(d.cells));
    BOOST_TEST(design::meets_constraints(d.cells, o.constraints));
    BOOST_TEST(d.cells.size() == 5u);
  }
  // The starts' best score, from fast mode's screening of the same forms.
  design::Options fast = o;
  fast.mode = design::Mode::fast;
  fast.form_budget = 1000;
  fast.score_slack = 0.9;  // searches every form: the oracle of every form's screening
  const design::Summary all = design::run_design(task, fast);
  double start_score = INFINITY;
  for (const design::Design& d : all.ranked)
    for (const auto& s : design::start_shapes(5))
      if (d.cells == s) start_score = std::min(start_score, d.score);
  BOOST_REQUIRE(std::isfinite(start_score));
  BOOST_TEST(local.ranked.front().completed());
  BOOST_TEST(local.ranked.front().best.run.effort_n_s <= start_score);
  BOOST_TEST(local.ranked.front().best.run.effort_n_s >= all.ranked.front().best.run.effort_n_s);
}

BOOST_AUTO_TEST_CASE(local_mode_reaches_past_the_enumerable_sizes_and_refuses_what_it_cannot_start) {
  experiment::Experiment task;
  task.wrenches = test::data_path("wrenches/lateral-and-yaw.csv");
  task.search.threads = 2;
  design::Options o;
  o.modules = 13;  // past fast mode's enumeration
  o.mode = design::Mode::local;
  o.local_budget = 30;
  o.form_budget = 2;
  const design::Summary s = design::run_design(task, o);
  BOOST_TEST(s.forms_screened <= 30);
  BOOST_TEST(s.forms_searched <= 2);
  BOOST_TEST(s.ranked.front().completed());
  design::Options boxed = o;
  boxed.constraints.max_extent = Extent{3, 3};  // 9 cells hold no 13
  BOOST_TEST(contains(error_of([&] { design::run_design(task, boxed); }), "no start shape of 13 modules"));
  o.modules = 17;
  BOOST_TEST(contains(error_of([&] { design::run_design(task, o); }), "modules must lie in [1, 16] in local mode"));
}
