#pragma once
// roll_set_points' body (roll_set_points.hpp), included once by each level's translation unit.
#include "box_interior_body.hpp"
#include "modopt/reproducible_atan2_body.hpp"
#include "roll_set_points.hpp"

namespace modopt::simulation::kernels {
namespace {

// reproducible_atan2_body.hpp's operations on W lanes.
template <int W>
struct LaneOps {
  using V = Lanes<W>;
  using Bits = decltype(V{} < V{});  // the comparisons' masks, so that they combine with them
  static V magnitude(V v) { return allocation::detail::magnitude(v); }
  static Bits negative(V v) { return ((Bits)v & (Bits)splat<W>(-0.0)) != 0; }
  static V with_sign(V z, V s) { return (V)((Bits)magnitude(z) | ((Bits)s & (Bits)splat<W>(-0.0))); }
  static V root(V v) { return kernels::root<W>(v); }
};

template <int W>
inline void roll_set_points_body(int count, const double* fy, const double* fz, double roll_limit_rad, double* roll,
                                 double* sin_roll, double* cos_roll, int* exact) {
  static_assert(kLanes % W == 0, "the lanes split into whole registers");
  using V = Lanes<W>;
  const V limit = splat<W>(roll_limit_rad);
  for (int base = 0; base < count; base += W) {
    V r, s, c;
    const auto ok =
        modopt::detail::roll_set_point_ops<LaneOps<W>>(load<W>(fy + base), load<W>(fz + base), limit, r, s, c);
    store<W>(roll + base, r), store<W>(sin_roll + base, s), store<W>(cos_roll + base, c);
    store<W>(exact + base, ones_where<W>(ok));
  }
}

}  // namespace
}  // namespace modopt::simulation::kernels
