#pragma once
// roll_errors' body (roll_errors.hpp), included once by each level's translation unit.
#include "node_sweep_body.hpp"
#include "roll_errors.hpp"

namespace modopt::simulation::kernels {
namespace {

template <int W>
[[gnu::always_inline]] inline void roll_errors_body(const RollErrorsInput& in, double* errors, double* roll_end,
                                                    double* zeros) {
  static_assert(kLanes % W == 0, "the lanes split into whole registers");
  using V = Lanes<W>;
  const int n = in.modules;
  for (int base = 0; base < kLanes; base += W) {
    const V f00 = load<W>(in.f00 + base), f01 = load<W>(in.f01 + base), f10 = load<W>(in.f10 + base),
            f11 = load<W>(in.f11 + base);
    V sum = V{};
    for (int i = 0; i < n; ++i) {
      const int at = i * kLanes + base;
      const V set_point = load<W>(in.set_point + at);
      V e0 = load<W>(in.roll + at) - set_point, e1 = load<W>(in.roll_rate + at);
      store<W>(errors + at, e0), store<W>(errors + n * kLanes + at, e1);
      for (int s = 1; s <= in.substeps; ++s) {
        const V next0 = f00 * e0 + f01 * e1, next1 = f10 * e0 + f11 * e1;
        e0 = next0, e1 = next1;
        store<W>(errors + 2 * n * s * kLanes + at, e0), store<W>(errors + (2 * n * s + n) * kLanes + at, e1);
      }
      const V roll = set_point + e0;
      store<W>(roll_end + at, roll);
      sum += roll * 0.0 + e1 * 0.0;
    }
    store<W>(zeros + base, sum);
  }
}

}  // namespace
}  // namespace modopt::simulation::kernels
