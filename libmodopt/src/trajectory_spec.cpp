// A trajectory's type and parameters, checked and made (trajectory_spec.hpp).
#include "trajectory_spec.hpp"

#include "modopt/params.hpp"
#include "modopt/trajectory_file.hpp"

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

}  // namespace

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
  if (t.type == "lissajous") return make_lissajous(t.amplitude_m, t.frequency_rad_s, t.phase_rad, tf, t.name);
  if (t.type == "hover") return make_hover(t.position_m, tf, t.name);
  if (t.type == "helix") {
    require_positive(t.radius_m, origin + ": radius_m");
    return make_helix(t.radius_m, t.scalar_frequency_rad_s, t.climb_m_s, tf, t.name);
  }
  if (t.type == "yaw") return make_yaw(t.amplitude_rad, t.scalar_frequency_rad_s, tf, t.name);
  fail(origin + ": unknown trajectory type \"" + t.type + "\" (" + join_names(trajectory_file_types()) + ")");
}

}  // namespace modopt
