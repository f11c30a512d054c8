#include "modopt/trajectory.hpp"

#include "modopt/params.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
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
  Hover(const Eigen::Vector3d& p, double tf) : p_(p) {
    duration_s_ = tf;
    name_ = "hover";
    signature_ = "hover p=" + vec_text(p) + " tf=" + std::to_string(tf);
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
  Helix(double r, double w, double c, double tf) : r_(r), w_(w), c_(c) {
    duration_s_ = tf;
    name_ = "helix";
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
  Yaw(double a, double w, double tf) : a_(a), w_(w) {
    duration_s_ = tf;
    name_ = "yaw";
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

Eigen::Vector3d json_vec(const nlohmann::json& j, const std::string& key, const std::string& origin) {
  if (!j.is_array() || j.size() != 3) fail(origin + ": \"" + key + "\" must be a list of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!j[i].is_number()) fail(origin + ": \"" + key + "\" must be a list of 3 numbers");
    v[i] = j[i].get<double>();
  }
  if (!v.allFinite()) fail(origin + ": \"" + key + "\" is not finite");
  return v;
}

double json_num(const nlohmann::json& j, const std::string& key, const std::string& origin) {
  if (!j.is_number()) fail(origin + ": \"" + key + "\" must be a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) fail(origin + ": \"" + key + "\" is not finite");
  return x;
}

std::unique_ptr<Trajectory> from_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("cannot read trajectory file '" + path + "'");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    fail(path + ": malformed JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    fail(path + ": a trajectory file is a JSON object with a \"type\"");
  const std::string type = j["type"];
  // Defaults come from the built-in trajectory of the same type; the file overrides them.
  Eigen::Vector3d a(2, 1, 0.5), w(1, 2, 1), d(M_PI / 2, 0, 0), p = Eigen::Vector3d::Zero();
  double duration = 2 * M_PI, radius = 0.5, freq = 1.0, climb = 0.1, amp = M_PI / 4;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    if (k == "type" || k == "name" || k == "description") continue;
    if (k == "duration_s") duration = json_num(*it, k, path);
    else if (type == "lissajous" && k == "amplitude_m") a = json_vec(*it, k, path);
    else if (type == "lissajous" && k == "frequency_rad_s") w = json_vec(*it, k, path);
    else if (type == "lissajous" && k == "phase_rad") d = json_vec(*it, k, path);
    else if (type == "hover" && k == "position_m") p = json_vec(*it, k, path);
    else if (type == "helix" && k == "radius_m") radius = json_num(*it, k, path);
    else if ((type == "helix" || type == "yaw") && k == "frequency_rad_s") freq = json_num(*it, k, path);
    else if (type == "helix" && k == "climb_m_s") climb = json_num(*it, k, path);
    else if (type == "yaw" && k == "amplitude_rad") amp = json_num(*it, k, path);
    else fail(path + ": unknown field \"" + k + "\" for a " + type + " trajectory");
  }
  require_positive(duration, path + ": duration_s");
  const std::string name = j.value("name", path);
  if (type == "lissajous") return make_lissajous(a, w, d, duration, name);
  if (type == "hover") return make_hover(p, duration);
  if (type == "helix") return make_helix(radius, freq, climb, duration);
  if (type == "yaw") return make_yaw(amp, freq, duration);
  fail(path + ": unknown trajectory type \"" + type + "\" (lissajous, hover, helix, yaw)");
}

}  // namespace

std::unique_ptr<Trajectory> make_lissajous(const Eigen::Vector3d& a, const Eigen::Vector3d& w, const Eigen::Vector3d& d,
                                           double tf, std::string name) {
  require_positive(tf, "trajectory duration");
  return std::make_unique<Lissajous>(a, w, d, tf, std::move(name));
}
std::unique_ptr<Trajectory> make_hover(const Eigen::Vector3d& p, double tf) {
  require_positive(tf, "trajectory duration");
  return std::make_unique<Hover>(p, tf);
}
std::unique_ptr<Trajectory> make_helix(double r, double w, double c, double tf) {
  require_positive(tf, "trajectory duration");
  require_positive(r, "helix radius");
  return std::make_unique<Helix>(r, w, c, tf);
}
std::unique_ptr<Trajectory> make_yaw(double a, double w, double tf) {
  require_positive(tf, "trajectory duration");
  return std::make_unique<Yaw>(a, w, tf);
}

std::vector<std::string> trajectory_names() { return {"lissajous", "lissajous-paper", "hover", "helix", "yaw"}; }

std::unique_ptr<Trajectory> load_trajectory(const std::string& source) {
  std::ifstream probe(source);
  if (probe.good()) return from_json(source);
  std::string name = source;
  double duration = 0;
  if (const auto colon = source.find(':'); colon != std::string::npos) {
    name = source.substr(0, colon);
    const std::string text = source.substr(colon + 1);
    char* end = nullptr;
    duration = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') fail("trajectory '" + source + "': '" + text + "' is not a duration in seconds");
    require_positive(duration, "trajectory duration");
  }
  const Eigen::Vector3d a(2, 1, 0.5), w(1, 2, 1), d(M_PI / 2, 0, 0);
  if (name == "lissajous") return make_lissajous(a, w, d, duration > 0 ? duration : 2 * M_PI, "lissajous");
  if (name == "lissajous-paper")
    return make_lissajous(a, 0.75 * w, d, duration > 0 ? duration : 4 * M_PI, "lissajous-paper");
  if (name == "hover") return make_hover(Eigen::Vector3d::Zero(), duration > 0 ? duration : 2.0);
  if (name == "helix") return make_helix(0.5, 1.0, 0.1, duration > 0 ? duration : 2 * M_PI);
  if (name == "yaw") return make_yaw(M_PI / 4, 1.0, duration > 0 ? duration : 2 * M_PI);
  std::string known;
  for (const auto& n : trajectory_names()) known += (known.empty() ? "" : ", ") + n;
  fail("unknown trajectory '" + source + "' (known: " + known + ", or a JSON file)");
}

}  // namespace modopt
