#include "modopt/trajectory.hpp"

#include "json_input.hpp"
#include "modopt/params.hpp"
#include "modopt/sampled_trajectory.hpp"
#include "modopt/text_input.hpp"
#include "modopt/trajectory_file.hpp"
#include "waypoint_json.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace modopt {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

std::string vec_text(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(17);
  out << '[' << v.x() << ',' << v.y() << ',' << v.z() << ']';
  return out.str();
}

class Lissajous final : public Trajectory {
 public:
  Lissajous(const Eigen::Vector3d& a, const Eigen::Vector3d& w, const Eigen::Vector3d& d, double tf, std::string name)
      : a_(a), w_(w), d_(d) {
    duration_s_ = tf;
    name_ = std::move(name);
    std::ostringstream s;
    s.precision(17);
    s << "lissajous a=" << vec_text(a) << " w=" << vec_text(w) << " d=" << vec_text(d) << " tf=" << tf;
    signature_ = s.str();
    offset_ = -a_.cwiseProduct(d_.array().sin().matrix());
  }
  Eigen::Vector3d position(double t) const override {
    return offset_ + a_.cwiseProduct((w_ * t + d_).array().sin().matrix());
  }
  TrajectoryPoint sample(double t) const override {
    TrajectoryPoint p;
    const Eigen::Array3d ph = (w_ * t + d_).array();
    p.position = offset_ + a_.cwiseProduct(ph.sin().matrix());
    p.velocity = (a_.array() * w_.array() * ph.cos()).matrix();
    p.acceleration = (-a_.array() * w_.array().square() * ph.sin()).matrix();
    return p;
  }

 private:
  Eigen::Vector3d a_, w_, d_, offset_;
};

class Hover final : public Trajectory {
 public:
  Hover(const Eigen::Vector3d& p, double tf, std::string name) : p_(p) {
    duration_s_ = tf;
    name_ = std::move(name);
    std::ostringstream s;
    s.precision(17);
    s << "hover p=" << vec_text(p) << " tf=" << tf;
    signature_ = s.str();
  }
  Eigen::Vector3d position(double) const override { return p_; }
  TrajectoryPoint sample(double) const override {
    TrajectoryPoint p;
    p.position = p_;
    p.velocity.setZero();
    p.acceleration.setZero();
    return p;
  }

 private:
  Eigen::Vector3d p_;
};

class Helix final : public Trajectory {
 public:
  Helix(double r, double w, double c, double tf, std::string name) : r_(r), w_(w), c_(c) {
    duration_s_ = tf;
    name_ = std::move(name);
    std::ostringstream s;
    s.precision(17);
    s << "helix r=" << r << " w=" << w << " c=" << c << " tf=" << tf;
    signature_ = s.str();
  }
  Eigen::Vector3d position(double t) const override {
    return {r_ * std::cos(w_ * t) - r_, r_ * std::sin(w_ * t), c_ * t};
  }
  TrajectoryPoint sample(double t) const override {
    TrajectoryPoint p;
    const double c = std::cos(w_ * t), s = std::sin(w_ * t);
    p.position = position(t);
    p.velocity = {-r_ * w_ * s, r_ * w_ * c, c_};
    p.acceleration = {-r_ * w_ * w_ * c, -r_ * w_ * w_ * s, 0.0};
    return p;
  }

 private:
  double r_, w_, c_;
};

class Yaw final : public Trajectory {
 public:
  Yaw(double a, double w, double tf, std::string name) : a_(a), w_(w) {
    duration_s_ = tf;
    name_ = std::move(name);
    std::ostringstream s;
    s.precision(17);
    s << "yaw a=" << a << " w=" << w << " tf=" << tf;
    signature_ = s.str();
  }
  Eigen::Vector3d position(double) const override { return Eigen::Vector3d::Zero(); }
  TrajectoryPoint sample(double t) const override {
    TrajectoryPoint p;
    p.position.setZero();
    p.velocity.setZero();
    p.acceleration.setZero();
    const double psi = a_ * (1 - std::cos(w_ * t));
    p.attitude << std::cos(psi), -std::sin(psi), 0, std::sin(psi), std::cos(psi), 0, 0, 0, 1;
    p.angular_velocity = {0, 0, a_ * w_ * std::sin(w_ * t)};
    p.angular_acceleration = {0, 0, a_ * w_ * w_ * std::cos(w_ * t)};
    return p;
  }

 private:
  double a_, w_;
};

std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// A duration in seconds: finite, > 0 and at most kMaxTrajectoryDurationS.
double checked_duration(double seconds, const std::string& origin) {
  require_positive(seconds, origin + ": duration_s");
  if (seconds > kMaxTrajectoryDurationS)
    fail(origin + ": duration_s " + number_text(seconds) + " exceeds the limit of " +
         number_text(kMaxTrajectoryDurationS) + " s");
  return seconds;
}

// Type and parameters of a trajectory; defaults are docs/conventions.md. Names and files both fill one.
struct TrajectorySpec {
  std::string type, name;
  Eigen::Vector3d amplitude_m{2, 1, 0.5}, frequency_rad_s{1, 2, 1}, phase_rad{M_PI / 2, 0, 0};  // lissajous
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();                                          // hover
  double radius_m = 0.5, climb_m_s = 0.1;                                                        // helix
  double amplitude_rad = M_PI / 4;                                                               // yaw
  double scalar_frequency_rad_s = 1.0;                                                           // helix, yaw
  double duration_s = 0;  // 0: the type's default

  double default_duration_s() const { return type == "hover" ? 2.0 : 2 * M_PI; }
};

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

std::unique_ptr<Trajectory> build(const TrajectorySpec& t, const std::string& origin) {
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

}  // namespace

std::unique_ptr<Trajectory> make_lissajous(const Eigen::Vector3d& a, const Eigen::Vector3d& w, const Eigen::Vector3d& d,
                                           double tf, std::string name) {
  require_positive(tf, "trajectory duration");
  return std::make_unique<Lissajous>(a, w, d, tf, std::move(name));
}
std::unique_ptr<Trajectory> make_hover(const Eigen::Vector3d& p, double tf, std::string name) {
  require_positive(tf, "trajectory duration");
  return std::make_unique<Hover>(p, tf, std::move(name));
}
std::unique_ptr<Trajectory> make_helix(double r, double w, double c, double tf, std::string name) {
  require_positive(tf, "trajectory duration");
  require_positive(r, "helix radius");
  return std::make_unique<Helix>(r, w, c, tf, std::move(name));
}
std::unique_ptr<Trajectory> make_yaw(double a, double w, double tf, std::string name) {
  require_positive(tf, "trajectory duration");
  return std::make_unique<Yaw>(a, w, tf, std::move(name));
}

std::vector<std::string> trajectory_file_types() { return {"lissajous", "hover", "helix", "yaw", "waypoints"}; }

std::vector<std::string> trajectory_names() { return {"lissajous", "lissajous-paper", "hover", "helix", "yaw"}; }

std::unique_ptr<Trajectory> trajectory_from_json(const std::string& text, const std::string& origin) {
  const nlohmann::json j =
      json_input::parse_object(text, origin, "a trajectory file is a JSON object with a \"type\"");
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
    else if ((type == "helix" || type == "yaw") && k == "frequency_rad_s") t.scalar_frequency_rad_s = number(*it, k, origin);
    else if (type == "helix" && k == "climb_m_s") t.climb_m_s = number(*it, k, origin);
    else if (type == "yaw" && k == "amplitude_rad") t.amplitude_rad = number(*it, k, origin);
    else fail(origin + ": unknown field \"" + k + "\" for a " + type + " trajectory");
  }
  return build(t, origin);
}

std::unique_ptr<Trajectory> load_trajectory(const std::string& source) {
  // A path is read as a file even when it is missing, so the error says so instead of listing names.
  const bool path_like = source.find('/') != std::string::npos || ends_with(source, ".json") || ends_with(source, ".csv");
  if (path_like || path_exists(source)) {
    const std::string text = read_text_file(source, "trajectory file");
    return ends_with(source, ".csv") ? sampled_trajectory_from_csv(text, source) : trajectory_from_json(text, source);
  }
  const std::string origin = "trajectory " + quote(source);
  std::string name = source;
  double duration = 0;
  if (const auto colon = source.find(':'); colon != std::string::npos) {
    name = source.substr(0, colon);
    duration = checked_duration(parse_number(source.substr(colon + 1), origin + ": duration"), origin);
  }
  const auto names = trajectory_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) {
    TrajectorySpec t;
    t.type = name == "lissajous-paper" ? "lissajous" : name;
    t.name = name;
    t.duration_s = duration;
    if (name == "lissajous-paper") {  // Figs. 10-11 as read off the plots: ω × 0.75 over 4π s
      t.frequency_rad_s *= 0.75;
      if (duration == 0) t.duration_s = 4 * M_PI;
    }
    return build(t, origin);
  }
  fail("unknown trajectory " + quote(source) + " (known: " + join_names(names) + ", or a JSON or CSV file)");
}

}  // namespace modopt
