#define BOOST_TEST_MODULE simulation_internals
#include <boost/test/unit_test.hpp>

// The simulation layer's private pieces against the public models they stand in for: the
// reference table against the trajectory, the split scheme's saturated-rotor count against the
// plant's, the SIMD node sweeps and the batch simulator against the scalar stepper and Simulator,
// the lanes' module commands against ModuleCommand::for_force, the acos left out against acos.
#include "attitude_bound.hpp"
#include "control_grid.hpp"
#include "held_commands.hpp"
#include "kernels/rigid_body.hpp"
#include "lane_commands.hpp"
#include "modopt/roll_trig.hpp"
#include "modopt/simulation/batch_simulator.hpp"
#include "modopt/simulation/plant_ode.hpp"
#include "modopt/simulation/tabulated_trajectory.hpp"
#include "split_stepper.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>

using namespace modopt;

namespace {

// Counts the calls that reach the trajectory.
class CountingTrajectory final : public Trajectory {
 public:
  explicit CountingTrajectory(const Trajectory& t) : t_(t) { duration_s_ = t.duration_s(); }
  TrajectoryPoint sample(double t) const override { return ++calls, t_.sample(t); }
  Eigen::Vector3d position(double t) const override { return ++calls, t_.position(t); }
  mutable long calls = 0;

 private:
  const Trajectory& t_;
};

bool same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// A batched run's result is the Simulator's: outcome, reason, steps, effort, errors, rotor use,
// the peak roll, rotor and dock loads.
void same_result(const simulation::Result& got, const simulation::Result& want) {
  BOOST_TEST(same_bits(got.peak_roll_rad, want.peak_roll_rad));
  BOOST_TEST(same_bits(got.peak_rotor_use, want.peak_rotor_use));
  BOOST_TEST(same_bits(got.peak_dock_utilisation, want.peak_dock_utilisation));
  BOOST_TEST((got.outcome == want.outcome));
  BOOST_TEST(got.reason == want.reason);
  BOOST_TEST(got.steps == want.steps);
  BOOST_TEST(std::memcmp(&got.effort_n_s, &want.effort_n_s, sizeof(double)) == 0);
  BOOST_TEST(std::memcmp(&got.partial_effort_n_s, &want.partial_effort_n_s, sizeof(double)) == 0);
  BOOST_TEST(got.time_reached_s == want.time_reached_s);
  BOOST_TEST(got.rms_position_error_m == want.rms_position_error_m);
  BOOST_TEST(got.max_position_error_m == want.max_position_error_m);
  BOOST_TEST(got.max_attitude_error_rad == want.max_attitude_error_rad);
  BOOST_TEST(got.saturated_rotor_updates == want.saturated_rotor_updates);
  BOOST_TEST(got.integrator_stats.rhs_evals == want.integrator_stats.rhs_evals);
}

// Every configuration's batched run against the Simulator's, bit for bit (same_result), with
// o untimed; the Simulator's results.
std::vector<simulation::Result> batch_as_simulator(const Structure& s, const Trajectory& t, simulation::Options o,
                                                   const std::vector<Config>& ks) {
  o.time_phases = false;
  simulation::Simulator scalar(s, t, o);
  simulation::BatchSimulator batch(s, t, o);
  const std::vector<simulation::Result> got = batch.run(ks);
  std::vector<simulation::Result> want;
  for (std::size_t i = 0; i < ks.size(); ++i) {
    want.push_back(scalar.run(ks[i]));
    BOOST_TEST_CONTEXT("configuration " << i) same_result(got[i], want.back());
  }
  return want;
}

// rect:2x3 with rotors weak enough that some of its configurations fail along lissajous:1.
Structure weak_rect_2x3() {
  ModuleParams weak;
  weak.rotor_force_max_n = 0.16;
  return Structure(load_form("rect:2x3"), weak);
}

// Every configuration of n modules, by the bits of 0 .. 2^n - 1.
std::vector<Config> every_config(int n) {
  std::vector<Config> ks;
  for (int index = 0; index < (1 << n); ++index) {
    Config k(n);
    for (int b = 0; b < n; ++b) k[b] = (index >> b) & 1;
    ks.push_back(k);
  }
  return ks;
}

// `count` configurations of 10 modules spread over the 1024: the bits of index · step + offset.
std::vector<Config> spread_configs(int count, int step, int offset) {
  std::vector<Config> ks;
  for (int index = 0; index < count; ++index) {
    Config k(10);
    for (int b = 0; b < 10; ++b) k[b] = ((index * step + offset) >> b) & 1;
    ks.push_back(k);
  }
  return ks;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_reference_table_returns_the_trajectory_bit_for_bit_and_calls_it_only_between_nodes) {
  // 2.0037 s: the last hold period is short, so its nodes are not on the regular grid.
  for (const std::string name : {"lissajous:2.0037", "helix:1", "yaw:0.5"})
    for (int substeps : {1, 2, 3}) {
      const auto t = load_trajectory(name);
      const CountingTrajectory counted(*t);
      simulation::Options o;
      o.control_rate_hz = 300;
      o.integrator.split_substeps = substeps;
      const simulation::TabulatedTrajectory table(counted, o);
      BOOST_REQUIRE(table.tabulated());
      counted.calls = 0;
      const double dt = 1.0 / o.control_rate_hz, tf = t->duration_s();
      const long steps = simulation::control_steps_for(tf, o.control_rate_hz);
      for (long j = 0; j < steps; ++j) {
        const double at = simulation::control_time(j, dt), hs = (simulation::period_end(j, dt, tf) - at) / substeps;
        const TrajectoryPoint p = table.sample(at), q = t->sample(at);
        BOOST_TEST(same_bits(p.position, q.position));
        BOOST_TEST(same_bits(p.velocity, q.velocity));
        BOOST_TEST(same_bits(p.acceleration, q.acceleration));
        BOOST_TEST(std::memcmp(p.attitude.data(), q.attitude.data(), sizeof(double) * 9) == 0);
        BOOST_TEST(same_bits(p.angular_velocity, q.angular_velocity));
        const TrajectoryPoint* at_j = table.sample_at(j, o);
        BOOST_REQUIRE(at_j != nullptr);
        BOOST_TEST(std::memcmp(&at_j->position, &p.position, sizeof(TrajectoryPoint)) == 0);
        const Eigen::Vector3d* nodes = table.node_positions(j, o);
        BOOST_REQUIRE(nodes != nullptr);
        for (int m = 0; m <= 2 * substeps; ++m) {
          const double node = simulation::split_node_time(at, hs, m);
          BOOST_TEST(same_bits(table.position(node), t->position(node)), name << " node " << m << " of period " << j);
          BOOST_TEST(same_bits(nodes[m], t->position(node)), name << " node " << m << " of period " << j);
        }
      }
      // Node positions only for the grid tabulated: not past its periods, nor for other runs.
      BOOST_TEST(table.node_positions(steps, o) == nullptr);
      BOOST_TEST(table.node_positions(-1, o) == nullptr);
      simulation::Options other = o;
      other.integrator.split_substeps = substeps + 1;
      BOOST_TEST(table.node_positions(0, other) == nullptr);
      other = o;
      other.control_rate_hz = 200;
      BOOST_TEST(table.node_positions(0, other) == nullptr);
      BOOST_TEST(table.sample_at(0, other) == nullptr);
      BOOST_TEST(table.sample_at(steps, o) == nullptr);  // the end is sampled by time
      BOOST_TEST(table.sample_at(-1, o) == nullptr);
      other = o;
      other.integrator.scheme = simulation::Scheme::rk4;
      BOOST_TEST(table.node_positions(0, other) == nullptr);
      BOOST_TEST(same_bits(table.sample(tf).position, t->sample(tf).position));
      BOOST_TEST(counted.calls == 0, name << ": " << counted.calls << " calls reached the trajectory at nodes");
      const double between = 0.3 * dt;  // no node: the trajectory answers
      BOOST_TEST(same_bits(table.position(between), t->position(between)));
      BOOST_TEST(same_bits(table.sample(between).velocity, t->sample(between).velocity));
      BOOST_TEST(same_bits(table.position(-1.0), t->position(-1.0)));
      BOOST_TEST(same_bits(table.position(tf + 1.0), t->position(tf + 1.0)));
      const double inf = std::numeric_limits<double>::infinity();
      BOOST_TEST(same_bits(table.position(inf), t->position(inf)));
      BOOST_TEST(std::isnan(table.position(std::nan(""))[0]) == std::isnan(t->position(std::nan(""))[0]));
      BOOST_TEST(counted.calls == 6);
    }
}

BOOST_AUTO_TEST_CASE(runs_beyond_the_table_limit_read_the_trajectory) {
  const auto t = load_trajectory("hover:400");  // 80000 steps at 200 Hz
  const simulation::TabulatedTrajectory table(*t, simulation::Options{});
  BOOST_TEST(!table.tabulated());
  BOOST_TEST(same_bits(table.position(1.0), t->position(1.0)));
}

BOOST_AUTO_TEST_CASE(the_split_scheme_counts_rotor_use_as_the_plant_does) {
  ModuleParams weak;
  weak.rotor_force_max_n = 0.12;
  const Structure s(load_form("rect:2x3"), weak);
  const auto traj = load_trajectory("hover:1");
  Plant plant(s, parse_config("101100", 6), RollGains{}, *traj);
  simulation::PlantOde ode(plant);
  simulation::SplitIntegrator split(ode, integrators::Options{}, 2);
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> force(-0.1, 0.6), roll(-0.5, 0.5), rate(-20, 20);
  int saturating = 0, far = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<double> y(plant.state_size(), 0.0), q(2, 0.0);
    y[state::kAttitude] = 1;
    for (int i = 0; i < plant.modules(); ++i) {
      plant.commands()[i] = ModuleCommand::for_force(0.3 * force(rng), force(rng), weak.roll_limit_rad);
      // Roll errors mostly within the series' 0.25 rad, some beyond it.
      const double e = trial % 4 == 0 ? roll(rng) : 0.4 * roll(rng);
      far += std::abs(e) > detail::kMaxRollError;
      y[state::roll(i)] = plant.commands()[i].roll() + e;
      y[state::roll_rate(i)] = rate(rng);
    }
    const RotorUse expected = plant.rotor_use(y.data());
    saturating += expected.saturated > 0;
    split.reset(0.0, y.data(), q.data());
    split.advance(0.005, y.data(), q.data());
    BOOST_TEST(split.rotor_use_at_start().saturated == expected.saturated, "trial " << trial);
    // The same rotor forces by the node sweep's roll series and the plant's: equal to rounding.
    BOOST_TEST(split.rotor_use_at_start().peak_force_n == expected.peak_force_n, boost::test_tools::tolerance(1e-12));
  }
  BOOST_TEST(saturating > 50);
  BOOST_TEST(far > 10);
}

// Every SIMD level of the node sweeps gives the scalar stepper's periods bit for bit: the state,
// the quadratures, whether the period was taken and the saturated rotors, on random commands
// and roll states (some saturating, some with roll errors beyond the series' range), for 1 to 4
// substeps (up to 9 nodes: more than one pass of 8 lanes) and structures of 1 to 17 modules.
// A period the split scheme took is refused when any state or quadrature is not finite, and
// only then: the largest finite values pass.
BOOST_AUTO_TEST_CASE(the_split_scheme_refuses_a_non_finite_period_and_only_that) {
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const auto traj = load_trajectory("hover:1");
  Plant plant(s, parse_config("101100", 6), RollGains{}, *traj);
  simulation::PlantOde ode(plant);
  simulation::SplitIntegrator split(ode, integrators::Options{}, 2);
  const std::vector<double> y0(plant.state_size(), 0.5), q0(2, 0.0);
  split.reset(0.0, y0.data(), q0.data());
  const double big = std::numeric_limits<double>::max(), inf = std::numeric_limits<double>::infinity();
  for (const double bad : {inf, -inf, std::numeric_limits<double>::quiet_NaN()})
    for (std::size_t at = 0; at < y0.size() + q0.size(); at += 5) {
      std::vector<double> y(y0.size(), -big), q(q0.size(), big);
      (at < y.size() ? y[at] : q[at - y.size()]) = bad;
      BOOST_TEST((split.conclude(true, y.data(), q.data()) == Outcome::integrator_failure),
                 "value " << bad << " at " << at);
    }
  std::vector<double> y(y0.size(), -big), q(q0.size(), big);
  y[1] = -0.0, y[2] = std::numeric_limits<double>::denorm_min();
  BOOST_TEST((split.conclude(true, y.data(), q.data()) == Outcome::completed));
}

BOOST_AUTO_TEST_CASE(every_simd_level_steps_exactly_like_the_scalar_sweeps) {
  using simulation::kernels::SimdLevel;
  std::vector<SimdLevel> levels;
  for (SimdLevel l : {SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512})
    if (simulation::kernels::supported(l)) levels.push_back(l);
  BOOST_TEST_MESSAGE("levels run here: " << levels.size() << " of 3");
  ModuleParams weak;
  weak.rotor_force_max_n = 0.12;
  std::mt19937 rng(2525);
  std::uniform_real_distribution<double> force(-0.1, 0.6), light(0.2, 0.3), roll(-0.3, 0.3), rate(-10, 10), unit(-1, 1);
  int taken = 0, declined = 0;
  for (const char* spec : {"line:1", "rect:2x5", "corner:3", "line:17"}) {
    const Structure s(load_form(spec), weak);
    const auto traj = load_trajectory("lissajous:1");
    Config k(s.size());
    for (auto& b : k) b = rng() & 1U;
    Plant plant(s, k, RollGains{}, *traj);
    for (int substeps = 1; substeps <= 4; ++substeps) {
      simulation::SplitStepper reference(plant, substeps, SimdLevel::scalar);
      std::vector<simulation::SplitStepper> batched;
      for (SimdLevel l : levels) batched.emplace_back(plant, substeps, l);
      for (int trial = 0; trial < 40; ++trial) {
        std::vector<double> y0(plant.state_size()), q0 = {unit(rng), unit(rng)};
        for (double& v : y0) v = unit(rng);
        for (int i = 0; i < plant.modules(); ++i) {
          // Odd trials: forces within the rotors' range, so that most of these periods are taken.
          const double fy = (trial % 2 ? 0.05 : 0.3) * force(rng), fz = trial % 2 ? light(rng) : force(rng);
          plant.commands()[i] = ModuleCommand::for_force(fy, fz, weak.roll_limit_rad);
          y0[state::roll(i)] = plant.commands()[i].roll() + (trial % 3 ? 0.2 : 1.0) * roll(rng);
          y0[state::roll_rate(i)] = (trial % 2 ? 0.1 : 1.0) * rate(rng);
        }
        std::vector<double> y = y0, q = q0;
        const bool ok = reference.advance(0.01, 0.005, y.data(), q.data());
        (ok ? taken : declined)++;
        for (std::size_t b = 0; b < batched.size(); ++b) {
          std::vector<double> yb = y0, qb = q0;
          BOOST_TEST(batched[b].advance(0.01, 0.005, yb.data(), qb.data()) == ok);
          BOOST_TEST(std::memcmp(yb.data(), y.data(), y.size() * sizeof(double)) == 0,
                     spec << " substeps " << substeps << " level " << to_string(levels[b]) << " trial " << trial);
          BOOST_TEST(std::memcmp(qb.data(), q.data(), q.size() * sizeof(double)) == 0);
          BOOST_TEST(batched[b].rotor_use_at_start().saturated == reference.rotor_use_at_start().saturated);
          BOOST_TEST(batched[b].rotor_use_at_start().peak_force_n == reference.rotor_use_at_start().peak_force_n);
        }
      }
    }
  }
  BOOST_TEST(taken > 50);
  BOOST_TEST(declined > 50);
}

// Steppers of different configurations advanced together (one lane each, 1 to 8 of
// them, in the first lanes or spread over them, their commands in lane layout, their
// states in the caller's lanes or not (some loaded there, some not yet), a period taken
// by some and declined by others) take each one's period bit for bit as
// the scalar stepper alone: state, quadratures, whether it was
// taken and the saturated rotors, on random commands and roll states, on every level here; and
// say of a taken period whether its state and quadratures are finite (lane 1 overflows). With
// the states in the caller's lanes, a loaded stepper's y is stale before the call: a declined
// period's y is then its start from the lanes, and a taken period's y is whole only where the
// caller asks, elsewhere its angular velocity, with the peak |roll| of its end.
BOOST_AUTO_TEST_CASE(steppers_advanced_together_step_exactly_like_each_alone) {
  using simulation::kernels::kLanes;
  using simulation::kernels::SimdLevel;
  ModuleParams weak;
  weak.rotor_force_max_n = 0.12;
  std::mt19937 rng(2526);
  std::uniform_real_distribution<double> force(-0.1, 0.6), light(0.2, 0.3), roll(-0.3, 0.3), rate(-10, 10), unit(-1, 1);
  const Structure s(load_form("rect:2x5"), weak);
  const auto traj = load_trajectory("lissajous:1");
  int taken = 0, declined = 0, compared = 0, finite_periods = 0, overflowed = 0;
  for (SimdLevel level : {SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512}) {
    if (!simulation::kernels::supported(level)) continue;
    for (int substeps = 1; substeps <= 3; ++substeps) {
      for (int count = 1; count <= kLanes; ++count) {
        std::vector<std::unique_ptr<Plant>> plants;
        std::vector<std::unique_ptr<simulation::SplitStepper>> alone, together;
        std::vector<std::vector<double>> y0(count), q0(count), y(count), q(count);
        for (int l = 0; l < count; ++l) {
          Config k(s.size());
          for (auto& b : k) b = rng() & 1U;
          plants.push_back(std::make_unique<Plant>(s, k, RollGains{}, *traj));
          Plant& plant = *plants.back();
          const bool mild = (l + count) % 2;  // within the rotors' range: most of these periods are taken
          y0[l].resize(plant.state_size());
          for (double& v : y0[l]) v = unit(rng);
          for (int i = 0; i < plant.modules(); ++i) {
            const double fy = (mild ? 0.05 : 0.3) * force(rng), fz = mild ? light(rng) : force(rng);
            plant.commands()[i] = ModuleCommand::for_force(fy, fz, weak.roll_limit_rad);
            y0[l][state::roll(i)] = plant.commands()[i].roll() + (mild ? 0.01 : 1.0) * roll(rng);
            y0[l][state::roll_rate(i)] = (mild ? 0.01 : 1.0) * rate(rng);
          }
          q0[l] = {unit(rng), unit(rng)};
          if (l == 1) y0[l][3] = std::numeric_limits<double>::max();  // a velocity whose RK4 sum overflows
          alone.push_back(std::make_unique<simulation::SplitStepper>(plant, substeps, SimdLevel::scalar));
          together.push_back(std::make_unique<simulation::SplitStepper>(plant, substeps, level));
        }
        std::vector<simulation::SplitStepper*> lanes;
        for (auto& t : together) lanes.push_back(t.get());
        // Twice: the second time with new configurations in the odd lanes, whose geometry the
        // first stepper's lanes must then reload (the even ones keep theirs).
        for (int round = 0; round < 2; ++round) {
          for (int l = 0; l < count; ++l) {
            if (round == 1 && l % 2) {
              Config k(s.size());
              for (auto& b : k) b = rng() & 1U;
              plants[l]->set_config(k);
              together[l]->configuration_changed();
            }
            together[l]->begin(0.01, 0.005, y0[l].data(), nullptr, (l + round) % 2 == 0);  // the roll errors either way
          }
          std::vector<double*> ys, qs;
          for (int l = 0; l < count; ++l)
            y[l] = y0[l], q[l] = q0[l], ys.push_back(y[l].data()), qs.push_back(q[l].data());
          bool whole[kLanes];  // in the second round, lanes 0 and 1 of every 4 whole, 2 and 3 not
          double peak_roll[kLanes];
          for (int l = 0; l < count; ++l) whole[l] = round == 0 || (l / 2) % 2 == 0, peak_roll[l] = -1;
          // Stepper l in lane l, or spread over the lanes in the second round; the commands in
          // lane layout, the lanes without a stepper holding finite leftovers.
          const int n = s.size();
          std::vector<int> lane_of(count);
          for (int l = 0; l < count; ++l) lane_of[l] = round == 0 ? l : l * kLanes / count;
          test::HeldCommands held(n);
          for (int v = 0; v < 5; ++v)
            for (double& x : held.values(v)) x = unit(rng);
          for (int l = 0; l < count; ++l) held.hold(lane_of[l], plants[l]->commands());
          const simulation::SplitStepper::LaneCommandArrays commands = held.arrays();
          // The states in the caller's lanes in the second round: the even steppers' loaded
          // already, the odd ones' lanes holding finite leftovers, which the call must replace.
          std::vector<double> rigid_state(kRigidStates * kLanes), roll(n * kLanes), roll_rate(n * kLanes);
          for (auto* v : {&rigid_state, &roll, &roll_rate})
            for (double& x : *v) x = unit(rng);
          bool loaded[kLanes] = {};
          for (int l = 0; l < count && round == 1; l += 2) {
            loaded[lane_of[l]] = true;
            for (double& v : y[l]) v = unit(rng);  // stale: the lanes hold the state
            for (int j = 0; j < kRigidStates; ++j) rigid_state[j * kLanes + lane_of[l]] = y0[l][j];
            for (int i = 0; i < n; ++i) {
              roll[i * kLanes + lane_of[l]] = y0[l][state::roll(i)];
              roll_rate[i * kLanes + lane_of[l]] = y0[l][state::roll_rate(i)];
            }
          }
          const simulation::SplitStepper::LaneStates lane_states{
              rigid_state.data(), roll.data(), roll_rate.data(), loaded, whole, peak_roll};
          bool taken_together[kLanes], finite[kLanes];
          simulation::SplitStepper::advance_together(lanes.data(), lane_of.data(), count, commands, ys.data(),
                                                     qs.data(), taken_together, finite,
                                                     round == 1 ? &lane_states : nullptr);
          for (int l = 0; l < count; ++l) {
            std::vector<double> ya = y0[l], qa = q0[l];
            const std::vector<double>&yt = y[l], &qt = q[l];
            const bool ok = alone[l]->advance(0.01, 0.005, ya.data(), qa.data());
            (ok ? taken : declined)++;
            BOOST_TEST(taken_together[l] == ok);
            if (!ok || whole[l])
              BOOST_TEST(std::memcmp(yt.data(), ya.data(), ya.size() * sizeof(double)) == 0,
                         to_string(level) << " substeps " << substeps << " lanes " << count << " lane " << l);
            else
              BOOST_TEST(std::memcmp(yt.data() + state::kAngularVelocity, ya.data() + state::kAngularVelocity,
                                     3 * sizeof(double)) == 0);
            if (ok && round == 1) {  // as ClosedLoopRun's peak roll from y
              double peak = 0;
              for (int i = 0; i < n; ++i) peak = std::max(peak, std::abs(ya[state::roll(i)]));
              BOOST_TEST(same_bits(peak_roll[l], peak));
            }
            BOOST_TEST(std::memcmp(qt.data(), qa.data(), qa.size() * sizeof(double)) == 0);
            BOOST_TEST(together[l]->rotor_use_at_start().saturated == alone[l]->rotor_use_at_start().saturated);
            BOOST_TEST(together[l]->rotor_use_at_start().peak_force_n == alone[l]->rotor_use_at_start().peak_force_n);
            if (ok && round == 1) {  // the lanes hold the period's end
              for (int j = 0; j < kRigidStates; ++j)
                BOOST_TEST(std::memcmp(&rigid_state[j * kLanes + lane_of[l]], &ya[j], sizeof(double)) == 0);
              for (int i = 0; i < n; ++i) {
                BOOST_TEST(std::memcmp(&roll[i * kLanes + lane_of[l]], &ya[state::roll(i)], sizeof(double)) == 0);
                BOOST_TEST(std::memcmp(&roll_rate[i * kLanes + lane_of[l]], &ya[state::roll_rate(i)], sizeof(double)) ==
                           0);
              }
            }
            if (ok) {
              const auto is_finite = [](double v) { return std::isfinite(v); };
              const bool all =
                  std::all_of(ya.begin(), ya.end(), is_finite) && std::all_of(qa.begin(), qa.end(), is_finite);
              BOOST_TEST(finite[l] == all);
              (all ? finite_periods : overflowed)++;
            }
            ++compared;
          }
        }
      }
    }
  }
  BOOST_TEST_MESSAGE("periods compared: " << compared);
  if (compared > 0) {
    BOOST_TEST(taken > 20);
    BOOST_TEST(declined > 20);
    BOOST_TEST(finite_periods > 20);
    BOOST_TEST(overflowed > 0);
  }
}

// The batch simulator's results are the Simulator's for every configuration of rect:2x3 (more
// than the lanes, so lanes are refilled; some runs fail, some stop at the bound), bit for bit:
// outcome, reason, steps, effort, errors, saturated rotors and the effort curve. The same
// through run_stream, each configuration with its own bound, from a source that sometimes has
// none to give (a lane idles and asks again) and pauses until run_stream has returned.
BOOST_AUTO_TEST_CASE(the_batch_simulator_gives_the_simulators_results) {
  const Structure s = weak_rect_2x3();
  const auto traj = load_trajectory("lissajous:1");
  const simulation::TabulatedTrajectory reference(*traj, simulation::Options{});
  simulation::Options o;
  o.time_phases = false;
  simulation::Simulator scalar(s, reference, o);
  simulation::BatchSimulator batch(s, reference, o);
  const std::vector<Config> ks = every_config(6);
  std::map<Outcome, int> outcomes;
  auto check = [&](const simulation::Result& got, const std::vector<double>& got_curve, std::size_t i, double bound) {
    std::vector<double> curve;
    const simulation::Result want = scalar.run(ks[i], bound, nullptr, &curve);
    ++outcomes[want.outcome];
    BOOST_TEST_CONTEXT("configuration " << i << ", bound " << bound) same_result(got, want);
    BOOST_TEST((got_curve == curve));
  };
  for (const double bound : {std::numeric_limits<double>::infinity(), 2.0}) {
    std::vector<std::vector<double>> curves;
    const std::vector<simulation::Result> got = batch.run(ks, bound, &curves);
    BOOST_TEST(got.size() == ks.size());
    outcomes.clear();
    for (std::size_t i = 0; i < ks.size(); ++i) check(got[i], curves[i], i, bound);
    BOOST_TEST_MESSAGE("bound " << bound << ": " << outcomes.size() << " distinct outcomes");
    BOOST_TEST(outcomes.size() >= 2u);
  }

  auto bound_of = [](std::size_t i) {
    return i % 2 ? 0.3 : std::numeric_limits<double>::infinity();
  };  // some runs stop at 0.3 N s
  const std::size_t pause_at = 20;
  std::vector<simulation::Result> got(ks.size());
  std::vector<std::vector<double>> curves(ks.size());
  std::vector<int> done(ks.size(), 0);
  std::size_t next = 0, asked = 0, calls = 0;
  bool paused = true;
  for (; next < ks.size(); paused = false) {
    ++calls;
    batch.run_stream(
        [&](simulation::BatchSimulator::Item& item) {
          if (next == ks.size() || ++asked % 7 == 0 || (paused && next == pause_at)) return false;
          item.id = next, item.config = ks[next], item.effort_bound = bound_of(next);
          ++next;
          return true;
        },
        [&](std::uint64_t id, const simulation::Result& r, std::vector<double>& curve) {
          ++done[id];
          got[id] = r, curves[id] = std::move(curve);
        },
        true);
    if (calls == 1) BOOST_TEST(std::count(done.begin(), done.end(), 1) == static_cast<long>(pause_at));
  }
  BOOST_TEST(calls == 2u);
  BOOST_TEST(std::count(done.begin(), done.end(), 1) == static_cast<long>(ks.size()));
  outcomes.clear();
  for (std::size_t i = 0; i < ks.size(); ++i) check(got[i], curves[i], i, bound_of(i));
  BOOST_TEST(outcomes.count(Outcome::stopped_at_bound) == 1u);
  BOOST_TEST(outcomes.count(Outcome::completed) == 1u);
}

// With the dock loads measured, then limited at the median of the peaks measured (so that some
// runs fail as dock-overload and others not), the batch simulator's results are the
// Simulator's for every configuration of rect:2x3 bit for bit, the peak dock utilisation among
// them: these runs read their whole state at each update, which the lanes must write back.
BOOST_AUTO_TEST_CASE(the_batch_simulator_measures_the_dock_loads_as_the_simulator_does) {
  const Structure s = weak_rect_2x3();
  const auto traj = load_trajectory("lissajous:1");
  const simulation::TabulatedTrajectory reference(*traj, simulation::Options{});
  const std::vector<Config> ks = every_config(6);
  std::optional<double> limit;
  for (int pass = 0; pass < 2; ++pass) {
    simulation::Options o;
    o.dock_loads = true, o.dock_limit = limit;
    std::vector<simulation::Result> runs;
    BOOST_TEST_CONTEXT("pass " << pass) runs = batch_as_simulator(s, reference, o, ks);
    std::vector<double> peaks;
    int overloaded = 0;
    for (const simulation::Result& r : runs) {
      if (std::isfinite(r.peak_dock_utilisation)) peaks.push_back(r.peak_dock_utilisation);
      overloaded += r.outcome == Outcome::dock_overload;
    }
    BOOST_TEST_MESSAGE("pass " << pass << ": " << overloaded << " runs dock-overloaded");
    BOOST_TEST((pass == 0 ? overloaded == 0 : overloaded > 0));
    BOOST_TEST(peaks.size() > 10u);
    std::nth_element(peaks.begin(), peaks.begin() + peaks.size() / 2, peaks.end());
    limit = peaks[peaks.size() / 2];
  }
}

// Runs that diverge at the tracking check, each at its own step (tight thresholds), end there
// as the Simulator's do while the other lanes go on: the batch's controller kernel decides
// each lane's check as the scalar controller does.
BOOST_AUTO_TEST_CASE(the_batch_simulator_diverges_where_the_simulator_does) {
  const Structure s(load_form("rect:2x5"), ModuleParams{});
  const auto traj = load_trajectory("lissajous:1");
  const simulation::TabulatedTrajectory reference(*traj, simulation::Options{});
  const std::vector<Config> ks = spread_configs(40, 37, 11);
  for (const auto& [position_m, attitude_rad] : {std::pair{0.004, 1.0}, std::pair{1.0, 0.01}}) {
    simulation::Options o;
    o.max_position_error_m = position_m, o.max_attitude_error_rad = attitude_rad;
    std::vector<simulation::Result> runs;
    BOOST_TEST_CONTEXT("thresholds " << position_m << " m, " << attitude_rad << " rad")
    runs = batch_as_simulator(s, reference, o, ks);
    std::map<long, int> diverged_at;
    for (const simulation::Result& r : runs)
      if (r.outcome == Outcome::diverged) ++diverged_at[r.steps];
    BOOST_TEST_MESSAGE(diverged_at.size() << " distinct steps of divergence");
    BOOST_TEST(diverged_at.size() >= 3u);
  }
}

// LaneCommands against ModuleCommand::for_force, bit for bit, for forces whose set points the
// kernel leaves to std::sin and std::cos (clamped at either limit, zero forces of each sign, NaN)
// among ordinary ones, on every level, in two rounds: the lanes not set keep their commands.
BOOST_AUTO_TEST_CASE(lane_commands_are_for_forces_commands) {
  using simulation::kernels::SimdLevel;
  const ModuleParams params;
  const Structure s(load_form("rect:2x3"), params);
  const int n = s.size(), L = simulation::kernels::kLanes;
  const auto traj = load_trajectory("lissajous:1");
  const double limit = params.roll_limit_rad, nan = std::numeric_limits<double>::quiet_NaN();
  const double forces[][2] = {{0.0, 0.0},  {-0.0, 0.0}, {0.0, -0.0},   {-0.0, -0.0}, {1.0, 0.1},
                              {-1.0, 0.1}, {0.3, -0.2}, {nan, 1.0},    {0.01, 0.2},  {-0.02, 0.15},
                              {0.2, 0.2},  {-0.2, 0.2}, {1e-300, 0.0}, {0.0, 0.3},   {-0.05, -0.0}};
  const int kinds = sizeof(forces) / sizeof(forces[0]);
  std::vector<std::unique_ptr<simulation::ClosedLoopRun>> owned;
  std::vector<simulation::ClosedLoopRun*> runs;
  for (int l = 0; l < L; ++l) {
    owned.push_back(std::make_unique<simulation::ClosedLoopRun>(s, *traj, simulation::Options{}));
    runs.push_back(owned.back().get());
    runs.back()->allocation().forces.resize(2 * n);
  }
  int checked = 0;
  for (SimdLevel level : {SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512}) {
    if (!simulation::kernels::supported(level)) continue;
    simulation::LaneCommands commands(n, limit, level);
    for (int round = 0; round < 2; ++round) {
      std::vector<int> lanes;
      for (int l = round; l < L; l += 1 + round) {
        lanes.push_back(l);
        for (int i = 0; i < n; ++i)
          for (int c = 0; c < 2; ++c)
            runs[l]->allocation().forces[2 * i + c] = forces[(l * n + i + 5 * round) % kinds][c];
      }
      commands.set(runs.data(), lanes, nullptr);
      for (int l = 0; l < L; ++l) {
        std::vector<ModuleCommand> got(n);
        commands.write_back(l, got);
        for (int i = 0; i < n; ++i) {
          const auto& f = runs[l]->allocation().forces;
          const ModuleCommand want = ModuleCommand::for_force(f[2 * i], f[2 * i + 1], limit);
          const double g[5] = {got[i].fy(), got[i].fz(), got[i].roll(), got[i].sin_roll(), got[i].cos_roll()};
          const double w[5] = {want.fy(), want.fz(), want.roll(), want.sin_roll(), want.cos_roll()};
          BOOST_TEST(std::memcmp(g, w, sizeof g) == 0,
                     to_string(level) << " round " << round << " lane " << l << " module " << i << " roll " << w[2]);
          ++checked;
        }
      }
    }
  }
  BOOST_TEST(checked >= 2 * L * n);
}

// AttitudeBound against the acos it stands in for: along walks of cosines across the threshold's
// cosine and the running maximum's, one ulp at a time at the edges, beyond ±1 and NaN, a cosine
// it calls certain passes the check and leaves the maximum's bits as they were.
BOOST_AUTO_TEST_CASE(the_attitude_bound_skips_only_acos_that_change_nothing) {
  std::mt19937 rng(25);
  long skipped = 0, taken = 0, near_edge = 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double threshold : {0.01, 0.3, 1.0, 2.5, M_PI, 4.0, 1e-12, std::numeric_limits<double>::infinity(),
                                 std::acos(0.999), std::acos(-0.25)}) {
    const simulation::AttitudeBound bound_of(threshold);
    for (int walk = 0; walk < 40; ++walk) {
      simulation::AttitudeBound bound = bound_of;
      bound.start();
      double maximum = 0, at_maximum = 1;
      const double centre = walk % 2 ? std::cos(std::min(threshold, M_PI)) : 1.0 - 1e-3 * (walk % 5);
      std::uniform_real_distribution<double> step(-3e-9, 3e-9), jump(-0.02, 0.02);
      double c = centre;
      for (int k = 0; k < 400; ++k) {
        if (k % 97 == 0) c = centre + jump(rng);
        else if (k % 13 == 0) c = std::nextafter(at_maximum + simulation::AttitudeBound::kMargin, k % 2 ? 2.0 : -2.0);
        else if (k % 11 == 0) c = std::nextafter(std::cos(std::min(threshold, M_PI)), k % 2 ? 2.0 : -2.0);
        else if (k % 31 == 0) c = k % 2 ? 1.0 + 1e-15 : -1.0 - 1e-15;
        else if (k == 399) c = nan;
        else c += step(rng);
        const double attitude = std::acos(std::clamp(c, -1.0, 1.0));
        const double raised = std::max(maximum, attitude);
        if (std::abs(c - at_maximum) < 2 * simulation::AttitudeBound::kMargin) ++near_edge;
        if (bound.certain(c)) {
          ++skipped;
          BOOST_TEST(attitude <= threshold, "cosine " << c << " threshold " << threshold);
          BOOST_TEST(std::memcmp(&raised, &maximum, sizeof(double)) == 0, "cosine " << c << " raised the maximum");
        } else {
          ++taken;
          if (attitude >= maximum) bound.maximum_at(c), at_maximum = c;
        }
        maximum = raised;
      }
    }
  }
  BOOST_TEST_MESSAGE("skipped " << skipped << ", taken " << taken << ", near the maximum's edge " << near_edge);
  BOOST_TEST(skipped > 10000);
  BOOST_TEST(taken > 10000);
  BOOST_TEST(near_edge > 1000);
  BOOST_TEST(!simulation::AttitudeBound(nan).certain(1.0));  // a NaN threshold fails every check
  BOOST_TEST(!simulation::AttitudeBound(1.0).certain(nan));
}

// At the edge of the check: thresholds of exactly a run's maximal attitude error (the run
// passes at its worst step) and the next double below (it diverges there), batched and scalar.
BOOST_AUTO_TEST_CASE(the_batch_simulator_checks_the_attitude_at_its_edge_as_the_simulator_does) {
  const Structure s(load_form("rect:2x5"), ModuleParams{});
  const auto traj = load_trajectory("lissajous:1");
  const simulation::TabulatedTrajectory reference(*traj, simulation::Options{});
  const std::vector<Config> ks = spread_configs(24, 41, 7);
  simulation::Options o;
  o.time_phases = false;
  const simulation::Result free_run = simulation::Simulator(s, reference, o).run(ks[3]);
  BOOST_REQUIRE(free_run.outcome == Outcome::completed);
  std::map<Outcome, int> outcomes;
  for (const double threshold :
       {free_run.max_attitude_error_rad, std::nextafter(free_run.max_attitude_error_rad, 0.0)}) {
    o.max_attitude_error_rad = threshold;
    simulation::Simulator scalar(s, reference, o);
    const std::vector<simulation::Result> got = simulation::BatchSimulator(s, reference, o).run(ks);
    for (std::size_t i = 0; i < ks.size(); ++i) {
      const simulation::Result want = scalar.run(ks[i]);
      ++outcomes[want.outcome];
      if (i == 3)
        BOOST_TEST(
            (want.outcome == (threshold == free_run.max_attitude_error_rad ? Outcome::completed : Outcome::diverged)));
      BOOST_TEST_CONTEXT("configuration " << i << ", threshold " << threshold) same_result(got[i], want);
    }
  }
  BOOST_TEST(outcomes.size() >= 2u);
}

BOOST_AUTO_TEST_CASE(simd_levels_parse_and_refuse_what_the_cpu_cannot_run) {
  using namespace simulation::kernels;
  for (SimdLevel l : {SimdLevel::scalar, SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512})
    BOOST_TEST((parse_simd_level(to_string(l)) == l));
  BOOST_CHECK_THROW(parse_simd_level("sse9"), std::invalid_argument);
  // The best level is the widest wide level this CPU runs; without AVX2 the scalar sweeps
  // (the portable kernel measured slower).
  SimdLevel widest = SimdLevel::scalar;
  for (SimdLevel l : {SimdLevel::avx2, SimdLevel::avx512})
    if (supported(l)) widest = l;
  BOOST_TEST((best_simd_level() == widest));
  const Structure s(load_form("rect:2x3"), ModuleParams{});
  const Plant plant(s, Config(6, 0), RollGains{});
  for (SimdLevel l : {SimdLevel::avx2, SimdLevel::avx512})
    if (!supported(l)) BOOST_CHECK_THROW(simulation::SplitStepper(plant, 2, l), std::invalid_argument);
}
