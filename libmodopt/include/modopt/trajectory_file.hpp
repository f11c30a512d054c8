#pragma once
// A trajectory written as JSON, the FILE of load_trajectory (trajectory.hpp):
// {"type": lissajous|hover|helix|yaw|waypoints (waypoint_trajectory.hpp), "name", "description", the type's parameters,
// "duration_s"}, each key at most once. Also the limits that a file and a NAME:SECONDS must both respect.
#include "modopt/trajectory.hpp"

#include <memory>
#include <string>
#include <vector>

namespace modopt {

// Longest trajectory accepted (about 28 hours): beyond this a duration is a typo, and a run would
// not end in any useful time.
constexpr double kMaxTrajectoryDurationS = 1e5;
// Largest |position| (m) or |angle| (rad) a task may be given: a double there still resolves
// 1.2e-7 m (rad), below the tracking errors a flight reports (1e-6 m and up). Beyond it the
// reference rounds while its derivatives do not, and a flight completes on a frozen reference.
constexpr double kMaxTrajectoryReach = 1e9;
// Most waypoints or samples a task takes (each solve is sparse, linear in the count).
constexpr int kMaxTrajectorySamples = 100000;

// The values of a file's "type".
std::vector<std::string> trajectory_file_types();

// The trajectory in text; throws std::invalid_argument starting with origin. Durations are finite,
// > 0 and at most kMaxTrajectoryDurationS; every parameter is finite, and so are the peak
// position, velocity and acceleration they imply.
std::unique_ptr<Trajectory> trajectory_from_json(const std::string& text, const std::string& origin);

}  // namespace modopt
