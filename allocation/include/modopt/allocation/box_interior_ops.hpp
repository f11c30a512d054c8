#pragma once
// The allocation's fast path (interior_path.hpp) for one 3-row part of one wrench, written once
// for a scalar double and for a GCC vector of doubles (one wrench or configuration a lane), so
// that BoxQp3::solve_interior, the batched simulator's kernels (simulation/src/kernels/
// box_interior.hpp) and the search's static cost run the same IEEE operations in the same order
// and accept the same parts with the same bits:
// - λ = (BBᵀ)⁻¹w in Eigen's order for a Matrix3d · Vector3d: rows 0 and 1 as an SSE2 pair of
//   column sums ((a0 + a1) + a2), row 2 as a reduction that pairs its last two terms
//   (a0 + (a1 + a2));
// - x_i = b_i · λ as Eigen's 3-vector dot, (a0 + a1) + a2;
// - accepted when every x_i lies in [lo, hi] (NaN counts as outside) and
//   ‖w − Bx‖∞ ≤ tol · max(scale, ‖|B| |x|‖∞), a NaN residual failing.
// Plain values only, internal linkage and no library call: translation units built with -m
// flags include it, and those must share no inline code with the rest (docs/performance.md).
#include <type_traits>

namespace modopt::allocation::detail {
namespace {

// The operations take and return vectors, whose calling convention depends on the target: a caller
// built for AVX2 (a target_clones clone, static_cost.cpp) and a copy of the callee emitted out of
// line for the default target would disagree (seen under the sanitizers' -O2). So they are always
// inlined, and no call takes a vector.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

template <class V>
__attribute__((always_inline)) inline V magnitude(V v) {  // std::abs: the sign bit cleared
  if constexpr (std::is_same_v<V, double>) {
    return __builtin_fabs(v);
  } else {
    typedef long long Bits __attribute__((vector_size(sizeof(V))));
    return (V)((Bits)v & ((Bits){} + 0x7fffffffffffffffLL));
  }
}
template <class V>
__attribute__((always_inline)) inline V larger(V a, V b) {  // std::max(a, b)
  return a < b ? b : a;
}

// g: (BBᵀ)⁻¹ column-major (9 values); w: the part's 3 rows. column(i, b0, b1, b2) sets column i
// of B; take_x(i, x) receives x_i. λ goes to lambda[3]. Returns 0 where the part is accepted
// and the number of failed tests elsewhere.
template <class V, class Column, class TakeX>
__attribute__((always_inline)) inline V box_interior_ops(const V* g, const V* w, int columns, V lo, V hi, V scale,
                                                         V tol, Column column, TakeX take_x, V* lambda) {
  const V zero = V{}, one = zero + 1.0;
  const V l0 = (g[0] * w[0] + g[3] * w[1]) + g[6] * w[2];
  const V l1 = (g[1] * w[0] + g[4] * w[1]) + g[7] * w[2];
  const V l2 = g[2] * w[0] + (g[5] * w[1] + g[8] * w[2]);
  V r0 = w[0], r1 = w[1], r2 = w[2], t0 = zero, t1 = zero, t2 = zero, outside = zero;
  for (int i = 0; i < columns; ++i) {
    V b0, b1, b2;
    column(i, b0, b1, b2);
    const V x = (b0 * l0 + b1 * l1) + b2 * l2;
    take_x(i, x);
    outside += ((x >= lo) & (x <= hi)) ? zero : one;
    r0 -= x * b0, r1 -= x * b1, r2 -= x * b2;
    const V ax = magnitude(x);
    t0 += ax * magnitude(b0), t1 += ax * magnitude(b1), t2 += ax * magnitude(b2);
  }
  lambda[0] = l0, lambda[1] = l1, lambda[2] = l2;
  const V residual = larger(larger(magnitude(r0), magnitude(r1)), magnitude(r2));
  const V limit = tol * larger(scale, larger(larger(t0, t1), t2));
  return outside + ((residual <= limit) ? zero : one);
}

#pragma GCC diagnostic pop

}  // namespace
}  // namespace modopt::allocation::detail
