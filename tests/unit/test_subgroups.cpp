#define BOOST_TEST_MODULE subgroups
#include <boost/test/unit_test.hpp>

#include "modopt/subgroups.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>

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

namespace {

// Alg. 2 read off the structure itself: rings about S from r_i (metres from the centre of mass) in
// grid units, keys rounded to 1e-9, layers then distances descending, each group's indices ascending.
Subgroups rings_about_s(const Structure& s) {
  std::map<std::pair<long long, long long>, std::vector<int>, std::greater<>> by_key;
  for (int i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d g = s.positions()[i] / s.spacing_m();
    const double layer = std::max(std::abs(g.x()), std::abs(g.y())), distance = std::hypot(g.x(), g.y());
    by_key[{std::llround(layer * 1e9), std::llround(distance * 1e9)}].push_back(i);
  }
  Subgroups out;
  for (const auto& [key, modules] : by_key) out.push_back(modules);
  return out;
}

Structure loaded(const std::string& form, const std::string& payload) {
  return Structure(load_form(form), ModuleParams{}, load_payload(payload));
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_payload_moves_the_rings_with_s) {
  const std::string rect = test::data_path("forms/rect-2x5.txt");
  // Off both mirror lines: no two modules are alike about S, ten subgroups of one (20 settings, not 36).
  const Structure corner = loaded(rect, R"([{"mass_kg": 0.05, "cell": [0, 0]}])");
  BOOST_TEST((create_subgroups(corner) == rings_about_s(corner)));
  BOOST_TEST(sizes(create_subgroups(corner)) == std::vector<std::size_t>(10, 1), boost::test_tools::per_element());
  BOOST_TEST(subgroup_count(create_subgroups(corner)).exact == 20u);
  // On the middle column S moves along y only: the left-right mirror pairs stay together.
  const Structure middle = loaded(rect, R"([{"mass_kg": 0.05, "cell": [2, 0]}])");
  BOOST_TEST((create_subgroups(middle) == rings_about_s(middle)));
  BOOST_TEST(sizes(create_subgroups(middle)) == (std::vector<std::size_t>{2, 2, 2, 2, 1, 1}),
             boost::test_tools::per_element());
  // A mass given by position, off the grid, and a cross with a mass off its centre.
  for (const Structure& s : {loaded(rect, R"([{"mass_kg": 0.01, "position_m": [0.013, -0.004, 0]}])"),
                             loaded(test::data_path("forms/cross-12.txt"), R"([{"mass_kg": 0.02, "cell": [1, 0]}])")})
    BOOST_TEST((create_subgroups(s) == rings_about_s(s)));
}

BOOST_AUTO_TEST_CASE(without_a_payload_or_with_a_balanced_one_the_structure_has_the_forms_subgroups) {
  std::vector<std::string> forms{"rect:2x3", "line:9", "corner:5", "ring:8", "square:5"};
  for (const auto& dir : {"forms", "forms/random"})
    for (const auto& f : std::filesystem::directory_iterator(test::data_path(dir)))
      if (f.is_regular_file()) forms.push_back(f.path().string());
  for (const std::string& f : forms) {
    const Form form = load_form(f);
    BOOST_TEST((create_subgroups(Structure(form, ModuleParams{})) == create_subgroups(form)), f);
  }
  // Equal masses at mirrored corners of the 2x5 rectangle leave S at the centroid.
  const std::string rect = test::data_path("forms/rect-2x5.txt");
  BOOST_TEST(
      (create_subgroups(loaded(rect, R"([{"mass_kg": 0.03, "cell": [0, 0]}, {"mass_kg": 0.03, "cell": [4, 1]}])")) ==
       create_subgroups(load_form(rect))));
}
