#define BOOST_TEST_MODULE subgroups
#include <boost/test/unit_test.hpp>

#include "modopt/subgroups.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <cmath>

using namespace modopt;

namespace {
std::vector<std::size_t> sizes(const Subgroups& g) {
  std::vector<std::size_t> s;
  for (const auto& x : g) s.push_back(x.size());
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(rectangle_2x5_gives_4_4_2) {
  const Subgroups g = create_subgroups(load_form(test::data_path("forms/rect-2x5.txt")));
  BOOST_TEST(sizes(g) == (std::vector<std::size_t>{4, 4, 2}), boost::test_tools::per_element());
  BOOST_TEST(subgroup_count(g).exact == 36u);
  BOOST_TEST(exhaustive_count(10).exact == 1024u);
  // Outermost first: the four corners (columns 0 and 4) lead.
  BOOST_TEST(g[0] == (std::vector<int>{0, 4, 5, 9}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(paper_fig6_forms) {
  BOOST_TEST(create_subgroups(load_form(test::data_path("forms/cross-12.txt"))).size() == 2u);
  BOOST_TEST(create_subgroups(load_form(test::data_path("forms/ring-20.txt"))).size() == 3u);
  BOOST_TEST(create_subgroups(load_form(test::data_path("forms/cross-20-asym.txt"))).size() == 4u);
}

BOOST_AUTO_TEST_CASE(subgroups_partition_and_are_ordered_outside_in) {
  for (int v = 1; v <= 16; ++v) {
    const Form f = form_from_spec("square:" + std::to_string(v));
    const Subgroups g = create_subgroups(f);
    std::vector<int> all;
    for (const auto& s : g) {
      BOOST_TEST(s.size() <= 8u);
      all.insert(all.end(), s.begin(), s.end());
    }
    std::sort(all.begin(), all.end());
    BOOST_TEST(all.size() == static_cast<std::size_t>(f.size()));
    BOOST_TEST((std::adjacent_find(all.begin(), all.end()) == all.end()));
    // Independent check of the order: (layer, distance) never increases along the search.
    const double c = (v - 1) / 2.0;
    auto key = [&](int i) {
      const double x = f.cells[i].col - c, y = f.cells[i].row - c;
      return std::make_pair(std::max(std::abs(x), std::abs(y)), std::hypot(x, y));
    };
    for (std::size_t i = 1; i < g.size(); ++i) BOOST_TEST((key(g[i].front()) < key(g[i - 1].front())));
    for (const auto& s : g)
      for (int i : s) BOOST_TEST(std::abs(key(i).second - key(s.front()).second) < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(counts_for_large_forms) {
  BOOST_TEST(exhaustive_count(64).fits == false);
  BOOST_TEST(exhaustive_count(256).to_string() == "2^256");
  BOOST_TEST(exhaustive_count(63).exact == (std::uint64_t{1} << 63));
  const Subgroups line = create_subgroups(form_from_spec("line:9"));
  BOOST_TEST(line.size() == 5u);  // pairs at ±4, ±3, ±2, ±1 and the centre
  BOOST_TEST(subgroup_count(line).exact == 4u * 4u + 2u);
}
