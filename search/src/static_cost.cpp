#include "static_cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace modopt::search {
namespace {

using allocation::InteriorFound;
using allocation::InteriorPart;
using allocation::InteriorPath;

// Part p of every wrench through the fast path, in BoxQp3::solve_interior's operations
// (box_qp3_interior.cpp), so that it accepts what solve_forces would: λ = (BBᵀ)⁻¹w and x = Bᵀλ
// in the box, with the residual within the tolerance. The wrenches are the inner index (J of
// them), so every step is one pass over all of them.
// Wider vectors where the processor has them; the same operations, so the same values (no FMA).
__attribute__((target_clones("avx2", "default"))) void interior_part(const InteriorPart& part, std::size_t J,
                                                                     const double* scale, StaticCostBuffers::Part& b) {
  if (!part.gram_inverse) {
    std::fill(b.accepted.begin(), b.accepted.end(), 0.0);
    return;  // a singular BBᵀ: every solve is the exact solver's
  }
  const double* g = part.gram_inverse;  // column-major
  const double* __restrict w = b.w.data();
  double* __restrict lambda = b.lambda.data();
  for (int row = 0; row < 3; ++row)
    for (std::size_t j = 0; j < J; ++j)
      lambda[row * J + j] = g[row] * w[j] + g[row + 3] * w[J + j] + g[row + 6] * w[2 * J + j];
  double* __restrict r = b.residual.data();
  double* __restrict terms = b.terms.data();
  // The largest excess of an x_i over the box: > 0 exactly where one leaves it (a difference of
  // two distinct doubles is never 0).
  double* __restrict excess = b.accepted.data();
  std::fill(excess, excess + J, -std::numeric_limits<double>::infinity());
  std::copy(w, w + 3 * J, r);
  std::fill(terms, terms + 3 * J, 0.0);
  const double lo = part.lo, hi = part.hi;
  for (int i = 0; i < part.columns; ++i) {
    const double* bi = part.b + 3 * i;
    const double b0 = bi[0], b1 = bi[1], b2 = bi[2];
    const double a0 = std::abs(b0), a1 = std::abs(b1), a2 = std::abs(b2);
    double* __restrict xi = b.x.data() + static_cast<std::size_t>(i) * J;
#pragma GCC ivdep
    for (std::size_t j = 0; j < J; ++j) {
      const double x = b0 * lambda[j] + b1 * lambda[J + j] + b2 * lambda[2 * J + j];
      xi[j] = x;
      excess[j] = std::max(excess[j], std::max(lo - x, x - hi));
      const double ax = std::abs(x);
      r[j] -= x * b0, r[J + j] -= x * b1, r[2 * J + j] -= x * b2;
      terms[j] += ax * a0, terms[J + j] += ax * a1, terms[2 * J + j] += ax * a2;
    }
  }
  for (std::size_t j = 0; j < J; ++j) {
    const double worst = std::max(std::max(std::abs(r[j]), std::abs(r[J + j])), std::abs(r[2 * J + j]));
    const double held = std::max(std::max(terms[j], terms[J + j]), terms[2 * J + j]);
    excess[j] = excess[j] <= 0 && worst <= part.residual_tol * std::max(scale[j], held) ? 1.0 : 0.0;
  }
}

// What the fast path found for part p of wrench j, gathered into `into` (n + 3 values).
InteriorFound found_part(const StaticCostBuffers::Part& b, int n, std::size_t J, std::size_t j, double* into) {
  InteriorFound f;
  f.accepted = b.accepted[j] != 0;
  if (!f.accepted) return f;
  for (int i = 0; i < n; ++i) into[i] = b.x[static_cast<std::size_t>(i) * J + j];
  for (int row = 0; row < 3; ++row) into[n + row] = b.lambda[row * J + j];
  f.x = into, f.lambda = into + n;
  return f;
}

// Wrench j through the allocator with what the fast path found: the result and the warm start
// a solve of it would leave.
void solve_found(allocation::Allocator& alloc, const std::vector<Vector6>& ws, std::size_t j, int n,
                 StaticCostBuffers& b) {
  b.found_x.resize(2 * (static_cast<std::size_t>(n) + 3));
  const InteriorFound found[2] = {found_part(b.part[0], n, ws.size(), j, b.found_x.data()),
                                  found_part(b.part[1], n, ws.size(), j, b.found_x.data() + n + 3)};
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
    part.w.resize(3 * J), part.lambda.resize(3 * J), part.residual.resize(3 * J), part.terms.resize(3 * J);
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
    if (!allocator_current) solve_found(alloc, ws, j - 1, n, b);
    solve_found(alloc, ws, j, n, b);
    if (b.result.status != Outcome::completed) return std::numeric_limits<double>::infinity();
    cost += dt * static_rotor_norm(b.result.forces);
    allocator_current = true;
  }
  return cost;
}

}  // namespace modopt::search
