#define BOOST_TEST_MODULE design_constrained
#include <boost/test/unit_test.hpp>

// local mode under constraints that no row-filled start meets (constrained_starts.hpp), against
// brute force over the polyominoes and against exact mode.
#include "local_search.hpp"
#include "modopt/design/constrained_starts.hpp"
#include "modopt/design/design.hpp"
#include "modopt/polyomino.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <fstream>
#include <set>

using namespace modopt;
using modopt::test::contains;
using modopt::test::error_of;

namespace {

bool holds(const std::vector<Cell>& form, const std::vector<Cell>& cells) {
  return std::all_of(cells.begin(), cells.end(),
                     [&](const Cell& c) { return std::find(form.begin(), form.end(), c) != form.end(); });
}

// The oracle: the fewest cells of a polyomino at the origin in the box that holds the cells.
int fewest_cells_holding(const std::vector<Cell>& cells, const Extent& box) {
  for (int k = 1; k <= box.cols * box.rows; ++k) {
    bool found = false;
    for_each_fixed_polyomino(k, box, [&](const std::vector<Cell>& p) { found = found || holds(p, cells); });
    if (found) return k;
  }
  return -1;
}

// The wrench set of the tests' made-up tasks: hover of n modules with a lateral push and moments.
std::string wrench_file(int n) {
  const std::string path = test::scratch_path("constrained_w" + std::to_string(n) + ".csv");
  const double fz = 0.3924 * n, push = n == 7 ? 0.06 : 0.08;
  std::ofstream(path) << "fx,fy,fz,mx,my,mz\n"
                      << push << ",0," << fz << ",0,0,0\n0," << push << "," << fz << ",0,0," << (n == 7 ? 0.002 : 0.003)
                      << "\n0,0," << fz << ",0.001,-0.001,0\n";
  return path;
}

design::Options local_options(int n) {
  design::Options o;
  o.modules = n;
  o.mode = design::Mode::local;
  return o;
}

// The design's best row meets the constraints (the payload's cells among the required).
void check_meets(const design::Summary& s, design::Constraints c, const std::vector<Cell>& payload_cells) {
  c.required_cells.insert(c.required_cells.end(), payload_cells.begin(), payload_cells.end());
  BOOST_TEST_REQUIRE(!s.ranked.empty());
  BOOST_TEST(s.ranked.front().completed());
  for (const design::Design& d : s.ranked) BOOST_TEST(design::meets_constraints(d.cells, c));
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_least_connection_is_the_fewest_cells_of_any_polyomino_that_holds_the_cells) {
  for (const Extent box : {Extent{4, 4}, Extent{5, 3}}) {
    std::vector<Cell> all;
    for (int r = 0; r < box.rows; ++r)
      for (int c = 0; c < box.cols; ++c) all.push_back({c, r});
    std::vector<std::vector<Cell>> sets{{}};
    for (std::size_t a = 0; a < all.size(); ++a) {
      sets.push_back({all[a]});
      for (std::size_t b = a + 1; b < all.size(); ++b) {
        sets.push_back({all[a], all[b]});
        for (std::size_t c = b + 1; c < all.size(); c += 3) sets.push_back({all[a], all[b], all[c]});
      }
    }
    for (const std::vector<Cell>& cells : sets) {
      const design::Connection got = design::least_connection(cells, box.cols, box.rows);
      BOOST_TEST(got.cells == fewest_cells_holding(cells, box), design::cells_text(cells));
      BOOST_TEST(static_cast<int>(got.form.size()) == got.cells);
      BOOST_TEST(holds(got.form, cells));
      BOOST_TEST(design::edge_connected(got.form));
      BOOST_TEST(std::any_of(got.form.begin(), got.form.end(), [](const Cell& c) { return c.col == 0; }));
      BOOST_TEST(std::any_of(got.form.begin(), got.form.end(), [](const Cell& c) { return c.row == 0; }));
    }
  }
}

BOOST_AUTO_TEST_CASE(constrained_starts_meet_the_constraints_and_refuse_only_what_no_form_meets) {
  // Every pair of required cells in 4 x 4, n = 5 ... 7, each box, with and without full rank: the
  // starts exist exactly when some polyomino meets the constraints (candidate_forms).
  long refused = 0, built = 0;
  for (const int n : {5, 6, 7})
    for (const Extent box : {Extent{4, 3}, Extent{3, 4}, Extent{2, 4}, Extent{4, 4}})
      for (const bool full_rank : {false, true})
        for (int a = 0; a < 16; ++a)
          for (int b = a; b < 16; b += 2) {
            design::Constraints c;
            c.max_extent = box;
            c.full_rank = full_rank;
            c.required_cells = {{a % 4, a / 4}, {b % 4, b / 4}};
            const bool feasible = !design::candidate_forms(n, c).empty();
            if (!feasible) {
              ++refused;
              BOOST_TEST(contains(error_of([&] { design::constrained_starts(n, c); }),
                                  "no form of " + std::to_string(n) + " modules meets the constraints"));
              continue;
            }
            ++built;
            const std::vector<std::vector<Cell>> starts = design::constrained_starts(n, c);
            BOOST_TEST(!starts.empty());
            for (const std::vector<Cell>& s : starts) {
              BOOST_TEST(static_cast<int>(s.size()) == n);
              BOOST_TEST(design::edge_connected(s));
              BOOST_TEST((design::at_origin(s) == s));
              BOOST_TEST(design::meets_constraints(s, c));
            }
          }
  BOOST_TEST(refused > 100);
  BOOST_TEST(built > 100);
}

BOOST_AUTO_TEST_CASE(impossible_constraints_are_refused_naming_the_constraint) {
  experiment::Experiment task;
  task.wrenches = wrench_file(11);
  design::Options o = local_options(11);
  o.constraints.required_cells = {{6, 5}};  // 6 + 5 steps from column 0 and row 0: 12 cells
  BOOST_TEST(contains(error_of([&] { design::run_design(task, o); }), "has 12 cells, more than 11"));
  o.constraints.required_cells = {{5, 1}};
  o.constraints.max_extent = Extent{5, 3};
  BOOST_TEST(contains(error_of([&] { design::run_design(task, o); }), "required cell 5,1 lies outside the extent 5x3"));
  o.constraints.required_cells.clear();
  o.constraints.max_extent = Extent{1, 11};
  o.constraints.full_rank = true;
  BOOST_TEST(contains(error_of([&] { design::run_design(task, o); }), "is collinear"));
}

BOOST_AUTO_TEST_CASE(local_mode_designs_what_no_row_filled_start_meets) {
  experiment::Experiment task;
  task.wrenches = wrench_file(11);
  // The payload at (4, 0) inside 5 x 3: none of the row-filled shapes of 11 holds both.
  experiment::Experiment carrying = task;
  carrying.payload = R"([{"mass_kg": 0.05, "cell": [4, 0]}])";
  design::Options boxed = local_options(11);
  boxed.constraints.max_extent = Extent{5, 3};
  check_meets(design::run_design(carrying, boxed), boxed.constraints, {{4, 0}});
  // (5, 5): only forms that reach it from column 0 and row 0, the staircase at the least.
  design::Options corner = local_options(11);
  corner.constraints.required_cells = {{5, 5}};
  check_meets(design::run_design(task, corner), corner.constraints, {});
  // n = 7, three cells and the extent: local's answer is exact mode's or above it.
  experiment::Experiment seven;
  seven.wrenches = wrench_file(7);
  seven.payload = R"([{"mass_kg": 0.02, "cell": [0, 2]}])";
  design::Options three = local_options(7);
  three.constraints.max_extent = Extent{4, 3};
  three.constraints.required_cells = {{1, 1}, {3, 0}};
  const design::Summary local = design::run_design(seven, three);
  check_meets(local, three.constraints, {{0, 2}});
  design::Options exact = three;
  exact.mode = design::Mode::exact;
  const design::Summary all = design::run_design(seven, exact);
  BOOST_TEST(all.forms_candidate == 23);
  BOOST_TEST(local.ranked.front().best.run.effort_n_s >= all.ranked.front().best.run.effort_n_s);
}

BOOST_AUTO_TEST_CASE(every_form_the_descent_visits_meets_the_constraints) {
  experiment::Experiment task;
  task.wrenches = wrench_file(11);
  task.search.method = search::Method::guided;
  for (const std::vector<Cell>& required : {std::vector<Cell>{{5, 5}}, std::vector<Cell>{{0, 0}, {4, 3}}}) {
    design::Options o = local_options(11);
    o.constraints.required_cells = required;
    if (required.size() == 2) o.constraints.max_extent = Extent{5, 4};
    const design::Visited v = design::descend(task, Payload{}, o, {});
    BOOST_TEST(v.forms.size() > 3u);  // the starts and their neighbours
    std::set<std::string> seen;
    for (const Form& f : v.forms) {
      BOOST_TEST(seen.insert(design::cells_text(f.cells)).second);
      BOOST_TEST(f.cells.size() == 11u);
      BOOST_TEST(design::edge_connected(f.cells));
      BOOST_TEST(design::meets_constraints(f.cells, o.constraints));
    }
  }
}
