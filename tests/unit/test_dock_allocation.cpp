#define BOOST_TEST_MODULE dock_allocation
#include <boost/test/unit_test.hpp>

#include "modopt/allocation/allocator.hpp"
#include "modopt/allocation/dock_active_set.hpp"
#include "modopt/allocation/dock_constraints.hpp"
#include "modopt/dock_loads.hpp"
#include "modopt/form.hpp"
#include "test_support.hpp"

#include <Eigen/Dense>
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "count_allocations.hpp"  // g_allocations

using namespace modopt;
using allocation::DockConstraints;

namespace {

Structure make(const std::string& spec) { return Structure(load_form(spec), ModuleParams{}); }

Config random_config(int n, std::mt19937& rng) {
  Config k(n);
  for (auto& bit : k) bit = static_cast<std::uint8_t>(rng() & 1u);
  return k;
}

// Forces inside the box (so A x is reachable), around hover with a lateral push.
Eigen::VectorXd random_forces(const Structure& s, std::mt19937& rng) {
  const auto lim = allocation::ForceLimits::from(s.params());
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x(2 * s.size());
  for (int i = 0; i < s.size(); ++i) {
    x[2 * i] = 0.6 * lim.fy_max * u(rng);
    x[2 * i + 1] = lim.fz_max * (0.45 + 0.4 * u(rng));
  }
  return x;
}

Eigen::Vector3d random_spin(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2, 2);
  return {u(rng), u(rng), u(rng)};
}

// The oracle: the dock loads of dock_loads.hpp from the module thrusts in S.
double exact_peak(const Structure& s, const Config& k, const Eigen::VectorXd& x, const Eigen::Vector3d& w,
                  const DockParams& p) {
  std::vector<Eigen::Vector3d> forces;
  for (int i = 0; i < s.size(); ++i)
    forces.push_back(module_rotation(k[i]) * Eigen::Vector3d(0, x[2 * i], x[2 * i + 1]));
  const DockLoadMap map(s, p);
  double peak = 0;
  for (const Vector6& d : map.dock_wrenches(module_loads(s, forces, w)))
    peak = std::max(peak, dock_utilisation(d, s.spacing_m(), p));
  return peak;
}

allocation::Options with_limit(double u) {
  allocation::Options o;
  o.dock_utilisation_max = u;
  return o;
}

// KKT of min ½‖x‖², Eᵀx = e, Cᵀx ≥ c at x with the solver's multipliers (λ, μ): stationarity
// x = Eλ + Cμ, μ ≥ 0, primal feasibility and complementarity. Returns the largest violation,
// relative. (Convex: KKT is sufficient, so this proves x optimal whoever found the multipliers.)
double kkt_violation(const allocation::DockActiveSetAllocator& a, const Eigen::VectorXd& x, const Vector6& w) {
  const Eigen::MatrixXd& E = a.equality_normals();
  const Eigen::MatrixXd& C = a.inequality_normals();
  const Eigen::VectorXd& c = a.inequality_bounds();
  const Eigen::VectorXd& lambda = a.dual().equality_multipliers;
  const Eigen::VectorXd& mu = a.dual().inequality_multipliers;
  double worst = (E.transpose() * x - w).cwiseAbs().maxCoeff() / (1 + w.cwiseAbs().maxCoeff());
  worst = std::max(worst, (E * lambda + C * mu - x).cwiseAbs().maxCoeff() / (1 + x.cwiseAbs().maxCoeff()));
  for (int j = 0; j < C.cols(); ++j) {
    const double slack = C.col(j).dot(x) - c[j], scale = 1 + C.col(j).norm() * x.norm();
    worst = std::max({worst, -slack / scale, -mu[j], mu[j] * std::abs(slack) / scale});
  }
  return worst;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_rows_bound_the_exact_utilisation_from_above_by_at_most_the_polygon) {
  std::mt19937 rng(5);
  const DockParams p;
  const double polygon = 1 / std::cos(M_PI / DockConstraints::kShearFacets);
  for (const std::string spec : {"rect:2x5", "square:3", "data/forms/t-10.txt"}) {
    const Structure s = make(spec.rfind("data/", 0) == 0 ? test::data_path(spec.substr(5)) : spec);
    DockConstraints dc(s, p, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
      const Config k = random_config(s.size(), rng);
      const Matrix6X a = allocation_matrix(s, k);
      dc.set_matrix(a);
      const Eigen::VectorXd x = random_forces(s, rng);
      const Eigen::Vector3d w = random_spin(rng);
      const double exact = exact_peak(s, k, x, w, p);
      BOOST_TEST(dc.peak_utilisation(x, w) == exact, boost::test_tools::tolerance(1e-10));
      // piece value = G x − h + U(1 − margin), per dock the max of its pieces.
      Eigen::VectorXd h;
      dc.bounds(w, h);
      const Eigen::VectorXd pieces = dc.rows() * x - h + Eigen::VectorXd::Constant(h.size(), 1.0 - 1e-7);
      double polygon_peak = 0;
      for (int r = 0; r < pieces.size(); ++r) polygon_peak = std::max(polygon_peak, pieces[r]);
      BOOST_TEST(dc.worst_slack(x, h) == (dc.rows() * x - h).maxCoeff(), boost::test_tools::tolerance(1e-9));
      BOOST_TEST(polygon_peak >= exact * (1 - 1e-12), spec);
      BOOST_TEST(polygon_peak <= exact * polygon * (1 + 1e-12), spec);
    }
  }
}

BOOST_AUTO_TEST_CASE(an_inactive_limit_gives_the_box_allocation_exactly) {
  const Structure s = make("square:3");
  const auto lim = allocation::ForceLimits::from(s.params());
  std::mt19937 rng(7);
  auto box = allocation::make_allocator(allocation::Backend::active_set, lim);
  auto docked = allocation::make_allocator(allocation::Backend::active_set, lim, with_limit(1e6), {&s, DockParams{}});
  for (int trial = 0; trial < 30; ++trial) {
    const Config k = random_config(s.size(), rng);
    const Matrix6X a = allocation_matrix(s, k);
    box->set_matrix(a), docked->set_matrix(a);
    const Vector6 w = a * random_forces(s, rng);
    docked->set_angular_velocity(random_spin(rng));
    allocation::Result r_box, r_dock;
    box->solve(w, r_box), docked->solve(w, r_dock);
    BOOST_REQUIRE((r_box.status == Outcome::completed && r_dock.status == Outcome::completed));
    BOOST_TEST((r_box.forces - r_dock.forces).cwiseAbs().maxCoeff() == 0.0);
    BOOST_TEST(r_dock.dock_utilisation > 0);
    BOOST_TEST(r_dock.worst_dock >= 0);
  }
}

// Random cases with the limit below the box allocation's peak: the dedicated solver meets KKT,
// agrees with Ipopt on the same constraints to 1e-7, and never exceeds the limit it met.
BOOST_AUTO_TEST_CASE(dock_limits_agree_with_ipopt_meet_kkt_and_hold) {
  std::mt19937 rng(11);
  int limited = 0, infeasible = 0;
  for (const std::string spec : {"rect:2x5", "square:3"}) {
    const Structure s = make(spec);
    const auto lim = allocation::ForceLimits::from(s.params());
    auto box = allocation::make_allocator(allocation::Backend::active_set, lim);
    for (int trial = 0; trial < 25; ++trial) {
      const Config k = random_config(s.size(), rng);
      const Matrix6X a = allocation_matrix(s, k);
      const Eigen::Vector3d spin = random_spin(rng);
      const Vector6 w = a * random_forces(s, rng);
      box->set_matrix(a);
      allocation::Result r_box;
      box->solve(w, r_box);
      BOOST_REQUIRE((r_box.status == Outcome::completed));
      const double free_peak = exact_peak(s, k, r_box.forces, spin, DockParams{});
      const double limit = free_peak * (trial % 5 == 4 ? 0.05 : 0.75 + 0.05 * (trial % 5));
      const allocation::DockModel model{&s, DockParams{}};
      allocation::DockActiveSetAllocator dedicated(lim, with_limit(limit), DockConstraints(s, DockParams{}, limit));
      auto ipopt = allocation::make_allocator(allocation::Backend::ipopt, lim, with_limit(limit), model);
      dedicated.set_matrix(a), ipopt->set_matrix(a);
      dedicated.set_angular_velocity(spin), ipopt->set_angular_velocity(spin);
      allocation::Result r, r_ip;
      dedicated.solve(w, r), ipopt->solve(w, r_ip);
      BOOST_TEST_CONTEXT(spec << " trial " << trial << ": " << r.message << " / " << r_ip.message) {
        BOOST_TEST(dedicated.used_dual());
        BOOST_TEST((r.status == r_ip.status));
        if (r.status == Outcome::completed) {
          ++limited;
          BOOST_TEST(r.dock_utilisation <= limit);
          BOOST_TEST(exact_peak(s, k, r.forces, spin, DockParams{}) <= limit);
          BOOST_TEST(kkt_violation(dedicated, r.forces, w) < 1e-9);
          if (r_ip.status == Outcome::completed)
            BOOST_TEST((r.forces - r_ip.forces).cwiseAbs().maxCoeff() < 1e-7 * lim.fz_max);
          BOOST_TEST(r.objective >= r_box.objective);  // a smaller set costs at least as much
        } else if (r.status == Outcome::infeasible) {
          ++infeasible;  // the Farkas certificate: Eλ + Cμ = 0, μ ≥ 0, eᵀλ + cᵀμ > 0
          const auto& d = dedicated.dual();
          const Eigen::VectorXd combo = dedicated.equality_normals() * d.certificate_equalities +
                                        dedicated.inequality_normals() * d.certificate_inequalities;
          BOOST_TEST(combo.norm() < 1e-9 * (1 + d.certificate_inequalities.norm()));
          BOOST_TEST(d.certificate_inequalities.minCoeff() >= 0);
          BOOST_TEST(w.dot(d.certificate_equalities) + dedicated.inequality_bounds().dot(d.certificate_inequalities) >
                     0);
          BOOST_TEST(test::contains(r.message, "Farkas"));
        }
      }
    }
  }
  BOOST_TEST(limited > 20);
  BOOST_TEST(infeasible > 0);
}

BOOST_AUTO_TEST_CASE(a_warm_start_changes_no_answer) {
  const Structure s = make("rect:2x5");
  const auto lim = allocation::ForceLimits::from(s.params());
  std::mt19937 rng(13);
  const Config k = random_config(s.size(), rng);
  const Matrix6X a = allocation_matrix(s, k);
  allocation::Options cold_options = with_limit(0.05);
  cold_options.warm_start = false;
  allocation::DockActiveSetAllocator warm(lim, with_limit(0.05), DockConstraints(s, DockParams{}, 0.05));
  allocation::DockActiveSetAllocator cold(lim, cold_options, DockConstraints(s, DockParams{}, 0.05));
  warm.set_matrix(a), cold.set_matrix(a);
  Eigen::VectorXd x = random_forces(s, rng), dx = 0.01 * random_forces(s, rng);
  int warm_iterations = 0, cold_iterations = 0, dual = 0;
  allocation::Result rw, rc;  // reused, as the simulator does
  for (int step = 0; step < 40; ++step) {
    const Vector6 w = a * (x + std::sin(0.1 * step) * dx);
    const Eigen::Vector3d spin(0.1 * step, 0.5, 1.0);
    warm.set_angular_velocity(spin), cold.set_angular_velocity(spin);
    const long before = g_allocations;
    warm.solve(w, rw);
    const long allocations = g_allocations - before;
    cold.solve(w, rc);
    BOOST_REQUIRE((rw.status == rc.status));
    if (rw.status != Outcome::completed) continue;
    dual += warm.used_dual();
    if (step > 0) BOOST_TEST(allocations == 0, "step " << step);
    BOOST_TEST((rw.forces - rc.forces).cwiseAbs().maxCoeff() < 1e-10);
    warm_iterations += rw.iterations, cold_iterations += rc.iterations;
  }
  BOOST_TEST(dual > 10);
  BOOST_TEST(warm_iterations < cold_iterations);
}

BOOST_AUTO_TEST_CASE(a_dock_limit_needs_a_structure_and_is_stamped_only_when_set) {
  const auto lim = allocation::ForceLimits::from(ModuleParams{});
  BOOST_TEST(test::contains(
      test::error_of([&] { allocation::make_allocator(allocation::Backend::active_set, lim, with_limit(0.5)); }),
      "dock_utilisation_max needs the structure"));
  BOOST_TEST(test::contains(
      test::error_of([&] { allocation::make_allocator(allocation::Backend::active_set, lim, with_limit(-1)); }),
      "dock_utilisation_max must lie in (0, inf)"));
  BOOST_TEST(allocation::Options{}.describe().find("dock") == std::string::npos);
  BOOST_TEST(test::contains(with_limit(0.5).describe(), "dock_utilisation_max=0.5"));
}
