#include "static_cost.hpp"

#include "modopt/allocation/box_interior_ops.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace modopt::search {
namespace {

using allocation::InteriorFound;
using allocation::InteriorPart;
using allocation::InteriorPath;

// Four wrenches as the lanes of one vector (GCC vector extensions). The helpers take and return
// vectors, whose calling convention differs between interior_part's AVX2 clone and its default
// one: they are always inlined (box_interior_ops.hpp says why), lambdas included.
#pragma GCC diagnostic ignored "-Wpsabi"
typedef double Wrenches __attribute__((vector_size(32)));
constexpr int kWrenches = sizeof(Wrenches) / sizeof(double);

template <class V>
__attribute__((always_inline)) inline V gather(const double* p) {  // p[0 .. width) as V, or one double
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
__attribute__((always_inline)) inline void scatter(double* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

// Wrenches j .. j + width of part p through the fast path, by the allocator's own operations
// (box_interior_ops.hpp), so that it accepts what solve_forces would, with the same x and λ.
template <class V>
__attribute__((always_inline)) inline void interior_wrenches(const InteriorPart& part, std::size_t J, std::size_t j,
                                                             const double* scale, StaticCostBuffers::Part& b) {
  V g[9], w[3], lambda[3];
  for (int e = 0; e < 9; ++e) g[e] = V{} + part.gram_inverse[e];  // shared by the wrenches
  for (int row = 0; row < 3; ++row) w[row] = gather<V>(b.w.data() + row * J + j);
  const double* bs = part.b;
  double* x = b.x.data() + j;
  const V failed = allocation::detail::box_interior_ops<V>(
      g, w, part.columns, V{} + part.lo, V{} + part.hi, gather<V>(scale + j), V{} + part.residual_tol,
      [bs](int i, V& b0, V& b1, V& b2)
          __attribute__((always_inline)) { b0 = V{} + bs[3 * i], b1 = V{} + bs[3 * i + 1], b2 = V{} + bs[3 * i + 2]; },
      [ x, J ](int i, V xi) __attribute__((always_inline)) { scatter(x + static_cast<std::size_t>(i) * J, xi); },
      lambda);
  for (int row = 0; row < 3; ++row) scatter(b.lambda.data() + row * J + j, lambda[row]);
  scatter(b.accepted.data() + j, failed == 0 ? V{} + 1.0 : V{});
}

// Part p of every wrench through the fast path, kWrenches at a time. The wrenches are the inner
// index (J of them). Wider vectors where the processor has them; the same operations, so the
// same values (no FMA).
__attribute__((target_clones("avx2", "default"))) void interior_part(const InteriorPart& part, std::size_t J,
                                                                     const double* scale, StaticCostBuffers::Part& b) {
  if (!part.gram_inverse) {
    std::fill(b.accepted.begin(), b.accepted.end(), 0.0);
    return;  // a singular BBᵀ: every solve is the exact solver's
  }
  std::size_t j = 0;
  for (; j + kWrenches <= J; j += kWrenches) interior_wrenches<Wrenches>(part, J, j, scale, b);
  for (; j < J; ++j) interior_wrenches<double>(part, J, j, scale, b);
}

// What the fast path found for part p of wrench j, where the buffers hold it.
InteriorFound found_part(const StaticCostBuffers::Part& b, std::size_t J, std::size_t j) {
  InteriorFound f;
  f.accepted = b.accepted[j] != 0;
  f.x = b.x.data() + j, f.lambda = b.lambda.data() + j, f.stride = static_cast<long>(J);
  return f;
}

// Wrench j through the allocator with what the fast path found: the result and the warm start
// a solve of it would leave.
void solve_found(allocation::Allocator& alloc, const std::vector<Vector6>& ws, std::size_t j, StaticCostBuffers& b) {
  const InteriorFound found[2] = {found_part(b.part[0], ws.size(), j), found_part(b.part[1], ws.size(), j)};
  alloc.solve_forces_found(ws[j], found, b.result);
}

bool all_finite(const std::vector<Vector6>& ws) {
  return std::all_of(ws.begin(), ws.end(), [](const Vector6& w) { return w.allFinite(); });
}

}  // namespace

double static_rotor_norm(const Eigen::VectorXd& forces) {
  double sum = 0;
  for (Eigen::Index i = 0; i < forces.size(); i += 2) sum += forces[i] * forces[i] + forces[i + 1] * forces[i + 1];
  return 0.5 * std::sqrt(sum);
}

void add_static_margins(const Eigen::VectorXd& forces, const ModuleParams& module, RunSummary& r) {
  for (Eigen::Index i = 0; i < forces.size(); i += 2) {
    const double fy = std::abs(forces[i]), fz = forces[i + 1], rotor = 0.25 * std::hypot(fy, fz);
    r.peak_rotor_use = std::fmax(r.peak_rotor_use, rotor / module.rotor_force_max_n);
    r.peak_roll_rad = std::fmax(r.peak_roll_rad, std::atan2(fy, fz));
    if (rotor > module.rotor_force_max_n) r.saturated_rotor_updates += 4;
  }
}

double static_cost(const Structure& s, allocation::Allocator& alloc, const Config& k, const std::vector<Vector6>& ws,
                   double dt, StaticCostBuffers& b) {
  fill_allocation_matrix(s, k, b.a);
  alloc.set_matrix(b.a);
  const InteriorPath* path = alloc.interior_path();
  double cost = 0;
  if (!path || !all_finite(ws)) {  // a backend without the fast path, or a wrench solve refuses
    for (const Vector6& w : ws) {
      alloc.solve_forces(w, b.result);
      if (b.result.status != Outcome::completed) return std::numeric_limits<double>::infinity();
      cost += dt * static_rotor_norm(b.result.forces);
    }
    return cost;
  }
  const std::size_t J = ws.size();
  const int n = path->part[0].columns;
  b.scale.resize(J);
  b.squares.assign(J, 0.0);
  for (std::size_t j = 0; j < J; ++j) b.scale[j] = ws[j].cwiseAbs().maxCoeff();  // as ActiveSetAllocator's
  for (int p = 0; p < 2; ++p) {
    const int* rows = p == 0 ? InteriorPath::kVerticalRows : InteriorPath::kLateralRows;
    StaticCostBuffers::Part& part = b.part[p];
    part.w.resize(3 * J), part.lambda.resize(3 * J);
    part.accepted.resize(J), part.x.resize(static_cast<std::size_t>(n) * J);
    for (int row = 0; row < 3; ++row)
      for (std::size_t j = 0; j < J; ++j) part.w[row * J + j] = ws[j][rows[row]];
    interior_part(path->part[p], J, b.scale.data(), part);
  }
  // Σ_i F_y,i² + F_z,i² in static_rotor_norm's order, so that a wrench the fast path takes costs
  // what its solve would, bit for bit (a wrench set's surrogate is its effort).
  for (int i = 0; i < n; ++i) {
    const double* lateral = b.part[1].x.data() + static_cast<std::size_t>(i) * J;
    const double* vertical = b.part[0].x.data() + static_cast<std::size_t>(i) * J;
    for (std::size_t j = 0; j < J; ++j) b.squares[j] += lateral[j] * lateral[j] + vertical[j] * vertical[j];
  }
  // A wrench the fast path took whole costs ½ (Σ x²)^½ without the allocator. One it did not goes
  // to the allocator, after the wrench before it when that one skipped it: the exact solver
  // starts from the previous wrench's λ, as a solve per wrench would.
  bool allocator_current = true;  // its warm start is the previous wrench's
  for (std::size_t j = 0; j < J; ++j) {
    if (b.part[0].accepted[j] != 0 && b.part[1].accepted[j] != 0) {
      cost += dt * (0.5 * std::sqrt(b.squares[j]));
      allocator_current = false;
      continue;
    }
    if (!allocator_current) solve_found(alloc, ws, j - 1, b);
    solve_found(alloc, ws, j, b);
    if (b.result.status != Outcome::completed) return std::numeric_limits<double>::infinity();
    cost += dt * static_rotor_norm(b.result.forces);
    allocator_current = true;
  }
  return cost;
}

}  // namespace modopt::search
