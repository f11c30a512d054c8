#pragma once
// box_interior's body (box_interior.hpp), included once by each level's translation unit.
#include "box_interior.hpp"
#include "node_sweep_body.hpp"

namespace modopt::simulation::kernels {
namespace {

template <int W>
inline Lanes<W> abs_lanes(Lanes<W> v) {  // std::abs: the sign bit cleared
  typedef long long Bits __attribute__((vector_size(8 * W)));
  return (Lanes<W>)((Bits)v & ~(Bits)splat<W>(-0.0));
}
template <int W>
inline Lanes<W> max_lanes(Lanes<W> a, Lanes<W> b) {  // std::max(a, b)
  return a < b ? b : a;
}

template <int W>
inline void box_interior_body(const BoxInteriorInput& in, double* x_out, double* lambda_out, int* accepted) {
  static_assert(kLanes % W == 0, "the lanes split into whole registers");
  using V = Lanes<W>;
  constexpr int L = kLanes;
  const int columns = in.columns;
  const V lo = splat<W>(in.lo), hi = splat<W>(in.hi), tol = splat<W>(in.residual_tol);  // no reloads after the stores
  for (int base = 0; base < L; base += W) {
    const V zero = {}, one = zero + 1;
    V g[9];
    for (int e = 0; e < 9; ++e) g[e] = load<W>(in.gram_inverse + e * L + base);
    const V w0 = load<W>(in.w + base), w1 = load<W>(in.w + L + base), w2 = load<W>(in.w + 2 * L + base);
    // Eigen's Matrix3d · Vector3d: rows 0 and 1 as an SSE2 pair of column sums, row 2 as a
    // reduction that pairs its last two terms (as in rigid_body_body.hpp).
    const V l0 = (g[0] * w0 + g[3] * w1) + g[6] * w2;
    const V l1 = (g[1] * w0 + g[4] * w1) + g[7] * w2;
    const V l2 = g[2] * w0 + (g[5] * w1 + g[8] * w2);
    V r0 = w0, r1 = w1, r2 = w2, t0 = zero, t1 = zero, t2 = zero, outside = zero;
    for (int i = 0; i < columns; ++i) {
      const double* bi = in.b + 3 * i * L + base;
      const V b0 = load<W>(bi), b1 = load<W>(bi + L), b2 = load<W>(bi + 2 * L);
      const V x = (b0 * l0 + b1 * l1) + b2 * l2;  // Eigen's 3-vector dot
      store<W>(x_out + i * L + base, x);
      outside += ((x >= lo) & (x <= hi)) ? zero : one;  // NaN counts as outside
      r0 -= x * b0, r1 -= x * b1, r2 -= x * b2;
      const V ax = abs_lanes<W>(x);
      t0 += ax * abs_lanes<W>(b0), t1 += ax * abs_lanes<W>(b1), t2 += ax * abs_lanes<W>(b2);
    }
    store<W>(lambda_out + base, l0), store<W>(lambda_out + L + base, l1), store<W>(lambda_out + 2 * L + base, l2);
    const V residual = max_lanes<W>(max_lanes<W>(abs_lanes<W>(r0), abs_lanes<W>(r1)), abs_lanes<W>(r2));
    const V terms = max_lanes<W>(max_lanes<W>(t0, t1), t2);
    const V limit = tol * max_lanes<W>(load<W>(in.scale + base), terms);
    const V fails = outside + ((residual <= limit) ? zero : one);  // a NaN residual fails
    double failed[W];
    store<W>(failed, fails);
    for (int l = 0; l < W; ++l) accepted[base + l] = failed[l] == 0;
  }
}

}  // namespace
}  // namespace modopt::simulation::kernels
