#define BOOST_TEST_MODULE stiff_roll
#include <boost/test/unit_test.hpp>

#include "modopt/config.hpp"
#include "modopt/form.hpp"
#include "modopt/simulation/integration.hpp"
#include "modopt/simulation/simulator.hpp"
#include "test_support.hpp"

#include <cmath>

// RK4 keeps the roll loop's |λ|max h within kRollStepBound (docs/architecture.md, "Stiff roll
// loops"): the rk4 scheme and the split scheme's RK4 periods, against closed forms and CVODE.
using namespace modopt;

namespace {

simulation::Options with(const std::string& scheme, RollGains gains) {
  simulation::Options o;
  o.integrator.scheme = simulation::parse_scheme(scheme);
  o.roll_gains = gains;
  return o;
}

double effort(const Structure& s, const Trajectory& task, const simulation::Options& o, const std::string& bits) {
  simulation::Simulator sim(s, task, o);
  const auto r = sim.run(parse_config(bits, s.size()));
  BOOST_REQUIRE_MESSAGE(r.completed(), bits << ": " << r.reason);
  return r.effort_n_s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_roll_loop_rate_is_the_largest_root_of_its_characteristic_polynomial) {
  BOOST_TEST(simulation::roll_loop_rate({14400, 240}) == 120.0);  // the defaults' double root
  BOOST_TEST(simulation::roll_loop_rate({1e6, 1}) == 1000.0);     // complex: |λ| = √kp
  const double over = simulation::roll_loop_rate({3, 4});         // λ = −1, −3
  BOOST_TEST(std::abs(over - 3) <= 1e-15);
  BOOST_TEST(simulation::roll_loop_rate({1, 1e200}) == 1e200);  // kd² would overflow
}

BOOST_AUTO_TEST_CASE(the_defaults_keep_their_step_and_stiffer_loops_get_a_shorter_one) {
  const simulation::IntegratorOptions o;
  BOOST_TEST(o.rk4_step_for(RollGains{}) == 1.25e-3);  // |λ| h = 0.15: every default flight as before
  BOOST_TEST(o.rk4_step_for({1e6, 2000}) == simulation::kRollStepBound / 1000);
  simulation::IntegratorOptions beyond;
  beyond.settings.rk4_step_s = 1e308;
  BOOST_TEST(beyond.rk4_step_for(RollGains{}) == simulation::kRollStepBound / 120);
}

BOOST_AUTO_TEST_CASE(gains_no_rk4_step_resolves_are_refused_naming_them) {
  for (const char* scheme : {"split", "rk4"}) {
    const std::string error = test::error_of([&] { with(scheme, {1e20, 240}).validate(); });
    BOOST_TEST(test::contains(error, "roll_gains kp = 1e+20"), error);
    BOOST_TEST(test::contains(error, "below the shortest, 1e-06 s"), error);
  }
  with("cvode-bdf", {1e20, 240}).validate();  // CVODE chooses its own steps
}

// Pure hover: every roll stays at zero and the effort is T m g √n / 2 (as in test_simulation),
// √24 · 0.04 · 9.81 / 4 · 0.1 N s on rect:2x3. At kp = 1e7 (|λ| h = 4 at 1.25 ms) RK4 gave
// 4.3 % more, with a 3.9 mm position error.
BOOST_AUTO_TEST_CASE(a_stiff_roll_loop_hovers_at_the_closed_form) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const auto hover = load_trajectory("hover:0.1");
  const ModuleParams p;
  const double expected = 0.1 * p.mass_kg * p.gravity_m_s2 * std::sqrt(6.0) / 2;
  for (const char* scheme : {"split", "rk4"}) {
    const double e = effort(s, *hover, with(scheme, {1e7, 240}), "001100");
    BOOST_TEST(std::abs(e - expected) <= 1e-12 * expected, scheme << ": " << e);
  }
}

// roll.kp 1e5 at critical damping (|λ| h = 0.4 at 1.25 ms, bounded to 0.3): both schemes were
// 2.2e-4 above CVODE at rtol 1e-11 on this flight; now 2.7e-5 (split) and 9.6e-6 (rk4), the
// rest from the rotors' saturation switching (docs/architecture.md).
BOOST_AUTO_TEST_CASE(a_stiff_roll_loop_flies_within_5e5_of_tight_cvode) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const auto task = load_trajectory("lissajous:2");
  const RollGains stiff{1e5, 2 * std::sqrt(1e5)};
  simulation::Options reference = with("cvode", stiff);
  reference.integrator.settings.rel_tol = 1e-11, reference.integrator.settings.abs_tol = 1e-13;
  const double exact = effort(s, *task, reference, "010101");
  for (const char* scheme : {"split", "rk4"}) {
    const double e = effort(s, *task, with(scheme, stiff), "010101");
    BOOST_TEST(std::abs(e - exact) <= 5e-5 * exact, scheme << ": " << (e - exact) / exact);
  }
}
