#define BOOST_TEST_MODULE polyomino
#include <boost/test/unit_test.hpp>

#include "modopt/polyomino.hpp"
#include "test_support.hpp"

#include <set>
#include <string>

using namespace modopt;

namespace {

std::string key(const std::vector<Cell>& cells) {
  std::string k;
  for (const Cell& c : cells) k += std::to_string(c.col) + "," + std::to_string(c.row) + ";";
  return k;
}

// The oracle: every subset of a cols x rows grid with n cells that is edge-connected, translated
// to its lowest column and row, deduplicated. Independent of the enumerator's growth order.
std::set<std::string> brute_force(int n, int cols, int rows) {
  std::set<std::string> shapes;
  const int cells = cols * rows;
  for (unsigned mask = 0; mask < (1u << cells); ++mask) {
    if (__builtin_popcount(mask) != n) continue;
    Form f;
    for (int i = 0; i < cells; ++i)
      if (mask >> i & 1u) f.cells.push_back({i % cols, i / cols});
    try {
      validate_form(f);
    } catch (const std::invalid_argument&) {
      continue;  // not connected
    }
    int cmin = cols, rmin = rows;
    for (const Cell& c : f.cells) cmin = std::min(cmin, c.col), rmin = std::min(rmin, c.row);
    std::set<std::pair<int, int>> picture_order;  // (-row, col): top row first
    for (const Cell& c : f.cells) picture_order.insert({-(c.row - rmin), c.col - cmin});
    std::vector<Cell> norm;
    for (const auto& [r, c] : picture_order) norm.push_back({c, -r});
    shapes.insert(key(norm));
  }
  return shapes;
}

}  // namespace

BOOST_AUTO_TEST_CASE(counts_match_oeis_a001168) {
  const long long a001168[] = {1, 2, 6, 19, 63, 216, 760, 2725, 9910, 36446};
  for (int n = 1; n <= 10; ++n) BOOST_TEST(count_fixed_polyominoes(n) == a001168[n - 1], "n = " << n);
}

BOOST_AUTO_TEST_CASE(every_polyomino_once_connected_and_normalised) {
  for (int n = 1; n <= 8; ++n) {
    std::set<std::string> seen;
    for_each_fixed_polyomino(n, std::nullopt, [&](const std::vector<Cell>& cells) {
      BOOST_REQUIRE(static_cast<int>(cells.size()) == n);
      Form f{"p", cells, std::nullopt};
      BOOST_CHECK_NO_THROW(validate_form(f));
      int cmin = cells[0].col, rmin = cells[0].row;
      for (const Cell& c : cells) cmin = std::min(cmin, c.col), rmin = std::min(rmin, c.row);
      BOOST_TEST(cmin == 0);
      BOOST_TEST(rmin == 0);
      BOOST_TEST(seen.insert(key(cells)).second, "duplicate " << key(cells));
    });
    BOOST_TEST(static_cast<long long>(seen.size()) == count_fixed_polyominoes(n));
  }
}

BOOST_AUTO_TEST_CASE(agrees_with_brute_force_inside_a_box) {
  // Every polyomino of up to 4 cells fits a 4x4 box, so the box's subsets give them all.
  for (int n = 1; n <= 4; ++n) {
    std::set<std::string> listed;
    for_each_fixed_polyomino(n, std::nullopt, [&](const std::vector<Cell>& c) { listed.insert(key(c)); });
    BOOST_TEST((listed == brute_force(n, 4, 4)), "n = " << n);
  }
  for (const auto& [n, cols, rows] : {std::tuple{5, 3, 2}, {4, 2, 3}, {6, 3, 3}, {7, 4, 3}, {3, 1, 5}}) {
    std::set<std::string> listed;
    for_each_fixed_polyomino(n, Extent{cols, rows}, [&](const std::vector<Cell>& c) { listed.insert(key(c)); });
    BOOST_TEST((listed == brute_force(n, cols, rows)), n << " cells in " << cols << "x" << rows);
  }
}

BOOST_AUTO_TEST_CASE(bad_requests_are_named) {
  BOOST_TEST(test::contains(test::error_of([] { count_fixed_polyominoes(0); }), "1 to 16"));
  BOOST_TEST(test::contains(test::error_of([] { count_fixed_polyominoes(17); }), "17 modules"));
  BOOST_TEST(test::contains(test::error_of([] { count_fixed_polyominoes(3, Extent{0, 2}); }), "0x2"));
  BOOST_TEST(count_fixed_polyominoes(4, Extent{1, 1}) == 0);
}
