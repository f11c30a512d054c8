#define BOOST_TEST_MODULE lane_allocation
#include <boost/test/unit_test.hpp>

// The allocation fast path's SIMD kernel (simulation/src/kernels/box_interior.hpp), on every
// level this CPU runs, against the active-set allocator it stands in for: each lane's verdict,
// and the forces and warm start of solve_forces_found from it, are solve_forces's, bit for bit;
// take_found, where the kernel accepted both parts, leaves the status and warm start that
// solve_forces_found leaves, and the forces unwritten.
#include "kernels/box_interior.hpp"
#include "modopt/allocation/allocator.hpp"
#include "modopt/form.hpp"
#include "modopt/structure.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

using namespace modopt;
using simulation::kernels::kLanes;
using simulation::kernels::SimdLevel;

namespace {

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_kernel_decides_and_solves_as_the_active_set_allocator) {
  const ModuleParams params;
  const allocation::ForceLimits limits = allocation::ForceLimits::from(params);
  std::mt19937 rng(2525);
  std::uniform_real_distribution<double> unit(-1, 1);
  int accepted = 0, rejected = 0, singular = 0;
  for (SimdLevel level : {SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512}) {
    if (!simulation::kernels::supported(level)) continue;
    for (const char* spec : {"rect:2x5", "square:6", "corner:3"}) {
      const Structure s(load_form(spec), params);
      const int n = s.size();
      // Lane l: a configuration (some with a singular BBᵀ: no fast path), its kernel-path
      // allocator and a reference allocator with the same matrix.
      // A third, `taken`, takes take_found where the kernel accepted both parts.
      std::vector<std::unique_ptr<allocation::Allocator>> path, reference, taken;
      std::vector<double> b[2], gram[2], w[2], x[2], lambda[2];
      for (int p = 0; p < 2; ++p)
        b[p].assign(3 * n * kLanes, 0), gram[p].assign(9 * kLanes, 0), w[p].assign(3 * kLanes, 0),
            x[p].assign(n * kLanes, 0), lambda[p].assign(3 * kLanes, 0);
      bool has_path[kLanes];
      double scale[kLanes];
      std::vector<Vector6> wrenches(kLanes);
      for (int l = 0; l < kLanes; ++l) {
        Config k(n);
        for (auto& bit : k) bit = l == 0 ? 0 : rng() & 1U;  // all zeros: rank-deficient
        Matrix6X a;
        fill_allocation_matrix(s, k, a);
        path.push_back(allocation::make_allocator(allocation::Backend::active_set, limits));
        reference.push_back(allocation::make_allocator(allocation::Backend::active_set, limits));
        taken.push_back(allocation::make_allocator(allocation::Backend::active_set, limits));
        path.back()->set_matrix(a), reference.back()->set_matrix(a), taken.back()->set_matrix(a);
        const allocation::InteriorPath* ip = path.back()->interior_path();
        BOOST_REQUIRE(ip);
        has_path[l] = ip->part[0].gram_inverse && ip->part[1].gram_inverse;
        singular += !has_path[l];
        for (int p = 0; p < 2 && has_path[l]; ++p) {
          for (int e = 0; e < 3 * n; ++e) b[p][e * kLanes + l] = ip->part[p].b[e];
          for (int e = 0; e < 9; ++e) gram[p][e * kLanes + l] = ip->part[p].gram_inverse[e];
        }
      }
      for (int trial = 0; trial < 12; ++trial) {
        // Around hover, pushed further out with the trial: inside the box at first, then not.
        const double push = 0.02 * trial;
        for (int l = 0; l < kLanes; ++l) {
          Vector6& wr = wrenches[l];
          for (int r = 0; r < 6; ++r) wr[r] = push * n * limits.fy_max * unit(rng);
          wr[2] += 0.5 * n * limits.fz_max;
          scale[l] = wr.cwiseAbs().maxCoeff();
          for (int r = 0; r < 3; ++r)
            w[0][r * kLanes + l] = wr[allocation::InteriorPath::kVerticalRows[r]],
                              w[1][r * kLanes + l] = wr[allocation::InteriorPath::kLateralRows[r]];
        }
        int verdict[2][kLanes];
        const allocation::InteriorPath* ip0 = path[1]->interior_path();
        for (int p = 0; p < 2; ++p) {
          simulation::kernels::BoxInteriorInput in;
          in.columns = n, in.b = b[p].data(), in.gram_inverse = gram[p].data(), in.w = w[p].data(), in.scale = scale;
          in.lo = ip0->part[p].lo, in.hi = ip0->part[p].hi, in.residual_tol = ip0->part[p].residual_tol;
          simulation::kernels::box_interior(level, in, x[p].data(), lambda[p].data(), verdict[p]);
        }
        for (int l = 0; l < kLanes; ++l) {
          allocation::Result want, got;
          reference[l]->solve_forces(wrenches[l], want);
          if (has_path[l]) {
            std::vector<double> found_x[2], found_lambda[2];
            allocation::InteriorFound found[2];
            for (int p = 0; p < 2; ++p) {
              found[p].accepted = verdict[p][l] != 0;
              for (int i = 0; i < n; ++i) found_x[p].push_back(x[p][i * kLanes + l]);
              for (int r = 0; r < 3; ++r) found_lambda[p].push_back(lambda[p][r * kLanes + l]);
              found[p].x = found_x[p].data(), found[p].lambda = found_lambda[p].data();
            }
            path[l]->solve_forces_found(wrenches[l], found, got);
            // Its warm start decides the exact solves of the trials after it: their iterations
            // and forces below are solve_forces's only if take_found left λ as it should.
            allocation::Result kept;
            kept.forces = Eigen::VectorXd::Constant(2 * n, -7.0);
            if (found[0].accepted && found[1].accepted) {
              taken[l]->take_found(wrenches[l], found, kept);
              BOOST_TEST((kept.forces.array() == -7.0).all(), "take_found wrote the forces");
            } else {
              taken[l]->solve_forces_found(wrenches[l], found, kept);
              if (want.status == Outcome::completed) BOOST_TEST(same_bits(kept.forces, want.forces));
            }
            BOOST_TEST((kept.status == want.status));
            BOOST_TEST(kept.iterations == want.iterations);
            BOOST_TEST(kept.message == want.message);
          } else {
            path[l]->solve_forces(wrenches[l], got);
          }
          if (has_path[l] && verdict[0][l] && verdict[1][l]) {
            ++accepted;
            BOOST_TEST(want.iterations == 0, spec << " lane " << l << ": the allocator took its fast path too");
          } else {
            ++rejected;
            // Where the kernel refused, so did the allocator's fast path: its exact solver iterated.
            if (has_path[l] && want.status == Outcome::completed) BOOST_TEST(want.iterations > 0);
          }
          BOOST_TEST((got.status == want.status));
          BOOST_TEST(got.iterations == want.iterations);
          if (want.status == Outcome::completed)
            BOOST_TEST(same_bits(got.forces, want.forces), to_string(level) << " " << spec << " lane " << l);
        }
      }
    }
  }
  BOOST_TEST_MESSAGE("lanes accepted " << accepted << ", refused " << rejected << ", singular " << singular);
  BOOST_TEST(accepted > 50);
  BOOST_TEST(rejected > 50);
}

BOOST_AUTO_TEST_CASE(take_found_refuses_a_wrench_that_is_not_finite) {
  const ModuleParams params;
  const Structure s(load_form("rect:2x5"), params);
  Matrix6X a;
  fill_allocation_matrix(s, Config(s.size(), 1), a);
  const auto alloc = allocation::make_allocator(allocation::Backend::active_set, allocation::ForceLimits::from(params));
  alloc->set_matrix(a);
  const double zeros[3 * 10] = {};
  allocation::InteriorFound found[2];
  for (auto& f : found) f.accepted = true, f.x = zeros, f.lambda = zeros;
  Vector6 w = Vector6::Zero();
  w[2] = std::numeric_limits<double>::quiet_NaN();
  allocation::Result out;
  BOOST_CHECK_THROW(alloc->take_found(w, found, out), std::invalid_argument);
  BOOST_CHECK_THROW(alloc->solve_forces(w, out), std::invalid_argument);  // as the exact path
  w[2] = 0;
  found[1].accepted = false;
  BOOST_CHECK_THROW(alloc->take_found(w, found, out), std::logic_error);
}

// LaneAllocation takes a finite scale (‖W*‖∞) of a lane whose parts the kernel both accepted as
// take_found's finiteness check. So the kernel must refuse every part with a NaN, and accept
// both parts only of wrenches whose scale is infinite or whose components are all finite: here
// each component in turn NaN, +∞ or −∞, with the rest around hover, and the box's limits
// finite and infinite.
BOOST_AUTO_TEST_CASE(the_kernel_accepts_no_wrench_with_a_nan_and_none_with_an_infinity_at_a_finite_scale) {
  const ModuleParams params;
  const Structure s(load_form("rect:2x5"), params);
  const int n = s.size();
  std::mt19937 rng(2514);
  Config k(n);
  for (auto& bit : k) bit = rng() & 1U;
  Matrix6X a;
  fill_allocation_matrix(s, k, a);
  const auto alloc = allocation::make_allocator(allocation::Backend::active_set, allocation::ForceLimits::from(params));
  alloc->set_matrix(a);
  const allocation::InteriorPath* ip = alloc->interior_path();
  BOOST_REQUIRE(ip && ip->part[0].gram_inverse && ip->part[1].gram_inverse);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  int cases = 0, refused_nan = 0, both_accepted = 0;
  for (SimdLevel level : {SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512}) {
    if (!simulation::kernels::supported(level)) continue;
    for (bool infinite_box : {false, true}) {
      for (int row = 0; row < 6; ++row) {
        for (double odd : {nan, inf, -inf}) {
          // Lane l: the odd value at `row`, the rest hover pushed by l.
          std::vector<double> b[2], gram[2], w[2], x[2], lambda[2];
          double scale[kLanes];
          for (int p = 0; p < 2; ++p) {
            b[p].assign(3 * n * kLanes, 0), gram[p].assign(9 * kLanes, 0), w[p].assign(3 * kLanes, 0);
            x[p].assign(n * kLanes, 0), lambda[p].assign(3 * kLanes, 0);
          }
          for (int l = 0; l < kLanes; ++l) {
            Vector6 wr = Vector6::Constant(0.01 * l);
            wr[2] += 0.5 * n * params.rotor_force_max_n;
            wr[row] = odd;
            scale[l] = wr.cwiseAbs().maxCoeff();  // as LaneAllocation's
            for (int p = 0; p < 2; ++p) {
              const int* rows =
                  p == 0 ? allocation::InteriorPath::kVerticalRows : allocation::InteriorPath::kLateralRows;
              for (int r = 0; r < 3; ++r) w[p][r * kLanes + l] = wr[rows[r]];
              for (int e = 0; e < 3 * n; ++e) b[p][e * kLanes + l] = ip->part[p].b[e];
              for (int e = 0; e < 9; ++e) gram[p][e * kLanes + l] = ip->part[p].gram_inverse[e];
            }
          }
          int verdict[2][kLanes];
          for (int p = 0; p < 2; ++p) {
            simulation::kernels::BoxInteriorInput in;
            in.columns = n, in.b = b[p].data(), in.gram_inverse = gram[p].data(), in.w = w[p].data(), in.scale = scale;
            in.lo = infinite_box ? -inf : ip->part[p].lo, in.hi = infinite_box ? inf : ip->part[p].hi;
            in.residual_tol = ip->part[p].residual_tol;
            simulation::kernels::box_interior(level, in, x[p].data(), lambda[p].data(), verdict[p]);
          }
          const int odd_part = row >= 2 && row <= 4 ? 0 : 1;
          for (int l = 0; l < kLanes; ++l) {
            ++cases;
            if (std::isnan(odd)) {
              BOOST_TEST(verdict[odd_part][l] == 0, to_string(level) << " row " << row << " lane " << l);
              refused_nan += verdict[odd_part][l] == 0;
            }
            if (verdict[0][l] && verdict[1][l]) {
              ++both_accepted;
              BOOST_TEST(!(scale[l] <= std::numeric_limits<double>::max()),
                         to_string(level) << " row " << row << " value " << odd << " lane " << l);
            }
          }
        }
      }
    }
  }
  BOOST_TEST_MESSAGE(cases << " lanes, " << refused_nan << " refused for a NaN, " << both_accepted << " accepted");
  BOOST_TEST(refused_nan > 0);
}
