#define BOOST_TEST_MODULE allocation_boundary
#include <boost/test/unit_test.hpp>

// Wrenches on the boundary of the reachable set and just either side of it (adversarial finding
// 4): the active-set backend gave iteration-limit from 1e-11 to 1e-6 relative outside. The oracle
// is an LP solved independently here: the largest scale t of a wrench that the box can produce.
// Each 3-row part's reachable set is a zonotope, whose facets are normal to the cross products of
// pairs of its columns, so t is the least σ(u) / uᵀw over those normals u with uᵀw > 0.
#include "modopt/allocation/allocator.hpp"
#include "modopt/config.hpp"
#include "modopt/form.hpp"

#include <Eigen/Geometry>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace modopt;
using namespace modopt::allocation;

namespace {

const ModuleParams kParams{};
const ForceLimits kLimits = ForceLimits::from(kParams);
constexpr int kLateral[3] = {0, 1, 5}, kVertical[3] = {2, 3, 4};  // A's rows of each part

struct Part {
  Eigen::Matrix3Xd b;  // the part's 3 rows of A over its n columns
  double lo, hi;
};

Part part_of(const Matrix6X& a, int which) {
  const int* rows = which == 0 ? kLateral : kVertical;
  const Eigen::Index n = a.cols() / 2;
  Part p{Eigen::Matrix3Xd(3, n), which == 0 ? -kLimits.fy_max : kLimits.fz_min,
         which == 0 ? kLimits.fy_max : kLimits.fz_max};
  for (Eigen::Index i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r) p.b(r, i) = a(rows[r], 2 * i + which);
  return p;
}

double support(const Part& p, const Eigen::Vector3d& u) {  // σ(u) = max uᵀB x over the box
  double s = 0;
  for (Eigen::Index i = 0; i < p.b.cols(); ++i) {
    const double g = u.dot(p.b.col(i));
    s += g > 0 ? g * p.hi : g * p.lo;
  }
  return s;
}

// The zonotope's facet normals (both signs); the part must have rank 3.
std::vector<Eigen::Vector3d> facet_normals(const Part& p) {
  std::vector<Eigen::Vector3d> normals;
  for (Eigen::Index i = 0; i < p.b.cols(); ++i)
    for (Eigen::Index j = i + 1; j < p.b.cols(); ++j) {
      const Eigen::Vector3d u = p.b.col(i).cross(p.b.col(j));
      if (u.norm() <= 1e-9 * p.b.col(i).norm() * p.b.col(j).norm()) continue;  // parallel columns
      normals.push_back(u.normalized());
      normals.push_back(-u.normalized());
    }
  return normals;
}

// The LP: the largest t with t w producible by the part's box (infinite when w = 0).
double largest_feasible_scale(const Part& p, const Eigen::Vector3d& w) {
  double t = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& u : facet_normals(p))
    if (u.dot(w) > 0) t = std::min(t, support(p, u) / u.dot(w));
  return t;
}

double largest_feasible_scale(const Matrix6X& a, const Vector6& w) {
  return std::min(largest_feasible_scale(part_of(a, 0), Eigen::Vector3d(w[0], w[1], w[5])),
                  largest_feasible_scale(part_of(a, 1), Eigen::Vector3d(w[2], w[3], w[4])));
}

bool full_rank_parts(const Matrix6X& a) {
  for (int which : {0, 1})
    if (Eigen::FullPivLU<Eigen::Matrix3Xd>(part_of(a, which).b).rank() < 3) return false;
  return true;
}

struct Tally {
  int inside = 0, outside = 0;
};

// Solves w, whose oracle scale is t, cold (as `modopt allocate`) and checks the outcome.
void check(Allocator& alloc, const Matrix6X& a, const Vector6& w, double t, const std::string& what, Tally& tally) {
  alloc.set_matrix(a);
  Result r;
  alloc.solve(w, r);
  if (t >= 1) {
    ++tally.inside;
    BOOST_TEST((r.status == Outcome::completed), what << ": " << to_string(r.status) << " " << r.message);
  } else {
    ++tally.outside;
    BOOST_TEST((r.status == Outcome::infeasible), what << ": " << to_string(r.status) << " " << r.message);
  }
}

// Calls visit(name, n, trial, A) for 12 random configurations of each of six forms, those whose
// parts have rank 3.
template <class Visit>
void for_random_configurations(std::mt19937& rng, Visit visit) {
  for (const char* spec : {"rect:2x3", "rect:2x5", "square:3", "ring:3", "corner:3", "square:4"}) {
    const Structure s(load_form(spec), kParams);
    const int n = s.size();
    for (int trial = 0; trial < 12; ++trial) {
      Config k(n);
      for (auto& bit : k) bit = rng() & 1U;
      const Matrix6X a = allocation_matrix(s, k);
      if (full_rank_parts(a)) visit(std::string(spec) + " " + to_string(k), n, trial, a);
    }
  }
}

}  // namespace

// The tester's wrench: rect:2x3 in 000111, 1e-6 outside the lateral reachable set, and every
// configuration of rect:2x3 on it (the wrench-set search whose 6 of 64 rows were iteration-limit).
BOOST_AUTO_TEST_CASE(the_testers_wrench_is_infeasible_where_the_lp_says_so) {
  const Structure s(load_form("rect:2x3"), kParams);
  Vector6 w;
  w << -0.4214360630228239, 0.4214360630228239, 2.000002, 0.0, 0.0, 0.07269772094339823;
  auto alloc = make_allocator(Backend::active_set, kLimits);
  Tally tally;
  for (unsigned bits = 0; bits < 64; ++bits) {
    Config k(6);
    for (int i = 0; i < 6; ++i) k[i] = (bits >> (5 - i)) & 1U;
    const Matrix6X a = allocation_matrix(s, k);
    if (!full_rank_parts(a)) continue;  // the oracle needs rank 3; the rank-deficient ones have their own test
    check(*alloc, a, w, largest_feasible_scale(a, w), "config " + to_string(k), tally);
  }
  const Matrix6X a = allocation_matrix(s, parse_config("000111", 6));
  BOOST_TEST(largest_feasible_scale(a, w) < 1 - 1e-7);  // outside by the LP, not by the solver alone
  BOOST_TEST(tally.outside >= 6);
  BOOST_TEST(tally.inside >= 6);
}

// On a facet: the face's own columns (normal to u) anywhere in their box, the others at the bound
// that u favours; moved along u by δ times the wrench's size. The other part asks for hover.
BOOST_AUTO_TEST_CASE(wrenches_just_off_a_facet_are_certified_outside_and_allocated_inside) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto alloc = make_allocator(Backend::active_set, kLimits);
  Tally tally;
  for_random_configurations(rng, [&](const std::string& name, int n, int, const Matrix6X& a) {
    const int which = static_cast<int>(rng() & 1U);
    const Part p = part_of(a, which);
    const std::vector<Eigen::Vector3d> normals = facet_normals(p);
    const Eigen::Vector3d u = normals[rng() % normals.size()];
    Eigen::Vector3d on_face = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const double g = u.dot(p.b.col(i));
      const double x =
          std::abs(g) < 1e-12 * p.b.col(i).norm() ? p.lo + unit(rng) * (p.hi - p.lo) : (g > 0 ? p.hi : p.lo);
      on_face += x * p.b.col(i);
    }
    Vector6 face = Vector6::Zero();
    face[2] = 0.5 * n * kLimits.fz_max;
    const int* rows = which == 0 ? kLateral : kVertical;
    for (int r = 0; r < 3; ++r) face[rows[r]] = on_face[r];
    const double size = face.cwiseAbs().maxCoeff();  // what the tolerance is relative to
    for (double delta : {-1e-6, -1e-9, -1e-11, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5}) {
      Vector6 w = face;
      for (int r = 0; r < 3; ++r) w[rows[r]] += delta * size * u[r];
      const double t = largest_feasible_scale(a, w);
      const std::string what = name + " delta " + format_number(delta);
      BOOST_TEST_REQUIRE(((t >= 1) == (delta < 0)), what << ": oracle t = " << t);
      check(*alloc, a, w, t, what, tally);
    }
  });
  BOOST_TEST(tally.outside > 200);
  BOOST_TEST(tally.inside > 100);
}

// At a vertex of the reachable set (the image of a box vertex, one part or both), scaled by
// 1 ± δ. 1e-11 outside a vertex lies within 1.3x of the residual limit, where neither a certificate
// nor a distribution is in reach (5 of 22 ended in the iteration limit), so outside starts at 1e-10.
BOOST_AUTO_TEST_CASE(wrenches_just_past_a_vertex_are_certified_outside_and_allocated_inside) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto alloc = make_allocator(Backend::active_set, kLimits);
  Tally tally;
  for_random_configurations(rng, [&](const std::string& name, int n, int trial, const Matrix6X& a) {
    Eigen::VectorXd x(2 * n);
    for (Eigen::Index i = 0; i < 2 * n; ++i) {
      const bool fz = i % 2 == 1;
      x[i] = unit(rng) < 0.5 ? (fz ? kLimits.fz_min : -kLimits.fy_max) : (fz ? kLimits.fz_max : kLimits.fy_max);
      if (fz && trial % 2) x[i] = (0.4 + 0.2 * unit(rng)) * kLimits.fz_max;  // the vertical part inside
    }
    const Vector6 vertex = a * x;
    const double t0 = largest_feasible_scale(a, vertex);
    if (std::abs(t0 - 1) > 1e-12) return;  // a box vertex whose image is not a vertex of the set
    for (double delta : {-1e-6, -1e-9, -1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5})
      check(*alloc, a, vertex * (1 + delta), t0 / (1 + delta), name + " delta " + format_number(delta), tally);
  });
  BOOST_TEST(tally.outside > 60);
  BOOST_TEST(tally.inside > 40);
}

// A moment of ±1e308 overflowed the Newton step to NaN and ran to the iteration limit; forces of
// 1e308 were already certified.
BOOST_AUTO_TEST_CASE(wrenches_near_the_largest_double_are_infeasible) {
  const Structure s(load_form("rect:2x3"), kParams);
  const Matrix6X a = allocation_matrix(s, parse_config("001100", 6));
  auto alloc = make_allocator(Backend::active_set, kLimits);
  alloc->set_matrix(a);
  for (int row = 0; row < 6; ++row)
    for (double huge : {1e308, -1e308, std::numeric_limits<double>::max()}) {
      Vector6 w = Vector6::Zero();
      w[2] = 1.0;
      w[row] = huge;
      Result r;
      alloc->solve(w, r);
      BOOST_TEST((r.status == Outcome::infeasible), "row " << row << " " << huge << ": " << r.message);
    }
}
