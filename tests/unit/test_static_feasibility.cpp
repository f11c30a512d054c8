#define BOOST_TEST_MODULE static_feasibility
#include <boost/test/unit_test.hpp>

#include "modopt/static_feasibility.hpp"
#include "test_support.hpp"

#include <cmath>

using namespace modopt;

// The static bounds (docs/static_feasibility.md) against closed forms: the hover thrust per rotor,
// peak accelerations of sinusoids (a ω²), the lateral module count, and the moment ranges.
namespace {

constexpr double kTol = 1e-9;  // relative: every oracle is a closed form of the same numbers

std::vector<StaticShortfall> along(const Structure& s, const Trajectory& t, const Config* k = nullptr) {
  return static_shortfalls(s, feed_forward_wrenches(s, ControllerGains{}, t, 1.0 / 200), DemandKind::trajectory, k);
}

StaticShortfall only(const std::vector<StaticShortfall>& v, const std::string& quantity) {
  BOOST_TEST_REQUIRE(v.size() == 1u);
  BOOST_TEST(v[0].quantity == quantity);
  return v[0];
}

// x-only lissajous: a_x(t) = -a ω² sin(ω t + π/2), peak a ω² at t = 0.
std::unique_ptr<Trajectory> sway_x(double a, double w) {
  return make_lissajous({a, 0, 0}, {w, 1, 1}, {M_PI / 2, 0, 0}, 2.0, "sway-x");
}

}  // namespace

BOOST_AUTO_TEST_CASE(module_heavier_than_its_rotors_lift_gives_the_hover_reason) {
  ModuleParams heavy;
  heavy.mass_kg = 0.07;  // 0.07 · 9.81 / 4 = 0.1717 N per rotor > 0.149 N
  const Structure s(load_form("rect:3x3"), heavy);
  const auto hover = make_hover({0, 0, 0}, 1.0);
  const StaticShortfall r = only(along(s, *hover), "hover");
  BOOST_TEST(r.asked == 9 * 0.07 * 9.81 / (4 * 9), boost::test_tools::tolerance(kTol));
  BOOST_TEST(r.available == 0.149);
  BOOST_TEST(test::contains(r.message, "hover needs 0.172 N per rotor"), r.message);
  BOOST_TEST(test::contains(r.message, "rotor_force_max_n is 0.149 N"), r.message);
  // The default 40 g module hovers (0.098 N per rotor): no reason.
  BOOST_TEST(along(Structure(load_form("rect:3x3"), ModuleParams{}), *hover).empty());
}

BOOST_AUTO_TEST_CASE(trajectory_too_fast_laterally_gives_the_acceleration_reason) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const double fy = 4 * 0.149 * std::sin(M_PI / 4), m = 6 * 0.040;
  const double best = 6 * fy / m;      // every module pushing along x: 10.5 m/s^2
  const auto fast = sway_x(1.0, 4.0);  // 16 m/s^2
  const StaticShortfall r = only(along(s, *fast), "lateral x");
  BOOST_TEST(r.asked == 16.0, boost::test_tools::tolerance(kTol));
  BOOST_TEST(r.available == best, boost::test_tools::tolerance(kTol));
  BOOST_TEST(r.at_s == 0.0);
  BOOST_TEST(test::contains(r.message, "the trajectory asks for 16 m/s^2 along x at t = 0 s"), r.message);
  BOOST_TEST(test::contains(r.message, "the best configuration can give 10.5 m/s^2 (all 6 modules pushing along x"),
             r.message);

  // 1 m/s^2 is within the best configuration's reach, not within one whose modules all push along y.
  const auto slow = sway_x(1.0, 1.0);
  BOOST_TEST(along(s, *slow).empty());
  const Config parallel(6, 0), two_along_x{1, 0, 0, 0, 0, 1};
  const StaticShortfall none = only(along(s, *slow, &parallel), "lateral x");
  BOOST_TEST(none.available == 0.0);
  BOOST_TEST(test::contains(none.message, "configuration 000000 can give 0 m/s^2 (0 of 6 modules push along x"),
             none.message);
  // 5 m/s^2 against two modules along x: 2 fy / m = 3.51 m/s^2.
  const auto medium = sway_x(5.0, 1.0);
  const StaticShortfall two = only(along(s, *medium, &two_along_x), "lateral x");
  BOOST_TEST(two.available == 2 * fy / m, boost::test_tools::tolerance(kTol));
}

BOOST_AUTO_TEST_CASE(lateral_demand_on_both_axes_needs_more_modules_than_the_form_has) {
  // 6.76 m/s^2 along x and along y: ⌈6.76 m / fy⌉ = 4 modules each, 8 > 6 (each axis alone fits).
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const auto both = make_lissajous({1, 1, 0}, {2.6, 2.6, 1}, {M_PI / 2, M_PI / 2, 0}, 2.0, "both");
  const StaticShortfall r = only(along(s, *both), "lateral x+y");
  const double fy = 4 * 0.149 * std::sin(M_PI / 4), m = 6 * 0.040;
  const double per_axis = std::ceil(2.6 * 2.6 * m / fy);
  BOOST_TEST(per_axis == 4.0);
  BOOST_TEST(r.asked == 2 * per_axis);
  BOOST_TEST(r.available == 6.0);
  BOOST_TEST(test::contains(r.message, "that takes 4 modules pushing along x and 4 along y"), r.message);
}

BOOST_AUTO_TEST_CASE(fast_yaw_gives_the_moment_reason_with_the_best_lever_arms) {
  // ψ = A (1 - cos ω t): Mz = I_zz A ω² cos ω t, peak at t = 0; the best configuration turns every
  // module to its longer lever arm: fy Σ max(|x_i|, |y_i|).
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const auto yaw = make_yaw(1.0, 20.0, 1.0);
  double levers = 0;
  for (const auto& r : s.positions()) levers += std::max(std::abs(r.x()), std::abs(r.y()));
  const double fy = 4 * 0.149 * std::sin(M_PI / 4);
  const StaticShortfall r = only(along(s, *yaw), "Mz");
  BOOST_TEST(r.asked == s.inertia()(2, 2) * 400.0, boost::test_tools::tolerance(kTol));
  BOOST_TEST(r.available == fy * levers, boost::test_tools::tolerance(kTol));
  BOOST_TEST(test::contains(r.message, "rad/s^2"), r.message);
  BOOST_TEST(along(s, *make_yaw(M_PI / 4, 1.0, 1.0)).empty());  // the default yaw task
}

BOOST_AUTO_TEST_CASE(wrench_set_bounds_on_thrust_and_tilt_moments) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const double fz = 4 * 0.149, n = 6;
  double y_max = 0;
  for (const auto& r : s.positions()) y_max = std::max(y_max, r.y());
  Vector6 up, down, full_thrust_rolls, one_module_rolls;
  up << 0, 0, 1.5 * n * fz, 0, 0, 0;
  down << 0, 0, -0.1, 0, 0, 0;
  full_thrust_rolls << 0, 0, n * fz, 0.01, 0, 0;       // every rotor at its limit: Mx = fz Σ y_i = 0
  one_module_rolls << 0, 0, fz, 2 * fz * y_max, 0, 0;  // the thrust of one module: Mx ≤ fz max y_i
  const auto v =
      static_shortfalls(s, wrench_set_demand({up, down, full_thrust_rolls, one_module_rolls}), DemandKind::wrench_set);
  BOOST_TEST_REQUIRE(v.size() == 3u);
  BOOST_TEST(v[0].quantity == "upward");
  BOOST_TEST(v[0].asked == 1.5 * n * fz, boost::test_tools::tolerance(kTol));
  BOOST_TEST(v[0].available == n * fz, boost::test_tools::tolerance(kTol));
  BOOST_TEST(v[0].at_s == 1.0);
  BOOST_TEST(test::contains(v[0].message, "in wrench 1"), v[0].message);
  BOOST_TEST(v[1].quantity == "downward");
  BOOST_TEST(v[1].at_s == 2.0);
  BOOST_TEST(v[2].quantity == "Mx");
  // The worst excess of the two: wrench 4 misses by fz y_max, wrench 3 by 0.01 N m.
  BOOST_TEST(fz * y_max > 0.01);
  BOOST_TEST(v[2].at_s == 4.0);
  BOOST_TEST(v[2].available == fz * y_max, boost::test_tools::tolerance(kTol));
}

BOOST_AUTO_TEST_CASE(the_papers_task_is_within_every_bound) {
  const Structure s(load_form("rect:2x5"), ModuleParams{});
  BOOST_TEST(along(s, *load_trajectory("lissajous")).empty());
  const Config wrong_size(4, 0);
  BOOST_TEST(test::contains(test::error_of([&] { along(s, *load_trajectory("lissajous"), &wrong_size); }),
                            "configuration has 4 modules"));
}

BOOST_AUTO_TEST_CASE(a_long_task_is_sampled_at_a_bounded_number_of_instants) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const auto short_task = make_hover({0, 0, 0}, 1.0), long_task = make_hover({0, 0, 0}, 1e5);
  BOOST_TEST(feed_forward_wrenches(s, ControllerGains{}, *short_task, 1.0 / 200).size() == 201u);  // 0..1 s and the end
  const auto demand = feed_forward_wrenches(s, ControllerGains{}, *long_task, 1.0 / 200);          // 2e7 updates
  BOOST_TEST(demand.size() <= std::size_t(kMaxDemandSamples + 2));
  BOOST_TEST(demand.size() >= std::size_t(kMaxDemandSamples));
  BOOST_TEST(demand.back().t_s == 1e5);
}

// A trajectory's runs stop at the first instant beyond a bound: the reason names that instant,
// and the peak or largest excess when it comes later (adversarial finding 8). A wrench set's rows
// have no time order: its reasons keep the peak row (wrench_set_bounds_on_thrust_and_tilt_moments).
BOOST_AUTO_TEST_CASE(a_trajectory_reason_names_the_first_instant_beyond_the_bound) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const double fz = 4 * 0.149, fy = fz * std::sin(M_PI / 4), hover = 6 * 0.040 * 9.81;
  double y_max = 0;
  for (const auto& r : s.positions()) y_max = std::max(y_max, r.y());
  std::vector<DemandedWrench> demand(4);
  for (int j = 0; j < 4; ++j) demand[j].t_s = 0.25 * j, demand[j].wrench << 0, 0, hover, 0, 0, 0;
  // Mx beyond its range from t = 0.25 s (just), most at t = 0.5 s; Fx beyond 6 fy at t = 0.25 s, peak at 0.75 s.
  // Mx's top: fz on each of the three modules at +y_max, the rest of the hover thrust at -y_max.
  const double mx_hi = (6 * fz - hover) * y_max;
  demand[1].wrench[3] = mx_hi * 1.01, demand[2].wrench[3] = mx_hi * 1.5;
  demand[1].wrench[0] = 6 * fy * 1.01, demand[3].wrench[0] = 6 * fy * 1.2;
  const auto v = static_shortfalls(s, demand, DemandKind::trajectory);
  BOOST_TEST_REQUIRE(v.size() == 2u);
  BOOST_TEST(v[0].quantity == "lateral x");
  BOOST_TEST(v[0].at_s == 0.25);
  BOOST_TEST(v[0].asked * 6 * 0.040 == 6 * fy * 1.2, boost::test_tools::tolerance(kTol));
  BOOST_TEST(test::contains(v[0].message, "along x at t = 0.75 s (beyond the bound from t = 0.25 s)"), v[0].message);
  BOOST_TEST(v[1].quantity == "Mx");
  BOOST_TEST(v[1].at_s == 0.25);
  BOOST_TEST(v[1].asked == mx_hi * 1.01, boost::test_tools::tolerance(kTol));
  BOOST_TEST(test::contains(v[1].message, "at t = 0.25 s;"), v[1].message);
  BOOST_TEST(test::contains(v[1].message, "; the largest excess, "), v[1].message);
  BOOST_TEST(test::contains(v[1].message, " N m, is at t = 0.5 s"), v[1].message);
}

// "lateral x+y" along a trajectory: every configuration is beyond its lateral bounds by the first
// instant at which the peaks so far need more modules than there are, and the reason names that
// instant and both peaks. Here 4 along x from t = 0.25 s and 3 along y from t = 0.5 s: 7 > 6 at
// 0.5 s, before the x peak (5 modules) at 0.75 s. A wrench set's reason names both rows, at_s NaN.
BOOST_AUTO_TEST_CASE(lateral_x_plus_y_names_the_first_instant_beyond_the_bound_and_both_peaks) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const double fy = 4 * 0.149 * std::sin(M_PI / 4), hover = 6 * 0.040 * 9.81;
  std::vector<DemandedWrench> demand(4);
  for (int j = 0; j < 4; ++j) demand[j].t_s = 0.25 * j, demand[j].wrench << 0, 0, hover, 0, 0, 0;
  demand[1].wrench[0] = 3.5 * fy, demand[2].wrench[1] = 2.5 * fy, demand[3].wrench[0] = 4.5 * fy;
  const auto v = static_shortfalls(s, demand, DemandKind::trajectory);
  BOOST_TEST_REQUIRE(v.size() == 1u);
  BOOST_TEST(v[0].quantity == "lateral x+y");
  BOOST_TEST(v[0].asked == 8.0);
  BOOST_TEST(v[0].at_s == 0.5);
  BOOST_TEST(test::contains(v[0].message, "along x at t = 0.75 s and "), v[0].message);
  BOOST_TEST(test::contains(v[0].message, "along y at t = 0.5 s (beyond the bound from t = 0.5 s): that takes 5"),
             v[0].message);
  // The x peak first: the bound is passed at the y peak, the later one, and no "from" is added.
  std::swap(demand[1].wrench, demand[3].wrench);
  const StaticShortfall same = static_shortfalls(s, demand, DemandKind::trajectory).at(0);
  BOOST_TEST(same.at_s == 0.5);
  BOOST_TEST(!test::contains(same.message, "beyond the bound from"), same.message);

  std::vector<Vector6> rows(2, demand[0].wrench);
  rows[0][0] = 4.5 * fy, rows[1][1] = 2.5 * fy;
  const auto w = static_shortfalls(s, wrench_set_demand(rows), DemandKind::wrench_set);
  BOOST_TEST_REQUIRE(w.size() == 1u);
  BOOST_TEST(w[0].quantity == "lateral x+y");
  BOOST_TEST(std::isnan(w[0].at_s));
  BOOST_TEST(test::contains(w[0].message, "along x in wrench 1 and "), w[0].message);
  BOOST_TEST(test::contains(w[0].message, " along y in wrench 2: that takes 5"), w[0].message);
}
