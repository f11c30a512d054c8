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
  const ModuleParams& p = s_.params();
  const double rotor_max = p.rotor_force_max_n, ix_over_d4 = p.roll_inertia_kg_m2 / (4 * p.rotor_offset_m);
  const double p00 = propagator(0, 0), p01 = propagator(0, 1), p10 = propagator(1, 0), p11 = propagator(1, 1);
  const SplitWorkspace& w = split_;
  double fx = 0, fy = 0, fz = 0, mx = 0, my = 0, mz = 0, u2 = 0;
  bool ok = true;
  for (int i = 0; i < n_; ++i) {
    const double e = p00 * w.e0[i] + p01 * w.e1[i], rate = p10 * w.e0[i] + p11 * w.e1[i];
    double sn, cs;
    ok &= detail::sincos_about(w.sin_ref[i], w.cos_ref[i], e, sn, cs);
    // Mixer of eq. (7) while unsaturated: rotor forces F/4 ± M/(4d), so Σ f² = F²/4 + 4 (M/4d)².
    const double thrust = -w.fy[i] * sn + w.fz[i] * cs;
    const double spread = std::abs(ix_over_d4 * (gains_.kp * e + gains_.kd * rate));  // |M| / 4d
    ok &= thrust / 4 - spread >= 0 && thrust / 4 + spread <= rotor_max;
    const double ax = thrust * w.kx[i] * sn, ay = thrust * w.ky[i] * sn, az = thrust * cs;  // R_Mi (0, −sin, cos)
    fx += ax, fy += ay, fz += az;
    mx += w.py[i] * az, my -= w.px[i] * az, mz += w.px[i] * ay - w.py[i] * ax;  // r_i × force, r_i = (x, y, 0)
    u2 += thrust * thrust / 4 + 4 * spread * spread;
  }
  return {{fx, fy, fz}, {mx, my, mz}, std::sqrt(u2), ok};
}

bool Plant::advance_split(double t, double h, int substeps, double* y, double* q) {
  SplitWorkspace& w = split_;
  const double hs = h / substeps;
  // Hold periods differ only by rounding ((j+1)·dt − j·dt): the propagators are reused then.
  if (std::abs(hs - w.h) > 1e-12 * hs) {
    w.h = hs;
    w.half = roll_propagator(gains_, hs / 2);
    w.full = roll_propagator(gains_, hs);
  }
  for (int i = 0; i < n_; ++i) {  // this period's commands and roll errors (geometry: set_config)
    const ModuleCommand& c = commands_[i];
    w.e0[i] = y[kRigidStates + 2 * i] - c.roll();
    w.e1[i] = y[kRigidStates + 2 * i + 1];
    w.sin_ref[i] = c.sin_roll();
    w.cos_ref[i] = c.cos_roll();
    w.fy[i] = c.fy();
    w.fz[i] = c.fz();
  }
  double rigid[kRigidStates], stage[kRigidStates], k[4][kRigidStates];
  std::copy(y, y + kRigidStates, rigid);
  double effort = q[0], error = q[1];
  // Module sums and reference positions at the nodes; a substep's end is the next one's start.
  NodeSums start = split_node(Eigen::Matrix2d::Identity());
  Eigen::Vector3d ref_start = reference_position(t);
  for (int sub = 0; sub < substeps; ++sub) {
    const NodeSums mid = split_node(w.half), end = split_node(w.full);
    if (!start.ok || !mid.ok || !end.ok) return false;
    const double ts = t + sub * hs;
    const Eigen::Vector3d ref_mid = reference_position(ts + hs / 2), ref_end = reference_position(ts + hs);
    double e[4];
    rigid_rhs(rigid, start.force, start.moment, k[0]);
    e[0] = error_rate(ref_start, rigid);
    for (int s = 1; s < 4; ++s) {
      const double c = s == 3 ? hs : hs / 2;
      const NodeSums& node = s == 3 ? end : mid;
      for (int j = 0; j < kRigidStates; ++j) stage[j] = rigid[j] + c * k[s - 1][j];
      rigid_rhs(stage, node.force, node.moment, k[s]);
      e[s] = error_rate(s == 3 ? ref_end : ref_mid, stage);
    }
    for (int j = 0; j < kRigidStates; ++j) rigid[j] += hs / 6 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
    error += hs / 6 * (e[0] + 2 * e[1] + 2 * e[2] + e[3]);
    effort += hs / 6 * (start.u_norm + 4 * mid.u_norm + end.u_norm);
    // The roll errors move to the end of this substep, whose node is the next one's start.
    for (int i = 0; i < n_; ++i) {
      const double e0 = w.e0[i], e1 = w.e1[i];
      w.e0[i] = w.full(0, 0) * e0 + w.full(0, 1) * e1;
      w.e1[i] = w.full(1, 0) * e0 + w.full(1, 1) * e1;
    }
    start = end;
    ref_start = ref_end;
  }
  std::copy(rigid, rigid + kRigidStates, y);
  for (int i = 0; i < n_; ++i) {
    y[kRigidStates + 2 * i] = commands_[i].roll() + w.e0[i];
    y[kRigidStates + 2 * i + 1] = w.e1[i];
  }
  q[0] = effort;
  q[1] = error;
  return true;
}

}  // namespace modopt
