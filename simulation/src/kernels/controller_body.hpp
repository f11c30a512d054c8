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

// Lanes base .. base + W − 1 of the reference fields f0 .. f0 + W − 1 (ref[c] holds field f0 + c):
// each lane's W consecutive fields loaded as one vector, then the W × W block transposed in
// log₂ W rounds, each of which interleaves vector k with vector k + W/2 (an index's and a
// position's bits rotated by one place per round).
template <int W>
struct ShuffleIndex {
  typedef long type __attribute__((vector_size(8 * W)));
};

template <int W>
[[gnu::always_inline]] inline void transposed_fields(const double* const* rows, int base, int f0, Lanes<W>* ref) {
  Lanes<W> v[W];
  for (int l = 0; l < W; ++l) v[l] = load<W>(rows[base + l] + f0);
  typename ShuffleIndex<W>::type low, high;
  for (int p = 0; p < W; ++p) low[p] = p / 2 + (p % 2) * W, high[p] = low[p] + W / 2;
  for (int round = 1; round < W; round *= 2) {
    Lanes<W> next[W];
    for (int k = 0; k < W / 2; ++k)
      next[2 * k] = __builtin_shuffle(v[k], v[k + W / 2], low),
               next[2 * k + 1] = __builtin_shuffle(v[k], v[k + W / 2], high);
    for (int k = 0; k < W; ++k) v[k] = next[k];
  }
  for (int c = 0; c < W; ++c) ref[c] = v[c];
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
    static_assert(kReferenceFields % W == 0, "the fields split into whole blocks");
    for (int f0 = 0; f0 < kReferenceFields; f0 += W) transposed_fields<W>(in.reference, base, f0, ref + f0);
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
