#pragma once
// rigid_period's body (rigid_body.hpp), included once by each level's
// translation unit.
#include "attitude_body.hpp"
#include "rigid_body.hpp"

namespace modopt::simulation::kernels {
namespace {

// Plant::rigid_rhs for W lanes held in registers: y[13], force[3], moment[3] -> out[13].
template <int W>
inline void rigid_rhs_lanes(const RigidBodyConstants& body, const Lanes<W>* y, const Lanes<W>* force,
                            const Lanes<W>* moment, Lanes<W>* out) {
  using V = Lanes<W>;
  const double* is = body.inertia;
  const double* inv = body.inertia_inverse;
  V r[3][3];
  attitude_matrix<W>(y + 6, r);
  const V qw = y[6], qx = y[7], qy = y[8], qz = y[9];
  const V f0 = force[0], f1 = force[1], f2 = force[2];
  for (int j = 0; j < 3; ++j) out[j] = y[3 + j];
  out[3] = (r[0][0] * f0 + r[0][1] * f1 + r[0][2] * f2) / body.mass;
  out[4] = (r[1][0] * f0 + r[1][1] * f1 + r[1][2] * f2) / body.mass;
  // Eigen's 3×3 product: rows 0 and 1 as an SSE2 pair of column sums, row 2 as a reduction
  // that pairs its last two terms.
  out[5] = (r[2][0] * f0 + (r[2][1] * f1 + r[2][2] * f2)) / body.mass - body.gravity;
  // q̇ = ½ q ⊗ (0, Ω), from the unnormalised q as Plant::rigid_rhs.
  const V w0 = y[10], w1 = y[11], w2 = y[12];
  out[6] = -0.5 * (qx * w0 + qy * w1 + qz * w2);
  out[7] = 0.5 * (qw * w0 + qy * w2 - qz * w1);
  out[8] = 0.5 * (qw * w1 + qz * w0 - qx * w2);
  out[9] = 0.5 * (qw * w2 + qx * w1 - qy * w0);
  // I⁻¹ (m − Ω × I Ω)
  // (The products in Eigen's order as above; for a planar structure I_S has no xz, yz terms.)
  const V i0 = is[0] * w0 + is[3] * w1 + is[6] * w2, i1 = is[1] * w0 + is[4] * w1 + is[7] * w2,
          i2 = is[2] * w0 + (is[5] * w1 + is[8] * w2);
  const V d0 = moment[0] - (w1 * i2 - w2 * i1), d1 = moment[1] - (w2 * i0 - w0 * i2),
          d2 = moment[2] - (w0 * i1 - w1 * i0);
  out[10] = inv[0] * d0 + inv[3] * d1 + inv[6] * d2;
  out[11] = inv[1] * d0 + inv[4] * d1 + inv[7] * d2;
  out[12] = inv[2] * d0 + (inv[5] * d1 + inv[8] * d2);
}

// SplitStepper::end's operations in its order, W lanes at a time.
template <int W>
inline void rigid_period_body(const RigidBodyConstants& body, const RigidPeriodInput& in, double* rigid,
                              double* effort_io, double* error_io) {
  using V = Lanes<W>;
  constexpr int R = kRigidLaneStates;
  for (int base = 0; base < kLanes; base += W) {
    V y[R], stage[R], k[4][R];
    for (int j = 0; j < R; ++j) y[j] = load<W>(rigid + j * kLanes + base);
    V effort = load<W>(effort_io + base), error = load<W>(error_io + base);
    const V hs = load<W>(in.hs + base), half = hs / 2, sixth = hs / 6;
    for (int sub = 0; sub < in.substeps; ++sub) {
      V e[4];
      for (int s = 0; s < 4; ++s) {
        const int node = s == 0 ? 2 * sub : s == 3 ? 2 * sub + 2 : 2 * sub + 1;
        const NodeSweepOutput& at = in.nodes[node];
        const V* from = y;
        if (s > 0) {
          const V c = s == 3 ? hs : half;
          for (int j = 0; j < R; ++j) stage[j] = y[j] + c * k[s - 1][j];
          from = stage;
        }
        V f[3], m[3];
        for (int c = 0; c < 3; ++c) f[c] = load<W>(at.force[c] + base), m[c] = load<W>(at.moment[c] + base);
        rigid_rhs_lanes<W>(body, from, f, m, k[s]);
        if (in.reference) {  // Plant::error_rate: ‖p − p*‖² in Eigen's order
          const double* ref = in.reference + 3 * node * kLanes + base;
          const V d0 = from[0] - load<W>(ref), d1 = from[1] - load<W>(ref + kLanes),
                  d2 = from[2] - load<W>(ref + 2 * kLanes);
          e[s] = (d0 * d0 + d1 * d1) + d2 * d2;
        } else {
          e[s] = V{};
        }
      }
      for (int j = 0; j < R; ++j) y[j] += sixth * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
      error += sixth * (e[0] + 2 * e[1] + 2 * e[2] + e[3]);
      const V u0 = load<W>(in.nodes[2 * sub].u_norm + base), u1 = load<W>(in.nodes[2 * sub + 1].u_norm + base),
              u2 = load<W>(in.nodes[2 * sub + 2].u_norm + base);
      effort += sixth * (u0 + 4 * u1 + u2);
    }
    for (int j = 0; j < R; ++j) store<W>(rigid + j * kLanes + base, y[j]);
    store<W>(effort_io + base, effort), store<W>(error_io + base, error);
  }
}

}  // namespace
}  // namespace modopt::simulation::kernels
