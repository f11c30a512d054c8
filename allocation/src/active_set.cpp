#include "active_set.hpp"

#include <limits>
#include <stdexcept>

namespace modopt::allocation {
namespace {
constexpr const int* kLateralRows = InteriorPath::kLateralRows;    // Fx, Fy, Mz
constexpr const int* kVerticalRows = InteriorPath::kVerticalRows;  // Fz, Mx, My
}  // namespace

void ActiveSetAllocator::set_matrix(const Matrix6X& a) {
  if (a.rows() != 6 || a.cols() % 2 != 0 || a.cols() == 0)
    throw std::invalid_argument("allocation matrix must be 6 x 2n");
  const Eigen::Index n = a.cols() / 2;
  Eigen::Matrix<double, 3, Eigen::Dynamic> lat(3, n), vert(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int r = 0; r < 3; ++r) {
      lat(r, i) = a(kLateralRows[r], 2 * i);
      vert(r, i) = a(kVerticalRows[r], 2 * i + 1);
      if (a(kVerticalRows[r], 2 * i) != 0.0 || a(kLateralRows[r], 2 * i + 1) != 0.0)
        throw std::invalid_argument(
            "active-set allocator: matrix is not a structure allocation matrix "
            "(Fy columns must touch only Fx, Fy, Mz; Fz columns only Fz, Mx, My)");
    }
  }
  a_ = a;
  lateral_.set(lat, -limits_.fy_max, limits_.fy_max);
  vertical_.set(vert, limits_.fz_min, limits_.fz_max);
  interior_.part[0] = vertical_.interior_part(options_.tolerance);
  interior_.part[1] = lateral_.interior_part(options_.tolerance);
}

void ActiveSetAllocator::write_forces(const double* lateral, const double* vertical, Result& out) const {
  const Eigen::Index n = a_.cols() / 2;
  out.forces.resize(2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    out.forces[2 * i] = lateral[i];
    out.forces[2 * i + 1] = vertical[i];
  }
  set_completed(out);
}

void ActiveSetAllocator::set_completed(Result& out) {
  out.status = Outcome::completed;
  out.objective = out.residual = std::numeric_limits<double>::quiet_NaN();
  out.message.clear();
}

void ActiveSetAllocator::solve_forces(const Vector6& w, Result& out) { solve_parts(w, nullptr, out); }

void ActiveSetAllocator::solve_forces_found(const Vector6& w, const InteriorFound found[2], Result& out) {
  solve_parts(w, found, out);
}

void ActiveSetAllocator::take_found(const Vector6& w, const InteriorFound found[2], Result& out) {
  if (!found[0].accepted || !found[1].accepted) throw std::logic_error("take_found: a part was refused");
  if (!w.allFinite()) throw std::invalid_argument("desired wrench is not finite");
  vertical_.take_warm_start(found[0]);
  lateral_.take_warm_start(found[1]);
  set_completed(out);
  out.iterations = 0;
}

void ActiveSetAllocator::solve(const Vector6& w, Result& out) {
  solve_forces(w, out);
  if (out.status != Outcome::completed) return;
  out.objective = 0.5 * out.forces.squaredNorm();
  out.residual = (a_ * out.forces - w).norm();
}

void ActiveSetAllocator::solve_parts(const Vector6& w, const InteriorFound* found, Result& out) {
  const Eigen::Index n = a_.cols() / 2;
  if (n == 0) throw std::logic_error("active-set allocator: set_matrix() was not called");
  if (!w.allFinite()) throw std::invalid_argument("desired wrench is not finite");
  if (!options_.warm_start) lateral_.reset_warm_start(), vertical_.reset_warm_start();
  int it_lat = 0, it_vert = 0;
  const double scale = w.cwiseAbs().maxCoeff();  // each part is held to the whole wrench's scale
  const Outcome s_vert = vertical_.solve(Eigen::Vector3d(w[2], w[3], w[4]), scale, options_.tolerance,
                                         options_.max_iterations, it_vert, found ? &found[0] : nullptr);
  const Outcome s_lat = s_vert == Outcome::completed
                            ? lateral_.solve(Eigen::Vector3d(w[0], w[1], w[5]), scale, options_.tolerance,
                                             options_.max_iterations, it_lat, found ? &found[1] : nullptr)
                            : s_vert;
  if (s_vert == Outcome::completed && s_lat == Outcome::completed) {
    write_forces(lateral_.x().data(), vertical_.x().data(), out);
    out.iterations = it_lat + it_vert;
  } else {
    out.iterations = it_lat + it_vert;
    out.forces.resize(2 * n);
    out.forces.setConstant(std::numeric_limits<double>::quiet_NaN());
    out.status = s_vert != Outcome::completed ? s_vert : s_lat;
    out.objective = out.residual = std::numeric_limits<double>::infinity();
    const char* part = s_vert != Outcome::completed ? "vertical (Fz, Mx, My)" : "lateral (Fx, Fy, Mz)";
    out.message = std::string(out.status == Outcome::infeasible ? "wrench outside the reachable set in its "
                                                                : "iteration limit in the ") +
                  part + " part";
  }
}

}  // namespace modopt::allocation
