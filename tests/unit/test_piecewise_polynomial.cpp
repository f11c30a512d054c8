#define BOOST_TEST_MODULE piecewise_polynomial
#include <boost/test/unit_test.hpp>

#include "modopt/piecewise_polynomial.hpp"
#include "test_support.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

using namespace modopt;

namespace {

double falling(int j, int k) {
  double f = 1;
  for (int i = 0; i < k; ++i) f *= j - i;
  return f;
}

// The oracle: min Σ_s ∫ (x⁗)² dt as an equality-constrained QP in all 8m coefficients, each
// segment in its own unscaled time u ∈ [0, h] (x = Σ a_j u^j: another parametrisation), with
// interpolation, rest-to-rest ends and continuity of derivatives 1..`continuity` at the interior
// knots. Independent of the C^6 construction inside min_snap.
struct SnapQp {
  Eigen::MatrixXd q;  // cost = aᵀ q a
  Eigen::MatrixXd e;  // e a = d
  Eigen::VectorXd d;
};

SnapQp snap_qp(const std::vector<double>& t, const std::vector<double>& x, int continuity) {
  const int m = static_cast<int>(t.size()) - 1, n = 8 * m;
  SnapQp qp{Eigen::MatrixXd::Zero(n, n), {}, {}};
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> rhs;
  const auto deriv = [&](int s, int k, double u) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    for (int j = k; j < 8; ++j) r[8 * s + j] = falling(j, k) * std::pow(u, j - k);
    return r;
  };
  for (int s = 0; s < m; ++s) {
    const double h = t[s + 1] - t[s];
    for (int a = 4; a < 8; ++a)
      for (int b = 4; b < 8; ++b)
        qp.q(8 * s + a, 8 * s + b) = falling(a, 4) * falling(b, 4) * std::pow(h, a + b - 7) / (a + b - 7);
    rows.push_back(deriv(s, 0, 0)), rhs.push_back(x[s]);
    rows.push_back(deriv(s, 0, h)), rhs.push_back(x[s + 1]);
  }
  for (int k = 1; k <= 3; ++k) {
    rows.push_back(deriv(0, k, 0)), rhs.push_back(0);
    rows.push_back(deriv(m - 1, k, t[m] - t[m - 1])), rhs.push_back(0);
  }
  for (int s = 1; s < m; ++s)
    for (int k = 1; k <= continuity; ++k)
      rows.push_back(deriv(s - 1, k, t[s] - t[s - 1]) - deriv(s, k, 0)), rhs.push_back(0);
  qp.e.resize(static_cast<Eigen::Index>(rows.size()), n);
  qp.d.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) qp.e.row(i) = rows[i].transpose(), qp.d[i] = rhs[i];
  return qp;
}

Eigen::VectorXd solve_kkt(const SnapQp& qp) {
  const auto n = qp.q.rows(), c = qp.e.rows();
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + c, n + c);
  kkt.topLeftCorner(n, n) = 2 * qp.q;
  kkt.topRightCorner(n, c) = qp.e.transpose();
  kkt.bottomLeftCorner(c, n) = qp.e;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + c);
  b.tail(c) = qp.d;
  return kkt.completeOrthogonalDecomposition().solve(b).head(n);
}

// min_snap's coefficients in the oracle's parametrisation: a_j = c_j / h^j.
Eigen::VectorXd unscaled(const PiecewisePolynomial& p) {
  const auto& t = p.knots();
  Eigen::VectorXd a(8 * static_cast<Eigen::Index>(p.pieces().size()));
  for (std::size_t s = 0; s < p.pieces().size(); ++s)
    for (int j = 0; j < 8; ++j) a[8 * s + j] = p.pieces()[s][j] / std::pow(t[s + 1] - t[s], j);
  return a;
}

// x^(k)(t) of the oracle's coefficients.
double oracle_eval(const Eigen::VectorXd& a, const std::vector<double>& t, double at, int k) {
  int s = 0;
  while (s + 2 < static_cast<int>(t.size()) && at >= t[s + 1]) ++s;
  const double u = at - t[s];
  double v = 0;
  for (int j = k; j < 8; ++j) v += a[8 * s + j] * falling(j, k) * std::pow(u, j - k);
  return v;
}

}  // namespace

BOOST_AUTO_TEST_CASE(two_waypoints_give_the_rest_to_rest_septic) {
  // x(τ) = x0 + Δ (35 τ⁴ − 84 τ⁵ + 70 τ⁶ − 20 τ⁷), the minimum-snap rest-to-rest polynomial.
  const PiecewisePolynomial p = min_snap({1.0, 3.0}, {0.5, 2.5});
  const double expected[8] = {0.5, 0, 0, 0, 2 * 35.0, 2 * -84.0, 2 * 70.0, 2 * -20.0};
  for (int j = 0; j < 8; ++j) BOOST_TEST(p.pieces()[0][j] == expected[j], boost::test_tools::tolerance(1e-9));
  BOOST_TEST(p.eval(2.0) == 1.5, boost::test_tools::tolerance(1e-12));                           // symmetric midpoint
  BOOST_TEST(p.eval(2.0, 1) == (2.0 / 2.0) * 35.0 / 16.0, boost::test_tools::tolerance(1e-12));  // Δ/h · 35/16
  BOOST_TEST(p.eval(0.0) == 0.5);  // held before the first knot and after the last
  BOOST_TEST(p.eval(9.0) == 2.5, boost::test_tools::tolerance(1e-12));
  for (int k = 1; k <= 3; ++k) BOOST_TEST(std::abs(p.eval(1.0, k)) + std::abs(p.eval(3.0, k)) < 1e-9);
}

BOOST_AUTO_TEST_CASE(equals_the_kkt_solution_of_the_snap_qp) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> gap(0.3, 2.5), value(-2, 2);
  for (int m : {1, 2, 3, 5, 8}) {
    std::vector<double> t{0.0}, x{value(rng)};
    for (int s = 0; s < m; ++s) t.push_back(t.back() + gap(rng)), x.push_back(value(rng));
    const PiecewisePolynomial p = min_snap(t, x);
    for (int continuity : {3, 4}) {  // continuous to jerk or to snap: the same minimiser
      const Eigen::VectorXd a = solve_kkt(snap_qp(t, x, continuity));
      for (int k = 0; k <= 4; ++k) {
        double scale = 0;  // the derivative's size along the curve: errors are relative to it
        for (double at = t.front(); at < t.back(); at += 0.0137) scale = std::max(scale, std::abs(p.eval(at, k)));
        for (double at = t.front(); at < t.back(); at += 0.0137)
          BOOST_TEST(std::abs(p.eval(at, k) - oracle_eval(a, t, at, k)) <= 1e-7 * scale, "m " << m << " order " << k);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(continuous_to_the_sixth_derivative_and_minimal_against_perturbations) {
  const std::vector<double> t{0, 0.7, 1.9, 2.4, 4.0}, x{0, 1.5, -0.5, 0.2, 3.0};
  const PiecewisePolynomial p = min_snap(t, x, {0.3, 0, 0}, {-0.2, 0.1, 0});
  BOOST_TEST(p.eval(0, 1) == 0.3, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(p.eval(4.0, 1) == -0.2, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(p.eval(4.0, 2) == 0.1, boost::test_tools::tolerance(1e-9));
  for (std::size_t s = 0; s < t.size(); ++s) BOOST_TEST(p.eval(t[s]) == x[s], boost::test_tools::tolerance(1e-10));
  for (std::size_t s = 1; s + 1 < t.size(); ++s)
    for (int k = 0; k <= 6; ++k) {
      const double before = p.eval(t[s] - 1e-9, k), after = p.eval(t[s] + 1e-9, k);
      BOOST_TEST(std::abs(before - after) < 1e-5 * (1 + std::abs(before)), "knot " << s << " order " << k);
    }
  // The snap cost of min_snap equals the oracle's and grows along every perturbation that keeps
  // the interpolation and continuity to snap (the QP's feasible directions), in both senses.
  const std::vector<double> rest{0, 1.5, -0.5, 0.2, 3.0};
  const PiecewisePolynomial r = min_snap(t, rest);
  const SnapQp qp = snap_qp(t, rest, 4);
  const Eigen::VectorXd a = unscaled(r);
  BOOST_TEST((qp.e * a - qp.d).norm() < 1e-9);
  BOOST_TEST(a.dot(qp.q * a) == r.snap_cost(), boost::test_tools::tolerance(1e-9));
  const Eigen::MatrixXd feasible = Eigen::FullPivLU<Eigen::MatrixXd>(qp.e).kernel();
  BOOST_REQUIRE(feasible.cols() > 0);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd w(feasible.cols());
    for (auto& v : w) v = noise(rng);
    const Eigen::VectorXd dir = feasible * w / (feasible * w).norm();
    for (double eps : {1e-3, -1e-3}) {
      const Eigen::VectorXd b = a + eps * dir;
      BOOST_TEST(b.dot(qp.q * b) > r.snap_cost());
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_knots_are_named) {
  BOOST_TEST(test::contains(test::error_of([] { min_snap({0.0}, {1.0}); }), "at least 2 knots"));
  BOOST_TEST(test::contains(test::error_of([] { min_snap({0.0, 1.0}, {1.0}); }), "2 knots but 1 values"));
  BOOST_TEST(test::contains(test::error_of([] { min_snap({0.0, 1.0, 1.0}, {0, 1, 2}); }), "knot 2"));
  BOOST_TEST(test::contains(test::error_of([] { min_snap({0.0, NAN}, {0, 1}); }), "not finite"));
}

BOOST_AUTO_TEST_CASE(cubic_spline_is_c2_not_a_knot_and_exact_on_cubics) {
  // A cubic through any samples is reproduced exactly: not-a-knot adds no condition it violates.
  const auto cubic = [](double t) { return 0.5 - t + 0.25 * t * t - 0.125 * t * t * t; };
  const std::vector<double> t{0, 0.4, 1.1, 1.5, 2.6, 3.0};
  std::vector<double> x;
  for (double v : t) x.push_back(cubic(v));
  const PiecewisePolynomial p = cubic_spline(t, x);
  for (double at = 0; at <= 3; at += 0.05) {
    BOOST_TEST(p.eval(at) == cubic(at), boost::test_tools::tolerance(1e-10));
    BOOST_TEST(p.eval(at, 2) == 0.5 - 0.75 * at, boost::test_tools::tolerance(1e-8));
  }
  // Any samples: C² at every knot, C³ at the second and the last but one.
  const std::vector<double> y{0, 1, -1, 2, 0.5, 0};
  const PiecewisePolynomial q = cubic_spline(t, y);
  for (std::size_t s = 0; s < t.size(); ++s)
    BOOST_TEST(q.eval(t[s]) + 1 == y[s] + 1, boost::test_tools::tolerance(1e-12));
  for (std::size_t s = 1; s + 1 < t.size(); ++s)
    for (int k = 1; k <= 3; ++k) {
      const double jump = std::abs(q.eval(t[s] - 1e-9, k) - q.eval(t[s] + 1e-9, k));
      const bool continuous = k <= 2 || s == 1 || s == t.size() - 2;
      if (continuous) BOOST_TEST(jump < 1e-5, "knot " << s << " order " << k);
      else BOOST_TEST(jump > 1e-3, "knot " << s << " order " << k);
    }
  // Two samples: the line; three: the parabola.
  const PiecewisePolynomial line = cubic_spline({1, 3}, {2, 6});
  BOOST_TEST(line.eval(2.5) == 5.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(line.eval(2.5, 2) == 0.0);
  const PiecewisePolynomial parabola = cubic_spline({0, 1, 3}, {0, 1, 9});  // x = t²
  BOOST_TEST(parabola.eval(2.0) == 4.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(parabola.eval(0.5, 2) == 2.0, boost::test_tools::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(hermite_takes_the_given_derivatives_at_every_sample) {
  const std::vector<double> t{0, 0.5, 1.7, 2.0}, x{0, 1, 0.5, 2}, v{1, -2, 0.5, 0}, a{0, 3, -1, 4};
  const PiecewisePolynomial cubic = hermite(t, x, v), quintic = hermite(t, x, v, a);
  for (std::size_t s = 0; s < t.size(); ++s)
    for (const double side : {-1e-12, 1e-12}) {
      const double at = std::clamp(t[s] + side, t.front(), t.back());
      BOOST_TEST(cubic.eval(at) + 1 == x[s] + 1, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(cubic.eval(at, 1) + 1 == v[s] + 1, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(quintic.eval(at) + 1 == x[s] + 1, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(quintic.eval(at, 1) + 1 == v[s] + 1, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(quintic.eval(at, 2) + 1 == a[s] + 1, boost::test_tools::tolerance(1e-8));
    }
  BOOST_TEST(test::contains(test::error_of([] { hermite({0, 1}, {0, 1}, {0}); }), "2 knots but 1 values"));
}

// A piecewise polynomial needs one knot more than pieces; the refusal counts both.
BOOST_AUTO_TEST_CASE(knots_and_pieces_that_do_not_fit_are_refused_with_their_counts) {
  using P = PiecewisePolynomial;
  BOOST_TEST(test::error_of([] {
               P({0, 1, 2}, std::vector<P::Coefficients>(3));
             }) == "a piecewise polynomial of 3 pieces has 3 knots (it needs one more knot than pieces, and a piece)");
  BOOST_TEST(test::error_of([] { P({0}, {}); }) ==
             "a piecewise polynomial of 0 pieces has 1 knots (it needs one more knot than pieces, and a piece)");
}
