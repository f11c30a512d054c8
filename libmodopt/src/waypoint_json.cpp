// The "waypoints" type of a trajectory file (waypoint_json.hpp).
#include "waypoint_json.hpp"

#include "modopt/params.hpp"
#include "modopt/waypoint_trajectory.hpp"

#include <stdexcept>

namespace modopt {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

}  // namespace

std::unique_ptr<Trajectory> waypoints_from_json(const nlohmann::json& j, const std::string& origin) {
  using json_input::number, json_input::vector3;
  WaypointSpec w;
  w.name = origin;
  const auto numbers = [&](const nlohmann::json& value, const std::string& key) {
    if (!value.is_array())
      fail(origin + ": \"" + key + "\" must be a list of numbers, got " + json_input::excerpt(value));
    std::vector<double> out;
    for (const auto& x : value) out.push_back(number(x, key, origin));
    return out;
  };
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    if (k == "type") continue;
    if (k == "description") json_input::string(*it, k, origin);
    else if (k == "name") w.name = json_input::string(*it, k, origin);
    else if (k == "points") {
      if (!it->is_array()) fail(origin + ": \"points\" must be a list of [x, y, z], got " + json_input::excerpt(*it));
      for (const auto& p : *it) w.points_m.push_back(vector3(p, k, origin));
    } else if (k == "times_s") w.times_s = numbers(*it, k);
    else if (k == "speed_m_s") w.speed_m_s = number(*it, k, origin);
    else if (k == "yaw_rad") w.yaw_rad = numbers(*it, k);
    else if (k == "start_velocity_m_s") w.start_velocity_m_s = vector3(*it, k, origin);
    else if (k == "end_velocity_m_s") w.end_velocity_m_s = vector3(*it, k, origin);
    else if (k == "duration_s") w.duration_s = number(*it, k, origin);
    else
      fail(origin + ": unknown field \"" + k + "\" for a waypoints trajectory (known: " +
           join_names({"points", "times_s", "speed_m_s", "yaw_rad", "start_velocity_m_s", "end_velocity_m_s",
                       "duration_s", "name", "description"}) +
           ")");
  }
  if (w.points_m.empty()) fail(origin + ": a waypoints trajectory needs \"points\"");
  return make_waypoints(w);
}

}  // namespace modopt
