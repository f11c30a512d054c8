#pragma once
// What a trajectory name ("lissajous:10") and a trajectory file both come to before the
// trajectory is made: its type and parameters, checked once for both (trajectory.cpp,
// trajectory_file.cpp).
#include "modopt/trajectory.hpp"

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>

namespace modopt {

// Type and parameters of a trajectory; defaults are docs/conventions.md. Names and files both fill one.
struct TrajectorySpec {
  std::string type, name;
  Eigen::Vector3d amplitude_m{2, 1, 0.5}, frequency_rad_s{1, 2, 1}, phase_rad{M_PI / 2, 0, 0};  // lissajous
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();                                         // hover
  double radius_m = 0.5, climb_m_s = 0.1;                                                       // helix
  double amplitude_rad = M_PI / 4;                                                              // yaw
  double scalar_frequency_rad_s = 1.0;                                                          // helix, yaw
  double duration_s = 0;                                                                        // 0: the type's default

  double default_duration_s() const { return type == "hover" ? 2.0 : 2 * M_PI; }
};

// A duration in seconds: finite, > 0 and at most kMaxTrajectoryDurationS (trajectory_file.hpp);
// throws std::invalid_argument starting with origin.
double checked_duration(double seconds, const std::string& origin);
// Throws std::invalid_argument "origin: field ..." unless |x| <= kMaxTrajectoryReach (trajectory_file.hpp).
void require_within_reach(double x, const std::string& field, const std::string& origin);
// The trajectory of the spec, its motion checked finite; throws std::invalid_argument starting
// with origin. Positions and angles are within reach; a lissajous phase beyond 2π is reduced to
// (−π, π] with the sine and cosine of the phase as given (glibc reduces them exactly), since
// ω t + φ would otherwise round away the motion (φ = 1e16: the reference stands still).
std::unique_ptr<Trajectory> make_trajectory(const TrajectorySpec& t, const std::string& origin);

}  // namespace modopt
