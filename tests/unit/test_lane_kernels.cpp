#define BOOST_TEST_MODULE lane_kernels
#include <boost/test/unit_test.hpp>

// The SIMD kernels of the lanes' control update and roll errors (simulation/src/kernels/
// controller.hpp, roll_errors.hpp), on every level this CPU runs, against the scalar
// computations they stand in for, bit for bit: rigid_state, tracking_error and desired_wrench
// over random states and references, with lanes far off their reference (runs that diverge),
// a zero quaternion, attitudes at and opposite their reference (the clamp of the cosine),
// infinities and NaN; the roll errors against the split scheme's recurrence.
#include "kernels/controller.hpp"
#include "kernels/roll_errors.hpp"
#include "modopt/controller.hpp"
#include "modopt/form.hpp"
#include "modopt/plant.hpp"
#include "modopt/structure.hpp"
#include "same_bits.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace modopt;
using namespace simulation::kernels;
using modopt::test::same_bits;

namespace {

struct Case {
  double y[kRigidStates];
  TrajectoryPoint ref;
};

Case random_case(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> unit(-1, 1);
  Case c;
  const Eigen::Quaterniond qr = Eigen::Quaterniond::UnitRandom();
  c.ref.position = {unit(rng), unit(rng), 1 + unit(rng)};
  c.ref.velocity = Eigen::Vector3d::Random(), c.ref.acceleration = 3 * Eigen::Vector3d::Random();
  c.ref.attitude = qr.toRotationMatrix();
  c.ref.angular_velocity = Eigen::Vector3d::Random(), c.ref.angular_acceleration = Eigen::Vector3d::Random();
  // A state near the reference, its quaternion not quite of unit norm.
  const Eigen::Quaterniond near =
      qr * Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * unit(rng), Eigen::Vector3d::Random().normalized()));
  const double scale = 1 + 1e-3 * unit(rng);
  double q[4] = {scale * near.w(), scale * near.x(), scale * near.y(), scale * near.z()};
  Eigen::Vector3d p = c.ref.position + 0.1 * Eigen::Vector3d::Random(), v = Eigen::Vector3d::Random(),
                  w = 2 * Eigen::Vector3d::Random();
  switch (kind) {
    case 1: p += 50 * Eigen::Vector3d::Random(); break;  // far off: the run diverges
    case 2: q[0] = q[1] = q[2] = q[3] = 0; break;        // Eigen leaves a zero quaternion as it is
    case 3: q[0] = qr.w(), q[1] = qr.x(), q[2] = qr.y(), q[3] = qr.z(); break;    // at the reference
    case 4: q[0] = -qr.z(), q[1] = qr.y(), q[2] = -qr.x(), q[3] = qr.w(); break;  // opposite it: cosine -1
    case 5: p[1] = std::numeric_limits<double>::quiet_NaN(); break;
    case 6: w[2] = std::numeric_limits<double>::infinity(); break;
    case 7: q[2] = std::numeric_limits<double>::quiet_NaN(); break;
    case 8: v *= 1e300, w *= 1e200; break;  // overflow to infinities
    default: break;
  }
  for (int j = 0; j < 3; ++j)
    c.y[state::kPosition + j] = p[j], c.y[state::kVelocity + j] = v[j], c.y[state::kAngularVelocity + j] = w[j];
  for (int j = 0; j < 4; ++j) c.y[state::kAttitude + j] = q[j];
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_kernel_gives_the_tracking_check_and_wrench_of_the_scalar_controller) {
  std::mt19937 rng(2510);
  const Structure s(load_form("rect:2x5"), ModuleParams{});
  ControllerGains tuned;
  tuned.kp = 7.3, tuned.kd = 4.1, tuned.kr = 6.7, tuned.komega = 2.9;
  int levels = 0, compared = 0, clamped = 0, diverging = 0, nan = 0;
  for (SimdLevel level : {SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512}) {
    if (!supported(level)) continue;
    ++levels;
    for (const ControllerGains& gains : {ControllerGains{}, tuned}) {
      ControllerInput in;
      std::vector<double> rigid(kRigidStates * kLanes);
      in.rigid = rigid.data();
      in.mass = s.total_mass_kg(), in.gravity = s.params().gravity_m_s2;
      std::copy(s.inertia().data(), s.inertia().data() + 9, in.inertia);
      in.kp = gains.kp, in.kd = gains.kd, in.kr = gains.kr, in.komega = gains.komega;
      for (int trial = 0; trial < 400; ++trial) {
        std::vector<Case> cases;
        for (int l = 0; l < kLanes; ++l) cases.push_back(random_case(rng, (trial + 3 * l) % 12));
        for (int l = 0; l < kLanes; ++l) {
          for (int j = 0; j < kRigidStates; ++j) rigid[j * kLanes + l] = cases[l].y[j];
          in.reference[l] = cases[l].ref.position.data();  // where its case keeps it
        }
        ControllerOutput out;
        controller(level, in, out);
        for (int l = 0; l < kLanes; ++l) {
          const RigidBodyState x = rigid_state(cases[l].y);
          const TrajectoryPoint& ref = cases[l].ref;
          const TrackingError want = tracking_error(x, ref);
          const Vector6 wrench = desired_wrench(s, gains, x, ref);
          const double c = out.attitude_cosine[l];
          BOOST_TEST(same_bits(out.position_error[l], want.position_m), to_string(level)
                                                                            << " trial " << trial << " lane " << l);
          BOOST_TEST(same_bits(std::acos(std::clamp(c, -1.0, 1.0)), want.attitude_rad),
                     to_string(level) << " trial " << trial << " lane " << l);
          for (int r = 0; r < 6; ++r)
            BOOST_TEST(same_bits(out.wrench[r][l], wrench[r]),
                       to_string(level) << " trial " << trial << " lane " << l << " row " << r);
          ++compared;
          clamped += std::abs(c) > 1;
          diverging += want.position_m > 1;
          nan += std::isnan(want.position_m) || std::isnan(wrench[5]);
        }
      }
    }
  }
  BOOST_TEST_MESSAGE(levels << " levels, lanes compared " << compared << ", clamped " << clamped << ", diverging "
                            << diverging << ", NaN " << nan);
  BOOST_TEST(levels >= 1);
  BOOST_TEST(clamped > 0);
  BOOST_TEST(diverging > 0);
  BOOST_TEST(nan > 0);
}

// The roll errors at the substeps' starts follow e ← f e from φ − φ*, each lane with its own f,
// and the end's rolls are φ* + e; the zeros are 0 exactly for lanes whose end is finite.
BOOST_AUTO_TEST_CASE(the_roll_errors_kernel_follows_the_split_schemes_recurrence) {
  std::mt19937 rng(2511);
  std::uniform_real_distribution<double> unit(-1, 1);
  int levels = 0, infinite = 0, finite = 0;
  for (SimdLevel level : {SimdLevel::portable, SimdLevel::avx2, SimdLevel::avx512}) {
    if (!supported(level)) continue;
    ++levels;
    for (const auto& [n, substeps] : {std::pair{1, 1}, std::pair{10, 2}, std::pair{7, 5}}) {
      std::vector<double> start(3 * n * kLanes), errors(2 * n * (substeps + 1) * kLanes), end(n * kLanes);
      RollErrorsInput in;
      in.modules = n, in.substeps = substeps;
      in.roll = start.data(), in.roll_rate = start.data() + n * kLanes, in.set_point = start.data() + 2 * n * kLanes;
      for (int trial = 0; trial < 50; ++trial) {
        for (double& v : start) v = unit(rng);
        for (int l = 0; l < kLanes; ++l) {
          const double tau = 1e-3 * (1 + unit(rng));  // exp(A τ) near the identity, each lane its own
          in.f00[l] = 1 + tau * unit(rng), in.f01[l] = tau, in.f10[l] = -40 * tau, in.f11[l] = 1 - 10 * tau;
        }
        const int odd = trial % kLanes;  // one lane's rate or set point not finite
        start[(trial % 2 ? n : 2 * n) * kLanes + odd] =
            trial % 3 ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity();
        double zeros[kLanes];
        roll_errors(level, in, errors.data(), end.data(), zeros);
        for (int l = 0; l < kLanes; ++l) {
          bool all_finite = true;
          for (int i = 0; i < n; ++i) {
            const double set_point = in.set_point[i * kLanes + l];
            double e0 = in.roll[i * kLanes + l] - set_point, e1 = in.roll_rate[i * kLanes + l];
            for (int s = 0; s <= substeps; ++s) {
              if (s > 0) {
                const double next0 = in.f00[l] * e0 + in.f01[l] * e1;
                e1 = in.f10[l] * e0 + in.f11[l] * e1, e0 = next0;
              }
              BOOST_TEST(same_bits(errors[(2 * n * s + i) * kLanes + l], e0), to_string(level)
                                                                                  << " lane " << l << " start " << s);
              BOOST_TEST(same_bits(errors[(2 * n * s + n + i) * kLanes + l], e1));
            }
            BOOST_TEST(same_bits(end[i * kLanes + l], set_point + e0));
            all_finite &= std::isfinite(set_point + e0) && std::isfinite(e1);
          }
          BOOST_TEST((zeros[l] == 0) == all_finite, to_string(level) << " lane " << l);
          (all_finite ? finite : infinite)++;
        }
      }
    }
  }
  BOOST_TEST(levels >= 1);
  BOOST_TEST(infinite > 0);
  BOOST_TEST(finite > 0);
}
