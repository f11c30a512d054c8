#include "split_stepper.hpp"

#include "control_grid.hpp"
#include "modopt/roll_trig.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace modopt::simulation {
namespace {

// exp(A τ) of the roll-error dynamics ė = A e, A = [[0, 1], [−kp, −kd]], by scaling and squaring
// of the Taylor series (exact to rounding for any gains).
Eigen::Matrix2d roll_propagator(const RollGains& g, double tau) {
  Eigen::Matrix2d a;
  a << 0.0, 1.0, -g.kp, -g.kd;
  a *= tau;
  int squarings = 0;
  for (double norm = a.cwiseAbs().rowwise().sum().maxCoeff(); norm > 0.5; norm /= 2) a /= 2, ++squarings;
  Eigen::Matrix2d term = Eigen::Matrix2d::Identity(), sum = term;
  for (int k = 1; k <= 20; ++k) sum += (term = term * a / k);
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

// x · 0 is ±0 for finite x and NaN otherwise, so the sum is 0 exactly when every x is finite;
// no branch per element.
bool all_finite(const double* v, int size) {
  double zeros = 0;
  for (int i = 0; i < size; ++i) zeros += v[i] * 0.0;
  return zeros == 0;
}

// The roll errors and rates at every substep's start and the period's end, from the period's
// start y: a substep moves them by exp(A hs) = f. Element e of start `sub` goes to
// out[2 n sub + e] (kernels/roll_errors.hpp forms the lanes' with the same operations).
void roll_errors_at_starts(const double* y, const ModuleCommand* commands, int n, int substeps,
                           const Eigen::Matrix2d& f, double* out) {
  for (int i = 0; i < n; ++i) {
    out[i] = y[state::roll(i)] - commands[i].roll();
    out[n + i] = y[state::roll_rate(i)];
  }
  // The coefficients in locals: the stores cannot alias them, so nothing is reloaded per module.
  const double f00 = f(0, 0), f01 = f(0, 1), f10 = f(1, 0), f11 = f(1, 1);
  for (int sub = 0; sub < substeps; ++sub) {
    const double* from = out + 2 * n * sub;
    double* to = out + 2 * n * (sub + 1);
    for (int i = 0; i < n; ++i) {
      const double e0 = from[i], e1 = from[n + i];
      to[i] = f00 * e0 + f01 * e1;
      to[n + i] = f10 * e0 + f11 * e1;
    }
  }
}

}  // namespace

SplitStepper::SplitStepper(const Plant& plant, int substeps, kernels::SimdLevel level)
    : plant_(plant), substeps_(substeps), level_(level), starts_(2 * (substeps + 1) * plant.modules()),
      nodes_(2 * substeps + 1), shared_(8 * plant.modules()), lanes_(2 * kernels::kLanes * plant.modules()) {
  if (level != kernels::SimdLevel::scalar && !kernels::supported(level))
    throw std::invalid_argument(std::string("split scheme: this CPU does not run the ") + kernels::to_string(level) +
                                " kernels");
  configuration_changed();
}

void SplitStepper::configuration_changed() {
  static std::atomic<unsigned long long> geometries{0};  // across threads: every batch's lanes name theirs apart
  geometry_id_ = ++geometries;
}

SplitStepper::NodeSums SplitStepper::node(const Eigen::Matrix2d& propagator, const double* e0, const double* e1) const {
  // Copies and local sums: the loop then stores nothing, so nothing is reloaded per module.
  const RollGains gains = plant_.roll_gains();
  const RotorMixer mixer = plant_.mixer();
  const ModuleCommand* commands = plant_.commands().data();
  const ModuleGeometry* geometry = plant_.geometry().data();
  const double p00 = propagator(0, 0), p01 = propagator(0, 1), p10 = propagator(1, 0), p11 = propagator(1, 1);
  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero(), moment_sum = Eigen::Vector3d::Zero();
  double u2 = 0;
  bool rolls_near = true;
  int saturated = 0;
  double peak = -std::numeric_limits<double>::infinity();
  const int n = plant_.modules();
  for (int i = 0; i < n; ++i) {
    const double e = p00 * e0[i] + p01 * e1[i], rate = p10 * e0[i] + p11 * e1[i];
    const ModuleCommand& c = commands[i];
    double sn, cs;
    rolls_near &= detail::sincos_about(c.sin_roll(), c.cos_roll(), e, sn, cs);
    const double thrust = thrust_along(c.fy(), c.fz(), sn, cs);
    const RotorPair f = mixer.command(thrust, roll_acceleration(gains, e, rate));
    // Rotors 0 and 1 carry plus(), 2 and 3 minus().
    saturated += 2 * (!mixer.within_limits(f.plus()) + !mixer.within_limits(f.minus()));
    peak = std::max(peak, std::max(f.plus(), f.minus()));
    // While no rotor saturates the rotor forces add up to the commanded thrust.
    const Eigen::Vector3d force = thrust * thrust_direction(geometry[i].axis, sn, cs);
    force_sum += force;
    moment_sum += moment_about_centre(geometry[i], force);
    u2 += f.norm2();
  }
  return {force_sum, moment_sum, std::sqrt(u2), rolls_near, saturated, peak};
}

void SplitStepper::sweep_nodes() {
  const int n = plant_.modules(), count = static_cast<int>(nodes_.size());
  if (level_ == kernels::SimdLevel::scalar) {
    for (int m = 0; m < count; ++m) {
      const double* e = start_of_node(m);
      nodes_[m] = node(propagator_of(m), e, e + n);
    }
    return;
  }
  double* shared = shared_.data();
  for (int i = 0; i < n; ++i) {
    const ModuleCommand& c = plant_.commands()[i];
    const ModuleGeometry& g = plant_.geometry()[i];
    const double values[8] = {c.sin_roll(), c.cos_roll(), c.fy(), c.fz(), g.axis.x, g.axis.y, g.x, g.y};
    for (int v = 0; v < 8; ++v) shared[v * n + i] = values[v];
  }
  kernels::NodeSweepInput in;
  in.modules = n;
  in.sin_ref = shared, in.cos_ref = shared + n, in.fy = shared + 2 * n, in.fz = shared + 3 * n;
  in.axis_x = shared + 4 * n, in.axis_y = shared + 5 * n, in.x = shared + 6 * n, in.y = shared + 7 * n;
  in.roll_error = lanes_.data(), in.roll_rate = lanes_.data() + kernels::kLanes * n;
  in.kp = plant_.roll_gains().kp, in.kd = plant_.roll_gains().kd;
  in.inertia_per_arm = plant_.mixer().inertia_per_arm(), in.force_max = plant_.mixer().force_max();
  kernels::NodeSweepOutput out;
  for (int first = 0; first < count; first += kernels::kLanes) {
    for (int l = 0; l < kernels::kLanes; ++l) {
      const int m = std::min(first + l, count - 1);  // spare lanes repeat the last node
      const Eigen::Matrix2d& p = propagator_of(m);
      in.p00[l] = p(0, 0), in.p01[l] = p(0, 1), in.p10[l] = p(1, 0), in.p11[l] = p(1, 1);
      const double* e = start_of_node(m);
      for (int i = 0; i < n; ++i)
        lanes_[i * kernels::kLanes + l] = e[i], lanes_[(n + i) * kernels::kLanes + l] = e[n + i];
    }
    kernels::node_sweep(level_, in, out);
    for (int l = 0; l < kernels::kLanes && first + l < count; ++l) nodes_[first + l] = sums_of_lane(out, l);
  }
}

void SplitStepper::advance_together(SplitStepper* const* steppers, const int* lanes, int count,
                                    const LaneCommandArrays& commands, double* const* y, double* const* q, bool* taken,
                                    bool* finite, const LaneStates* states) {
  if (count < 1 || count > kernels::kLanes)
    throw std::logic_error("split scheme: " + std::to_string(count) + " steppers cannot advance together (1 to " +
                           std::to_string(kernels::kLanes) + ")");
  constexpr int L = kernels::kLanes, R = kRigidStates;
  static_assert(R == kernels::kRigidLaneStates, "the kernel's state is the plant's rigid state");
  SplitStepper& first = *steppers[0];
  const Plant& plant = first.plant_;
  const int n = plant.modules(), nodes = static_cast<int>(first.nodes_.size()), substeps = first.substeps_;
  // Per module and lane, element [i * L + l]: 4 arrays of geometry, then the roll errors and
  // rates at each substep's start and the period's end (2 arrays each), the rolls and rates at
  // the period's start and the rolls at its end; then the rigid states [j * L + l] (these and the
  // rolls and rates at the start unless the caller keeps them: states) and the reference
  // positions at the nodes. The geometry stays from the call before when the lane holds it
  // already; a lane no stepper uses keeps what it held (finite, and unread).
  std::vector<double>& buffer = first.batch_;
  buffer.resize((4 + 2 * (substeps + 1) + 3) * n * L + R * L + 3 * nodes * L);
  double* geometry = buffer.data();
  double* errors = geometry + 4 * n * L;
  double* rolls = errors + 2 * (substeps + 1) * n * L;  // φ, φ̇ at the start, φ at the end
  double* const own_rigid = rolls + 3 * n * L;
  double* reference = own_rigid + R * L;
  double* rigid = states ? states->rigid : own_rigid;
  kernels::RollErrorsInput roll_in;
  roll_in.modules = n, roll_in.substeps = substeps;
  double* const roll = states ? states->roll : rolls;
  double* const roll_rate = states ? states->roll_rate : rolls + n * L;
  roll_in.roll = roll, roll_in.roll_rate = roll_rate, roll_in.set_point = commands.roll;
  double* roll_end = rolls + 2 * n * L;
  kernels::RigidPeriodInput period;
  period.substeps = substeps;
  period.reference = plant.has_reference() ? reference : nullptr;
  double effort[L], error[L];
  // One node sweep input per kind of node (propagator_of): the period's start, a substep's
  // middle, its end; each lane's propagator from its stepper.
  kernels::NodeSweepInput in[3];
  // The stepper of each lane; the last one's for a lane without one (its per-lane constants).
  int stepper_of[L];
  for (int l = 0, k = 0; l < L; ++l) stepper_of[l] = k < count && lanes[k] == l ? k++ : count - 1;
  for (int l = 0; l < L; ++l) {
    const SplitStepper& s = *steppers[stepper_of[l]];
    const Eigen::Matrix2d& f = s.full_;
    roll_in.f00[l] = f(0, 0), roll_in.f01[l] = f(0, 1), roll_in.f10[l] = f(1, 0), roll_in.f11[l] = f(1, 1);
    period.hs[l] = s.hs_;
    effort[l] = error[l] = 0;
    for (int kind = 0; kind < 3; ++kind) {
      const Eigen::Matrix2d& p = s.propagator_of(kind);
      in[kind].p00[l] = p(0, 0), in[kind].p01[l] = p(0, 1), in[kind].p10[l] = p(1, 0), in[kind].p11[l] = p(1, 1);
    }
  }
  for (int k = 0; k < count; ++k) {
    const int l = lanes[k];
    const SplitStepper& s = *steppers[k];
    const double* yl = y[k];
    if (first.lane_geometry_[l] != s.geometry_id_) {
      first.lane_geometry_[l] = s.geometry_id_;
      const ModuleGeometry* g = s.plant_.geometry().data();
      for (int i = 0; i < n; ++i) {
        geometry[i * L + l] = g[i].axis.x, geometry[(n + i) * L + l] = g[i].axis.y;
        geometry[(2 * n + i) * L + l] = g[i].x, geometry[(3 * n + i) * L + l] = g[i].y;
      }
    }
    if (!states || !states->loaded[l]) {
      for (int j = 0; j < R; ++j) rigid[j * L + l] = yl[j];
      for (int i = 0; i < n; ++i) roll[i * L + l] = yl[state::roll(i)], roll_rate[i * L + l] = yl[state::roll_rate(i)];
    }
    effort[l] = q[k][0], error[l] = q[k][1];
    if (!period.reference) continue;
    if (s.references_)  // read in place: no copy of each position on the way
      for (int m = 0; m < nodes; ++m)
        for (int c = 0; c < 3; ++c) reference[(3 * m + c) * L + l] = s.references_[m][c];
    else
      for (int m = 0; m < nodes; ++m) {
        const Eigen::Vector3d p = s.reference_at(m);
        for (int c = 0; c < 3; ++c) reference[(3 * m + c) * L + l] = p[c];
      }
  }
  double roll_zeros[L];
  kernels::roll_errors(first.level_, roll_in, errors, roll_end, roll_zeros);  // as begin and write_end form them
  for (kernels::NodeSweepInput& input : in) {
    input.modules = n;
    input.per_lane_modules = true;
    input.sin_ref = commands.sin_roll, input.cos_ref = commands.cos_roll, input.fy = commands.fy,
    input.fz = commands.fz;
    input.axis_x = geometry, input.axis_y = geometry + n * L, input.x = geometry + 2 * n * L,
    input.y = geometry + 3 * n * L;
    input.kp = plant.roll_gains().kp, input.kd = plant.roll_gains().kd;
    input.inertia_per_arm = plant.mixer().inertia_per_arm(), input.force_max = plant.mixer().force_max();
  }
  std::vector<kernels::NodeSweepOutput>& swept = first.swept_;
  swept.resize(nodes);
  for (int m = 0; m < nodes; ++m) {
    kernels::NodeSweepInput& input = in[m == 0 ? 0 : m % 2 ? 1 : 2];
    const double* at_start = errors + 2 * n * L * start_of(m);
    input.roll_error = at_start, input.roll_rate = at_start + n * L;
    kernels::node_sweep(first.level_, input, swept[m]);
  }
  // nodes_ok of every lane at once.
  int ok[L];
  for (int l = 0; l < L; ++l) ok[l] = 1;
  for (int m = 0; m < nodes; ++m)
    for (int l = 0; l < L; ++l) ok[l] &= swept[m].rolls_near[l] & (swept[m].saturated[l] == 0);
  bool any = false;
  for (int k = 0; k < count; ++k) {
    const int l = lanes[k];
    const kernels::NodeSweepOutput& start = swept[0];
    steppers[k]->rotor_use_at_start_ = {start.rolls_near[l] ? start.saturated[l] : -1, start.peak_rotor[l]};
    any |= (taken[k] = ok[l] != 0);
    // The fallback advances y from the period's start, which the lanes held (the rigid-body
    // kernel below overwrites it there).
    if (!taken[k] && states && states->loaded[l]) states->write_state(l, n, y[k]);
  }
  if (!any) return;
  if (first.body_.mass == 0) {
    const Structure& s = plant.structure();
    const Eigen::Matrix3d inverse = s.inertia().inverse();  // as Plant's
    first.body_.mass = s.total_mass_kg(), first.body_.gravity = s.params().gravity_m_s2;
    std::copy(s.inertia().data(), s.inertia().data() + 9, first.body_.inertia);
    std::copy(inverse.data(), inverse.data() + 9, first.body_.inertia_inverse);
  }
  period.nodes = swept.data();
  kernels::rigid_period(first.level_, first.body_, period, rigid, effort, error);
  const double* last_rate = errors + (2 * substeps + 1) * n * L;  // at the period's end
  // The finiteness check as all_finite's sums of x · 0, the rigid states' in lane layout.
  double zeros[L];
  for (int l = 0; l < L; ++l) zeros[l] = effort[l] * 0.0 + error[l] * 0.0;
  for (int j = 0; j < R; ++j)
    for (int l = 0; l < L; ++l) zeros[l] += rigid[j * L + l] * 0.0;
  for (int k = 0; k < count; ++k) {
    finite[k] = false;
    if (!taken[k]) continue;
    const int l = lanes[k];
    double* yl = y[k];
    if (!states || !states->whole || states->whole[k]) {
      for (int j = 0; j < R; ++j) yl[j] = rigid[j * L + l];
      for (int i = 0; i < n; ++i)
        yl[state::roll(i)] = roll_end[i * L + l], yl[state::roll_rate(i)] = last_rate[i * L + l];
    } else {
      for (int j = state::kAngularVelocity; j < R; ++j) yl[j] = rigid[j * L + l];
    }
    q[k][0] = effort[l], q[k][1] = error[l];
    finite[k] = zeros[l] + roll_zeros[l] == 0;
  }
  if (!states) return;
  if (states->peak_roll) {
    // Every lane at once, in module order from 0, as a run's peak roll over y's rolls.
    double peak[L];
    for (int l = 0; l < L; ++l) peak[l] = 0;
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < L; ++l) peak[l] = std::max(peak[l], std::abs(roll_end[i * L + l]));
    for (int k = 0; k < count; ++k) states->peak_roll[k] = peak[lanes[k]];
  }
  // The next period starts where this one ends: every lane at once (a declined lane's are then unread).
  std::copy(roll_end, roll_end + n * L, roll), std::copy(last_rate, last_rate + n * L, roll_rate);
}

void SplitStepper::LaneStates::write_state(int lane, int modules, double* y) const {
  constexpr int L = kernels::kLanes;
  for (int j = 0; j < kRigidStates; ++j) y[j] = rigid[j * L + lane];
  for (int i = 0; i < modules; ++i)
    y[state::roll(i)] = roll[i * L + lane], y[state::roll_rate(i)] = roll_rate[i * L + lane];
}

SplitStepper::NodeSums SplitStepper::sums_of_lane(const kernels::NodeSweepOutput& out, int l) {
  NodeSums sums;
  sums.force = {out.force[0][l], out.force[1][l], out.force[2][l]};
  sums.moment = {out.moment[0][l], out.moment[1][l], out.moment[2][l]};
  sums.u_norm = out.u_norm[l];
  sums.rolls_near = out.rolls_near[l] != 0;
  sums.saturated = out.saturated[l];
  sums.peak_rotor = out.peak_rotor[l];
  return sums;
}

void SplitStepper::set_propagators(double hs) {
  h_ = hs;
  half_ = roll_propagator(plant_.roll_gains(), hs / 2);
  full_ = roll_propagator(plant_.roll_gains(), hs);
}

void SplitStepper::form_roll_errors(const double* y) {
  roll_errors_at_starts(y, plant_.commands().data(), plant_.modules(), substeps_, full_, starts_.data());
}

bool SplitStepper::nodes_ok() {
  rotor_use_at_start_ = {nodes_[0].rolls_near ? nodes_[0].saturated : -1, nodes_[0].peak_rotor};
  return std::all_of(nodes_.begin(), nodes_.end(), [](const NodeSums& at) { return at.ok(); });
}

void SplitStepper::write_end(double* y, double* q, double effort, double error) const {
  const int n = plant_.modules();
  const double* last = starts_.data() + 2 * n * substeps_;
  const ModuleCommand* commands = plant_.commands().data();
  for (int i = 0; i < n; ++i) {
    y[state::roll(i)] = commands[i].roll() + last[i];
    y[state::roll_rate(i)] = last[n + i];
  }
  q[0] = effort;
  q[1] = error;
}

bool SplitStepper::end(double* y, double* q) {
  const double hs = hs_;
  if (!nodes_ok()) return false;

  double rigid[kRigidStates], stage[kRigidStates], k[4][kRigidStates];
  std::copy(y, y + kRigidStates, rigid);
  double effort = q[0], error = q[1];
  Eigen::Vector3d ref_start = reference_at(0);
  for (int sub = 0; sub < substeps_; ++sub) {
    // A substep's end is the next one's start.
    const NodeSums &start = nodes_[2 * sub], &mid = nodes_[2 * sub + 1], &end = nodes_[2 * sub + 2];
    const Eigen::Vector3d ref_mid = reference_at(2 * sub + 1), ref_end = reference_at(2 * sub + 2);
    double e[4];
    plant_.rigid_rhs(rigid, start.force, start.moment, k[0]);
    e[0] = plant_.error_rate(ref_start, rigid);
    for (int s = 1; s < 4; ++s) {
      const double c = s == 3 ? hs : hs / 2;
      const NodeSums& at = s == 3 ? end : mid;
      for (int j = 0; j < kRigidStates; ++j) stage[j] = rigid[j] + c * k[s - 1][j];
      plant_.rigid_rhs(stage, at.force, at.moment, k[s]);
      e[s] = plant_.error_rate(s == 3 ? ref_end : ref_mid, stage);
    }
    for (int j = 0; j < kRigidStates; ++j) rigid[j] += hs / 6 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
    error += hs / 6 * (e[0] + 2 * e[1] + 2 * e[2] + e[3]);
    effort += hs / 6 * (start.u_norm + 4 * mid.u_norm + end.u_norm);
    ref_start = ref_end;
  }
  std::copy(rigid, rigid + kRigidStates, y);
  write_end(y, q, effort, error);
  return true;
}

SplitIntegrator::SplitIntegrator(PlantOde& ode, const integrators::Options& fallback, int substeps,
                                 kernels::SimdLevel level)
    : split_(ode.plant(), substeps, level), fallback_(integrators::make_integrator(ode, fallback)), y0_(ode.size()),
      q0_(ode.quadrature_size()) {}

void SplitIntegrator::reset(double t0, const double* y0, const double* q0) {
  t0_ = t0, start_in_y_ = false;
  std::copy(y0, y0 + y0_.size(), y0_.begin());
  std::copy(q0, q0 + q0_.size(), q0_.begin());
}

modopt::Outcome SplitIntegrator::conclude(bool taken, double* y, double* q) {
  return conclude(
      taken, taken && all_finite(y, static_cast<int>(y0_.size())) && all_finite(q, static_cast<int>(q0_.size())), y, q);
}

modopt::Outcome SplitIntegrator::fall_back(double* y, double* q) {
  if (start_in_y_) reset(t0_, y, q);
  fallback_->reset(t0_, y0_.data(), q0_.data());
  const modopt::Outcome fallback = fallback_->advance(t_out_, y, q);
  message_ = fallback_->message();
  return fallback;
}

modopt::Outcome SplitIntegrator::refuse_non_finite() {
  message_ = "split: non-finite state in the period from t = " + std::to_string(t0_) + " s";
  return modopt::Outcome::integrator_failure;
}

integrators::Stats SplitIntegrator::stats() const {
  integrators::Stats s = fallback_->stats();
  s.steps += split_steps_;
  s.rhs_evals += split_nodes_;  // one module sweep per node, the cost of one RHS evaluation
  return s;
}

}  // namespace modopt::simulation
