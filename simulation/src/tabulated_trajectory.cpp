#include "modopt/simulation/tabulated_trajectory.hpp"

#include "control_grid.hpp"

#include <cmath>

namespace modopt::simulation {

TabulatedTrajectory::TabulatedTrajectory(const Trajectory& trajectory, const Options& options)
    : trajectory_(trajectory), rate_hz_(options.control_rate_hz) {
  duration_s_ = trajectory.duration_s();
  name_ = trajectory.name();
  signature_ = trajectory.signature();
  options.validate();
  const long steps = control_steps_for(duration_s_, rate_hz_);
  if (steps > kMaxTabulatedSteps) return;
  const double tf = duration_s_, dt = 1.0 / rate_hz_;
  const bool split = options.integrator.scheme == Scheme::split;
  const int substeps = options.integrator.split_substeps;
  substeps_ = substeps;
  nodes_per_period_ = split ? 2 * substeps + 1 : 0;
  for (long j = 0; j <= steps; ++j) {
    const double t = j < steps ? control_time(j, dt) : tf;
    sample_times_.push_back(t);
    samples_.push_back(trajectory.sample(t));
    if (!split || j == steps) continue;
    const double hs = (period_end(j, dt, tf) - t) / substeps;
    for (int m = 0; m < nodes_per_period_; ++m) {
      node_times_.push_back(split_node_time(t, hs, m));
      node_positions_.push_back(trajectory.position(node_times_.back()));
    }
  }
}

TrajectoryPoint TabulatedTrajectory::sample(double t) const {
  const long steps = static_cast<long>(sample_times_.size()) - 1;
  if (steps > 0 && t == sample_times_[steps]) return samples_[steps];
  const double j = std::nearbyint(t * rate_hz_);
  if (j >= 0 && j < steps && sample_times_[static_cast<long>(j)] == t) return samples_[static_cast<long>(j)];
  return trajectory_.sample(t);
}

Eigen::Vector3d TabulatedTrajectory::position(double t) const {
  const long periods = nodes_per_period_ > 0 ? static_cast<long>(node_times_.size()) / nodes_per_period_ : 0;
  // A node of period j lies in [t_j, t_{j+1}] up to rounding: try the period t falls in and the one before.
  const double guess = std::floor(t * rate_hz_);
  if (!(guess >= 0 && guess <= periods)) return trajectory_.position(t);  // NaN, infinite or off the table
  for (long j = static_cast<long>(guess); j >= 0 && j >= static_cast<long>(guess) - 1; --j) {
    if (j >= periods) continue;
    const double from = sample_times_[j], to = sample_times_[j + 1];
    const double m = std::nearbyint((t - from) / (to - from) * (nodes_per_period_ - 1));
    if (m < 0 || m >= nodes_per_period_) continue;
    const long at = j * nodes_per_period_ + static_cast<long>(m);
    if (node_times_[at] == t) return node_positions_[at];
  }
  return trajectory_.position(t);
}

const Eigen::Vector3d* TabulatedTrajectory::node_positions(long j, const Options& options) const {
  const bool same_grid = options.control_rate_hz == rate_hz_ && options.integrator.scheme == Scheme::split &&
                         options.integrator.split_substeps == substeps_ && nodes_per_period_ > 0;
  if (!same_grid || j < 0 || j >= static_cast<long>(node_positions_.size()) / nodes_per_period_) return nullptr;
  return node_positions_.data() + j * nodes_per_period_;
}

const TrajectoryPoint* TabulatedTrajectory::sample_at(long j, const Options& options) const {
  const long steps = static_cast<long>(samples_.size()) - 1;  // the last sample is the end's
  if (options.control_rate_hz != rate_hz_ || j < 0 || j >= steps) return nullptr;
  return &samples_[j];
}

}  // namespace modopt::simulation
