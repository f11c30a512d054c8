#define BOOST_TEST_MODULE reproducible_atan2
#include <boost/test/unit_test.hpp>

// reproducible_atan2 (libmodopt) against long double's atan2l (the oracle, 11 bits more than a
// double) over a dense grid of signs, magnitudes, zeros, infinities and NaN, and against
// std::atan2's special values; and the roll set points' SIMD kernel
// (simulation/src/kernels/roll_set_points.hpp) against the scalar reproducible_atan2 and
// ModuleCommand::for_force, bit for bit, on every level this CPU runs.
#include "kernels/roll_set_points.hpp"
#include "modopt/module_control.hpp"
#include "modopt/reproducible_atan2.hpp"
#include "same_bits.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace modopt;
using modopt::test::same_bits;
using simulation::kernels::kLanes;
using simulation::kernels::SimdLevel;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Both signs of zeros, infinities, NaN, the extremes of the range, values about the atan
// reduction's breakpoints (7/16, 11/16, 1), and random values of every magnitude.
std::vector<double> grid_values() {
  std::vector<double> v = {0.0,
                           kInf,
                           kNaN,
                           std::numeric_limits<double>::denorm_min(),
                           DBL_MIN,
                           DBL_MAX,
                           1.0,
                           0.4375,
                           0.6875,
                           std::nextafter(1.0, 0.0),
                           std::nextafter(1.0, 2.0),
                           3.0,
                           1e-200,
                           1e200};
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> exponent(-1070, 1020), near(-10, 10), mantissa(1, 2);
  for (int i = 0; i < 120; ++i) v.push_back(std::ldexp(mantissa(rng), static_cast<int>(exponent(rng))));
  for (int i = 0; i < 300; ++i) v.push_back(std::ldexp(mantissa(rng), static_cast<int>(near(rng))));
  const std::size_t positive = v.size();
  for (std::size_t i = 0; i < positive; ++i) v.push_back(-v[i]);
  return v;
}

// |a − oracle| in units in the last place of the double nearest the oracle.
double ulps(double a, long double oracle) {
  const double rounded = static_cast<double>(oracle);
  const double ulp = std::nextafter(std::fabs(rounded), kInf) - std::fabs(rounded);
  return static_cast<double>(std::fabs(static_cast<long double>(a) - oracle) / ulp);
}

}  // namespace

BOOST_AUTO_TEST_CASE(it_is_atan2_to_within_two_ulp_with_atan2s_special_values) {
  const std::vector<double> v = grid_values();
  double worst = 0;
  long pairs = 0;
  auto check = [&](double y, double x) {
    const double a = reproducible_atan2(y, x), reference = std::atan2(y, x);
    ++pairs;
    if (std::isnan(reference)) {
      BOOST_TEST(std::isnan(a), "atan2(" << y << ", " << x << ") = " << a);
    } else if (y == 0 || x == 0 || std::isinf(x) || std::isinf(y)) {
      // std::atan2's special values (±0, ±π, ±π/2, ±π/4, ±3π/4): its bits.
      BOOST_TEST(same_bits(a, reference), "atan2(" << y << ", " << x << ") = " << a << ", not " << reference);
    } else {
      worst = std::max(worst, ulps(a, std::atan2(static_cast<long double>(y), static_cast<long double>(x))));
    }
  };
  for (double y : v)
    for (double x : v) check(y, x);
  // Densely along the ratios where the reduction switches, and in the roll set points' domain.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> ratio(0.35, 1.3), unit(-1, 1), scale(0.01, 100);
  for (int i = 0; i < 200000; ++i) {
    const double x = scale(rng) * (unit(rng) < 0 ? -1 : 1);
    check(ratio(rng) * x * (unit(rng) < 0 ? -1 : 1), x);
    check(unit(rng), std::fabs(unit(rng)));
  }
  BOOST_TEST_MESSAGE("worst error " << worst << " ulp over " << pairs << " pairs");
  BOOST_TEST(worst <= 2.0);  // 1.502 measured, in π/2 − atan r
}

BOOST_AUTO_TEST_CASE(each_levels_roll_set_points_are_for_forces_bit_for_bit) {
  const std::vector<double> v = grid_values();
  const int count = static_cast<int>(v.size() * v.size());
  const int padded = (count + kLanes - 1) / kLanes * kLanes;
  std::vector<double> fy(padded), fz(padded), roll(padded), sn(padded), cs(padded);
  std::vector<int> exact(padded);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < v.size(); ++j) fy[i * v.size() + j] = v[i], fz[i * v.size() + j] = v[j];
  int levels = 0;
  for (SimdLevel level : {SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512}) {
    if (!simulation::kernels::supported(level)) continue;
    ++levels;
    // No limit: the rolls are reproducible_atan2(−fy, fz) itself.
    simulation::kernels::roll_set_points(level, count, fy.data(), fz.data(), kInf, roll.data(), sn.data(), cs.data(),
                                         exact.data());
    int differing = 0;
    for (int e = 0; e < count; ++e) differing += !same_bits(roll[e], reproducible_atan2(-fy[e], fz[e]));
    BOOST_TEST(differing == 0, to_string(level) << ": " << differing << " atan2 differ");
    // The paper's limit: the commands are for_force's.
    const double limit = ModuleParams().roll_limit_rad;
    simulation::kernels::roll_set_points(level, count, fy.data(), fz.data(), limit, roll.data(), sn.data(), cs.data(),
                                         exact.data());
    int clamped = 0;
    differing = 0;
    for (int e = 0; e < count; ++e) {
      const ModuleCommand lane = exact[e] ? ModuleCommand::from_set_point(fy[e], fz[e], roll[e], sn[e], cs[e])
                                          : ModuleCommand::with_roll(fy[e], fz[e], roll[e]);
      const ModuleCommand scalar = ModuleCommand::for_force(fy[e], fz[e], limit);
      clamped += std::fabs(roll[e]) == limit;
      differing += !same_bits(lane.roll(), scalar.roll()) || !same_bits(lane.sin_roll(), scalar.sin_roll()) ||
                   !same_bits(lane.cos_roll(), scalar.cos_roll());
    }
    BOOST_TEST(differing == 0, to_string(level) << ": " << differing << " commands differ");
    BOOST_TEST(clamped > count / 10);  // both paths taken
  }
  BOOST_TEST(levels >= 1);  // portable runs on every x86-64
}

BOOST_AUTO_TEST_CASE(for_force_holds_the_roll_and_its_sine_and_cosine_together) {
  const double limit = ModuleParams().roll_limit_rad;
  for (const auto& [fy, fz] : {std::pair{-0.3, 1.2}, {0.5, 0.5}, {2.0, 0.1}, {0.0, 0.0}, {0.0, -1.0}}) {
    const ModuleCommand c = ModuleCommand::for_force(fy, fz, limit);
    BOOST_TEST(c.roll() == std::clamp(std::atan2(-fy, fz), -limit, limit), boost::test_tools::tolerance(1e-15));
    BOOST_TEST(c.sin_roll() == std::sin(c.roll()), boost::test_tools::tolerance(1e-15));
    BOOST_TEST(c.cos_roll() == std::cos(c.roll()), boost::test_tools::tolerance(1e-15));
  }
}
