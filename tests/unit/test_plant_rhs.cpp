#define BOOST_TEST_MODULE plant_rhs
#include <boost/test/unit_test.hpp>

#include "modopt/config.hpp"
#include "modopt/form.hpp"
#include "modopt/plant.hpp"
#include "modopt/roll_trig.hpp"
#include "modopt/simulation/plant_ode.hpp"
#include "modopt/trajectory.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

// The plant's right-hand side, the one the split scheme's declined periods integrate by RK4,
// against the formulas it had before it dropped MixResult's Vector4d, the series-first
// roll_sincos and the per-evaluation reference lookup: bit for bit.
using namespace modopt;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// roll_sincos as it was: the series first, the library functions when it declines.
void roll_sincos_oracle(const ModuleCommand& c, double roll, double& sn, double& cs) {
  if (!detail::sincos_about(c.sin_roll(), c.cos_roll(), roll - c.roll(), sn, cs))
    sn = std::sin(roll), cs = std::cos(roll);
}

// Module i's contribution through MixResult's Vector4d: force in S, φ̈ and Σ f².
struct OracleForce {
  Eigen::Vector3d force;
  double roll_accel, rotor_norm2;
};
OracleForce module_force_oracle(const Plant& p, int i, double roll, double roll_rate) {
  const ModuleCommand& c = p.commands()[i];
  double sn, cs;
  roll_sincos_oracle(c, roll, sn, cs);
  const MixResult m = p.mixer().mix(thrust_along(c.fy(), c.fz(), sn, cs),
                                    roll_acceleration(p.roll_gains(), roll - c.roll(), roll_rate));
  return {m.thrust() * thrust_direction(p.geometry()[i].axis, sn, cs),
          m.roll_moment(p.mixer().rotor_offset_m()) / p.structure().params().roll_inertia_kg_m2,
          m.applied.squaredNorm()};
}

// The right-hand side and quadratures assembled from the oracle's module forces.
void rhs_oracle(const Plant& p, const Trajectory& reference, double t, const double* y, double* ydot, double* qdot) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  double u2 = 0;
  for (int i = 0; i < p.modules(); ++i) {
    const OracleForce f = module_force_oracle(p, i, y[state::roll(i)], y[state::roll_rate(i)]);
    force += f.force;
    moment += moment_about_centre(p.geometry()[i], f.force);
    u2 += f.rotor_norm2;
    ydot[state::roll(i)] = y[state::roll_rate(i)], ydot[state::roll_rate(i)] = f.roll_accel;
  }
  p.rigid_rhs(y, force, moment, ydot);
  qdot[0] = std::sqrt(u2);
  qdot[1] = (Eigen::Map<const Eigen::Vector3d>(y) - reference.position(t)).squaredNorm();
}

// A state near hover with rolls up to `roll_spread` from the set points, so that some rotors
// saturate and some roll errors leave the series' range.
std::vector<double> random_state(const Plant& p, std::mt19937_64& rng, double roll_spread) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> y(p.state_size());
  for (int j = 0; j < kRigidStates; ++j) y[j] = u(rng);
  y[state::kAttitude] += 2;  // a quaternion away from zero; the plant normalises it
  for (int i = 0; i < p.modules(); ++i) {
    y[state::roll(i)] = p.commands()[i].roll() + roll_spread * u(rng);
    y[state::roll_rate(i)] = 20 * u(rng);
  }
  return y;
}

void set_random_commands(Plant& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double fmax = p.structure().params().rotor_force_max_n;
  for (int i = 0; i < p.modules(); ++i)
    p.commands()[i] = i % 3 ? ModuleCommand::for_force(fmax * u(rng), 2 * fmax * (1 + u(rng)), 0.5)
                            : ModuleCommand::with_roll(fmax * u(rng), 4 * fmax * u(rng), 0.6 * u(rng));
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_saturated_pair_sums_as_mix_result_does) {
  const ModuleParams params;
  const RotorMixer mixer(params);
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> thrust(-2 * params.rotor_force_max_n, 6 * params.rotor_force_max_n);
  std::uniform_real_distribution<double> accel(-4e4, 4e4);
  int clipped = 0;
  for (int k = 0; k < 200000; ++k) {
    const double f = thrust(rng), a = k % 7 ? accel(rng) : 0.0;
    const MixResult m = mixer.mix(f, a);
    const SaturatedPair s = mixer.saturate(mixer.command(f, a));
    clipped += m.saturated > 0;
    BOOST_TEST_REQUIRE(same_bits(s.thrust(), m.thrust()));
    BOOST_TEST_REQUIRE(same_bits(s.roll_moment(mixer.rotor_offset_m()), m.roll_moment(mixer.rotor_offset_m())));
    BOOST_TEST_REQUIRE(same_bits(s.norm2(), m.applied.squaredNorm()));
  }
  BOOST_TEST(clipped > 20000);  // both sides of the range were exercised
}

BOOST_AUTO_TEST_CASE(roll_sincos_takes_the_library_functions_exactly_where_the_series_declined) {
  const double limit = detail::kMaxRollError, nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> errors = {
      0.0, -0.0, limit, -limit, std::nextafter(limit, 1.0), -std::nextafter(limit, 1.0), std::nextafter(limit, 0.0),
      3.0, -7.5, nan};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int k = 0; k < 20000; ++k) errors.push_back(u(rng));
  for (const double set_point : {0.0, 0.3, -0.45, 1.2})
    for (const double e : errors) {
      const ModuleCommand c = ModuleCommand::with_roll(0.1, 0.5, set_point);
      const double roll = set_point + e;
      double sn, cs, sn_oracle, cs_oracle;
      detail::roll_sincos(c, roll, sn, cs);
      roll_sincos_oracle(c, roll, sn_oracle, cs_oracle);
      if (std::isnan(e)) {
        BOOST_TEST((std::isnan(sn) && std::isnan(cs)));
        continue;
      }
      BOOST_TEST_REQUIRE(same_bits(sn, sn_oracle), "e = " << e);
      BOOST_TEST_REQUIRE(same_bits(cs, cs_oracle), "e = " << e);
    }
}

BOOST_AUTO_TEST_CASE(the_plant_and_its_ode_give_the_unchanged_right_hand_side_bit_for_bit) {
  const Structure s(load_form("rect:2x5"), ModuleParams{});
  const auto reference = load_trajectory("lissajous");
  Plant plant(s, parse_config("1000110001", 10), RollGains{}, *reference);
  simulation::PlantOde ode(plant);
  std::mt19937_64 rng(3);
  const int n = plant.state_size();
  std::vector<double> ydot(n), qdot(2), ydot_oracle(n), qdot_oracle(2), ode_ydot(n), ode_q(2), quad_only(2);
  // RK4's stage times of one step and the next, a time repeated after another, and a jump back:
  // the ODE's kept reference must follow every change of t.
  const double times[] = {0.1, 0.100625, 0.100625, 0.10125, 0.10125, 0.1015625, 2.5, 0.100625, 0.0, 0.0, 6.0};
  for (int round = 0; round < 200; ++round) {
    set_random_commands(plant, rng);
    for (const double t : times) {
      const std::vector<double> y = random_state(plant, rng, round % 2 ? 0.2 : 0.5);
      rhs_oracle(plant, *reference, t, y.data(), ydot_oracle.data(), qdot_oracle.data());
      plant.rhs_and_quadratures(t, y.data(), ydot.data(), qdot.data());
      ode.rhs_and_quadratures(t, y.data(), ode_ydot.data(), ode_q.data());
      ode.quadratures(t, y.data(), quad_only.data());
      for (int j = 0; j < n; ++j) {
        BOOST_TEST_REQUIRE(same_bits(ydot[j], ydot_oracle[j]), "t = " << t << ", row " << j);
        BOOST_TEST_REQUIRE(same_bits(ode_ydot[j], ydot_oracle[j]), "t = " << t << ", row " << j);
      }
      for (int j = 0; j < 2; ++j) {
        BOOST_TEST_REQUIRE(same_bits(qdot[j], qdot_oracle[j]), "t = " << t << ", quadrature " << j);
        BOOST_TEST_REQUIRE(same_bits(ode_q[j], qdot_oracle[j]), "t = " << t << ", quadrature " << j);
        BOOST_TEST_REQUIRE(same_bits(quad_only[j], qdot_oracle[j]), "t = " << t << ", quadrature " << j);
      }
    }
  }
}
