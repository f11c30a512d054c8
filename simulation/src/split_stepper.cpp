#include "split_stepper.hpp"

#include "control_grid.hpp"
#include "modopt/roll_trig.hpp"

#include <algorithm>
#include <cmath>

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

bool all_finite(const double* v, int size) {
  return std::all_of(v, v + size, [](double x) { return std::isfinite(x); });
}

}  // namespace

SplitStepper::SplitStepper(const Plant& plant, int substeps)
    : plant_(plant), substeps_(substeps), e0_(plant.modules()), e1_(plant.modules()) {}

SplitStepper::NodeSums SplitStepper::node(const Eigen::Matrix2d& propagator) const {
  // Copies and local sums: the loop then stores nothing, so nothing is reloaded per module.
  const RollGains gains = plant_.roll_gains();
  const RotorMixer mixer = plant_.mixer();
  const ModuleCommand* commands = plant_.commands().data();
  const ModuleGeometry* geometry = plant_.geometry().data();
  const double *e0 = e0_.data(), *e1 = e1_.data();
  const double p00 = propagator(0, 0), p01 = propagator(0, 1), p10 = propagator(1, 0), p11 = propagator(1, 1);
  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero(), moment_sum = Eigen::Vector3d::Zero();
  double u2 = 0;
  bool rolls_near = true;
  int saturated = 0;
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
    // While no rotor saturates the rotor forces add up to the commanded thrust.
    const Eigen::Vector3d force = thrust * thrust_direction(geometry[i].axis, sn, cs);
    force_sum += force;
    moment_sum += moment_about_centre(geometry[i], force);
    u2 += f.norm2();
  }
  return {force_sum, moment_sum, std::sqrt(u2), rolls_near, saturated};
}

bool SplitStepper::advance(double t, double h, double* y, double* q) {
  const double hs = h / substeps_;
  // Hold periods differ only by rounding ((j+1)·dt − j·dt): the propagators are reused then.
  if (std::abs(hs - h_) > 1e-12 * hs) {
    h_ = hs;
    half_ = roll_propagator(plant_.roll_gains(), hs / 2);
    full_ = roll_propagator(plant_.roll_gains(), hs);
  }
  const std::vector<ModuleCommand>& commands = plant_.commands();
  for (int i = 0; i < plant_.modules(); ++i) {
    e0_[i] = y[state::roll(i)] - commands[i].roll();
    e1_[i] = y[state::roll_rate(i)];
  }
  double rigid[kRigidStates], stage[kRigidStates], k[4][kRigidStates];
  std::copy(y, y + kRigidStates, rigid);
  double effort = q[0], error = q[1];
  // Module sums and reference positions at the nodes; a substep's end is the next one's start.
  NodeSums start = node(Eigen::Matrix2d::Identity());
  saturated_at_start_ = start.rolls_near ? start.saturated : -1;
  Eigen::Vector3d ref_start = plant_.reference_position(t);
  for (int sub = 0; sub < substeps_; ++sub) {
    const NodeSums mid = node(half_), end = node(full_);
    if (!start.ok() || !mid.ok() || !end.ok()) return false;
    const Eigen::Vector3d ref_mid = plant_.reference_position(split_node_time(t, hs, 2 * sub + 1)),
                          ref_end = plant_.reference_position(split_node_time(t, hs, 2 * sub + 2));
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
    // The roll errors move to the end of this substep, whose node is the next one's start.
    for (int i = 0; i < plant_.modules(); ++i) {
      const double e0 = e0_[i], e1 = e1_[i];
      e0_[i] = full_(0, 0) * e0 + full_(0, 1) * e1;
      e1_[i] = full_(1, 0) * e0 + full_(1, 1) * e1;
    }
    start = end;
    ref_start = ref_end;
  }
  std::copy(rigid, rigid + kRigidStates, y);
  for (int i = 0; i < plant_.modules(); ++i) {
    y[state::roll(i)] = commands[i].roll() + e0_[i];
    y[state::roll_rate(i)] = e1_[i];
  }
  q[0] = effort;
  q[1] = error;
  return true;
}

SplitIntegrator::SplitIntegrator(PlantOde& ode, const integrators::Options& fallback, int substeps)
    : split_(ode.plant(), substeps),
      fallback_(integrators::make_integrator(ode, fallback)),
      y0_(ode.size()),
      q0_(ode.quadrature_size()) {}

void SplitIntegrator::reset(double t0, const double* y0, const double* q0) {
  t0_ = t0;
  std::copy(y0, y0 + y0_.size(), y0_.begin());
  std::copy(q0, q0 + q0_.size(), q0_.begin());
}

modopt::Outcome SplitIntegrator::advance(double t_out, double* y, double* q) {
  std::copy(y0_.begin(), y0_.end(), y);
  std::copy(q0_.begin(), q0_.end(), q);
  if (!split_.advance(t0_, t_out - t0_, y, q)) {
    fallback_->reset(t0_, y0_.data(), q0_.data());
    const modopt::Outcome fallback = fallback_->advance(t_out, y, q);
    message_ = fallback_->message();
    return fallback;
  }
  split_steps_ += split_.substeps();
  split_nodes_ += 2L * split_.substeps() + 1;
  if (!all_finite(y, static_cast<int>(y0_.size())) || !all_finite(q, static_cast<int>(q0_.size()))) {
    message_ = "split: non-finite state in the period from t = " + std::to_string(t0_) + " s";
    return modopt::Outcome::integrator_failure;
  }
  message_.clear();
  return modopt::Outcome::completed;
}

int SplitIntegrator::saturated_rotors_at_start() const {
  const int counted = split_.saturated_at_start();
  return counted >= 0 ? counted : split_.plant().saturated_rotors(y0_.data());
}

integrators::Stats SplitIntegrator::stats() const {
  integrators::Stats s = fallback_->stats();
  s.steps += split_steps_;
  s.rhs_evals += split_nodes_;  // one module sweep per node, the cost of one RHS evaluation
  return s;
}

}  // namespace modopt::simulation
