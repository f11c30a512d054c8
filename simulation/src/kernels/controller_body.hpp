#pragma once
// controller's body (controller.hpp), included once by each level's translation unit.
#include "attitude_body.hpp"
#include "controller.hpp"

namespace modopt::simulation::kernels {
namespace {

// Eigen's product of a 3×3 matrix and a 3-vector: rows 0 and 1 as an SSE2 pair of column sums,
// row 2 as a reduction that pairs its last two terms. m(i, k) is m[i][k].
template <int W>
[[gnu::always_inline]] inline void times_vector(const Lanes<W> (&m)[3][3], const Lanes<W>* v, Lanes<W>* out) {
  for (int i = 0; i < 2; ++i) out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  out[2] = m[2][0] * v[0] + (m[2][1] * v[1] + m[2][2] * v[2]);
}

template <int W>
[[gnu::always_inline]] inline void controller_body(const ControllerInput& in, ControllerOutput& out) {
  static_assert(kLanes % W == 0, "the lanes split into whole registers");
  using V = Lanes<W>;
  V is[3][3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) is[i][k] = splat<W>(in.inertia[i + 3 * k]);
  for (int base = 0; base < kLanes; base += W) {
    V y[kControllerStates], ref[kReferenceFields];
    for (int j = 0; j < kControllerStates; ++j) y[j] = load<W>(in.rigid + j * kLanes + base);
    for (int f = 0; f < kReferenceFields; ++f) ref[f] = load<W>(in.reference + f * kLanes + base);
    V r[3][3];  // rigid_state's attitude
    attitude_matrix<W>(y + 6, r);
    // tracking_error: ‖p* − p‖ (squaredNorm in SSE2 pairs), and Rᵀ R* summed left to right.
    const V d0 = ref[kReferencePosition] - y[0], d1 = ref[kReferencePosition + 1] - y[1],
            d2 = ref[kReferencePosition + 2] - y[2];
    store<W>(out.position_error + base, root<W>((d0 * d0 + d1 * d1) + d2 * d2));
    V rel[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const V* a = ref + kReferenceAttitude + 3 * j;  // column j of R*
        rel[i][j] = r[0][i] * a[0] + r[1][i] * a[1] + r[2][i] * a[2];
      }
    // Eigen's trace of the product pairs its last two terms.
    store<W>(out.attitude_cosine + base, 0.5 * ((rel[0][0] + (rel[1][1] + rel[2][2])) - 1.0));
    // desired_wrench: F* = n m Rᵀ acc, the scalar taken into Rᵀ's coefficients.
    V acc[3];
    for (int c = 0; c < 3; ++c)
      acc[c] = ref[kReferenceAcceleration + c] + in.kp * (ref[kReferencePosition + c] - y[c]) +
               in.kd * (ref[kReferenceVelocity + c] - y[3 + c]) + (c == 2 ? in.gravity : 0.0);
    for (int i = 0; i < 3; ++i) {
      const V f = (in.mass * r[0][i]) * acc[0] + (in.mass * r[1][i]) * acc[1] + (in.mass * r[2][i]) * acc[2];
      store<W>(out.wrench[i] + base, f);
    }
    // M* = I_S (KR e_R + KΩ e_Ω + Rᵀ R* Ω̇*) + Ω × I_S Ω, each product into its own temporary.
    const V e_r[3] = {0.5 * (rel[2][1] - rel[1][2]), 0.5 * (rel[0][2] - rel[2][0]), 0.5 * (rel[1][0] - rel[0][1])};
    V rel_w[3], rel_dw[3], inner[3], is_inner[3], is_w[3];
    times_vector<W>(rel, ref + kReferenceAngularVelocity, rel_w);
    times_vector<W>(rel, ref + kReferenceAngularAcceleration, rel_dw);
    const V* omega = y + 10;
    for (int c = 0; c < 3; ++c) inner[c] = in.kr * e_r[c] + in.komega * (rel_w[c] - omega[c]) + rel_dw[c];
    times_vector<W>(is, inner, is_inner);
    times_vector<W>(is, omega, is_w);
    const V cross[3] = {omega[1] * is_w[2] - omega[2] * is_w[1], omega[2] * is_w[0] - omega[0] * is_w[2],
                        omega[0] * is_w[1] - omega[1] * is_w[0]};
    for (int c = 0; c < 3; ++c) store<W>(out.wrench[3 + c] + base, is_inner[c] + cross[c]);
  }
}

}  // namespace
}  // namespace modopt::simulation::kernels
