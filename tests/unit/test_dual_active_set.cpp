#define BOOST_TEST_MODULE dual_active_set
#include <boost/test/unit_test.hpp>

#include "modopt/allocation/allocator.hpp"
#include "modopt/allocation/dual_active_set.hpp"
#include "modopt/form.hpp"
#include "modopt/structure.hpp"
#include "test_support.hpp"

#include <Eigen/Dense>
#include <optional>
#include <random>

using namespace modopt;
using allocation::solve_dual_active_set;

namespace {

struct Qp {
  Eigen::MatrixXd G, E, C;
  Eigen::VectorXd g, e, c;
};

Qp random_qp(std::mt19937& rng, int n, int p, int m) {
  std::normal_distribution<double> v(0, 1);
  Qp qp;
  Eigen::MatrixXd a(n, n);
  for (auto& x : a.reshaped()) x = v(rng);
  qp.G = a * a.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
  qp.g = Eigen::VectorXd::NullaryExpr(n, [&] { return v(rng); });
  qp.E = Eigen::MatrixXd::NullaryExpr(n, p, [&] { return v(rng); });
  qp.e = Eigen::VectorXd::NullaryExpr(p, [&] { return v(rng); });
  qp.C = Eigen::MatrixXd::NullaryExpr(n, m, [&] { return v(rng); });
  qp.c = Eigen::VectorXd::NullaryExpr(m, [&] { return v(rng) + 0.5; });  // often violated at the start
  return qp;
}

// The oracle: every subset of the inequalities taken as equalities, its KKT system solved; the
// optimum is the one point that is feasible with nonnegative multipliers (strict convexity).
std::optional<Eigen::VectorXd> enumerate(const Qp& qp) {
  const int n = static_cast<int>(qp.G.rows()), p = static_cast<int>(qp.E.cols()), m = static_cast<int>(qp.C.cols());
  for (unsigned mask = 0; mask < (1u << m); ++mask) {
    std::vector<int> on;
    for (int j = 0; j < m; ++j)
      if (mask >> j & 1u) on.push_back(j);
    const int k = p + static_cast<int>(on.size());
    if (k > n) continue;
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + k, n + k);
    Eigen::VectorXd rhs(n + k);
    kkt.topLeftCorner(n, n) = qp.G;
    rhs.head(n) = -qp.g;
    for (int i = 0; i < k; ++i) {
      const Eigen::VectorXd col = i < p ? Eigen::VectorXd(qp.E.col(i)) : Eigen::VectorXd(qp.C.col(on[i - p]));
      kkt.block(0, n + i, n, 1) = -col;
      kkt.block(n + i, 0, 1, n) = col.transpose();
      rhs[n + i] = i < p ? qp.e[i] : qp.c[on[i - p]];
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
    if (lu.rank() < n + k) continue;
    const Eigen::VectorXd sol = lu.solve(rhs);
    bool ok = true;
    for (int i = p; i < k; ++i) ok = ok && sol[n + i] >= -1e-9;
    for (int j = 0; j < m; ++j) ok = ok && qp.C.col(j).dot(sol.head(n)) - qp.c[j] >= -1e-9;
    if (ok) return Eigen::VectorXd(sol.head(n));
  }
  return std::nullopt;
}

}  // namespace

BOOST_AUTO_TEST_CASE(agrees_with_the_enumeration_of_active_sets_and_satisfies_kkt) {
  std::mt19937 rng(42);
  int solved = 0, infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 3 + trial % 6, p = trial % 3, m = 2 + trial % 9;
    const Qp qp = random_qp(rng, n, std::min(p, n - 1), m);
    const auto r = solve_dual_active_set(qp.G, qp.g, qp.E, qp.e, qp.C, qp.c);
    const auto oracle = enumerate(qp);
    BOOST_REQUIRE_MESSAGE(r.status != Outcome::iteration_limit, "trial " << trial << ": " << r.message);
    BOOST_TEST((r.status == Outcome::completed) == oracle.has_value(), "trial " << trial << ": " << r.message);
    if (r.status == Outcome::completed && oracle) {
      ++solved;
      BOOST_TEST((r.x - *oracle).norm() < 1e-8 * (1 + oracle->norm()), "trial " << trial);
      const Eigen::VectorXd stationarity =
          qp.G * r.x + qp.g - qp.E * r.equality_multipliers - qp.C * r.inequality_multipliers;
      BOOST_TEST(stationarity.norm() < 1e-9 * (1 + qp.g.norm()));
      BOOST_TEST((qp.E.transpose() * r.x - qp.e).norm() < 1e-9);
      for (int j = 0; j < m; ++j) {
        const double slack = qp.C.col(j).dot(r.x) - qp.c[j];
        BOOST_TEST(slack >= -1e-9);
        BOOST_TEST(r.inequality_multipliers[j] >= 0);
        if (r.inequality_multipliers[j] > 0) BOOST_TEST(std::abs(slack) < 1e-9 * (1 + std::abs(qp.c[j])));  // active
      }
      BOOST_TEST(r.objective == 0.5 * r.x.dot(qp.G * r.x) + qp.g.dot(r.x), boost::test_tools::tolerance(1e-12));
    }
    if (r.status == Outcome::infeasible) {
      ++infeasible;  // the certificate: Eλ + Cμ = 0, μ ≥ 0 and eᵀλ + cᵀμ > 0
      BOOST_TEST((qp.E * r.certificate_equalities + qp.C * r.certificate_inequalities).norm() < 1e-9);
      BOOST_TEST(r.certificate_inequalities.minCoeff() >= 0);
      BOOST_TEST(qp.e.dot(r.certificate_equalities) + qp.c.dot(r.certificate_inequalities) > 0);
    }
  }
  BOOST_TEST(solved > 100);
  BOOST_TEST(infeasible > 10);
}

BOOST_AUTO_TEST_CASE(contradictions_are_proven_infeasible) {
  // x ≥ 1 and −x ≥ 0 in one dimension.
  const Eigen::MatrixXd g = Eigen::MatrixXd::Identity(1, 1);
  Eigen::MatrixXd c(1, 2);
  c << 1, -1;
  const auto r = solve_dual_active_set(g, Eigen::VectorXd::Zero(1), Eigen::MatrixXd(1, 0), Eigen::VectorXd(0), c,
                                       Eigen::Vector2d(1, 0));
  BOOST_TEST((r.status == Outcome::infeasible));
  BOOST_TEST(r.certificate_inequalities.minCoeff() >= 0);
  // Two equal equalities with different values.
  Eigen::MatrixXd e(2, 2);
  e << 1, 1, 0, 0;
  const auto twice = solve_dual_active_set(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Zero(2), e,
                                           Eigen::Vector2d(1, 2), Eigen::MatrixXd(2, 0), Eigen::VectorXd(0));
  BOOST_TEST((twice.status == Outcome::infeasible));
  BOOST_TEST(test::contains(twice.message, "equality 2"));
  BOOST_TEST(test::contains(test::error_of([] {
                              solve_dual_active_set(-Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Zero(2),
                                                    Eigen::MatrixXd(2, 0), Eigen::VectorXd(0), Eigen::MatrixXd(2, 0),
                                                    Eigen::VectorXd(0));
                            }),
                            "not positive definite"));
}

BOOST_AUTO_TEST_CASE(the_box_allocation_of_eq_6_equals_the_dedicated_solvers) {
  // min ½‖x‖² s.t. A x = w and the box of eq. (6), written as general inequalities.
  const Structure s(load_form("rect:2x5"), ModuleParams{});
  const auto limits = allocation::ForceLimits::from(s.params());
  auto box = allocation::make_allocator(allocation::Backend::active_set, limits);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> lateral(-0.3, 0.3), moment(-0.02, 0.02);
  int infeasible = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Config k(10);
    for (auto& bit : k) bit = static_cast<std::uint8_t>(rng() & 1u);
    const Matrix6X a = allocation_matrix(s, k);
    Vector6 w;
    w << lateral(rng), lateral(rng), 0.39 * 10 * (0.6 + trial % 5 * 0.25), moment(rng), moment(rng), moment(rng);
    Eigen::MatrixXd c(20, 40);
    Eigen::VectorXd lower(40);
    c.setZero();
    for (int i = 0; i < 10; ++i) {
      c(2 * i, 4 * i) = 1, lower[4 * i] = -limits.fy_max;           //  Fy ≥ −fy_max
      c(2 * i, 4 * i + 1) = -1, lower[4 * i + 1] = -limits.fy_max;  // −Fy ≥ −fy_max
      c(2 * i + 1, 4 * i + 2) = 1, lower[4 * i + 2] = limits.fz_min;
      c(2 * i + 1, 4 * i + 3) = -1, lower[4 * i + 3] = -limits.fz_max;
    }
    const auto r =
        solve_dual_active_set(Eigen::MatrixXd::Identity(20, 20), Eigen::VectorXd::Zero(20), a.transpose(), w, c, lower);
    box->set_matrix(a);
    allocation::Result ref;
    box->solve(w, ref);
    BOOST_TEST((r.status == ref.status), "trial " << trial << ": " << r.message << " / " << ref.message);
    if (r.status == Outcome::completed && ref.status == Outcome::completed)
      BOOST_TEST((r.x - ref.forces).norm() < 1e-9, "trial " << trial);
    infeasible += r.status == Outcome::infeasible;
  }
  BOOST_TEST(infeasible > 0);
  BOOST_TEST(infeasible < 60);
}

// Data of the wrong size is refused with the sizes given and the sizes G asks for.
BOOST_AUTO_TEST_CASE(wrong_sizes_are_refused_with_the_numbers) {
  const Eigen::MatrixXd G = Eigen::MatrixXd::Identity(3, 3);
  allocation::DualActiveSet solver;
  solver.set_problem(G, 1, 2);
  allocation::DualActiveSetResult out;
  BOOST_TEST(test::error_of([&] {
               solver.solve(Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Zero(3, 1), Eigen::VectorXd::Zero(1),
                            Eigen::MatrixXd::Zero(3, 2), Eigen::VectorXd::Zero(2), 50, false, out);
             }) ==
             "dual active set: got g 2, E 3x1, e 1, C 3x2, c 2; G of set_problem is 3x3 with 1 equalities and 2 "
             "inequalities, which needs g 3, E 3x1, e 1, C 3x2, c 2");
  BOOST_TEST(test::error_of([&] {
               solve_dual_active_set(Eigen::MatrixXd::Identity(3, 2), Eigen::VectorXd::Zero(3), Eigen::MatrixXd(3, 0),
                                     Eigen::VectorXd(0), Eigen::MatrixXd(3, 0), Eigen::VectorXd(0));
             }) == "dual active set: G is 3x2 and g has 3 entries (G must be square, with one entry of g per row)");
}
