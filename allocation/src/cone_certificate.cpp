#include "modopt/allocation/cone_certificate.hpp"

#include "solver_units.hpp"

#include <algorithm>
#include <cmath>

namespace modopt::allocation {
namespace {

constexpr int kPerModule = 5;              // the polyhedron's columns per module
constexpr int kMostCutRounds = 64;         // rounds of tangent cuts before the proof gives up
constexpr double kThrustTolerance = 1e-9;  // relative: a minimiser this close to ‖F_i‖ = T is in the cone

}  // namespace

DualActiveSetResult solve_cone_polyhedron(const Matrix6X& a, const Vector6& w, const ForceLimits& limits,
                                          int max_iterations, const std::vector<TangentCut>& cuts) {
  // The dual active set's tolerances are absolute below 1 (1e-10 of max(1, ...)): as for Ipopt,
  // the wrench goes to it in units of its size (solver_units.hpp; forces, wrench and thrust
  // divided by scale), so that a wrench 1e-6 outside the cone is certified at 1e-6 N as at 1 N.
  // A Farkas direction holds at any positive scale.
  const double scale = solver_force_unit(limits, a, w);
  const Eigen::Index nx = a.cols(), base = kPerModule * nx / 2;
  const double t = limits.tan_roll_max, thrust = limits.thrust_max / scale;
  const double fy_cap = thrust * t / std::sqrt(1 + t * t);  // T sin φ_max
  // Cᵀ x ≥ c, five columns per module (Fy at 2i, Fz at 2i + 1); Fz ≥ 0 follows from the first two.
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(nx, base + static_cast<Eigen::Index>(cuts.size()));
  Eigen::VectorXd bounds = Eigen::VectorXd::Zero(c.cols());
  for (Eigen::Index i = 0; 2 * i < nx; ++i) {
    const Eigen::Index fy = 2 * i, fz = 2 * i + 1, j = kPerModule * i;
    c(fy, j) = -1, c(fz, j) = t;         // tan φ_max Fz − Fy ≥ 0
    c(fy, j + 1) = 1, c(fz, j + 1) = t;  // tan φ_max Fz + Fy ≥ 0
    c(fz, j + 2) = -1, bounds[j + 2] = -thrust;
    c(fy, j + 3) = -1, bounds[j + 3] = -fy_cap;
    c(fy, j + 4) = 1, bounds[j + 4] = -fy_cap;
  }
  for (std::size_t k = 0; k < cuts.size(); ++k) {  // −sin θ Fy_i − cos θ Fz_i ≥ −T
    const Eigen::Index j = base + static_cast<Eigen::Index>(k), i = cuts[k].module;
    c(2 * i, j) = -std::sin(cuts[k].angle_rad), c(2 * i + 1, j) = -std::cos(cuts[k].angle_rad);
    bounds[j] = -thrust;
  }
  DualActiveSetResult r = solve_dual_active_set(Eigen::MatrixXd::Identity(nx, nx), Eigen::VectorXd::Zero(nx),
                                                a.transpose(), w / scale, c, bounds, max_iterations);
  r.x *= scale, r.objective *= scale * scale;  // in newtons again; the multipliers scale with x
  r.equality_multipliers *= scale, r.inequality_multipliers *= scale;
  return r;
}

ConeProof prove_outside_cone(const Matrix6X& a, const Vector6& w, const ForceLimits& limits, int max_iterations) {
  ConeProof proof;
  for (int round = 0;; ++round) {
    proof.result = solve_cone_polyhedron(a, w, limits, max_iterations, proof.cuts);
    if (proof.result.status != Outcome::completed) return proof;
    // The polyhedron holds the cone, so its minimiser, where it lies in the cone, is the cone's.
    // Where a module's force leaves the thrust circle, the tangent at its angle cuts it off.
    bool inside = true;
    for (Eigen::Index i = 0; 2 * i < a.cols(); ++i) {
      const double fy = proof.result.x[2 * i], fz = proof.result.x[2 * i + 1];
      if (std::hypot(fy, fz) <= limits.thrust_max * (1 + kThrustTolerance)) continue;
      inside = false;
      if (round < kMostCutRounds) proof.cuts.push_back({static_cast<int>(i), std::atan2(fy, fz)});
    }
    proof.in_cone = inside;
    if (inside || round == kMostCutRounds) return proof;
  }
}

}  // namespace modopt::allocation
