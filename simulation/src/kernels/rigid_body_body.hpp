#pragma once
// rigid_rhs's body (rigid_body.hpp), included once by each level's translation unit.
#include "node_sweep_body.hpp"
#include "rigid_body.hpp"

namespace modopt::simulation::kernels {
namespace {

template <int W>
inline void rigid_rhs_body(const RigidBodyConstants& body, const double* y, const double* force,
                           const double* moment, double* out) {
  using V = Lanes<W>;
  auto at = [](const double* p, int j, int base) { return load<W>(p + j * kLanes + base); };
  const double* is = body.inertia;
  const double* inv = body.inertia_inverse;
  for (int base = 0; base < kLanes; base += W) {
    // Eigen's Quaternion::normalized (squaredNorm over (x, y, z, w) in SSE2 pairs) and toRotationMatrix.
    const V qw = at(y, 6, base), qx = at(y, 7, base), qy = at(y, 8, base), qz = at(y, 9, base);
    const V z2 = (qx * qx + qz * qz) + (qy * qy + qw * qw);
    double squared[W], root[W];
    store<W>(squared, z2);
    for (int l = 0; l < W; ++l) root[l] = __builtin_sqrt(squared[l]);
    const V norm = load<W>(root);
    const auto scaled = z2 > 0;  // Eigen leaves a zero quaternion as it is
    const V x = scaled ? qx / norm : qx, yq = scaled ? qy / norm : qy, z = scaled ? qz / norm : qz,
            w = scaled ? qw / norm : qw;
    const V tx = 2 * x, ty = 2 * yq, tz = 2 * z;
    const V twx = tx * w, twy = ty * w, twz = tz * w, txx = tx * x, txy = ty * x, txz = tz * x;
    const V tyy = ty * yq, tyz = tz * yq, tzz = tz * z;
    const V r00 = 1 - (tyy + tzz), r01 = txy - twz, r02 = txz + twy;
    const V r10 = txy + twz, r11 = 1 - (txx + tzz), r12 = tyz - twx;
    const V r20 = txz - twy, r21 = tyz + twx, r22 = 1 - (txx + tyy);
    const V f0 = at(force, 0, base), f1 = at(force, 1, base), f2 = at(force, 2, base);
    for (int j = 0; j < 3; ++j) store<W>(out + j * kLanes + base, at(y, 3 + j, base));
    store<W>(out + 3 * kLanes + base, (r00 * f0 + r01 * f1 + r02 * f2) / body.mass);
    store<W>(out + 4 * kLanes + base, (r10 * f0 + r11 * f1 + r12 * f2) / body.mass);
    // Eigen's 3×3 product: rows 0 and 1 as an SSE2 pair of column sums, row 2 as a reduction
    // that pairs its last two terms.
    store<W>(out + 5 * kLanes + base, (r20 * f0 + (r21 * f1 + r22 * f2)) / body.mass - body.gravity);
    // q̇ = ½ q ⊗ (0, Ω), from the unnormalised q as Plant::rigid_rhs.
    const V w0 = at(y, 10, base), w1 = at(y, 11, base), w2 = at(y, 12, base);
    store<W>(out + 6 * kLanes + base, -0.5 * (qx * w0 + qy * w1 + qz * w2));
    store<W>(out + 7 * kLanes + base, 0.5 * (qw * w0 + qy * w2 - qz * w1));
    store<W>(out + 8 * kLanes + base, 0.5 * (qw * w1 + qz * w0 - qx * w2));
    store<W>(out + 9 * kLanes + base, 0.5 * (qw * w2 + qx * w1 - qy * w0));
    // I⁻¹ (m − Ω × I Ω)
    // (The products in Eigen's order as above; for a planar structure I_S has no xz, yz terms.)
    const V i0 = is[0] * w0 + is[3] * w1 + is[6] * w2, i1 = is[1] * w0 + is[4] * w1 + is[7] * w2,
            i2 = is[2] * w0 + (is[5] * w1 + is[8] * w2);
    const V d0 = at(moment, 0, base) - (w1 * i2 - w2 * i1), d1 = at(moment, 1, base) - (w2 * i0 - w0 * i2),
            d2 = at(moment, 2, base) - (w0 * i1 - w1 * i0);
    store<W>(out + 10 * kLanes + base, inv[0] * d0 + inv[3] * d1 + inv[6] * d2);
    store<W>(out + 11 * kLanes + base, inv[1] * d0 + inv[4] * d1 + inv[7] * d2);
    store<W>(out + 12 * kLanes + base, inv[2] * d0 + (inv[5] * d1 + inv[8] * d2));
  }
}

}  // namespace
}  // namespace modopt::simulation::kernels
