#pragma once
// The node sweep's body, included once by each level's translation unit and compiled with that
// unit's target flags. Everything here has internal linkage and calls no library function, so
// no code built with one unit's flags can be picked by the linker for another (node_sweep.hpp).
#include "modopt/allocation/box_interior_ops.hpp"
#include "node_sweep.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace modopt::simulation::kernels {
namespace {

// roll_trig.hpp's series, coefficient for coefficient.
constexpr double kS[6] = {-1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880, -1.0 / 39916800, 1.0 / 6227020800};
constexpr double kC[7] = {-1.0 / 2,       1.0 / 24,        -1.0 / 720,        1.0 / 40320,
                          -1.0 / 3628800, 1.0 / 479001600, -1.0 / 87178291200};
constexpr double kMaxRollError = 0.25;

// W doubles (GCC/Clang vector extensions), W the unit's register width: 2 for SSE2, 4 for
// AVX2, 8 for AVX-512. The lanes are swept W at a time, so that the nine accumulators stay in
// registers.
template <int W>
struct Vector {
  typedef double type __attribute__((vector_size(8 * W)));
};
template <int W>
using Lanes = typename Vector<W>::type;

// The helpers below take and return vectors, which GCC warns changes the ABI between units of
// different flags; they have internal linkage and are inlined, so no call crosses a unit.
#pragma GCC diagnostic ignored "-Wpsabi"
template <int W>
inline Lanes<W> load(const double* p) {
  Lanes<W> v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
template <int W>
inline void store(double* p, Lanes<W> v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// W ints, for the per-lane counts and verdicts the kernels return.
template <int W>
struct IntVector {
  typedef int type __attribute__((vector_size(4 * W)));
};
template <int W>
using IntLanes = typename IntVector<W>::type;
template <int W>
inline void store(int* p, IntLanes<W> v) {
  __builtin_memcpy(p, &v, sizeof v);
}
// 1 where a lane's mask (a comparison's -1 or 0) is set, else 0.
template <int W, class Mask>
inline IntLanes<W> ones_where(Mask m) {
  return -__builtin_convertvector(m, IntLanes<W>);
}

// The correctly rounded square root of each lane, as std::sqrt (a negative lane gives the same
// default NaN), in one instruction of the unit's width instead of W scalar ones.
template <int W>
inline Lanes<W> root(Lanes<W> v) {
#if defined(__AVX512F__)
  if constexpr (W == 8) return (Lanes<W>)_mm512_mask_sqrt_pd((__m512d)v, 0xff, (__m512d)v);
#endif
#if defined(__AVX__)
  if constexpr (W == 4) return (Lanes<W>)_mm256_sqrt_pd((__m256d)v);
#endif
#if defined(__SSE2__)
  if constexpr (W == 2) return (Lanes<W>)_mm_sqrt_pd((__m128d)v);
#endif
  for (int l = 0; l < W; ++l) v[l] = __builtin_sqrt(v[l]);
  return v;
}

template <int W>
inline Lanes<W> splat(double s) {
  Lanes<W> v;
  for (int l = 0; l < W; ++l) v[l] = s;
  return v;
}
// Module i's value of a command or geometry array for lanes base .. base + W - 1.
template <int W, bool PerLane>
inline Lanes<W> module_value(const double* p, int i, int base) {
  return PerLane ? load<W>(p + i * kLanes + base) : splat<W>(p[i]);
}

template <int W, bool PerLane>
inline void node_sweep_lanes(const NodeSweepInput& in, NodeSweepOutput& out) {
  static_assert(kLanes % W == 0, "the lanes split into whole registers");
  using V = Lanes<W>;
  const double kp = in.kp, kd = in.kd, ipa = in.inertia_per_arm, fmax = in.force_max;
  for (int base = 0; base < kLanes; base += W) {
    const V zero = {}, one = zero + 1;
    V fx = zero, fy_sum = zero, fz_sum = zero, mx = zero, my = zero, mz = zero, u2 = zero;
    V far = zero, bad = zero;  // roll errors beyond the series' range; rotor pairs out of limits
    V peak = zero - __builtin_inf();
    const V p00 = load<W>(in.p00 + base), p01 = load<W>(in.p01 + base), p10 = load<W>(in.p10 + base),
            p11 = load<W>(in.p11 + base);
    for (int i = 0; i < in.modules; ++i) {
      const V px = module_value<W, PerLane>(in.x, i, base), py = module_value<W, PerLane>(in.y, i, base);
      const V sr = module_value<W, PerLane>(in.sin_ref, i, base), cr = module_value<W, PerLane>(in.cos_ref, i, base);
      const V fy = module_value<W, PerLane>(in.fy, i, base), fz = module_value<W, PerLane>(in.fz, i, base);
      const V ax = module_value<W, PerLane>(in.axis_x, i, base), ay = module_value<W, PerLane>(in.axis_y, i, base);
      const V e0 = load<W>(in.roll_error + i * kLanes + base), e1 = load<W>(in.roll_rate + i * kLanes + base);
      const V e = p00 * e0 + p01 * e1, rate = p10 * e0 + p11 * e1;
      const V e2 = e * e;
      const V se = e * (1 + e2 * (kS[0] + e2 * (kS[1] + e2 * (kS[2] + e2 * (kS[3] + e2 * (kS[4] + e2 * kS[5]))))));
      const V ce =
          1 + e2 * (kC[0] + e2 * (kC[1] + e2 * (kC[2] + e2 * (kC[3] + e2 * (kC[4] + e2 * (kC[5] + e2 * kC[6]))))));
      const V sn = sr * ce + cr * se, cs = cr * ce - sr * se;
      far += (allocation::detail::magnitude(e) <= kMaxRollError) ? zero : one;  // NaN counts as far
      const V thrust = -fy * sn + fz * cs;
      const V quarter = thrust / 4, spread = ipa * -(kp * e + kd * rate);
      const V plus = quarter + spread, minus = quarter - spread;
      bad += ((plus >= 0) & (plus <= fmax)) ? zero : one;
      bad += ((minus >= 0) & (minus <= fmax)) ? zero : one;
      // The scalar sweep's std::max(peak, std::max(plus, minus)), whose NaN plus leaves peak as it is.
      peak = allocation::detail::larger(peak, allocation::detail::larger(plus, minus));
      const V f0 = thrust * (ax * sn), f1 = thrust * (ay * sn), f2 = thrust * cs;
      fx += f0, fy_sum += f1, fz_sum += f2;
      mx += py * f2, my += -px * f2, mz += px * f1 - py * f0;
      u2 += 4 * (quarter * quarter + spread * spread);
    }
    store<W>(out.force[0] + base, fx), store<W>(out.force[1] + base, fy_sum), store<W>(out.force[2] + base, fz_sum);
    store<W>(out.moment[0] + base, mx), store<W>(out.moment[1] + base, my), store<W>(out.moment[2] + base, mz);
    store<W>(out.peak_rotor + base, peak), store<W>(out.u_norm + base, root<W>(u2));
    store<W>(out.rolls_near + base, ones_where<W>(far == 0));
    const IntLanes<W> pairs = __builtin_convertvector(bad, IntLanes<W>);
    store<W>(out.saturated + base, pairs + pairs);  // 2 rotors per pair
  }
}

template <int W>
inline void node_sweep_body(const NodeSweepInput& in, NodeSweepOutput& out) {
  in.per_lane_modules ? node_sweep_lanes<W, true>(in, out) : node_sweep_lanes<W, false>(in, out);
}

}  // namespace
}  // namespace modopt::simulation::kernels
