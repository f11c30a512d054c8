#include "modopt/dock_loads.hpp"

#include "modopt/params.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace modopt {
namespace {

Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d h;
  h << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return h;
}

// The four magnets of a dock in its frame (n, t, z), about the dock point.
std::array<Eigen::Vector3d, 4> magnets(double spacing_m, const DockParams& p) {
  const double t = spacing_m / 2, z = p.cage_height_m / 2;
  return {Eigen::Vector3d(0, t, z), Eigen::Vector3d(0, -t, z), Eigen::Vector3d(0, t, -z), Eigen::Vector3d(0, -t, -z)};
}

// Σ_m (|q|² I − q qᵀ) over the magnets: the dock's rotational stiffness per unit magnet stiffness.
Eigen::Vector3d rotational_stiffness(double spacing_m, const DockParams& p) {
  const double s2 = spacing_m * spacing_m, h2 = p.cage_height_m * p.cage_height_m;
  return {s2 + h2, h2, s2};
}

}  // namespace

std::vector<Dock> docks_of(const Structure& s) {
  std::map<std::pair<int, int>, int> at;
  for (int i = 0; i < s.size(); ++i) at[{s.form().cells[i].col, s.form().cells[i].row}] = i;
  std::vector<Dock> out;
  for (int i = 0; i < s.size(); ++i) {
    const Cell c = s.form().cells[i];
    for (const auto& [dc, dr] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{-1, 0}, std::pair{0, -1}}) {
      const auto it = at.find({c.col + dc, c.row + dr});
      if (it == at.end() || it->second < i) continue;
      Dock d;
      d.first = i, d.second = it->second;
      d.point = (s.positions()[i] + s.positions()[it->second]) / 2;
      const Eigen::Vector3d n(dc, dr, 0), z = Eigen::Vector3d::UnitZ();
      d.frame.col(0) = n, d.frame.col(1) = z.cross(n), d.frame.col(2) = z;
      out.push_back(d);
    }
  }
  return out;
}

std::vector<int> payload_carriers(const Structure& s) {
  std::vector<int> carrier;
  for (std::size_t j = 0; j < s.payload().masses.size(); ++j) {
    const Eigen::Vector3d& q = s.payload_positions()[j];
    int best = 0;
    for (int i = 1; i < s.size(); ++i)
      if ((s.positions()[i] - q).squaredNorm() < (s.positions()[best] - q).squaredNorm()) best = i;
    carrier.push_back(best);  // a mass at a cell's centre is nearest to that cell's module
  }
  return carrier;
}

std::vector<Vector6> module_loads(const Structure& s, const std::vector<Eigen::Vector3d>& forces,
                                  const Eigen::Vector3d& w) {
  std::vector<Vector6> loads;
  ModuleLoads(s).compute(forces, w, loads);
  return loads;
}

ModuleLoads::ModuleLoads(const Structure& s)
    : s_(s), inertia_(s.inertia()), own_(s.params().inertia_kg_m2.asDiagonal()), carriers_(payload_carriers(s)) {
  // I_S − (the true inertia) = Σ m x y in the xy entries: the product of inertia that the paper's
  // I_S omits. Its moment is shared equally, so that the loads balance the motion exactly.
  double xy = 0, payload_xy = 0;
  for (const Eigen::Vector3d& r : s.positions()) xy += r.x() * r.y();
  for (std::size_t j = 0; j < s.payload().masses.size(); ++j)
    payload_xy += s.payload().masses[j].mass_kg * s.payload_positions()[j].x() * s.payload_positions()[j].y();
  omitted_.setZero();
  omitted_(0, 1) = omitted_(1, 0) = s.params().mass_kg * xy + payload_xy;
}

void ModuleLoads::compute(const std::vector<Eigen::Vector3d>& forces, const Eigen::Vector3d& w,
                          std::vector<Vector6>& loads) const {
  const int n = s_.size();
  if (static_cast<int>(forces.size()) != n)
    throw std::invalid_argument("module loads: " + std::to_string(forces.size()) + " module forces for " +
                                std::to_string(n) + " modules");
  const double m = s_.params().mass_kg;
  const auto& r = s_.positions();
  const auto& q = s_.payload_positions();
  const std::vector<PointMass>& payload = s_.payload().masses;
  Eigen::Vector3d total = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) total += forces[i], moment += r[i].cross(forces[i]);
  // The motion of Sec. II: M a = ΣF + M g, I_S α = ΣM − ω × I_S ω. Gravity pulls every mass in
  // proportion to it, as the motion does, so it loads no dock.
  const Eigen::Matrix3d& is = s_.inertia();
  const Eigen::Vector3d a = total / s_.total_mass_kg();
  const Eigen::Vector3d alpha = inertia_.solve(moment - w.cross(is * w));
  const auto acceleration_at = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return a + alpha.cross(p) + w.cross(w.cross(p));
  };
  const auto rotation_load = [&](const Eigen::Matrix3d& own) -> Eigen::Vector3d {
    return own * alpha + w.cross(own * w);
  };
  const Eigen::Vector3d shared = rotation_load(omitted_) / n;
  loads.resize(n);
  for (int i = 0; i < n; ++i) {
    loads[i].head<3>() = m * acceleration_at(r[i]) - forces[i];
    loads[i].tail<3>() = rotation_load(own_) + shared;
  }
  // Each payload mass rides on its carrier module: the docks move it with that module.
  for (std::size_t j = 0; j < payload.size(); ++j) {
    const int i = carriers_[j];
    const Eigen::Vector3d f = payload[j].mass_kg * acceleration_at(q[j]);
    loads[i].head<3>() += f;
    loads[i].tail<3>() += rotation_load(payload[j].inertia_kg_m2.asDiagonal()) + (q[j] - r[i]).cross(f);
  }
}

std::vector<Cut> straight_cuts(const Structure& s, const std::vector<Dock>& docks) {
  std::vector<Cut> cuts;
  for (const bool columns : {true, false}) {
    const auto coord = [&](int i) { return columns ? s.form().cells[i].col : s.form().cells[i].row; };
    int lo = coord(0), hi = coord(0);
    for (int i = 0; i < s.size(); ++i) lo = std::min(lo, coord(i)), hi = std::max(hi, coord(i));
    for (int line = lo; line < hi; ++line) {
      Cut cut;
      cut.between_columns = columns, cut.index = line;
      for (int i = 0; i < s.size(); ++i)
        if (coord(i) <= line) cut.side.push_back(i);
      for (std::size_t e = 0; e < docks.size(); ++e)
        if ((coord(docks[e].first) <= line) != (coord(docks[e].second) <= line))
          cut.docks.push_back(static_cast<int>(e));
      cuts.push_back(std::move(cut));
    }
  }
  return cuts;
}

Vector6 cut_wrench(const Structure& s, const std::vector<Vector6>& loads, const std::vector<int>& side,
                   const Eigen::Vector3d& point) {
  Vector6 w = Vector6::Zero();
  for (const int i : side) {
    w.head<3>() += loads[i].head<3>();
    w.tail<3>() += loads[i].tail<3>() + (s.positions()[i] - point).cross(Eigen::Vector3d(loads[i].head<3>()));
  }
  return w;
}

DockLoadMap::DockLoadMap(const Structure& s, const DockParams& params) : docks_(docks_of(s)), n_(s.size()) {
  params.validate();
  const Eigen::Vector3d rot = rotational_stiffness(s.spacing_m(), params);
  Vector6 local;
  local << 4, 4, 4, rot.x(), rot.y(), rot.z();  // per unit magnet stiffness; only ratios matter
  // Compatibility B_e: the second module's displacement relative to the first at the dock point,
  // (d; φ) = (δ_b − (p − r_b)× θ_b − δ_a + (p − r_a)× θ_a; θ_b − θ_a), and K_e in S.
  for (const Dock& d : docks_) {
    Eigen::Matrix<double, 6, 12> b = Eigen::Matrix<double, 6, 12>::Zero();
    b.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();
    b.block<3, 3>(0, 3) = hat(d.point - s.positions()[d.first]);
    b.block<3, 3>(0, 6) = Eigen::Matrix3d::Identity();
    b.block<3, 3>(0, 9) = -hat(d.point - s.positions()[d.second]);
    b.block<3, 3>(3, 3) = -Eigen::Matrix3d::Identity();
    b.block<3, 3>(3, 9) = Eigen::Matrix3d::Identity();
    Eigen::Matrix<double, 6, 6> q = Eigen::Matrix<double, 6, 6>::Zero();
    q.block<3, 3>(0, 0) = q.block<3, 3>(3, 3) = d.frame;
    const Eigen::Matrix<double, 6, 6> k = q * local.asDiagonal() * q.transpose();
    compatibility_.push_back(b);
    stiffness_.push_back(k);
    wrench_maps_.push_back(k * b);
  }
  // K = Σ Bᵀ K B, with module 0 held (its 6 rigid-body modes): the dock loads of self-balanced
  // module loads do not depend on which module is held.
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t e = 0; e < docks_.size(); ++e) {
    const Eigen::Matrix<double, 12, 12> ke = compatibility_[e].transpose() * stiffness_[e] * compatibility_[e];
    const int modules[2] = {docks_[e].first, docks_[e].second};
    for (int bi = 0; bi < 2; ++bi)
      for (int bj = 0; bj < 2; ++bj)
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) {
            const int row = 6 * modules[bi] + i - 6, col = 6 * modules[bj] + j - 6;
            if (row >= 0 && col >= 0 && ke(6 * bi + i, 6 * bj + j) != 0)
              entries.emplace_back(row, col, ke(6 * bi + i, 6 * bj + j));
          }
  }
  const int size = 6 * (n_ - 1);
  Eigen::SparseMatrix<double> kg(size, size);
  kg.setFromTriplets(entries.begin(), entries.end());
  if (size > 0) {
    solver_.compute(kg);
    if (solver_.info() != Eigen::Success) throw std::logic_error("dock stiffness of a connected form is not definite");
  }
}

std::vector<Vector6> DockLoadMap::dock_wrenches(const std::vector<Vector6>& loads) const {
  std::vector<Vector6> wrenches;
  Workspace work;
  dock_wrenches(loads, wrenches, work);
  return wrenches;
}

void DockLoadMap::dock_wrenches(const std::vector<Vector6>& loads, std::vector<Vector6>& wrenches,
                                Workspace& work) const {
  if (static_cast<int>(loads.size()) != n_)
    throw std::invalid_argument("dock wrenches: " + std::to_string(loads.size()) + " module loads for " +
                                std::to_string(n_) + " modules");
  Eigen::VectorXd& u = work.displacements;
  u.setZero(6 * n_);
  if (n_ > 1) {
    const Eigen::Index size = 6 * (n_ - 1);
    work.rhs.resize(size), work.solved.resize(size);
    for (int i = 1; i < n_; ++i) work.rhs.segment<6>(6 * (i - 1)) = -loads[i];
    // SimplicialLDLT::solve step by step (Eigen 3.4's _solve_impl, the same operations in the same
    // order), with its last permutation out of place: in place it allocates a mask per solve.
    Eigen::VectorXd& y = work.solved;
    const bool permuted = solver_.permutationP().size() > 0;
    if (permuted) y = solver_.permutationP() * work.rhs;
    else y = work.rhs;
    solver_.matrixL().solveInPlace(y);
    y = solver_.vectorD().asDiagonal().inverse() * y;
    solver_.matrixU().solveInPlace(y);
    if (permuted) u.tail(size) = solver_.permutationPinv() * y;
    else u.tail(size) = y;
  }
  wrenches.resize(docks_.size());
  for (std::size_t e = 0; e < docks_.size(); ++e) {
    Eigen::Matrix<double, 12, 1> ue;
    ue << u.segment<6>(6 * docks_[e].first), u.segment<6>(6 * docks_[e].second);
    const Vector6 w = wrench_maps_[e] * ue;  // in S
    wrenches[e] << docks_[e].frame.transpose() * w.head<3>(), docks_[e].frame.transpose() * w.tail<3>();
  }
}

std::array<Eigen::Matrix<double, 3, 6>, 4> magnet_force_maps(double spacing_m, const DockParams& p) {
  const Eigen::Vector3d rot = rotational_stiffness(spacing_m, p);
  const std::array<Eigen::Vector3d, 4> q = magnets(spacing_m, p);
  std::array<Eigen::Matrix<double, 3, 6>, 4> maps;
  for (std::size_t m = 0; m < q.size(); ++m) {
    maps[m].leftCols<3>() = Eigen::Matrix3d::Identity() / 4;
    maps[m].rightCols<3>() = -hat(q[m]) * rot.cwiseInverse().asDiagonal();  // θ × q = −q × θ
  }
  return maps;
}

double dock_utilisation(const Vector6& w, double spacing_m, const DockParams& p) {
  return dock_utilisation(w, magnet_force_maps(spacing_m, p), p);
}

double dock_utilisation(const Vector6& w, const MagnetForceMaps& maps, const DockParams& p) {
  double worst = 0;
  for (const Eigen::Matrix<double, 3, 6>& map : maps) {
    const Eigen::Vector3d f = map * w;
    worst = std::max(worst, std::max(f.x(), 0.0) / p.magnet_pull_n +
                                std::hypot(f.y(), f.z()) / (p.magnet_friction * p.magnet_pull_n));
  }
  return worst;
}

}  // namespace modopt
