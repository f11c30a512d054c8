#pragma once
// A task from a planner's waypoints: minimum-snap position (piecewise_polynomial.hpp) per axis through the
// points, and yaw ψ through its own values the same way, R* = Rz(ψ). Rest to rest unless end
// velocities are given. JSON: {"type": "waypoints", "points": [[x, y, z], ...], "times_s": [...]
// or "speed_m_s": v, "yaw_rad": [...], "start_velocity_m_s": [...], "end_velocity_m_s": [...],
// "duration_s": T}.
#include "modopt/trajectory.hpp"

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace modopt {

struct WaypointSpec {
  std::vector<Eigen::Vector3d> points_m;  // at least 2
  // Time of each point, from 0, strictly increasing; or empty, and each segment then takes its
  // length divided by speed_m_s (the mean speed on it; a task of two points, rest to rest,
  // peaks at 35/16 of it).
  std::vector<double> times_s;
  std::optional<double> speed_m_s;
  std::vector<double> yaw_rad;  // one per point (radians, not wrapped), or empty: ψ = 0
  Eigen::Vector3d start_velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_velocity_m_s = Eigen::Vector3d::Zero();
  // At least the last point's time: the structure then hovers at the last point (only at rest).
  // Unset: the last point's time.
  std::optional<double> duration_s;
  std::string name = "waypoints";
};

// Throws std::invalid_argument naming the point or field at fault.
std::unique_ptr<Trajectory> make_waypoints(const WaypointSpec& spec);

}  // namespace modopt
