// The split scheme of Plant::advance_split (see plant.hpp): exact roll loops, RK4 rigid body.
#include "modopt/plant.hpp"

#include "roll_trig.hpp"

#include <algorithm>
#include <cmath>

namespace modopt {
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

}  // namespace

Plant::NodeSums Plant::split_node(const Eigen::Matrix2d& propagator) const {
  // Copies and local sums: the loop then stores nothing, so nothing is reloaded per module.
  const double ix = s_.params().roll_inertia_kg_m2;
  const RollGains gains = gains_;
  const RotorMixer mixer = mixer_;
  const ModuleCommand* commands = commands_.data();
  const ModuleGeometry* geometry = geometry_.data();
  const double *e0 = split_.e0.data(), *e1 = split_.e1.data();
  const double p00 = propagator(0, 0), p01 = propagator(0, 1), p10 = propagator(1, 0), p11 = propagator(1, 1);
  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero(), moment_sum = Eigen::Vector3d::Zero();
  double u2 = 0;
  bool ok = true;
  for (int i = 0; i < n_; ++i) {
    const double e = p00 * e0[i] + p01 * e1[i], rate = p10 * e0[i] + p11 * e1[i];
    const ModuleCommand& c = commands[i];
    double sn, cs;
    ok &= detail::sincos_about(c.sin_roll(), c.cos_roll(), e, sn, cs);
    const double thrust = thrust_along(c.fy(), c.fz(), sn, cs);
    const RotorPair f = mixer.command(thrust, roll_moment(ix, gains, e, rate));
    ok &= mixer.within_limits(f.plus) & mixer.within_limits(f.minus);
    // While no rotor saturates the rotor forces add up to the commanded thrust.
    const Eigen::Vector3d force = thrust * thrust_direction(geometry[i].axis, sn, cs);
    force_sum += force;
    moment_sum += moment_about_centre(geometry[i], force);
    u2 += 2 * (f.plus * f.plus + f.minus * f.minus);
  }
  return {force_sum, moment_sum, std::sqrt(u2), ok};
}

bool Plant::advance_split(double t, double h, int substeps, double* y, double* q) {
  const double hs = h / substeps;
  // Hold periods differ only by rounding ((j+1)·dt − j·dt): the propagators are reused then.
  if (std::abs(hs - split_.h) > 1e-12 * hs) {
    split_.h = hs;
    split_.half = roll_propagator(gains_, hs / 2);
    split_.full = roll_propagator(gains_, hs);
  }
  for (int i = 0; i < n_; ++i) {
    split_.e0[i] = y[state::roll(i)] - commands_[i].roll();
    split_.e1[i] = y[state::roll_rate(i)];
  }
  double rigid[kRigidStates], stage[kRigidStates], k[4][kRigidStates];
  std::copy(y, y + kRigidStates, rigid);
  double effort = q[0], error = q[1];
  // Module sums and reference positions at the nodes; a substep's end is the next one's start.
  NodeSums start = split_node(Eigen::Matrix2d::Identity());
  Eigen::Vector3d ref_start = reference_position(t);
  for (int sub = 0; sub < substeps; ++sub) {
    const NodeSums mid = split_node(split_.half), end = split_node(split_.full);
    if (!start.ok || !mid.ok || !end.ok) return false;
    const double ts = t + sub * hs;
    const Eigen::Vector3d ref_mid = reference_position(ts + hs / 2), ref_end = reference_position(ts + hs);
    double e[4];
    rigid_rhs(rigid, start.force, start.moment, k[0]);
    e[0] = error_rate(ref_start, rigid);
    for (int s = 1; s < 4; ++s) {
      const double c = s == 3 ? hs : hs / 2;
      const NodeSums& at = s == 3 ? end : mid;
      for (int j = 0; j < kRigidStates; ++j) stage[j] = rigid[j] + c * k[s - 1][j];
      rigid_rhs(stage, at.force, at.moment, k[s]);
      e[s] = error_rate(s == 3 ? ref_end : ref_mid, stage);
    }
    for (int j = 0; j < kRigidStates; ++j) rigid[j] += hs / 6 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
    error += hs / 6 * (e[0] + 2 * e[1] + 2 * e[2] + e[3]);
    effort += hs / 6 * (start.u_norm + 4 * mid.u_norm + end.u_norm);
    // The roll errors move to the end of this substep, whose node is the next one's start.
    for (int i = 0; i < n_; ++i) {
      const double e0 = split_.e0[i], e1 = split_.e1[i];
      split_.e0[i] = split_.full(0, 0) * e0 + split_.full(0, 1) * e1;
      split_.e1[i] = split_.full(1, 0) * e0 + split_.full(1, 1) * e1;
    }
    start = end;
    ref_start = ref_end;
  }
  std::copy(rigid, rigid + kRigidStates, y);
  for (int i = 0; i < n_; ++i) {
    y[state::roll(i)] = commands_[i].roll() + split_.e0[i];
    y[state::roll_rate(i)] = split_.e1[i];
  }
  q[0] = effort;
  q[1] = error;
  return true;
}

}  // namespace modopt
