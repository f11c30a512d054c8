#include "modopt/controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace modopt {
namespace {
Eigen::Vector3d vee(const Eigen::Matrix3d& m) { return {m(2, 1), m(0, 2), m(1, 0)}; }
}  // namespace

Vector6 desired_wrench(const Structure& s, const ControllerGains& g, const RigidBodyState& x,
                       const TrajectoryPoint& ref) {
  const double nm = s.total_mass_kg();
  const Eigen::Matrix3d& r = x.attitude;
  const Eigen::Vector3d acc = ref.acceleration + g.kp * (ref.position - x.position) +
                              g.kd * (ref.velocity - x.velocity) + Eigen::Vector3d(0, 0, s.params().gravity_m_s2);
  const Eigen::Matrix3d rel = r.transpose() * ref.attitude;  // Rᵀ R*
  const Eigen::Vector3d e_r = 0.5 * vee(rel - rel.transpose());
  const Eigen::Vector3d e_w = rel * ref.angular_velocity - x.angular_velocity;
  const Eigen::Matrix3d& is = s.inertia();
  const Eigen::Vector3d& w = x.angular_velocity;
  Vector6 out;
  out.head<3>() = nm * r.transpose() * acc;
  out.tail<3>() = is * (g.kr * e_r + g.komega * e_w + rel * ref.angular_acceleration) + w.cross(is * w);
  return out;
}

TrackingError tracking_error(const RigidBodyState& x, const TrajectoryPoint& ref) {
  TrackingError e;
  e.position_m = (ref.position - x.position).norm();
  const double c = 0.5 * ((x.attitude.transpose() * ref.attitude).trace() - 1.0);
  e.attitude_rad = std::acos(std::clamp(c, -1.0, 1.0));
  return e;
}

}  // namespace modopt
