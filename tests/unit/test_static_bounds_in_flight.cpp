#define BOOST_TEST_MODULE static_bounds_in_flight
#include <boost/test/unit_test.hpp>

#include "modopt/sampled_trajectory.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/static_feasibility.hpp"
#include "test_support.hpp"

#include <cmath>
#include <sstream>

using namespace modopt;

// The static bounds (docs/static_feasibility.md) against the scalar Simulator, the reference, over
// small forms flown exhaustively, three roll limits and tasks on both sides of the roll and thrust
// bounds: a task clearly beyond configuration k's bounds fails in flight for k, one clearly beyond
// the best configuration's fails for every configuration, and the flights that complete meet them
// all but for a few within a small excess (below).
namespace {

// Constant acceleration `a` from rest, sampled every 0.01 s as a CSV task is.
std::unique_ptr<Trajectory> constant_acceleration(const Eigen::Vector3d& a, double seconds) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "t,x,y,z,vx,vy,vz,ax,ay,az\n";
  const long samples = std::lround(seconds * 100);
  for (long j = 0; j <= samples; ++j) {
    const double t = j / 100.0;
    const Eigen::Vector3d p = 0.5 * a * t * t, v = a * t;
    csv << t << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << v.x() << ',' << v.y() << ',' << v.z() << ','
        << a.x() << ',' << a.y() << ',' << a.z() << '\n';
  }
  return sampled_trajectory_from_csv(csv.str(), "constant acceleration");
}

std::vector<Config> every_configuration(int n) {
  std::vector<Config> out;
  for (int bits = 0; bits < (1 << n); ++bits) {
    Config k(n);
    for (int i = 0; i < n; ++i) k[i] = (bits >> (n - 1 - i)) & 1;
    out.push_back(k);
  }
  return out;
}

// A run may complete past a bound by lagging the reference within the divergence thresholds
// (1 m, 1 rad) when the excess is small: at 1.05 times the roll limit's 1.99 m/s^2 along the
// diagonal (roll 0.2 rad), three configurations of rect:2x3 complete 2 s, 0.1 m/s^2 behind. So
// the claim is checked for demands at least 10% beyond the bound, and the closer ones counted.
bool clearly_beyond(const std::vector<StaticShortfall>& reasons) {
  return !reasons.empty() && reasons.front().asked >= 1.1 * reasons.front().available;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_task_beyond_a_bound_fails_in_flight_and_a_completed_flight_meets_every_bound) {
  int refused = 0, refused_by_the_plant_only = 0, completed = 0, completed_close_beyond = 0;
  for (const std::string form : {"corner:3", "rect:2x2", "rect:2x3"}) {
    for (const double roll : {0.2, M_PI / 4, 1.5}) {
      ModuleParams p;
      p.roll_limit_rad = roll;
      const Structure s(load_form(form), p);
      const double g = p.gravity_m_s2, thrust = 4 * p.rotor_force_max_n / p.mass_kg;
      // The best configuration's lateral bound in level flight: the roll limit or the thrust.
      const double level = std::min(g * std::tan(roll), std::sqrt(thrust * thrust - g * g));
      for (const double share : {0.8, 0.95, 1.05, 1.2, 1.5}) {
        const double a = share * level;
        for (const Eigen::Vector3d& acc : {Eigen::Vector3d(a, 0, 0), Eigen::Vector3d(0, a, 0),
                                           Eigen::Vector3d(a / 2, a / 2, 0), Eigen::Vector3d(a / 2, 0, 1.0)}) {
          const auto task = constant_acceleration(acc, 2.0);
          const simulation::Options options;
          const auto demand = feed_forward_wrenches(s, options.gains, *task, 1.0 / options.control_rate_hz);
          const auto best = static_shortfalls(s, demand, DemandKind::trajectory);
          const bool box_refuses =
              !static_shortfalls(s, demand, DemandKind::trajectory, nullptr, Bounds::allocation_box).empty();
          refused += !best.empty(), refused_by_the_plant_only += !best.empty() && !box_refuses;
          simulation::Simulator sim(s, *task, options);
          for (const Config& k : every_configuration(s.size())) {
            const auto own = static_shortfalls(s, demand, DemandKind::trajectory, &k);
            const simulation::Result r = sim.run(k);
            const std::string what = form + " roll " + std::to_string(roll) + " a (" + std::to_string(acc.x()) + ", " +
                                     std::to_string(acc.y()) + ", " + std::to_string(acc.z()) + ") " + to_string(k);
            if (clearly_beyond(best)) BOOST_TEST(!r.completed(), what + ": " + best.front().message);
            if (clearly_beyond(own)) BOOST_TEST(!r.completed(), what + ": " + own.front().message);
            if (!r.completed()) continue;
            ++completed;
            completed_close_beyond += !own.empty();
          }
        }
      }
    }
  }
  BOOST_TEST_MESSAGE(completed << " flights completed, " << completed_close_beyond
                               << " of them less than 10% beyond a bound of their configuration");
  // The cases reach both sides, and the new bounds refuse tasks that the box alone lets through.
  BOOST_TEST(completed > 0);
  BOOST_TEST(completed_close_beyond < completed / 10);
  BOOST_TEST(refused_by_the_plant_only > 0);
  BOOST_TEST(refused > refused_by_the_plant_only);
}
