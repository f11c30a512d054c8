// A trajectory's type and parameters, checked and made (trajectory_spec.hpp).
#include "trajectory_spec.hpp"

#include "modopt/params.hpp"
#include "modopt/trajectory_file.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace modopt {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// Every sample of a spec is finite when its peak position, velocity and acceleration and its
// largest phase ω t are: checked here, so that no parameter overflows into inf or NaN later.
// ω² on its own too, since the samples may form a ω² as a (ω²), where a = 0 and ω² = inf is NaN.
void require_finite_motion(const TrajectorySpec& t, double tf, const std::string& origin) {
  std::vector<double> peaks;
  const auto add = [&](double amplitude, double frequency) {
    const double a = std::abs(amplitude), w = std::abs(frequency);
    peaks.insert(peaks.end(), {a * w, w * w, a * w * w, w * tf});
  };
  if (t.type == "lissajous")
    for (int i = 0; i < 3; ++i) {
      add(t.amplitude_m[i], t.frequency_rad_s[i]);
      peaks.push_back(std::abs(t.frequency_rad_s[i]) * tf + std::abs(t.phase_rad[i]));
    }
  if (t.type == "helix") {
    add(t.radius_m, t.scalar_frequency_rad_s);
    peaks.push_back(std::abs(t.climb_m_s) * tf);
  }
  if (t.type == "yaw") add(t.amplitude_rad, t.scalar_frequency_rad_s);
  for (const double p : peaks)
    if (!std::isfinite(p))
      fail(origin + ": the " + t.type +
           " parameters overflow (amplitude x frequency^2 or frequency x duration is not finite)");
}

// The positions and angles a spec gives or reaches, each within reach.
void require_reach(const TrajectorySpec& t, double tf, const std::string& origin) {
  const char* axes[] = {"[0]", "[1]", "[2]"};
  for (int i = 0; i < 3; ++i) {
    if (t.type == "lissajous") require_within_reach(t.amplitude_m[i], std::string("amplitude_m") + axes[i], origin);
    if (t.type == "hover") require_within_reach(t.position_m[i], std::string("position_m") + axes[i], origin);
  }
  if (t.type == "helix") {
    require_within_reach(t.radius_m, "radius_m", origin);
    require_within_reach(t.climb_m_s * tf, "climb_m_s x duration_s", origin);
  }
  if (t.type == "yaw") require_within_reach(t.amplitude_rad, "amplitude_rad", origin);
}

Eigen::Vector3d reduced_phases(Eigen::Vector3d phase) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(phase[i]) > 2 * M_PI) phase[i] = std::atan2(std::sin(phase[i]), std::cos(phase[i]));
  return phase;
}

}  // namespace

void require_within_reach(double x, const std::string& field, const std::string& origin) {
  if (std::abs(x) <= kMaxTrajectoryReach) return;
  fail(
      origin + ": " + field + " = " + number_text(x) + " is beyond " + number_text(kMaxTrajectoryReach) +
      " (m or rad): a double resolves 1.2e-7 there, and farther out the reference rounds while its derivatives do not");
}

double checked_duration(double seconds, const std::string& origin) {
  require_positive(seconds, origin + ": duration_s");
  if (seconds > kMaxTrajectoryDurationS)
    fail(origin + ": duration_s " + number_text(seconds) + " exceeds the limit of " +
         number_text(kMaxTrajectoryDurationS) + " s");
  return seconds;
}

std::unique_ptr<Trajectory> make_trajectory(const TrajectorySpec& t, const std::string& origin) {
  const double tf = t.duration_s > 0 ? t.duration_s : t.default_duration_s();  // files and names check theirs
  require_finite_motion(t, tf, origin);
  require_reach(t, tf, origin);
  if (t.type == "lissajous")
    return make_lissajous(t.amplitude_m, t.frequency_rad_s, reduced_phases(t.phase_rad), tf, t.name);
  if (t.type == "hover") return make_hover(t.position_m, tf, t.name);
  if (t.type == "helix") {
    require_positive(t.radius_m, origin + ": radius_m");
    return make_helix(t.radius_m, t.scalar_frequency_rad_s, t.climb_m_s, tf, t.name);
  }
  if (t.type == "yaw") return make_yaw(t.amplitude_rad, t.scalar_frequency_rad_s, tf, t.name);
  fail(origin + ": unknown trajectory type \"" + t.type + "\" (" + join_names(trajectory_file_types()) + ")");
}

}  // namespace modopt
