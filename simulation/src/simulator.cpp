#include "modopt/simulation/simulator.hpp"

#include "control_grid.hpp"
#include "dock_meter.hpp"
#include "modopt/simulation/plant_ode.hpp"
#include "split_stepper.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace modopt::simulation {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The rotor margins of one control update.
void count_rotor_use(Result& r, const RotorUse& use, double force_max) {
  r.saturated_rotor_updates += use.saturated;
  r.peak_rotor_use = std::max(r.peak_rotor_use, use.peak_force_n / force_max);
}

}  // namespace

void Options::validate() const { check_ranges(*this); }

// The layout of results files written before the field lists; the values come from them.
std::string Options::describe() const {
  return "rate_hz=" + full_precision(control_rate_hz) + " gains=" + values_tuple(gains) +
         " roll_gains=" + values_tuple(roll_gains) + " allocator=" + allocation::to_string(allocator) + " [" +
         allocation.describe() + "] integrator=[" + integrator.describe() + "] divergence=(" +
         full_precision(max_position_error_m) + " m," + full_precision(max_attitude_error_rad) + " rad)" +
         // Only when dock loads are computed, so that the stamps of every other run stay as they were.
         (measures_docks() ? " docks=(loads=" + fields_detail::value_text(dock_loads) + " limit=" +
                                 fields_detail::value_text(dock_limit) + " " +
                                 values_tuple(docks) + ")"
                           : "");
}

long control_steps_for(double duration_s, double rate_hz) {
  const double steps = std::ceil(duration_s * rate_hz - 1e-9);
  if (!(steps <= static_cast<double>(kMaxControlSteps)))
    throw std::invalid_argument("a " + format_number(duration_s) + " s trajectory at " + format_number(rate_hz) +
                                " Hz needs " + format_number(steps) + " control steps (limit " +
                                std::to_string(kMaxControlSteps) + ")");
  return std::max(1L, static_cast<long>(steps));
}

namespace {
// The split scheme's integrator, kept by type so that the saturated rotors at each update come
// from its first node sweep; any other scheme through make_plant_integrator.
std::unique_ptr<integrators::Integrator> make_integrator(PlantOde& ode, const IntegratorOptions& o, SplitIntegrator*& split) {
  split = nullptr;
  if (o.scheme != Scheme::split) return make_plant_integrator(ode, o);
  o.validate();
  auto made = std::make_unique<SplitIntegrator>(ode, o.full_rhs(), o.split_substeps);
  split = made.get();
  return made;
}
}  // namespace

class Simulator::Workspace {
 public:
  Workspace(const Structure& s, const Trajectory& traj, const Options& o)
      : plant(s, Config(s.size(), 0), o.roll_gains, traj),
        ode(plant),
        allocator(allocation::make_allocator(o.allocator, allocation::ForceLimits::from(s.params()), o.allocation)),
        integrator(make_integrator(ode, o.integrator, split)),
        y(plant.state_size()),
        q(Plant::quadrature_size()) {
    if (o.measures_docks()) docks = std::make_unique<DockMeter>(s, o.docks);
  }
  Plant plant;
  PlantOde ode;
  std::unique_ptr<allocation::Allocator> allocator;
  SplitIntegrator* split = nullptr;  // set before `integrator`, which owns it, when the scheme is split
  std::unique_ptr<integrators::Integrator> integrator;
  std::vector<double> y, q;
  Matrix6X a;
  allocation::Result alloc;
  std::unique_ptr<DockMeter> docks;  // when Options::measures_docks
  long control_steps_total = 0;
};

Simulator::Simulator(const Structure& s, const Trajectory& trajectory, const Options& options)
    : s_(s), trajectory_(trajectory), options_(options) {
  options_.validate();
  control_steps_for(trajectory.duration_s(), options_.control_rate_hz);
  ws_ = std::make_unique<Workspace>(s, trajectory, options_);
}

Simulator::~Simulator() = default;

long Simulator::control_steps_total() const { return ws_->control_steps_total; }

Result Simulator::run(const Config& k, double effort_bound, Observer* observer, std::vector<double>* effort_curve) {
  const auto start = Clock::now();
  Workspace& w = *ws_;
  const int n = s_.size();
  w.plant.set_config(k);
  fill_allocation_matrix(s_, k, w.a);
  w.allocator->set_matrix(w.a);
  const integrators::Stats stats_before = w.integrator->stats();

  const double tf = trajectory_.duration_s(), dt = 1.0 / options_.control_rate_hz;
  const long steps = control_steps_for(tf, options_.control_rate_hz);
  const TrajectoryPoint ref0 = trajectory_.sample(0.0);
  set_rigid_state({ref0.position, ref0.velocity, ref0.attitude, ref0.angular_velocity}, w.y.data());
  for (int i = 0; i < n; ++i) w.y[state::roll(i)] = w.y[state::roll_rate(i)] = 0.0;
  std::fill(w.q.begin(), w.q.end(), 0.0);
  if (effort_curve) effort_curve->clear(), effort_curve->reserve(steps);

  Result r;
  bool measured = false;  // the margins stay NaN until an update has allocated forces
  const double force_max = s_.params().rotor_force_max_n;
  Sample sample;
  double t = 0;
  auto finish = [&](Outcome o, std::string reason) {
    r.finish(o, w.q[0]);
    if (!measured) r.peak_rotor_use = r.peak_roll_rad = r.peak_dock_utilisation = std::numeric_limits<double>::quiet_NaN();
    r.reason = std::move(reason);
    r.time_reached_s = t;
    r.rms_position_error_m = t > 0 ? std::sqrt(w.q[1] / t) : 0.0;
    r.integrator_stats = w.integrator->stats().since(stats_before);
    r.wall_time_s = seconds_since(start);
    w.control_steps_total += r.steps;
    return r;
  };
  auto check_tracking = [&](const RigidBodyState& x, const TrajectoryPoint& ref) -> bool {
    const TrackingError e = tracking_error(x, ref);
    r.max_position_error_m = std::max(r.max_position_error_m, e.position_m);
    r.max_attitude_error_rad = std::max(r.max_attitude_error_rad, e.attitude_rad);
    sample.attitude_error_rad = e.attitude_rad;
    return e.position_m <= options_.max_position_error_m && e.attitude_rad <= options_.max_attitude_error_rad;
  };

  const bool timed = options_.time_phases;
  for (long j = 0; j < steps; ++j) {
    t = control_time(j, dt);
    const double t_next = period_end(j, dt, tf);
    const RigidBodyState x = rigid_state(w.y.data());
    const TrajectoryPoint ref = trajectory_.sample(t);
    if (!check_tracking(x, ref))
      return finish(Outcome::diverged, "tracking error beyond the divergence thresholds at t = " + std::to_string(t) + " s");
    const Vector6 wrench = desired_wrench(s_, options_.gains, x, ref);
    const auto alloc_start = timed ? Clock::now() : Clock::time_point();
    w.allocator->solve(wrench, w.alloc);
    if (timed) r.allocation_time_s += seconds_since(alloc_start);
    if (w.alloc.status != Outcome::completed)
      return finish(w.alloc.status, "allocation " + std::string(to_string(w.alloc.status)) + " at t = " +
                                        std::to_string(t) + " s: " + w.alloc.message);
    for (int i = 0; i < n; ++i) {
      ModuleCommand& c = w.plant.commands()[i];
      c = ModuleCommand::for_force(w.alloc.forces[2 * i], w.alloc.forces[2 * i + 1], s_.params().roll_limit_rad);
      if (j == 0) w.y[state::roll(i)] = c.roll();  // start trimmed: the roll loop is already settled
    }
    if (!measured) {
      measured = true;
      r.peak_rotor_use = r.peak_roll_rad = 0;
      if (w.docks) r.peak_dock_utilisation = 0;
    }
    for (int i = 0; i < n; ++i) r.peak_roll_rad = std::max(r.peak_roll_rad, std::abs(w.y[state::roll(i)]));
    if (!w.split) count_rotor_use(r, w.plant.rotor_use(w.y.data()), force_max);
    if (observer || w.docks) {
      sample.thrust.resize(n);
      sample.roll.resize(n);
      for (int i = 0; i < n; ++i) {
        const ModuleCommand& c = w.plant.commands()[i];
        sample.roll[i] = w.y[state::roll(i)];
        sample.thrust[i] = thrust_along_roll(c.fy(), c.fz(), sample.roll[i]);
      }
    }
    if (observer) {
      sample.t = t;
      sample.reference = ref;
      sample.state = x;
      sample.wrench = wrench;
      sample.effort = w.q[0];
      sample.roll_rate.resize(n);
      sample.roll_setpoint.resize(n);
      for (int i = 0; i < n; ++i)
        sample.roll_rate[i] = w.y[state::roll_rate(i)], sample.roll_setpoint[i] = w.plant.commands()[i].roll();
      observer->on_sample(sample);
    }
    if (w.docks) {
      const DockMeter::Worst worst = w.docks->measure(k, sample.thrust, sample.roll, x.angular_velocity);
      r.peak_dock_utilisation = std::max(r.peak_dock_utilisation, worst.utilisation);
      if (options_.dock_limit && worst.utilisation > *options_.dock_limit) {
        // The split scheme counts an update's rotors while it advances, which this one will not.
        if (w.split) count_rotor_use(r, w.plant.rotor_use(w.y.data()), force_max);
        return finish(Outcome::dock_overload, w.docks->name(worst.dock) + " at utilisation " +
                                                  format_number(worst.utilisation) + " (limit " +
                                                  format_number(*options_.dock_limit) + ") at t = " + std::to_string(t) +
                                                  " s");
      }
    }
    const auto int_start = timed ? Clock::now() : Clock::time_point();
    w.integrator->reset(t, w.y.data(), w.q.data());
    const modopt::Outcome advanced = w.integrator->advance(t_next, w.y.data(), w.q.data());
    if (timed) r.integration_time_s += seconds_since(int_start);
    // The split scheme's first node sweep is at this update's state: it counts the saturated rotors.
    if (w.split) count_rotor_use(r, w.split->rotor_use_at_start(), force_max);
    if (advanced != Outcome::completed) return finish(Outcome::integrator_failure, w.integrator->message());
    ++r.steps;
    t = t_next;
    if (effort_curve) effort_curve->push_back(w.q[0]);
    if (w.q[0] > effort_bound) return finish(Outcome::stopped_at_bound, "effort exceeded the bound");
  }
  if (!check_tracking(rigid_state(w.y.data()), trajectory_.sample(tf)))
    return finish(Outcome::diverged, "tracking error beyond the divergence thresholds at the end");
  return finish(Outcome::completed, "");
}

}  // namespace modopt::simulation
