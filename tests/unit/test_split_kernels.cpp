#define BOOST_TEST_MODULE split_kernels
#include <boost/test/unit_test.hpp>

// The split scheme's lane kernels (simulation/src/kernels/: the node sweep and the rigid body's
// period) on every level this CPU runs, against the scalar stepper (SimdLevel::scalar, the
// reference), at the edges the random commands of test_simulation_internals rarely reach: roll
// errors and rates that are NaN or infinite, roll errors on either side of the series' range
// (0.25 rad), rotors far outside [0, f_max], zero and NaN attitudes, and odd module counts.
// A period's state, quadratures, verdict and rotor use at its start must be the scalar
// stepper's bit for bit, one stepper at a time (the nodes as lanes) and advanced together
// (configurations as lanes).
#include "held_commands.hpp"
#include "modopt/plant.hpp"
#include "same_bits.hpp"
#include "split_stepper.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

using namespace modopt;
using modopt::test::same_bits;
using simulation::kernels::kLanes;
using simulation::kernels::SimdLevel;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kEdgeCases = 9;

std::vector<SimdLevel> levels_here() {
  std::vector<SimdLevel> levels;
  for (SimdLevel l : {SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512})
    if (simulation::kernels::supported(l)) levels.push_back(l);
  return levels;
}

// Commands and a start state for edge case `edge` (0 .. kEdgeCases - 1): mild commands whose
// period the split scheme takes, then one module (or the attitude) pushed to an edge.
std::vector<double> edge_state(Plant& plant, int edge, std::mt19937& rng, double roll_limit) {
  std::uniform_real_distribution<double> unit(-1, 1), light(0.2, 0.3);
  std::vector<double> y(plant.state_size());
  for (double& v : y) v = 0.1 * unit(rng);
  const int n = plant.modules(), odd = static_cast<int>(rng() % n);
  for (int i = 0; i < n; ++i) {
    plant.commands()[i] = ModuleCommand::for_force(0.01 * unit(rng), light(rng), roll_limit);
    y[state::roll(i)] = plant.commands()[i].roll() + 0.005 * unit(rng);
    y[state::roll_rate(i)] = 0.01 * unit(rng);
  }
  const double set_point = plant.commands()[odd].roll();
  switch (edge) {
    case 0: break;                                          // every node within range: taken
    case 1: y[state::roll(odd)] = kNaN; break;              // a NaN roll error
    case 2: y[state::roll_rate(odd)] = kInf; break;         // an infinite rate: e and the spread not finite
    case 3: y[state::roll(odd)] = set_point + 0.25; break;  // at the series' range, rate 0.01: beyond it later
    case 4: y[state::roll(odd)] = set_point + std::nextafter(0.25, 1.0), y[state::roll_rate(odd)] = 0; break;
    case 5: plant.commands()[odd] = ModuleCommand::for_force(0, 40, roll_limit); break;  // rotors far above f_max
    case 6:
      for (int j = 6; j < 10; ++j) y[j] = 0;
      break;                     // a zero attitude: left unnormalised
    case 7: y[7] = kNaN; break;  // a NaN attitude
    case 8:                      // an infinite thrust and rate: no rotor force finite
      plant.commands()[odd] = ModuleCommand::for_force(0, kInf, roll_limit), y[state::roll_rate(odd)] = kInf;
      break;
  }
  return y;
}

}  // namespace

BOOST_AUTO_TEST_CASE(each_levels_node_sweeps_and_rigid_period_are_the_scalar_steppers_at_the_edges) {
  const std::vector<SimdLevel> levels = levels_here();
  BOOST_TEST_MESSAGE("levels run here: " << levels.size() << " of 3");
  const auto traj = load_trajectory("lissajous:1");
  std::mt19937 rng(2510);
  int taken = 0, declined = 0;
  for (const char* spec : {"line:1", "line:7", "rect:2x5", "rect:4x5"}) {
    const Structure s(load_form(spec), ModuleParams{});
    Config k(s.size());
    for (auto& b : k) b = rng() & 1U;
    Plant plant(s, k, RollGains{}, *traj);
    for (int substeps = 1; substeps <= 3; ++substeps) {
      simulation::SplitStepper reference(plant, substeps, SimdLevel::scalar);
      std::vector<std::unique_ptr<simulation::SplitStepper>> lanes;
      for (SimdLevel l : levels) lanes.push_back(std::make_unique<simulation::SplitStepper>(plant, substeps, l));
      for (int trial = 0; trial < 3 * kEdgeCases; ++trial) {
        const std::vector<double> y0 = edge_state(plant, trial % kEdgeCases, rng, s.params().roll_limit_rad);
        std::vector<double> y = y0, q = {0.5, 0.25};
        const std::vector<double> q0 = q;
        const bool ok = reference.advance(0.01, 0.005, y.data(), q.data());
        (ok ? taken : declined)++;
        for (std::size_t b = 0; b < lanes.size(); ++b) {
          std::vector<double> yb = y0, qb = q0;
          BOOST_TEST(lanes[b]->advance(0.01, 0.005, yb.data(), qb.data()) == ok);
          BOOST_TEST(same_bits(yb, y),
                     spec << " substeps " << substeps << " " << to_string(levels[b]) << " edge " << trial % kEdgeCases);
          BOOST_TEST(same_bits(qb, q));
          BOOST_TEST(lanes[b]->rotor_use_at_start().saturated == reference.rotor_use_at_start().saturated);
          BOOST_TEST(
              same_bits(lanes[b]->rotor_use_at_start().peak_force_n, reference.rotor_use_at_start().peak_force_n));
        }
      }
    }
  }
  BOOST_TEST(taken > 20);
  BOOST_TEST(declined > 20);
}

BOOST_AUTO_TEST_CASE(lanes_advanced_together_at_the_edges_are_each_scalar_stepper_alone) {
  const auto traj = load_trajectory("lissajous:1");
  std::mt19937 rng(2511);
  int compared = 0, taken = 0;
  for (SimdLevel level : levels_here())
    for (const char* spec : {"line:7", "rect:4x5"}) {
      const Structure s(load_form(spec), ModuleParams{});
      for (int substeps = 1; substeps <= 2; ++substeps) {
        // Every lane an edge case of its own, each of them in every lane over kLanes rounds.
        for (int round = 0; round < kLanes; ++round) {
          std::vector<std::unique_ptr<Plant>> plants;
          std::vector<std::unique_ptr<simulation::SplitStepper>> alone, together;
          std::vector<std::vector<double>> y0, y(kLanes), q(kLanes);
          std::vector<simulation::SplitStepper*> lanes;
          std::vector<double*> ys, qs;
          for (int l = 0; l < kLanes; ++l) {
            Config k(s.size());
            for (auto& b : k) b = rng() & 1U;
            plants.push_back(std::make_unique<Plant>(s, k, RollGains{}, *traj));
            y0.push_back(edge_state(*plants.back(), (l + round) % kEdgeCases, rng, s.params().roll_limit_rad));
            alone.push_back(std::make_unique<simulation::SplitStepper>(*plants.back(), substeps, SimdLevel::scalar));
            together.push_back(std::make_unique<simulation::SplitStepper>(*plants.back(), substeps, level));
            together.back()->begin(0.01, 0.005, y0.back().data(), nullptr, true);
            lanes.push_back(together.back().get());
            y[l] = y0[l], q[l] = {0.5, 0.25};
            ys.push_back(y[l].data()), qs.push_back(q[l].data());
          }
          // The commands in lane layout, as the batch holds them: stepper l in lane l.
          test::HeldCommands held(s.size());
          std::vector<int> lane_of(kLanes);
          for (int l = 0; l < kLanes; ++l) lane_of[l] = l, held.hold(l, plants[l]->commands());
          bool taken_together[kLanes], finite[kLanes];
          simulation::SplitStepper::advance_together(lanes.data(), lane_of.data(), kLanes, held.arrays(), ys.data(),
                                                     qs.data(), taken_together, finite);
          for (int l = 0; l < kLanes; ++l) {
            std::vector<double> ya = y0[l], qa = {0.5, 0.25};
            const bool ok = alone[l]->advance(0.01, 0.005, ya.data(), qa.data());
            taken += ok;
            BOOST_TEST(taken_together[l] == ok);
            BOOST_TEST(same_bits(y[l], ya),
                       to_string(level) << " " << spec << " lane " << l << " edge " << (l + round) % kEdgeCases);
            BOOST_TEST(same_bits(q[l], qa));
            BOOST_TEST(together[l]->rotor_use_at_start().saturated == alone[l]->rotor_use_at_start().saturated);
            BOOST_TEST(
                same_bits(together[l]->rotor_use_at_start().peak_force_n, alone[l]->rotor_use_at_start().peak_force_n));
            ++compared;
          }
        }
      }
    }
  BOOST_TEST_MESSAGE("lanes compared: " << compared << ", taken " << taken);
  if (compared > 0) BOOST_TEST(taken > compared / 4);
}
