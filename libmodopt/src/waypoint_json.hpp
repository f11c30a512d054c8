#pragma once
// The "waypoints" type of a trajectory file (waypoint_trajectory.hpp), for trajectory_from_json.
#include "json_input.hpp"
#include "modopt/trajectory.hpp"

#include <memory>
#include <string>

namespace modopt {

std::unique_ptr<Trajectory> waypoints_from_json(const nlohmann::json& j, const std::string& origin);

}  // namespace modopt
