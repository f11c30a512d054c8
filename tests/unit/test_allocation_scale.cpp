#define BOOST_TEST_MODULE allocation_scale
#include <boost/test/unit_test.hpp>

// Eq. (6) does not depend on the units of force: a robot whose masses, inertias and rotor limits
// are all k times larger flies the same flight with k times the effort. Ipopt's tolerances are
// absolute, and the Ipopt backends failed on 1000 kg modules (adversarial finding 3) until the QP
// went to Ipopt in units of the structure's force (solver_units.hpp). The settings that Ipopt
// cannot meet at any scale are refused.
#include "modopt/allocation/allocator.hpp"
#include "modopt/config.hpp"
#include "modopt/form.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

using namespace modopt;
using namespace modopt::allocation;

namespace {

const Form kFormL = form_from_picture("#..\n#..\n###\n", "L");

ModuleParams scaled(double k) {
  ModuleParams p;
  p.mass_kg *= k;
  p.inertia_kg_m2 *= k;
  p.roll_inertia_kg_m2 *= k;
  p.rotor_force_max_n *= k;
  return p;
}

simulation::Result fly(const ModuleParams& p, Backend backend, const allocation::Options& allocation = {}) {
  const Structure s(kFormL, p);
  const auto trajectory = load_trajectory("lissajous:2");
  simulation::Options o;
  o.allocator = backend;
  o.allocation = allocation;
  return simulation::Simulator(s, *trajectory, o).run(parse_config("00101", 5));
}

}  // namespace

// x0.025, x1000 and x25000 (1000 kg modules, where ipopt failed at t = 0.04 s): each backend's
// effort is k times its own at x1, as active-set's is.
BOOST_AUTO_TEST_CASE(every_backend_scales_its_effort_with_the_robot) {
  for (Backend backend : {Backend::active_set, Backend::ipopt, Backend::ipopt_cone}) {
    const auto base = fly(ModuleParams{}, backend);
    BOOST_TEST_REQUIRE((base.outcome == Outcome::completed), to_string(backend) << ": " << base.reason);
    for (double k : {0.025, 1000.0, 25000.0}) {
      const auto r = fly(scaled(k), backend);
      BOOST_TEST_REQUIRE((r.outcome == Outcome::completed), to_string(backend) << " x" << k << ": " << r.reason);
      BOOST_TEST(std::abs(r.effort_n_s / (k * base.effort_n_s) - 1) < 1e-12, to_string(backend) << " x" << k);
    }
  }
}

// Random wrenches at rotor limits of 1e5 N (Ipopt failed 28 of 120): x uniform in 1.15 times the
// box, so that some lie outside; ipopt gives active-set's verdict and distribution, ipopt-cone
// distributions within the residual limit and a certificate wherever the box has one. A wrench
// that the box and the polyhedron around the cone allow and the cone does not is certified by
// tangent cuts of the thrust circles (cone_certificate.hpp): every ipopt-cone failure is decided.
BOOST_AUTO_TEST_CASE(ipopt_agrees_with_active_set_at_large_rotor_limits) {
  ModuleParams p;
  p.rotor_force_max_n = 1e5;
  const ForceLimits limits = ForceLimits::from(p);
  auto exact = make_allocator(Backend::active_set, limits);
  auto ipopt = make_allocator(Backend::ipopt, limits);
  auto cone = make_allocator(Backend::ipopt_cone, limits);
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> unit(-1.15, 1.15);
  int completed = 0, infeasible = 0;
  for (const char* spec : {"rect:2x3", "corner:3", "line:4", "rect:2x5"}) {
    const Structure s(load_form(spec), p);
    for (int trial = 0; trial < 30; ++trial) {
      Config k(s.size());
      for (auto& bit : k) bit = rng() & 1U;
      const Matrix6X a = allocation_matrix(s, k);
      Eigen::VectorXd x(a.cols());
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        x[i] = i % 2 ? 0.5 * limits.fz_max * (1 + unit(rng)) : limits.fy_max * unit(rng);
        if (trial % 2)  // inside the box: reachable
          x[i] =
              i % 2 ? std::clamp(x[i], limits.fz_min, limits.fz_max) : std::clamp(x[i], -limits.fy_max, limits.fy_max);
      }
      const Vector6 w = a * x;
      exact->set_matrix(a), ipopt->set_matrix(a), cone->set_matrix(a);
      Result re, ri, rc;
      exact->solve(w, re), ipopt->solve(w, ri), cone->solve(w, rc);
      const std::string what = std::string(spec) + " " + to_string(k);
      BOOST_TEST_REQUIRE((re.status == Outcome::completed || re.status == Outcome::infeasible), what);
      BOOST_TEST((ri.status == re.status), what << ": ipopt " << to_string(ri.status) << " " << ri.message);
      if (re.status == Outcome::completed && ri.status == Outcome::completed)
        BOOST_TEST((ri.forces - re.forces).cwiseAbs().maxCoeff() <= 1e-6 * limits.fz_max, what);
      if (re.status == Outcome::infeasible) BOOST_TEST((rc.status == Outcome::infeasible), what << ": " << rc.message);
      if (rc.status == Outcome::solver_failure)
        BOOST_TEST(rc.message.find("the wrench is reachable") != std::string::npos, what << ": " << rc.message);
      if (rc.status == Outcome::completed)
        BOOST_TEST((a * rc.forces - w).cwiseAbs().maxCoeff() <= residual_limit({}, limits, a, w, rc.forces), what);
      completed += re.status == Outcome::completed;
      infeasible += re.status == Outcome::infeasible;
    }
  }
  BOOST_TEST(completed > 30);
  BOOST_TEST(infeasible > 3);
}

// A tolerance of 1e-320 (accepted before) failed both Ipopt backends at t = 0, an ipopt_mu_target
// of 0.0099 ipopt-cone; outside their ranges they are refused with the setting named, and at the
// ends of the ranges every backend flies, within the tolerance of active-set's effort.
BOOST_AUTO_TEST_CASE(tolerances_ipopt_cannot_meet_are_refused_and_the_ranges_fly) {
  const ForceLimits limits = ForceLimits::from(ModuleParams{});
  for (const auto& [tolerance, mu_target, setting] : {std::tuple{1e-320, 1e-14, "tolerance"},
                                                      {1e-15, 1e-14, "tolerance"},
                                                      {1e-12, 0.0099, "ipopt_mu_target"},
                                                      {1e-12, 1e-8, "ipopt_mu_target"}}) {
    allocation::Options o;
    o.tolerance = tolerance, o.ipopt_mu_target = mu_target;
    for (Backend backend : {Backend::active_set, Backend::ipopt, Backend::ipopt_cone}) {
      try {
        make_allocator(backend, limits, o);
        BOOST_ERROR(setting << " accepted");
      } catch (const std::invalid_argument& e) {
        BOOST_TEST(std::string(e.what()).find(setting) != std::string::npos, e.what());
      }
    }
  }
  const double reference = fly(ModuleParams{}, Backend::active_set).effort_n_s;
  for (const auto& [tolerance, mu_target] : {std::pair{1e-14, 1e-14}, {1e-12, 9.9e-9}, {0.0099, 1e-14}}) {
    allocation::Options o;
    o.tolerance = tolerance, o.ipopt_mu_target = mu_target;
    for (Backend backend : {Backend::active_set, Backend::ipopt, Backend::ipopt_cone}) {
      const auto r = fly(ModuleParams{}, backend, o);
      BOOST_TEST_REQUIRE((r.outcome == Outcome::completed), to_string(backend)
                                                                << " " << o.describe() << ": " << r.reason);
      BOOST_TEST(std::abs(r.effort_n_s / reference - 1) < 1e-7, to_string(backend) << " " << o.describe());
    }
  }
}
