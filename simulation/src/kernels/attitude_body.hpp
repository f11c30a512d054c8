#pragma once
// The rotation matrix of the lanes' attitudes, shared by the kernels that need it (the rigid
// body's right-hand side, the controller), included by their bodies.
#include "node_sweep_body.hpp"

namespace modopt::simulation::kernels {
namespace {

// Eigen's Quaternion::normalized (squaredNorm over (x, y, z, w) in SSE2 pairs; a zero
// quaternion left as it is) and toRotationMatrix, of (w, x, y, z) = q[0 .. 3]; r[i][k] = R(i, k).
template <int W>
[[gnu::always_inline]] inline void attitude_matrix(const Lanes<W>* q, Lanes<W> (&r)[3][3]) {
  using V = Lanes<W>;
  const V qw = q[0], qx = q[1], qy = q[2], qz = q[3];
  const V z2 = (qx * qx + qz * qz) + (qy * qy + qw * qw);
  const V norm = root<W>(z2);
  const auto scaled = z2 > 0;
  const V x = scaled ? qx / norm : qx, y = scaled ? qy / norm : qy, z = scaled ? qz / norm : qz,
          w = scaled ? qw / norm : qw;
  const V tx = 2 * x, ty = 2 * y, tz = 2 * z;
  const V twx = tx * w, twy = ty * w, twz = tz * w, txx = tx * x, txy = ty * x, txz = tz * x;
  const V tyy = ty * y, tyz = tz * y, tzz = tz * z;
  r[0][0] = 1 - (tyy + tzz), r[0][1] = txy - twz, r[0][2] = txz + twy;
  r[1][0] = txy + twz, r[1][1] = 1 - (txx + tzz), r[1][2] = tyz - twx;
  r[2][0] = txz - twy, r[2][1] = tyz + twx, r[2][2] = 1 - (txx + tyy);
}

}  // namespace
}  // namespace modopt::simulation::kernels
