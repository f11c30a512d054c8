#pragma once
// The operations of reproducible_atan2 and of a module command's roll set point
// (ModuleCommand::for_force), written once for a scalar double and for the SIMD lanes of the
// simulation's kernels, so that every caller runs the same IEEE operations in the same order
// and gets the same bits: the scalar engine, each SIMD level, on any x86-64 (no FMA: the
// project builds with -ffp-contract=off). `Ops` supplies what differs between a double and a
// vector: |v|, the sign-bit test, copysign and the square root (ScalarOps below; the kernels
// define their own). Internal linkage and no library call, so that translation units built
// with different -m flags share no code (docs/performance.md).
//
// atan2(y, x) = ±atan(r) or ±(π/2 − atan r), and π minus those for x < 0, with
// r = min(|x|, |y|)/max(|x|, |y|) in [0, 1]. atan r is fdlibm's s_atan.c (Sun Microsystems,
// 1993, freely distributable): r reduced to t = r, (2r − 1)/(2 + r) or (r − 1)/(r + 1) about
// 0, ½ or 1, atan(c) as a high and a low part, and its degree-11 odd polynomial in t. Every
// branch is a select, so that the lanes need no divergence; zeros, infinities and NaN take the
// same selects (std::atan2's special values, NaN for a NaN operand).
#include <cmath>

namespace modopt::detail {
namespace {

struct ScalarOps {
  static double magnitude(double v) { return std::fabs(v); }
  static bool negative(double v) { return std::signbit(v); }  // -0.0 too
  static double with_sign(double z, double s) { return std::copysign(z, s); }
  static double root(double v) { return std::sqrt(v); }
};

template <class Ops, class V>
inline V reproducible_atan2_ops(V y, V x) {
  constexpr double kAtan[11] = {0x1.555555555550dp-2,  -0x1.999999998ebc4p-3, 0x1.24924920083ffp-3,
                                -0x1.c71c6fe231671p-4, 0x1.745cdc54c206ep-4,  -0x1.3b0f2af749a6dp-4,
                                0x1.10d66a0d03d51p-4,  -0x1.dde2d52defd9ap-5, 0x1.97b4b24760debp-5,
                                -0x1.2b4442c6a6c2fp-5, 0x1.0ad3ae322da11p-6};
  constexpr double kAtanHalfHi = 0x1.dac670561bb4fp-2, kAtanHalfLo = 0x1.a2b7f222f65e2p-56;
  constexpr double kAtanOneHi = 0x1.921fb54442d18p-1, kAtanOneLo = 0x1.1a62633145c07p-55;
  constexpr double kHalfPiHi = 0x1.921fb54442d18p+0, kHalfPiLo = 0x1.1a62633145c07p-54;
  constexpr double kPiHi = 0x1.921fb54442d18p+1, kPiLo = 0x1.1a62633145c07p-53;
  const V zero = V{}, one = zero + 1.0;
  const V ax = Ops::magnitude(x), ay = Ops::magnitude(y);
  const auto swap = ax < ay;
  const V num = swap ? ax : ay, den = swap ? ay : ax;
  V r = num / den;
  r = num == den ? one : r;    // two infinities (two equal finite values give 1 anyway)
  r = num == zero ? zero : r;  // two zeros
  const auto mid = r >= 0.4375, high = r >= 0.6875;
  const V t = (high ? r - 1.0 : mid ? 2.0 * r - 1.0 : r) / (high ? r + 1.0 : mid ? 2.0 + r : one);
  const V c_hi = high ? zero + kAtanOneHi : mid ? zero + kAtanHalfHi : zero;
  const V c_lo = high ? zero + kAtanOneLo : mid ? zero + kAtanHalfLo : zero;
  const V z = t * t, w = z * z;
  const V odd = z * (kAtan[0] + w * (kAtan[2] + w * (kAtan[4] + w * (kAtan[6] + w * (kAtan[8] + w * kAtan[10])))));
  const V even = w * (kAtan[1] + w * (kAtan[3] + w * (kAtan[5] + w * (kAtan[7] + w * kAtan[9]))));
  const V a = c_hi - ((t * (odd + even) - c_lo) - t);  // atan r; c = 0 gives t − t(odd + even) exactly
  // atan r, π/2 − atan r, π − atan r or π/2 + atan r, the constant's low part first.
  const auto negative = Ops::negative(x);
  const V q_hi = swap ? zero + kHalfPiHi : negative ? zero + kPiHi : zero;
  const V q_lo = swap ? zero + kHalfPiLo : negative ? zero + kPiLo : zero;
  const V angle = q_hi + (swap != negative ? q_lo - a : q_lo + a);
  return (x != x) | (y != y) ? x + y : Ops::with_sign(angle, y);
}

// ModuleCommand::for_force's set point: roll = clamp(atan2(−fy, fz), −limit, limit) as
// std::clamp does it, and sin_roll, cos_roll = (−fy, fz)/‖F‖. Returns where those are the
// roll's sine and cosine (‖F‖ > 0 and |roll| < limit); elsewhere the caller takes them from
// the roll.
template <class Ops, class V>
inline auto roll_set_point_ops(V fy, V fz, V limit, V& roll, V& sin_roll, V& cos_roll) {
  const V a = reproducible_atan2_ops<Ops>(-fy, fz), lo = -limit;
  roll = a < lo ? lo : limit < a ? limit : a;
  const V norm = Ops::root(fy * fy + fz * fz);
  sin_roll = -fy / norm;
  cos_roll = fz / norm;
  return (norm > 0) & (Ops::magnitude(roll) < limit);
}

}  // namespace
}  // namespace modopt::detail
