#pragma once
// Reference trajectories T = (r*(t), R*(t)) of paper Sec. III-A, with analytic derivatives
// (docs/conventions.md): lissajous, lissajous-paper, hover, helix and yaw (a rotation about z, which
// needs Mz). Built by name or read from a JSON file {"type": ..., parameters..., "duration_s"}.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace modopt {

struct TrajectoryPoint {
  Eigen::Vector3d position, velocity, acceleration;                // world frame, m, m/s, m/s²
  Eigen::Matrix3d attitude = Eigen::Matrix3d::Identity();          // R*: S -> W
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      // Ω* in the desired frame
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  // Ω̇* in the desired frame
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual TrajectoryPoint sample(double t) const = 0;
  // Position only (cheap; used inside the integrator's error quadrature).
  virtual Eigen::Vector3d position(double t) const { return sample(t).position; }
  double duration_s() const { return duration_s_; }
  const std::string& name() const { return name_; }
  // Canonical text of the type and parameters, to stamp result files.
  const std::string& signature() const { return signature_; }

 protected:
  double duration_s_ = 0;
  std::string name_, signature_;
};

// r*(t) = −a∘sin δ + a∘sin(ω t + δ), R* = I.
std::unique_ptr<Trajectory> make_lissajous(const Eigen::Vector3d& amplitude_m, const Eigen::Vector3d& frequency_rad_s,
                                           const Eigen::Vector3d& phase_rad, double duration_s, std::string name);
std::unique_ptr<Trajectory> make_hover(const Eigen::Vector3d& position_m, double duration_s,
                                       std::string name = "hover");
// Circle of radius r in the xy plane starting at the origin, climbing at climb_m_s.
std::unique_ptr<Trajectory> make_helix(double radius_m, double frequency_rad_s, double climb_m_s, double duration_s,
                                       std::string name = "helix");
// Hover at the origin while yawing ψ(t) = A (1 − cos ω t).
std::unique_ptr<Trajectory> make_yaw(double amplitude_rad, double frequency_rad_s, double duration_s,
                                     std::string name = "yaw");

std::vector<std::string> trajectory_names();
// NAME (optionally "NAME:DURATION_S"), a JSON file (trajectory_file.hpp) or a CSV of samples
// (sampled_trajectory.hpp); throws std::invalid_argument naming the problem.
std::unique_ptr<Trajectory> load_trajectory(const std::string& name_or_file);
// Whether load_trajectory reads source as a file even when nothing is at it: it has a '/' or ends
// in .json or .csv (otherwise only a file that exists is read, and anything else is a name).
bool looks_like_trajectory_file(const std::string& source);

}  // namespace modopt
