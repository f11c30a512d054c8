#pragma once
// The reference trajectory tabulated at the times a run of the closed loop samples it: the
// control updates j·dt (and the end), and the split scheme's nodes within each hold period.
// Every run of a search samples the same times, so one table is built per search and shared
// read-only by the workers (the profile: `sin` at every node of every configuration was
// 9.5 % of exhaustive search). A time that is not a node falls through to the trajectory itself
// (the RK4 fallback, other schemes), so every value is the trajectory's own, bit for bit.
#include "modopt/simulation/simulator.hpp"
#include "modopt/trajectory.hpp"

#include <vector>

namespace modopt::simulation {

class TabulatedTrajectory final : public Trajectory {
 public:
  // Runs longer than this many control steps are not tabulated (memory: ~350 bytes a step).
  static constexpr long kMaxTabulatedSteps = 1L << 16;
  // Borrows `trajectory`, which must outlive the table: temporaries are refused.
  TabulatedTrajectory(const Trajectory& trajectory, const Options& options);
  TabulatedTrajectory(Trajectory&&, const Options&) = delete;
  TrajectoryPoint sample(double t) const override;
  Eigen::Vector3d position(double t) const override;
  bool tabulated() const { return !samples_.empty(); }
  // sample() at control update j of runs with `options`' rate, without the look-up by time;
  // null when it is not tabulated (another grid, j off the table).
  const TrajectoryPoint* sample_at(long j, const Options& options) const;
  // position() at the split nodes of hold period j (node m at [m]), for runs with `options`'
  // rate and substeps; null when they are not tabulated (another scheme or grid, j off the table).
  const Eigen::Vector3d* node_positions(long j, const Options& options) const;

 private:
  const Trajectory& trajectory_;
  double rate_hz_ = 0;
  int substeps_ = 0;
  int nodes_per_period_ = 0;  // split nodes of a hold period, its start included (0 when not split)
  std::vector<double> sample_times_, node_times_;
  std::vector<TrajectoryPoint> samples_;
  std::vector<Eigen::Vector3d> node_positions_;
};

}  // namespace modopt::simulation
