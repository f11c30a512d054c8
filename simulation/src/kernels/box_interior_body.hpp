#pragma once
// box_interior's body (box_interior.hpp), included once by each level's translation unit: the
// allocation's own fast-path operations (box_interior_ops.hpp) on W lanes.
#include "box_interior.hpp"
#include "modopt/allocation/box_interior_ops.hpp"
#include "node_sweep_body.hpp"

namespace modopt::simulation::kernels {
namespace {

template <int W>
inline void box_interior_body(const BoxInteriorInput& in, double* x_out, double* lambda_out, int* accepted) {
  static_assert(kLanes % W == 0, "the lanes split into whole registers");
  using V = Lanes<W>;
  constexpr int L = kLanes;
  const V lo = splat<W>(in.lo), hi = splat<W>(in.hi), tol = splat<W>(in.residual_tol);  // no reloads after the stores
  for (int base = 0; base < L; base += W) {
    V g[9], w[3], lambda[3];
    for (int e = 0; e < 9; ++e) g[e] = load<W>(in.gram_inverse + e * L + base);
    for (int r = 0; r < 3; ++r) w[r] = load<W>(in.w + r * L + base);
    const V fails = allocation::detail::box_interior_ops<V>(
        g, w, in.columns, lo, hi, load<W>(in.scale + base), tol,
        [&](int i, V& b0, V& b1, V& b2) {
          const double* bi = in.b + 3 * i * L + base;
          b0 = load<W>(bi), b1 = load<W>(bi + L), b2 = load<W>(bi + 2 * L);
        },
        [&](int i, V x) { store<W>(x_out + i * L + base, x); }, lambda);
    for (int r = 0; r < 3; ++r) store<W>(lambda_out + r * L + base, lambda[r]);
    store<W>(accepted + base, ones_where<W>(fails == 0));
  }
}

}  // namespace
}  // namespace modopt::simulation::kernels
