// Trajectory files (trajectory_file.hpp).
#include "modopt/trajectory_file.hpp"

#include "json_input.hpp"
#include "modopt/params.hpp"
#include "trajectory_spec.hpp"
#include "waypoint_json.hpp"

#include <algorithm>
#include <stdexcept>

namespace modopt {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

}  // namespace

std::vector<std::string> trajectory_file_types() { return {"lissajous", "hover", "helix", "yaw", "waypoints"}; }

std::unique_ptr<Trajectory> trajectory_from_json(const std::string& text, const std::string& origin) {
  const nlohmann::json j = json_input::parse_object(text, origin, "a trajectory file is a JSON object with a \"type\"");
  if (!j.contains("type")) fail(origin + ": a trajectory file is a JSON object with a \"type\"");
  TrajectorySpec t;
  t.type = json_input::string(j.at("type"), "type", origin);
  const auto types = trajectory_file_types();
  if (std::find(types.begin(), types.end(), t.type) == types.end())
    fail(origin + ": unknown trajectory type \"" + t.type + "\" (" + join_names(types) + ")");
  if (t.type == "waypoints") return waypoints_from_json(j, origin);
  t.name = origin;
  using json_input::number, json_input::vector3;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const std::string& type = t.type;
    if (k == "type") continue;
    if (k == "description") json_input::string(*it, k, origin);
    else if (k == "name") t.name = json_input::string(*it, k, origin);
    else if (k == "duration_s") t.duration_s = checked_duration(number(*it, k, origin), origin);
    else if (type == "lissajous" && k == "amplitude_m") t.amplitude_m = vector3(*it, k, origin);
    else if (type == "lissajous" && k == "frequency_rad_s") t.frequency_rad_s = vector3(*it, k, origin);
    else if (type == "lissajous" && k == "phase_rad") t.phase_rad = vector3(*it, k, origin);
    else if (type == "hover" && k == "position_m") t.position_m = vector3(*it, k, origin);
    else if (type == "helix" && k == "radius_m") t.radius_m = number(*it, k, origin);
    else if ((type == "helix" || type == "yaw") && k == "frequency_rad_s")
      t.scalar_frequency_rad_s = number(*it, k, origin);
    else if (type == "helix" && k == "climb_m_s") t.climb_m_s = number(*it, k, origin);
    else if (type == "yaw" && k == "amplitude_rad") t.amplitude_rad = number(*it, k, origin);
    else fail(origin + ": unknown field \"" + k + "\" for a " + type + " trajectory");
  }
  return make_trajectory(t, origin);
}

}  // namespace modopt
