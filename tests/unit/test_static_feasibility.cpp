#define BOOST_TEST_MODULE static_feasibility
#include <boost/test/unit_test.hpp>

#include "modopt/numbers_apart.hpp"
#include "modopt/static_feasibility.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <random>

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
  // Level flight at t = 0 (Fz = m g): the roll limit leaves g tan(phi_max) = 9.81 m/s^2 at 45°,
  // tighter than the box's 6 fy_max / m = 10.5 m/s^2, which the box bounds alone give.
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const double fy = 4 * 0.149 * std::sin(M_PI / 4), m = 6 * 0.040;
  const auto fast = sway_x(1.0, 4.0);  // 16 m/s^2
  const StaticShortfall r = only(along(s, *fast), "lateral x");
  BOOST_TEST(r.asked == 16.0, boost::test_tools::tolerance(kTol));
  BOOST_TEST(r.available == 9.81 * std::tan(M_PI / 4), boost::test_tools::tolerance(kTol));
  BOOST_TEST(r.at_s == 0.0);
  BOOST_TEST(test::contains(r.message,
                            "the trajectory asks for 16 m/s^2 along x at t = 0 s; within the roll limit of "
                            "0.785 rad the modules can give at most 9.81 m/s^2 along x with the thrust "
                            "asked then (Fz / m = 9.81 m/s^2)"),
             r.message);
  const StaticShortfall box = only(static_shortfalls(s, feed_forward_wrenches(s, ControllerGains{}, *fast, 1.0 / 200),
                                                     DemandKind::trajectory, nullptr, Bounds::allocation_box),
                                   "lateral x");
  BOOST_TEST(box.available == 6 * fy / m, boost::test_tools::tolerance(kTol));
  BOOST_TEST(test::contains(box.message, "the best configuration can give 10.5 m/s^2 (all 6 modules pushing along x"),
             box.message);

  // 1 m/s^2 is within the best configuration's reach, not within one whose modules all push along y.
  const auto slow = sway_x(1.0, 1.0);
  BOOST_TEST(along(s, *slow).empty());
  const Config parallel(6, 0), two_along_x{1, 0, 0, 0, 0, 1};
  const StaticShortfall none = only(along(s, *slow, &parallel), "lateral x");
  BOOST_TEST(none.available == 0.0);
  BOOST_TEST(test::contains(none.message, "configuration 000000 can give 0 m/s^2 (0 of 6 modules push along x"),
             none.message);
  // 5 m/s^2 against two modules along x: the box's 2 fy / m = 3.51 m/s^2 is tighter than the roll
  // limit (9.81) and than two thrust circles (2 fz_max / m = 4.97, the other four carrying m g).
  const auto medium = sway_x(5.0, 1.0);
  const StaticShortfall two = only(along(s, *medium, &two_along_x), "lateral x");
  BOOST_TEST(two.available == 2 * fy / m, boost::test_tools::tolerance(kTol));
}

// The roll limit in level flight, g tan(phi_max), for the best configuration and for any k; a
// large roll limit leaves the rotors' thrust: sqrt((n fz_max / m)^2 - g^2). The limits of the
// parameter range (1e-3 rad, 89°) and the tester's cases (roll 0.2 rad, 2.2 m/s^2; 1.5 rad, 12).
BOOST_AUTO_TEST_CASE(the_roll_limit_and_the_thrust_bound_level_flight_in_closed_form) {
  const double g = 9.81, m = 6 * 0.040, thrust = 6 * 4 * 0.149 / m;  // 14.9 m/s^2
  for (const double roll : {1e-3, 0.2, 0.5, M_PI / 4}) {             // tan(roll) g below the thrust's 11.2
    ModuleParams p;
    p.roll_limit_rad = roll;
    const Structure s(load_form("rect:2x3"), p);
    const double limit = g * std::tan(roll);
    BOOST_TEST(along(s, *sway_x(1.0, std::sqrt(0.99 * limit))).empty(), roll);
    const StaticShortfall r = only(along(s, *sway_x(1.0, std::sqrt(1.1 * limit))), "lateral x");
    BOOST_TEST(r.asked == 1.1 * limit, boost::test_tools::tolerance(kTol));
    BOOST_TEST(r.available == limit, boost::test_tools::tolerance(kTol));
    BOOST_TEST(test::contains(r.message, "within the roll limit of"), r.message);
    const Config all_along_x(6, 1);
    BOOST_TEST(only(along(s, *sway_x(1.0, std::sqrt(1.1 * limit)), &all_along_x), "lateral x").available == limit,
               boost::test_tools::tolerance(kTol));
  }
  {
    ModuleParams p;
    p.roll_limit_rad = 0.2;
    const Structure s(load_form("rect:2x3"), p);
    const StaticShortfall r = only(along(s, *sway_x(1.0, std::sqrt(2.2))), "lateral x");
    BOOST_TEST(test::contains(r.message,
                              "within the roll limit of 0.2 rad the modules can give at most 1.99 m/s^2 "
                              "along x with the thrust asked then"),
               r.message);
  }
  for (const double roll : {1.5, 89 * M_PI / 180}) {
    ModuleParams p;
    p.roll_limit_rad = roll;
    const Structure s(load_form("rect:2x3"), p);
    const double limit = std::sqrt(thrust * thrust - g * g);  // 11.2 m/s^2
    BOOST_TEST(along(s, *sway_x(1.0, std::sqrt(0.99 * limit))).empty(), roll);
    const StaticShortfall r = only(along(s, *sway_x(1.0, std::sqrt(12.0))), "lateral x");
    BOOST_TEST(r.available == limit, boost::test_tools::tolerance(kTol));
    BOOST_TEST(test::contains(r.message,
                              "12 m/s^2 along x at t = 0 s; with the thrust asked then (Fz / m = 9.81 "
                              "m/s^2) the modules can give at most 11.2 m/s^2 along x (every rotor at "
                              "rotor_force_max_n)"),
               r.message);
  }
}

// Both axes at one instant: |Fx| + |Fy| <= tan(phi_max) Fz, and (|Fx| + |Fy|, Fz) within the
// circle of n fz_max; for configuration k, the x and y groups' circles with some split of Fz.
BOOST_AUTO_TEST_CASE(both_axes_at_one_instant_share_the_roll_cone_and_the_thrust) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const double fz = 4 * 0.149, mg = 6 * 0.040 * 9.81, n = 6;
  Vector6 w;
  w << 1.3, 1.3, mg, 0, 0, 0;  // each within tan 45° m g = 2.35 N, the two not
  const StaticShortfall cone =
      only(static_shortfalls(s, wrench_set_demand({w}), DemandKind::wrench_set), "lateral x+y");
  BOOST_TEST(cone.asked == 2.6, boost::test_tools::tolerance(kTol));
  BOOST_TEST(cone.available == mg, boost::test_tools::tolerance(kTol));
  BOOST_TEST(test::contains(cone.message,
                            "the wrench set asks for 1.3 N along x and 1.3 N along y in wrench 1 (2.6 N "
                            "together); within the roll limit of 0.785 rad the modules can give at "
                            "most 2.35 N along x and y together"),
             cone.message);
  // At a large roll limit the thrust circle: sqrt((n fz)^2 - (m g)^2) = 2.69 N for both together.
  ModuleParams wide;
  wide.roll_limit_rad = 1.5;
  const Structure t(load_form("rect:2x3"), wide);
  w << 1.5, 1.5, mg, 0, 0, 0;
  const StaticShortfall circle =
      only(static_shortfalls(t, wrench_set_demand({w}), DemandKind::wrench_set), "lateral x+y");
  BOOST_TEST(circle.available == std::sqrt(n * n * fz * fz - mg * mg), boost::test_tools::tolerance(kTol));
  BOOST_TEST(test::contains(circle.message, "the modules can give at most 2.69 N along x and y together (every rotor"),
             circle.message);
  // Configuration 111000, three modules along each axis, 1 N along x, 0.5 N along y, 3.22 N up:
  // the x group's circle carries at most sqrt((3 fz)^2 - 1) of the thrust, the y group's
  // sqrt((3 fz)^2 - 0.25), 3.2 N in all; each axis alone fits, and so do the best configuration's
  // bounds ((1.5, 3.22) within the circle of 6 fz = 3.58 N).
  const Config half{1, 1, 1, 0, 0, 0};
  w << 1, 0.5, 3.22, 0, 0, 0;
  BOOST_TEST(static_shortfalls(s, wrench_set_demand({w}), DemandKind::wrench_set).empty());
  const StaticShortfall split =
      only(static_shortfalls(s, wrench_set_demand({w}), DemandKind::wrench_set, &half), "lateral x+y");
  BOOST_TEST(split.asked == 3.22);
  BOOST_TEST(split.available == std::sqrt(9 * fz * fz - 1) + std::sqrt(9 * fz * fz - 0.25),
             boost::test_tools::tolerance(kTol));
  BOOST_TEST(test::contains(split.message,
                            "with those lateral forces the 3 modules along x and the 3 along y of "
                            "configuration 111000 can carry at most Fz = 3.2 N"),
             split.message);
  // The box allocators check only the box, which neither row is beyond (1.2 N takes 3 modules of
  // fy = 0.421 N on each axis): the roll limit's 2.4 N > 2.35 N is not theirs.
  Vector6 cone_row;
  cone_row << 1.2, 1.2, mg, 0, 0, 0;
  BOOST_TEST(
      static_shortfalls(s, wrench_set_demand({w}), DemandKind::wrench_set, &half, Bounds::allocation_box).empty());
  BOOST_TEST(
      static_shortfalls(s, wrench_set_demand({cone_row}), DemandKind::wrench_set, nullptr, Bounds::allocation_box)
          .empty());
}

BOOST_AUTO_TEST_CASE(lateral_demand_on_both_axes_needs_more_modules_than_the_form_has) {
  // 6.76 m/s^2 along x and along y at t = 0: with the box, ⌈6.76 m / fy⌉ = 4 modules each, 8 > 6
  // (each axis alone fits); the roll limit says more, 13.5 m/s^2 together against g tan 45°.
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const auto both = make_lissajous({1, 1, 0}, {2.6, 2.6, 1}, {M_PI / 2, M_PI / 2, 0}, 2.0, "both");
  const auto demand = feed_forward_wrenches(s, ControllerGains{}, *both, 1.0 / 200);
  const StaticShortfall r =
      only(static_shortfalls(s, demand, DemandKind::trajectory, nullptr, Bounds::allocation_box), "lateral x+y");
  const double fy = 4 * 0.149 * std::sin(M_PI / 4), m = 6 * 0.040;
  const double per_axis = std::ceil(2.6 * 2.6 * m / fy);
  BOOST_TEST(per_axis == 4.0);
  BOOST_TEST(r.asked == 2 * per_axis);
  BOOST_TEST(r.available == 6.0);
  BOOST_TEST(test::contains(r.message, "that takes 4 modules pushing along x and 4 along y"), r.message);
  const StaticShortfall cone = only(along(s, *both), "lateral x+y");
  BOOST_TEST(cone.unit == "m/s^2");
  BOOST_TEST(cone.asked == 2 * 2.6 * 2.6, boost::test_tools::tolerance(kTol));
  BOOST_TEST(cone.available == 9.81, boost::test_tools::tolerance(kTol));
}

BOOST_AUTO_TEST_CASE(fast_yaw_gives_the_moment_reason_with_the_best_lever_arms) {
  // ψ = A (1 - cos ω t): Mz = I_zz A ω² cos ω t, peak at t = 0; the best configuration turns every
  // module to its longer lever arm, s at the four corners of rect:2x3 and s/2 in the middle. In the
  // box: fy Σ max(|x_i|, |y_i|) = 5 s fy. Within the roll limit each |Fl_i| <= tan(phi) Fz_i, and
  // the most puts the hover thrust m g on the corners, T cos(phi) each, the rest in the middle:
  // tan(phi) (4 s T cos(phi) + s/2 (m g - 4 T cos(phi))), 4 % below the box at 45°.
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const double sp = 0.115, t = 4 * 0.149, phi = M_PI / 4, fy = t * std::sin(phi), mg = 6 * 0.040 * 9.81;
  const double cone = std::tan(phi) * (4 * sp * t * std::cos(phi) + sp / 2 * (mg - 4 * t * std::cos(phi)));
  BOOST_TEST_REQUIRE(cone < 5 * sp * fy);
  const auto yaw = make_yaw(1.0, 20.0, 1.0);
  const StaticShortfall r = only(along(s, *yaw), "Mz");
  BOOST_TEST(r.asked == s.inertia()(2, 2) * 400.0, boost::test_tools::tolerance(kTol));
  BOOST_TEST(r.available == cone, boost::test_tools::tolerance(kTol));
  BOOST_TEST(test::contains(r.message, "within the roll limit of 0.785 rad"), r.message);
  BOOST_TEST(test::contains(r.message, "rad/s^2"), r.message);
  BOOST_TEST(along(s, *make_yaw(M_PI / 4, 1.0, 1.0)).empty());  // the default yaw task
  // No distribution of the thrust gives more: random splits of m g, each module's lateral force at
  // the most its cone, box and thrust circle allow, on its longer arm.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<double> share(6);
    double total = 0;
    for (double& f : share) total += (f = unit(random));
    double mz = 0;
    for (int i = 0; i < 6; ++i) {
      const double fz = std::min(t, mg * share[i] / total), x = s.positions()[i].x(), y = s.positions()[i].y();
      const double lateral = std::min({fy, std::tan(phi) * fz, std::sqrt(t * t - fz * fz)});
      mz += std::max(std::abs(x), std::abs(y)) * lateral;
    }
    BOOST_TEST_REQUIRE(mz <= cone * (1 + 1e-12));
  }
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

// The hover bound is no looser than the allocator (relative 1e-12): a rotor limit 5e-10 below
// hover is reported; and the two numbers it compares print apart (0.0981 against 0.09809).
BOOST_AUTO_TEST_CASE(hover_just_beyond_the_rotor_limit_is_reported_with_numbers_that_differ) {
  const auto hover = make_hover({0, 0, 0}, 1.0);
  ModuleParams weak;
  weak.rotor_force_max_n = weak.mass_kg * weak.gravity_m_s2 / 4 * (1 - 5e-10);
  const StaticShortfall r = only(along(Structure(load_form("rect:2x2"), weak), *hover), "hover");
  BOOST_TEST(test::contains(r.message, "hover needs 0.0981 N per rotor"), r.message);
  BOOST_TEST(test::contains(r.message, "rotor_force_max_n is 0.09809999995 N"), r.message);
  weak.rotor_force_max_n = 0.09809;
  const StaticShortfall close = only(along(Structure(load_form("rect:2x2"), weak), *hover), "hover");
  BOOST_TEST(test::contains(close.message,
                            "hover needs 0.0981 N per rotor (4 modules, 0.16 kg); rotor_force_max_n is "
                            "0.09809 N"),
             close.message);
}

BOOST_AUTO_TEST_CASE(numbers_apart_prints_the_fewest_digits_that_tell_two_numbers_apart) {
  using Texts = std::pair<std::string, std::string>;
  BOOST_TEST((numbers_apart(0.0981, 0.09809, 3) == Texts{"0.0981", "0.09809"}));
  BOOST_TEST((numbers_apart(0.0866666, 0.0866667, 6) == Texts{"0.0866666", "0.0866667"}));
  BOOST_TEST((numbers_apart(2.5, 2.5, 3) == Texts{"2.5", "2.5"}));
  BOOST_TEST((numbers_apart(1.0, 2.0, 3) == Texts{"1", "2"}));
  // Neighbouring doubles need 16 or 17 digits: apart, and read back in the same order.
  for (const double a : {0.02, 1.0 / 3, 9.81, 1e-300, 123456.789, -0.5}) {
    const double b = std::nextafter(a, INFINITY);
    const auto [ta, tb] = numbers_apart(a, b, 6);
    BOOST_TEST(ta != tb, a);
    BOOST_TEST(std::stod(ta) < std::stod(tb), ta + " " + tb);
  }
  // The dock-overload case of the tester: utilisation 0.020000000000000125 against 0.02.
  BOOST_TEST((numbers_apart(0.020000000000000125, 0.02, 6) == Texts{"0.0200000000000001", "0.02"}));
}
