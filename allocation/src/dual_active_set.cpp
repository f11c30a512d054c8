#include "modopt/allocation/dual_active_set.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace modopt::allocation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDependent = 1e-12;  // relative: a constraint normal in the span of the active ones
constexpr double kViolation = 1e-10;  // relative: a constraint counts as violated below this

std::string shape(const Eigen::MatrixXd& m) { return std::to_string(m.rows()) + "x" + std::to_string(m.cols()); }

// "g 6, E 6x2, e 2, C 6x12, c 12": the sizes of a solve's data, for a message.
std::string sizes(Eigen::Index g, Eigen::Index e_rows, Eigen::Index e_cols, Eigen::Index e, Eigen::Index c_rows,
                  Eigen::Index c_cols, Eigen::Index c) {
  const auto n = [](Eigen::Index i) { return std::to_string(i); };
  return "g " + n(g) + ", E " + n(e_rows) + "x" + n(e_cols) + ", e " + n(e) + ", C " + n(c_rows) + "x" + n(c_cols) +
         ", c " + n(c);
}

}  // namespace

void DualActiveSet::set_problem(const Eigen::MatrixXd& G, Eigen::Index equalities, Eigen::Index inequalities) {
  if (G.rows() != G.cols()) throw std::invalid_argument("dual active set: G is " + shape(G) + ", not square");
  const Eigen::LLT<Eigen::MatrixXd> llt(G);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("dual active set: G is not positive definite");
  n_ = G.rows(), p_ = equalities, m_ = inequalities;
  g_ = G;
  j0_ = Eigen::MatrixXd::Identity(n_, n_);
  llt.matrixU().solveInPlace(j0_);  // L⁻ᵀ
  j_.resize(n_, n_), r_.resize(n_, n_);
  active_.reserve(n_ + 1), previous_.reserve(n_ + 1);
  previous_.clear();  // a new problem starts cold: its answers must not depend on the last one's
  is_active_.assign(p_ + m_, 0);
  x_.resize(n_), u_.resize(n_ + 1), d_.resize(n_), z_.resize(n_), r_dir_.resize(n_), gx_.resize(n_);
  norms_.resize(m_);
}

void DualActiveSet::directions(const Eigen::Ref<const Eigen::VectorXd>& normal) {
  d_.noalias() = j_.transpose() * normal;
  z_.noalias() = j_.rightCols(n_ - q_) * d_.tail(n_ - q_);
  auto r = r_dir_.head(q_);
  r = d_.head(q_);
  r_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r);
}

bool DualActiveSet::add(Eigen::Index id) {
  for (Eigen::Index k = n_ - 1; k > q_; --k) {  // zero d below position q, rotating J alike
    double c = d_[k - 1], s = d_[k];
    const double h = std::hypot(c, s);
    if (h == 0) continue;
    d_[k] = 0, c /= h, s /= h;
    if (c < 0) c = -c, s = -s, d_[k - 1] = -h;
    else d_[k - 1] = h;
    const double nu = s / (1 + c);
    for (Eigen::Index i = 0; i < n_; ++i) {
      const double t1 = j_(i, k - 1), t2 = j_(i, k);
      j_(i, k - 1) = t1 * c + t2 * s;
      j_(i, k) = nu * (t1 + j_(i, k - 1)) - t2;
    }
  }
  if (std::abs(d_[q_]) <= kDependent * std::max(1.0, d_.head(q_ + 1).norm())) return false;
  r_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  ++q_;
  active_.push_back(id);
  is_active_[id] = 1;
  return true;
}

// Removes the active constraint at position k and restores R to triangular form.
void DualActiveSet::drop(int k) {
  is_active_[active_[k]] = 0;
  active_.erase(active_.begin() + k);
  for (int col = k; col + 1 < q_; ++col) r_.col(col) = r_.col(col + 1);
  r_.col(q_ - 1).setZero();
  --q_;
  for (int row = k; row < q_; ++row) {
    double c = r_(row, row), s = r_(row + 1, row);
    const double h = std::hypot(c, s);
    if (h == 0) continue;
    r_(row + 1, row) = 0, c /= h, s /= h;
    if (c < 0) c = -c, s = -s, r_(row, row) = -h;
    else r_(row, row) = h;
    const double nu = s / (1 + c);
    for (int col = row + 1; col < q_; ++col) {
      const double t1 = r_(row, col), t2 = r_(row + 1, col);
      r_(row, col) = t1 * c + t2 * s;
      r_(row + 1, col) = nu * (t1 + r_(row, col)) - t2;
    }
    for (Eigen::Index i = 0; i < n_; ++i) {
      const double t1 = j_(i, row), t2 = j_(i, row + 1);
      j_(i, row) = t1 * c + t2 * s;
      j_(i, row + 1) = nu * (j_(i, row) + t1) - t2;
    }
  }
  for (int i = k; i < q_; ++i) u_[i] = u_[i + 1];
  u_[q_] = 0;
}

void DualActiveSet::finish(Outcome status, const Eigen::VectorXd& g, DualActiveSetResult& out) {
  out.status = status, out.x = x_;
  out.equality_multipliers.setZero(p_), out.inequality_multipliers.setZero(m_);
  for (int k = 0; k < q_; ++k)
    (active_[k] < p_ ? out.equality_multipliers[active_[k]] : out.inequality_multipliers[active_[k] - p_]) = u_[k];
  gx_.noalias() = g_ * x_;
  out.objective = 0.5 * x_.dot(gx_) + g.dot(x_);
  if (status != Outcome::completed) return;
  out.message.clear();
  previous_.clear();
  for (const Eigen::Index id : active_)
    if (id >= p_) previous_.push_back(id - p_);
}

void DualActiveSet::solve(const Eigen::VectorXd& g, const Eigen::MatrixXd& E, const Eigen::VectorXd& e,
                          const Eigen::MatrixXd& C, const Eigen::VectorXd& c, int max_iterations, bool warm_start,
                          DualActiveSetResult& out) {
  if (g.size() != n_ || E.rows() != n_ || E.cols() != p_ || e.size() != p_ || C.rows() != n_ || C.cols() != m_ ||
      c.size() != m_)
    throw std::invalid_argument(
        "dual active set: got " + sizes(g.size(), E.rows(), E.cols(), e.size(), C.rows(), C.cols(), c.size()) +
        "; G of set_problem is " + std::to_string(n_) + "x" + std::to_string(n_) + " with " + std::to_string(p_) +
        " equalities and " + std::to_string(m_) + " inequalities, which needs " + sizes(n_, n_, p_, p_, n_, m_, m_));
  j_ = j0_, r_.setZero(), q_ = 0;
  active_.clear();
  std::fill(is_active_.begin(), is_active_.end(), 0);
  gx_.noalias() = j0_.transpose() * g;
  x_.noalias() = -j0_ * gx_;  // the unconstrained minimum −G⁻¹g
  u_.setZero();
  out.iterations = 0;
  out.certificate_equalities.setZero(p_), out.certificate_inequalities.setZero(m_);
  if (!warm_start) previous_.clear();
  std::size_t next_previous = 0;
  norms_.setConstant(-1);  // computed when first needed: most constraints are never near violated

  for (Eigen::Index i = 0; i < p_; ++i) {  // the equalities, each held from here on
    directions(E.col(i));
    const double curvature = z_.dot(E.col(i));
    const double step = curvature > kDependent * d_.squaredNorm() ? (e[i] - E.col(i).dot(x_)) / curvature : 0.0;
    x_ += step * z_;
    u_.head(q_) -= step * r_dir_.head(q_);
    u_[q_] = step;
    if (!add(i)) {  // depends on earlier equalities: consistent, or no x satisfies them
      u_[q_] = 0;
      if (std::abs(E.col(i).dot(x_) - e[i]) >
          kViolation * std::max({1.0, std::abs(e[i]), E.col(i).norm() * x_.norm()})) {
        out.message = "equality " + std::to_string(i + 1) + " contradicts the earlier ones";
        return finish(Outcome::infeasible, g, out);
      }
    }
  }

  double x_norm = 0;  // ‖x‖ while the constraints are scanned (x does not change meanwhile)
  const auto violation = [&](Eigen::Index j) {  // the slack when below −tolerance, else 0
    const double slack = C.col(j).dot(x_) - c[j];
    const double floor = -kViolation * std::max(1.0, std::abs(c[j]));
    if (slack >= floor) return 0.0;  // the tolerance below is at least this wide
    if (norms_[j] < 0) norms_[j] = C.col(j).norm();
    return slack < -kViolation * std::max({1.0, std::abs(c[j]), norms_[j] * x_norm}) ? slack : 0.0;
  };
  while (true) {
    x_norm = x_.norm();
    if (++out.iterations > max_iterations) {
      out.message = "no solution within " + std::to_string(max_iterations) + " iterations";
      return finish(Outcome::iteration_limit, g, out);
    }
    Eigen::Index worst = -1;  // a previously active inequality that is violated, else the most violated
    while (worst < 0 && next_previous < previous_.size()) {
      const Eigen::Index j = previous_[next_previous++];
      if (!is_active_[p_ + j] && violation(j) < 0) worst = j;
    }
    if (worst < 0) {
      double worst_slack = 0;
      for (Eigen::Index j = 0; j < m_; ++j) {
        const double slack = violation(j);
        if (slack < worst_slack) worst = j, worst_slack = slack;
      }
    }
    if (worst < 0) return finish(Outcome::completed, g, out);
    const auto np = C.col(worst);
    double added = 0;  // the entering constraint's multiplier
    while (true) {
      directions(np);
      double dual_step = kInf;
      int leaving = -1;
      for (int k = 0; k < q_; ++k)
        if (active_[k] >= p_ && r_dir_[k] > 0 && u_[k] / r_dir_[k] < dual_step)
          dual_step = u_[k] / r_dir_[k], leaving = k;
      const double curvature = z_.dot(np);
      const double slack = np.dot(x_) - c[worst];
      const double primal_step = curvature > kDependent * d_.squaredNorm() ? -slack / curvature : kInf;
      const double step = std::min(dual_step, primal_step);
      if (step == kInf) {  // np is a combination of the active normals that cannot be met
        out.certificate_inequalities[worst] = 1;
        for (int k = 0; k < q_; ++k)
          (active_[k] < p_ ? out.certificate_equalities[active_[k]] : out.certificate_inequalities[active_[k] - p_]) =
              -r_dir_[k];
        out.message = "inequality " + std::to_string(worst + 1) + " cannot hold with the active ones";
        return finish(Outcome::infeasible, g, out);
      }
      u_.head(q_) -= step * r_dir_.head(q_);
      added += step;
      if (primal_step < kInf) x_ += step * z_;
      if (step == primal_step) {
        if (!add(p_ + worst)) {
          out.message = "a dependent constraint entered (numerical breakdown)";
          return finish(Outcome::iteration_limit, g, out);
        }
        u_[q_ - 1] = added;
        break;
      }
      drop(leaving);  // its multiplier reached zero
    }
  }
}

DualActiveSetResult solve_dual_active_set(const Eigen::MatrixXd& G, const Eigen::VectorXd& g, const Eigen::MatrixXd& E,
                                          const Eigen::VectorXd& e, const Eigen::MatrixXd& C, const Eigen::VectorXd& c,
                                          int max_iterations) {
  if (G.rows() != G.cols() || g.size() != G.rows())
    throw std::invalid_argument("dual active set: G is " + shape(G) + " and g has " + std::to_string(g.size()) +
                                " entries (G must be square, with one entry of g per row)");
  DualActiveSet solver;
  solver.set_problem(G, E.cols(), C.cols());
  DualActiveSetResult out;
  solver.solve(g, E, e, C, c, max_iterations, false, out);
  return out;
}

}  // namespace modopt::allocation
