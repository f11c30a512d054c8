#include "modopt/trajectory.hpp"

#include "modopt/params.hpp"
#include "modopt/sampled_trajectory.hpp"
#include "modopt/text_input.hpp"
#include "modopt/trajectory_file.hpp"
#include "trajectory_spec.hpp"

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

std::vector<std::string> trajectory_names() { return {"lissajous", "lissajous-paper", "hover", "helix", "yaw"}; }

bool looks_like_trajectory_file(const std::string& source) {
  const std::string suffix = lowercase(source);
  return source.find('/') != std::string::npos || ends_with(suffix, ".json") || ends_with(suffix, ".csv");
}

std::unique_ptr<Trajectory> load_trajectory(const std::string& source) {
  // A path is read as a file even when it is missing, so the error says so instead of listing names.
  const std::string suffix = lowercase(source);  // run.CSV is a CSV too
  if (looks_like_trajectory_file(source) || path_exists(source)) {
    const std::string text = read_text_file(source, "trajectory file");
    // Neither suffix (run.txt): a JSON file is an object, a CSV of samples starts with its header.
    const bool csv = ends_with(suffix, ".csv") || (!ends_with(suffix, ".json") && !starts_like_json(text));
    return csv ? sampled_trajectory_from_csv(text, source) : trajectory_from_json(text, source);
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
    return make_trajectory(t, origin);
  }
  fail("unknown trajectory " + quote(source) + " (known: " + join_names(names) + ", or a JSON or CSV file)");
}

}  // namespace modopt
