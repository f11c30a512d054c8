#include "closed_loop_run.hpp"

#include "control_grid.hpp"
#include "modopt/numbers_apart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace modopt::simulation {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The split scheme's integrator, kept by type so that the saturated rotors at each update come
// from its first node sweep; any other scheme through make_plant_integrator.
std::unique_ptr<integrators::Integrator> make_integrator(PlantOde& ode, const IntegratorOptions& o,
                                                         SplitIntegrator*& split) {
  split = nullptr;
  if (o.scheme != Scheme::split) return make_plant_integrator(ode, o);
  o.validate();
  auto made = std::make_unique<SplitIntegrator>(ode, o.full_rhs(ode.plant().roll_gains()), o.split_substeps);
  split = made.get();
  return made;
}

}  // namespace

ClosedLoopRun::ClosedLoopRun(const Structure& s, const Trajectory& trajectory, const Options& options)
    : s_(s), trajectory_(trajectory), table_(dynamic_cast<const TabulatedTrajectory*>(&trajectory)), options_(options),
      plant_(s, Config(s.size(), 0), options.roll_gains, trajectory), ode_(plant_),
      allocator_(allocation::make_allocator(options.allocator, allocation::ForceLimits::from(s.params()),
                                            options.allocation, allocation::DockModel{&s, s.params().dock})),
      integrator_(make_integrator(ode_, options.integrator, split_)), y_(plant_.state_size()),
      q_(Plant::quadrature_size()), attitude_bound_(options.max_attitude_error_rad) {
  if (options.measures_docks()) docks_ = std::make_unique<DockMeter>(s, s.params().dock);
}

void ClosedLoopRun::start(const Config& k, double effort_bound, Observer* observer, std::vector<double>* effort_curve) {
  start_ = Clock::now();
  const int n = s_.size();
  plant_.set_config(k);
  if (split_) split_->stepper().configuration_changed();
  k_ = k;
  fill_allocation_matrix(s_, k, a_);
  allocator_->set_matrix(a_);
  stats_before_ = integrator_->stats();
  bound_ = effort_bound, observer_ = observer, curve_ = effort_curve;
  tf_ = trajectory_.duration_s(), dt_ = 1.0 / options_.control_rate_hz;
  steps_ = control_steps_for(tf_, options_.control_rate_hz);
  const TrajectoryPoint ref0 = trajectory_.sample(0.0);
  set_rigid_state({ref0.position, ref0.velocity, ref0.attitude, ref0.angular_velocity}, y_.data());
  for (int i = 0; i < n; ++i) y_[state::roll(i)] = y_[state::roll_rate(i)] = 0.0;
  std::fill(q_.begin(), q_.end(), 0.0);
  if (curve_) curve_->clear(), curve_->reserve(steps_);
  r_ = Result();
  attitude_bound_.start();
  t_ = 0, j_ = 0;
  finished_ = false;
  measured_ = false;
  rolls_in_lanes_ = false;
}

void ClosedLoopRun::finish(Outcome o, std::string reason) {
  r_.finish(o, q_[0]);
  if (!measured_)
    r_.peak_rotor_use = r_.peak_roll_rad = r_.peak_dock_utilisation = std::numeric_limits<double>::quiet_NaN();
  r_.reason = std::move(reason);
  r_.time_reached_s = t_;
  // The quadrature takes ‖p − p*‖² at RK4 stages, predictions off the flown path by about
  // |a| h²/8, so it overstates a mean square below (|a| h²)²; an RMS is never above the maximum.
  r_.rms_position_error_m = t_ > 0 ? std::min(std::sqrt(q_[1] / t_), r_.max_position_error_m) : 0.0;
  r_.integrator_stats = integrator_->stats().since(stats_before_);
  r_.wall_time_s = seconds_since(start_);
  control_steps_total_ += r_.steps;
  finished_ = true;
}

bool ClosedLoopRun::check_tracking(const TrackingError& e) {
  r_.max_position_error_m = std::max(r_.max_position_error_m, e.position_m);
  r_.max_attitude_error_rad = std::max(r_.max_attitude_error_rad, e.attitude_rad);
  sample_.attitude_error_rad = e.attitude_rad;
  return e.position_m <= options_.max_position_error_m && e.attitude_rad <= options_.max_attitude_error_rad;
}

void ClosedLoopRun::count_rotor_use(const RotorUse& use) {
  r_.saturated_rotor_updates += use.saturated;
  r_.peak_rotor_use = std::max(r_.peak_rotor_use, use.peak_force_n / s_.params().rotor_force_max_n);
}

bool ClosedLoopRun::update() {
  if (!update_to_allocation()) return false;
  allocate();
  return update_from_allocation();
}

bool ClosedLoopRun::update_to_allocation() {
  if (!begin_update()) return false;
  x_ = rigid_state(y_.data());
  if (!check_tracking(tracking_error(x_, *ref_))) return diverged();
  wrench_ = desired_wrench(s_, options_.gains, x_, *ref_);
  allocator_->set_angular_velocity(x_.angular_velocity);  // dock limits: the centripetal loads
  return true;
}

bool ClosedLoopRun::begin_update() {
  if (j_ == steps_) {
    if (!check_tracking(tracking_error(rigid_state(y_.data()), trajectory_.sample(tf_))))
      finish(Outcome::diverged, "tracking error beyond the divergence thresholds at the end");
    else finish(Outcome::completed, "");
    return false;
  }
  t_ = control_time(j_, dt_);
  t_next_ = period_end(j_, dt_, tf_);
  ref_ = table_ ? table_->sample_at(j_, options_) : nullptr;
  if (!ref_) sampled_ = trajectory_.sample(t_), ref_ = &sampled_;
  return true;
}

bool ClosedLoopRun::update_to_allocation(double position_error, double attitude_cosine, const Vector6& wrench) {
  if (!observer_ && attitude_bound_.certain(attitude_cosine)) {  // the acos would pass and raise no maximum
    r_.max_position_error_m = std::max(r_.max_position_error_m, position_error);
    if (!(position_error <= options_.max_position_error_m)) return diverged();
  } else {
    const double attitude = std::acos(std::clamp(attitude_cosine, -1.0, 1.0));
    if (attitude >= r_.max_attitude_error_rad) attitude_bound_.maximum_at(attitude_cosine);
    if (!check_tracking({position_error, attitude})) return diverged();
  }
  // The state as rigid_state gives it, where update_from_commands reads more than Ω.
  if (observer_ || docks_) x_ = rigid_state(y_.data());
  else x_.angular_velocity = Eigen::Map<const Eigen::Vector3d>(y_.data() + state::kAngularVelocity);
  wrench_ = wrench;
  allocator_->set_angular_velocity(x_.angular_velocity);
  return true;
}

bool ClosedLoopRun::diverged() {
  finish(Outcome::diverged, "tracking error beyond the divergence thresholds at t = " + std::to_string(t_) + " s");
  return false;
}

void ClosedLoopRun::allocate() {
  const bool timed = options_.time_phases;
  const auto alloc_start = timed ? Clock::now() : Clock::time_point();
  allocator_->solve_forces(wrench_, alloc_);  // the loop reads no objective or residual
  if (timed) r_.allocation_time_s += seconds_since(alloc_start);
}

bool ClosedLoopRun::update_from_allocation() {
  if (alloc_.status != Outcome::completed) {
    finish(alloc_.status, "allocation " + std::string(to_string(alloc_.status)) + " at t = " + std::to_string(t_) +
                              " s: " + alloc_.message);
    return false;
  }
  for (int i = 0; i < s_.size(); ++i)
    plant_.commands()[i] =
        ModuleCommand::for_force(alloc_.forces[2 * i], alloc_.forces[2 * i + 1], s_.params().roll_limit_rad);
  return update_from_commands();
}

bool ClosedLoopRun::update_from_commands() {
  const int n = s_.size();
  const RigidBodyState& x = x_;
  const TrajectoryPoint& ref = *ref_;
  const Vector6& wrench = wrench_;
  if (j_ == 0)  // start trimmed: the roll loop is already settled
    for (int i = 0; i < n; ++i) y_[state::roll(i)] = plant_.commands()[i].roll();
  if (!measured_) {
    measured_ = true;
    r_.peak_rotor_use = r_.peak_roll_rad = 0;
    if (docks_) r_.peak_dock_utilisation = 0;
  }
  if (rolls_in_lanes_) r_.peak_roll_rad = std::max(r_.peak_roll_rad, lane_peak_roll_);
  else
    for (int i = 0; i < n; ++i) r_.peak_roll_rad = std::max(r_.peak_roll_rad, std::abs(y_[state::roll(i)]));
  if (!split_) count_rotor_use(plant_.rotor_use(y_.data()));
  if (observer_ || docks_) {
    sample_.thrust.resize(n);
    sample_.roll.resize(n);
    for (int i = 0; i < n; ++i) {
      const ModuleCommand& c = plant_.commands()[i];
      sample_.roll[i] = y_[state::roll(i)];
      sample_.thrust[i] = thrust_along_roll(c.fy(), c.fz(), sample_.roll[i]);
    }
  }
  if (observer_) {
    sample_.t = t_;
    sample_.reference = ref;
    sample_.state = x;
    sample_.wrench = wrench;
    sample_.effort = q_[0];
    sample_.roll_rate.resize(n);
    sample_.roll_setpoint.resize(n);
    for (int i = 0; i < n; ++i)
      sample_.roll_rate[i] = y_[state::roll_rate(i)], sample_.roll_setpoint[i] = plant_.commands()[i].roll();
    observer_->on_sample(sample_);
  }
  if (docks_) {
    const DockMeter::Worst worst = docks_->measure(k_, sample_.thrust, sample_.roll, x.angular_velocity);
    r_.peak_dock_utilisation = std::max(r_.peak_dock_utilisation, worst.utilisation);
    if (options_.dock_limit && worst.utilisation > *options_.dock_limit) {
      // The split scheme counts an update's rotors while it advances, which this one will not.
      if (split_) count_rotor_use(plant_.rotor_use(y_.data()));
      // Six digits, or as many as tell the utilisation from its limit.
      const auto [utilisation, limit] = numbers_apart(worst.utilisation, *options_.dock_limit, 6);
      finish(Outcome::dock_overload, docks_->name(worst.dock) + " at utilisation " + utilisation + " (limit " + limit +
                                         ") at t = " + std::to_string(t_) + " s");
      return false;
    }
  }
  return true;
}

void ClosedLoopRun::begin_hold(bool together) {
  if (options_.time_phases) hold_start_ = Clock::now();
  effort_at_hold_ = q_[0];
  if (together) split_->reset_in_place(t_);  // advance_together leaves a declined period's y_ and q_ as they are
  else integrator_->reset(t_, y_.data(), q_.data());
  if (split_) split_->begin(t_next_, y_.data(), table_ ? table_->node_positions(j_, options_) : nullptr, together);
}

void ClosedLoopRun::sweep_nodes() {
  if (split_) split_->stepper().sweep_nodes();
}

void ClosedLoopRun::end_hold() {
  rolls_in_lanes_ = false;
  after_hold(split_ ? split_->end(y_.data(), q_.data()) : integrator_->advance(t_next_, y_.data(), q_.data()));
}

void ClosedLoopRun::end_hold(bool split_taken, bool finite, const double* lane_peak_roll) {
  rolls_in_lanes_ = lane_peak_roll != nullptr;
  if (rolls_in_lanes_) lane_peak_roll_ = *lane_peak_roll;
  after_hold(split_->conclude(split_taken, finite, y_.data(), q_.data()));
}

void ClosedLoopRun::after_hold(modopt::Outcome advanced) {
  if (options_.time_phases) r_.integration_time_s += seconds_since(hold_start_);
  // The split scheme's first node sweep is at this update's state: it counts the saturated rotors.
  if (split_) count_rotor_use(split_->rotor_use_at_start());
  if (advanced != Outcome::completed) {
    // The integrators leave q_ where they stopped inside the period (split: at its end, when the
    // state it reached is not finite); the run reached t_, and its effort is the effort there.
    q_[0] = effort_at_hold_;
    return finish(Outcome::integrator_failure, integrator_->message());
  }
  ++r_.steps;
  ++j_;
  t_ = t_next_;
  if (curve_) curve_->push_back(q_[0]);
  if (q_[0] > bound_) finish(Outcome::stopped_at_bound, "effort exceeded the bound");
}

}  // namespace modopt::simulation
