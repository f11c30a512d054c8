#include "modopt/waypoint_trajectory.hpp"

#include "modopt/params.hpp"
#include "modopt/piecewise_polynomial.hpp"
#include "modopt/text_input.hpp"
#include "modopt/trajectory_file.hpp"
#include "polynomial_trajectory.hpp"
#include "trajectory_spec.hpp"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace modopt {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

std::string list_text(const std::vector<double>& v) {
  std::ostringstream out;
  out.precision(17);
  out << '[';
  for (std::size_t i = 0; i < v.size(); ++i) out << (i ? "," : "") << v[i];
  out << ']';
  return out.str();
}

std::vector<double> point_times(const WaypointSpec& w, const std::string& origin) {
  if (!w.times_s.empty()) {
    if (w.speed_m_s) fail(origin + ": give times_s or speed_m_s, not both");
    if (w.times_s.size() != w.points_m.size())
      fail(origin + ": times_s has " + std::to_string(w.times_s.size()) + " times for " +
           std::to_string(w.points_m.size()) + " points");
    if (w.times_s[0] != 0) fail(origin + ": times_s must start at 0 (the start of the task)");
    for (std::size_t i = 1; i < w.times_s.size(); ++i)
      if (!(w.times_s[i] > w.times_s[i - 1]))
        fail(origin + ": times_s must increase (point " + std::to_string(i + 1) + " at " + format_number(w.times_s[i]) +
             " s is not after point " + std::to_string(i) + ")");
    return w.times_s;
  }
  if (!w.speed_m_s) fail(origin + ": give times_s (one per point) or speed_m_s");
  require_positive(*w.speed_m_s, origin + ": speed_m_s");
  std::vector<double> t{0.0};
  for (std::size_t i = 1; i < w.points_m.size(); ++i) {
    const double length = (w.points_m[i] - w.points_m[i - 1]).norm();
    if (length == 0)
      fail(origin + ": points " + std::to_string(i) + " and " + std::to_string(i + 1) +
           " coincide, so speed_m_s gives no time between them: give times_s");
    t.push_back(t.back() + length / *w.speed_m_s);
  }
  return t;
}

}  // namespace

std::unique_ptr<Trajectory> make_waypoints(const WaypointSpec& w) {
  const std::string origin = "waypoint task " + quote(w.name);
  const std::size_t n = w.points_m.size();
  if (n < 2) fail(origin + ": needs at least 2 points, got " + std::to_string(n));
  if (n > static_cast<std::size_t>(kMaxTrajectorySamples))
    fail(origin + ": has " + std::to_string(n) + " points, more than the limit of " +
         std::to_string(kMaxTrajectorySamples));
  for (std::size_t i = 0; i < n; ++i) {
    if (!w.points_m[i].allFinite()) fail(origin + ": point " + std::to_string(i + 1) + " is not finite");
    for (int a = 0; a < 3; ++a) require_within_reach(w.points_m[i][a], "point " + std::to_string(i + 1), origin);
  }
  if (!w.yaw_rad.empty() && w.yaw_rad.size() != n)
    fail(origin + ": yaw_rad has " + std::to_string(w.yaw_rad.size()) + " angles for " + std::to_string(n) + " points");
  for (const double psi : w.yaw_rad)
    if (!std::isfinite(psi)) fail(origin + ": yaw_rad is not finite");
    else require_within_reach(psi, "yaw_rad", origin);
  if (!w.start_velocity_m_s.allFinite() || !w.end_velocity_m_s.allFinite())
    fail(origin + ": an end velocity is not finite");
  const std::vector<double> t = point_times(w, origin);
  double tf = t.back();
  if (w.duration_s) {
    if (!(*w.duration_s >= t.back()))
      fail(origin + ": duration_s " + format_number(*w.duration_s) + " ends before the last point at " +
           format_number(t.back()) + " s");
    if (*w.duration_s > t.back() && !w.end_velocity_m_s.isZero())
      fail(origin + ": duration_s beyond the last point needs the task to end at rest (end_velocity_m_s is not zero)");
    tf = *w.duration_s;
  }
  if (tf > kMaxTrajectoryDurationS)
    fail(origin + ": lasts " + format_number(tf) + " s, beyond the limit of " + format_number(kMaxTrajectoryDurationS) +
         " s");

  std::vector<PiecewisePolynomial> axes;
  std::vector<double> flat;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = w.points_m[i][axis];
    flat.insert(flat.end(), values.begin(), values.end());
    axes.push_back(min_snap(t, values, {w.start_velocity_m_s[axis], 0, 0}, {w.end_velocity_m_s[axis], 0, 0}));
    require_finite_motion(axes.back(), origin);
  }
  std::optional<PiecewisePolynomial> yaw;
  if (!w.yaw_rad.empty()) {
    yaw = min_snap(t, w.yaw_rad);
    require_finite_motion(*yaw, origin);
  }
  std::ostringstream signature;
  signature.precision(17);
  signature << "waypoints xyz=" << list_text(flat) << " t=" << list_text(t) << " yaw=" << list_text(w.yaw_rad)
            << " v0=" << list_text({w.start_velocity_m_s.x(), w.start_velocity_m_s.y(), w.start_velocity_m_s.z()})
            << " vf=" << list_text({w.end_velocity_m_s.x(), w.end_velocity_m_s.y(), w.end_velocity_m_s.z()})
            << " tf=" << tf;
  return std::make_unique<PolynomialTrajectory>(std::move(axes), std::move(yaw), tf, w.name, signature.str());
}

}  // namespace modopt
