#include "modopt/allocation/dual_active_set.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace modopt::allocation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDependent = 1e-12;  // relative: a constraint normal in the span of the active ones
constexpr double kViolation = 1e-10;  // relative: a constraint counts as violated below this

// The factors of Goldfarb–Idnani: J with J Jᵀ = G⁻¹ and Jᵀ N = [R; 0] for the active normals N,
// kept by Givens rotations as constraints enter and leave.
class Factors {
 public:
  explicit Factors(const Eigen::MatrixXd& g) : n_(static_cast<int>(g.rows())), r_(Eigen::MatrixXd::Zero(n_, n_)) {
    const Eigen::LLT<Eigen::MatrixXd> llt(g);
    if (llt.info() != Eigen::Success) throw std::invalid_argument("dual active set: G is not positive definite");
    j_ = llt.matrixU().solve(Eigen::MatrixXd::Identity(n_, n_));  // L⁻ᵀ
  }
  int active() const { return q_; }
  // d = Jᵀ n, the primal step direction z = J₂ d₂ and the dual one r = R⁻¹ d₁.
  void directions(const Eigen::VectorXd& normal, Eigen::VectorXd& d, Eigen::VectorXd& z, Eigen::VectorXd& r) const {
    d = j_.transpose() * normal;
    z = j_.rightCols(n_ - q_) * d.tail(n_ - q_);
    r = r_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solve(d.head(q_));
  }
  // Appends the constraint whose d = Jᵀ n is given; false when its normal depends on the others.
  bool add(Eigen::VectorXd d) {
    for (int k = n_ - 1; k > q_; --k) {  // zero d below position q, rotating J alike
      double c = d[k - 1], s = d[k];
      const double h = std::hypot(c, s);
      if (h == 0) continue;
      d[k] = 0, c /= h, s /= h;
      if (c < 0) c = -c, s = -s, d[k - 1] = -h;
      else d[k - 1] = h;
      const double nu = s / (1 + c);
      for (int i = 0; i < n_; ++i) {
        const double t1 = j_(i, k - 1), t2 = j_(i, k);
        j_(i, k - 1) = t1 * c + t2 * s;
        j_(i, k) = nu * (t1 + j_(i, k - 1)) - t2;
      }
    }
    if (std::abs(d[q_]) <= kDependent * std::max(1.0, d.head(q_ + 1).norm())) return false;
    r_.col(q_).head(q_ + 1) = d.head(q_ + 1);
    ++q_;
    return true;
  }
  // Removes the active constraint at position k and restores R to triangular form.
  void drop(int k) {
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
      for (int i = 0; i < n_; ++i) {
        const double t1 = j_(i, row), t2 = j_(i, row + 1);
        j_(i, row) = t1 * c + t2 * s;
        j_(i, row + 1) = nu * (j_(i, row) + t1) - t2;
      }
    }
  }

 private:
  int n_;
  int q_ = 0;
  Eigen::MatrixXd j_, r_;
};

}  // namespace

DualActiveSetResult solve_dual_active_set(const Eigen::MatrixXd& G, const Eigen::VectorXd& g, const Eigen::MatrixXd& E,
                                          const Eigen::VectorXd& e, const Eigen::MatrixXd& C, const Eigen::VectorXd& c,
                                          int max_iterations) {
  const Eigen::Index n = G.rows(), p = E.cols(), m = C.cols();
  if (G.cols() != n || g.size() != n || E.rows() != n || e.size() != p || C.rows() != n || c.size() != m)
    throw std::invalid_argument("dual active set: the sizes of G, g, E, e, C and c disagree");
  DualActiveSetResult out;
  Factors f(G);
  Eigen::VectorXd x = -G.llt().solve(g);
  std::vector<Eigen::Index> active;  // constraint ids: 0..p-1 equalities, p + j inequality j
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n + 1), d, z, r;
  const auto finish = [&](Outcome status, std::string message) {
    out.status = status, out.message = std::move(message), out.x = x;
    out.equality_multipliers = Eigen::VectorXd::Zero(p), out.inequality_multipliers = Eigen::VectorXd::Zero(m);
    for (std::size_t k = 0; k < active.size(); ++k)
      (active[k] < p ? out.equality_multipliers[active[k]] : out.inequality_multipliers[active[k] - p]) = u[k];
    out.objective = 0.5 * x.dot(G * x) + g.dot(x);
    return out;
  };

  for (Eigen::Index i = 0; i < p; ++i) {  // the equalities, each held from here on
    const Eigen::VectorXd np = E.col(i);
    f.directions(np, d, z, r);
    const double curvature = z.dot(np);
    const double step = curvature > kDependent * d.squaredNorm() ? (e[i] - np.dot(x)) / curvature : 0.0;
    x += step * z;
    u.head(f.active()) -= step * r;
    u[f.active()] = step;
    if (!f.add(d)) {  // depends on earlier equalities: consistent, or no x satisfies them
      if (std::abs(np.dot(x) - e[i]) > kViolation * std::max({1.0, std::abs(e[i]), np.norm() * x.norm()}))
        return finish(Outcome::infeasible, "equality " + std::to_string(i + 1) + " contradicts the earlier ones");
      u[f.active()] = 0;
      continue;
    }
    active.push_back(i);
  }

  while (true) {
    if (++out.iterations > max_iterations)
      return finish(Outcome::iteration_limit, "no solution within " + std::to_string(max_iterations) + " iterations");
    Eigen::Index worst = -1;  // the most violated inequality
    double worst_slack = 0;
    for (Eigen::Index j = 0; j < m; ++j) {
      const double slack = C.col(j).dot(x) - c[j];
      const double tol = kViolation * std::max({1.0, std::abs(c[j]), C.col(j).norm() * x.norm()});
      if (slack < -tol && slack < worst_slack) worst = j, worst_slack = slack;
    }
    if (worst < 0) return finish(Outcome::completed, "");
    const Eigen::VectorXd np = C.col(worst);
    double added = 0;  // the entering constraint's multiplier
    while (true) {
      f.directions(np, d, z, r);
      double dual_step = kInf;
      int leaving = -1;
      for (int k = 0; k < f.active(); ++k)
        if (active[k] >= p && r[k] > 0 && u[k] / r[k] < dual_step) dual_step = u[k] / r[k], leaving = k;
      const double curvature = z.dot(np);
      const double slack = np.dot(x) - c[worst];
      const double primal_step = curvature > kDependent * d.squaredNorm() ? -slack / curvature : kInf;
      const double step = std::min(dual_step, primal_step);
      if (step == kInf) {  // np is a combination of the active normals that cannot be met
        out.certificate_equalities = Eigen::VectorXd::Zero(p), out.certificate_inequalities = Eigen::VectorXd::Zero(m);
        out.certificate_inequalities[worst] = 1;
        for (int k = 0; k < f.active(); ++k)
          (active[k] < p ? out.certificate_equalities[active[k]] : out.certificate_inequalities[active[k] - p]) = -r[k];
        return finish(Outcome::infeasible, "inequality " + std::to_string(worst + 1) + " cannot hold with the active ones");
      }
      u.head(f.active()) -= step * r;
      added += step;
      if (primal_step < kInf) x += step * z;
      if (step == primal_step) {
        if (!f.add(d)) return finish(Outcome::iteration_limit, "a dependent constraint entered (numerical breakdown)");
        u[f.active() - 1] = added;
        active.push_back(p + worst);
        break;
      }
      f.drop(leaving);  // its multiplier reached zero
      for (int k = leaving; k + 1 <= f.active(); ++k) u[k] = u[k + 1];
      u[f.active()] = 0;
      active.erase(active.begin() + leaving);
    }
  }
}

}  // namespace modopt::allocation
