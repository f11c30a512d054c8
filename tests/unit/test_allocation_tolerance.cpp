#define BOOST_TEST_MODULE allocation_tolerance
#include <boost/test/unit_test.hpp>

// Where eq. (6)'s answer is decided by its tolerance: wrench components no module produces (a
// rank-deficient A), and wrenches too small to be met relative to themselves.
#include "modopt/allocation/allocator.hpp"
#include "modopt/config.hpp"
#include "modopt/form.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <string>

using namespace modopt;
using namespace modopt::allocation;

namespace {

const ModuleParams kParams{};
const ForceLimits kLimits = ForceLimits::from(kParams);

// The left null space of A (the wrench directions no x produces), by SVD: independent of the
// solver's own null-space computation.
Eigen::MatrixXd unreachable_directions(const Matrix6X& a) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullU);
  const auto& sv = svd.singularValues();
  int rank = 0;
  while (rank < sv.size() && sv[rank] > 1e-12 * sv[0]) ++rank;
  return svd.matrixU().rightCols(6 - rank);
}

struct Case {
  std::string form, config;
  Payload payload;
};

}  // namespace

// A line has no Mx and one orientation no Fx (zero rows of A); a line with one rotated module has
// Fy and Mz rows in proportion (a null direction off the axes). A reachable wrench plus a component
// along such a direction: 1e-9 of the wrench's scale is infeasible, naming the part; a twentieth
// of the tolerance is completed with the reachable wrench's forces. Before the fix the regularised
// Newton step amplified that component and ran into the iteration limit (Mx = 1e-9 on line:6, the
// line:4 payload case) or called a within-tolerance Fx infeasible (rect:2x3 "000000").
BOOST_AUTO_TEST_CASE(unreachable_components_are_infeasible_beyond_the_tolerance_and_met_within) {
  PointMass offset;  // off the line's axis of symmetry: the CoM moves and Mx is asked as roundoff
  offset.mass_kg = 0.02, offset.cell = Cell{3, 0};
  const Options options;
  int infeasible = 0, completed = 0;
  for (const Case& c : std::vector<Case>{{"line:6", "000000", {}},
                                         {"line:6", "101101", {}},
                                         {"line:4", "0010", Payload{{offset}}},
                                         {"line:5", "00100", {}},
                                         {"rect:2x3", "000000", {}},
                                         {"rect:2x3", "111111", {}}}) {
    const Structure s(load_form(c.form), kParams, c.payload);
    const Matrix6X a = allocation_matrix(s, parse_config(c.config, s.size()));
    const Eigen::MatrixXd null = unreachable_directions(a);
    BOOST_TEST_REQUIRE(null.cols() >= 1, c.form << " " << c.config);
    const double weight = s.total_mass_kg() * kParams.gravity_m_s2;
    Vector6 reachable = Vector6::Zero();
    reachable[2] = weight;
    Vector6 asked = Vector6::Zero();  // a pitch and a sideways push, less what A cannot produce
    asked << 0.01 * weight, 0.02 * weight, weight, 0.003, 0.002, 0.001;
    const Vector6 pushed = asked - null * (null.transpose() * asked);
    auto alloc = make_allocator(Backend::active_set, kLimits, options);
    alloc->set_matrix(a);
    // Cold (a fresh allocator's first solve, as `modopt allocate`) and warm from the reachable
    // wrench's solution (as along a trajectory).
    for (const auto& [w, cold] : {std::pair{reachable, true}, {reachable, false}, {pushed, true}, {pushed, false}}) {
      Result want;
      if (cold) alloc->set_matrix(a);
      alloc->solve(w, want);
      BOOST_TEST_REQUIRE((want.status == Outcome::completed), c.form << " " << c.config << ": " << want.message);
      for (Eigen::Index k = 0; k < null.cols(); ++k) {
        const Eigen::VectorXd u = null.col(k) / null.col(k).cwiseAbs().maxCoeff();
        const double scale = w.cwiseAbs().maxCoeff();
        Result beyond, within;
        if (cold) alloc->set_matrix(a);
        alloc->solve(w + 1e-9 * scale * u, beyond);
        BOOST_TEST((beyond.status == Outcome::infeasible), c.form << " " << c.config << " direction " << k << ": "
                                                                  << to_string(beyond.status) << " (" << beyond.message
                                                                  << ")");
        ++infeasible;
        const Vector6 near = w + 0.05 * options.tolerance * scale * u;
        if (cold) alloc->set_matrix(a);
        alloc->solve(near, within);
        BOOST_TEST_REQUIRE((within.status == Outcome::completed),
                           c.form << " " << c.config << " direction " << k << ": " << within.message);
        BOOST_TEST((a * within.forces - near).cwiseAbs().maxCoeff() <=
                   residual_limit(options, kLimits, a, near, within.forces));
        BOOST_TEST((within.forces - want.forces).cwiseAbs().maxCoeff() <= 1e-12 * kLimits.fz_max,
                   c.form << " " << c.config);
        ++completed;
      }
    }
  }
  BOOST_TEST(infeasible >= 28);
  BOOST_TEST(completed >= 28);
}

// A vertical part that is Mx only, beyond the tolerance: the reason names the part.
BOOST_AUTO_TEST_CASE(an_unreachable_moment_names_its_part) {
  const Structure s(load_form("line:6"), kParams);
  auto alloc = make_allocator(Backend::active_set, kLimits);
  alloc->set_matrix(allocation_matrix(s, parse_config("000000", s.size())));
  Vector6 w = Vector6::Zero();
  w[2] = s.size() * kParams.mass_kg * kParams.gravity_m_s2;
  w[3] = 1e-9;
  Result r;
  alloc->solve(w, r);
  BOOST_TEST((r.status == Outcome::infeasible), r.message);
  BOOST_TEST(r.message == "wrench outside the reachable set in its vertical (Fz, Mx, My) part");
}

// A zero wrench, and a subnormal one that no rounding of the forces can meet relative to itself,
// are met by every backend (the floor of residual_limit): Ipopt missed the zero wrench by
// 1.1e-16 N against a limit of 3.9e-28, and the exact solver hit its iteration limit at 1e-320.
BOOST_AUTO_TEST_CASE(zero_and_subnormal_wrenches_are_met) {
  const Structure s(load_form("rect:2x3"), kParams);
  const Matrix6X a = allocation_matrix(s, parse_config("010101", s.size()));
  Vector6 subnormal_fz = Vector6::Zero(), subnormal_mx = Vector6::Zero();
  subnormal_fz[2] = 1e-320;
  subnormal_mx[3] = 1e-320;
  for (const auto& name : backend_names()) {
    auto alloc = make_allocator(parse_backend(name), kLimits);
    alloc->set_matrix(a);
    for (const Vector6& w : {Vector6(Vector6::Zero()), subnormal_fz, subnormal_mx}) {
      Result r;
      alloc->solve(w, r);
      BOOST_TEST((r.status == Outcome::completed), name << " " << w.transpose() << ": " << r.message);
      if (r.status == Outcome::completed) BOOST_TEST(r.forces.cwiseAbs().maxCoeff() <= 1e-12, name);
    }
  }
}

// The floor is the rounding of the structure's largest thrust: far below its weight, so a wrench
// that matters is never accepted at x = 0.
BOOST_AUTO_TEST_CASE(the_residual_floor_is_the_rounding_of_the_largest_thrust) {
  const Structure s(load_form("rect:2x3"), kParams);
  const Matrix6X a = allocation_matrix(s, parse_config("010101", s.size()));
  const Options options;
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(a.cols());
  const double floor = std::numeric_limits<double>::epsilon() * s.size() * kLimits.fz_max * std::sqrt(13.0);
  BOOST_TEST(residual_limit(options, kLimits, a, Vector6::Zero(), none) == floor);
  Vector6 hover = Vector6::Zero();
  hover[2] = s.size() * kParams.mass_kg * kParams.gravity_m_s2;
  BOOST_TEST(residual_limit(options, kLimits, a, hover, none) == options.tolerance * hover[2] * std::sqrt(13.0));
}

// A tiny wrench is met as a large one is, relative to itself: Ipopt's tolerances are absolute,
// and ipopt-cone stopped at forces near 0 for Fz from 1e-13 to 3e-9 N (1e-10 N off at 1e-10 N,
// against a limit of 1.6e-15). Every backend gives the exact solver's answer, within 1e-6 of the
// wrench (no bound is active: the minimum-norm solution).
BOOST_AUTO_TEST_CASE(tiny_wrenches_are_met_relative_to_themselves) {
  for (const auto& [form, config] : {std::pair{"rect:2x2", "0000"}, {"rect:2x3", "010101"}}) {
    const Structure s(load_form(form), kParams);
    const Matrix6X a = allocation_matrix(s, parse_config(config, s.size()));
    auto exact = make_allocator(Backend::active_set, kLimits);
    exact->set_matrix(a);
    for (const auto& name : backend_names()) {
      auto alloc = make_allocator(parse_backend(name), kLimits);
      alloc->set_matrix(a);
      for (double size : {1e-13, 1e-12, 3e-12, 1e-11, 1e-10, 1e-9, 3e-9, 1e-8, 1e-6}) {
        Vector6 w = Vector6::Zero();
        w[2] = size;
        w[3] = size / 20;  // a roll moment too: the forces differ between modules
        Result r, want;
        exact->solve(w, want);
        BOOST_REQUIRE(want.status == Outcome::completed);
        alloc->solve(w, r);
        BOOST_TEST((r.status == Outcome::completed), name << " " << form << " Fz " << size << ": " << r.message);
        if (r.status == Outcome::completed)
          BOOST_TEST((r.forces - want.forces).cwiseAbs().maxCoeff() <= 1e-6 * size, name << " " << form << " " << size);
      }
    }
  }
}
