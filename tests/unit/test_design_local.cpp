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

// The independent oracle of moves and growths: the most cells q shares with p at any translation.
int most_shared(const std::vector<Cell>& p, const std::vector<Cell>& q) {
  const int n = static_cast<int>(std::max(p.size(), q.size()));
  int most = 0;
  for (int dc = -n; dc <= n; ++dc)
    for (int dr = -n; dr <= n; ++dr) {
      int shared = 0;
      for (const Cell& c : q) shared += std::count(p.begin(), p.end(), Cell{c.col + dc, c.row + dr});
      most = std::max(most, shared);
    }
  return most;
}

// A move: q shares all but one cell with p.
bool one_move_apart(const std::vector<Cell>& p, const std::vector<Cell>& q) {
  return most_shared(p, q) == static_cast<int>(p.size()) - 1;
}

// The polyominoes of n + 1 cells that hold p: every growth of p, by brute force.
std::set<std::string> growths_of(const std::vector<Cell>& p) {
  std::set<std::string> out;
  for_each_fixed_polyomino(static_cast<int>(p.size()) + 1, std::nullopt, [&](const std::vector<Cell>& q) {
    if (most_shared(q, p) == static_cast<int>(p.size())) out.insert(design::cells_text(q));
  });
  return out;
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

BOOST_AUTO_TEST_CASE(the_growths_are_the_polyominoes_one_cell_larger_that_hold_the_form_each_once) {
  for (int n : {1, 2, 3, 4}) {
    for_each_fixed_polyomino(n, std::nullopt, [&](const std::vector<Cell>& p) {
      const auto grown = design::grown_forms(p);
      BOOST_TEST(texts(grown).size() == grown.size());
      BOOST_TEST(texts(grown) == growths_of(p), boost::test_tools::per_element());
    });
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
  // The starts' best score (the row-filled shapes and the seeds), from fast mode's screening of the same forms.
  const auto every_form = [&](int n) {
    design::Options fast = o;
    fast.modules = n;
    fast.mode = design::Mode::fast;
    fast.form_budget = 1000;
    fast.score_slack = 0.9;                              // searches every form: the oracle of every form's screening
    if (n < 5) fast.constraints.required_cells.clear();  // the seeds' sizes hold no required cells
    return design::run_design(task, fast);
  };
  const design::Summary all = every_form(5);
  const design::Seeds seeds = design::seed_forms(task, o);
  BOOST_TEST(local.seed_forms_screened == seeds.forms_screened);
  double start_score = INFINITY;
  for (const design::Design& d : all.ranked) {
    const bool seed = std::find(seeds.forms.begin(), seeds.forms.end(), d.cells) != seeds.forms.end();
    const auto rows = design::start_shapes(5);
    if ((seed || std::find(rows.begin(), rows.end(), d.cells) != rows.end()) &&
        design::meets_constraints(d.cells, o.constraints))
      start_score = std::min(start_score, d.score);
  }
  BOOST_REQUIRE(std::isfinite(start_score));
  // The seeds are the growths of the kSeedBeam best forms of 4 cells by score (ties to enumeration order).
  std::vector<design::Design> four = every_form(4).ranked;
  BOOST_TEST_REQUIRE(four.size() == 19u);  // A001168
  std::stable_sort(four.begin(), four.end(), [](const design::Design& a, const design::Design& b) {
    return a.score < b.score || (a.score == b.score && a.form_index < b.form_index);
  });
  std::set<std::string> grown;
  for (int i = 0; i < design::kSeedBeam; ++i) {
    const std::set<std::string> g = growths_of(four[i].cells);
    grown.insert(g.begin(), g.end());
  }
  BOOST_TEST(seeds.forms_screened == 19);
  BOOST_TEST(texts(seeds.forms).size() == seeds.forms.size());
  BOOST_TEST(texts(seeds.forms) == grown, boost::test_tools::per_element());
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
  BOOST_TEST(
      contains(error_of([&] { design::run_design(task, boxed); }), "the extent 3x3 holds 9 cells, fewer than 13"));
  o.modules = 17;
  BOOST_TEST(contains(error_of([&] { design::run_design(task, o); }), "modules must lie in [1, 16] in local mode"));
}
