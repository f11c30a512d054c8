#pragma once
// The dock loads of a flight (dock_loads.hpp) at every control update: an Observer of
// Simulator::run that keeps, per dock, its peak utilisation and when it happened, and per
// straight cut the peak force and moment it transmits. The module forces are the allocated
// thrusts along each module's roll at the update.
#include "modopt/config.hpp"
#include "modopt/dock_loads.hpp"
#include "modopt/simulation/simulator.hpp"

#include <functional>
#include <vector>

namespace modopt::simulation {

// Each module's thrust vector in S (N): module i of k thrusting thrust[i] along (0, −sin φ, cos φ)
// of its frame M_i, φ = roll[i]. out is resized to the modules.
void thrust_vectors(const Config& k, const std::vector<double>& thrust, const std::vector<double>& roll,
                    std::vector<Eigen::Vector3d>& out);

struct DockPeak {
  double utilisation = 0;  // 1: the dock opens
  double time_s = 0;
  Vector6 wrench = Vector6::Zero();  // at the peak: second on first, dock frame (n, t, z)
};

struct CutPeak {
  double force_n = 0, force_time_s = 0;
  double moment_n_m = 0, moment_time_s = 0;  // about the middle of the docks the cut crosses
};

class DockLoadRecorder final : public Observer {
 public:
  // per_sample, if given, receives the time and every dock's utilisation at each update.
  DockLoadRecorder(const Structure& s, const Config& k, const DockParams& params,
                   std::function<void(double, const std::vector<double>&)> per_sample = {});
  void on_sample(const Sample& sample) override;

  const std::vector<Dock>& docks() const { return map_.docks(); }
  const std::vector<DockPeak>& dock_peaks() const { return dock_peaks_; }
  const std::vector<Cut>& cuts() const { return cuts_; }
  const std::vector<CutPeak>& cut_peaks() const { return cut_peaks_; }
  // The dock with the largest peak utilisation (-1 for a single module: no docks).
  int worst_dock() const;
  double peak_utilisation() const;
  // Control updates observed: 0 when the run stopped before its first, and then the peaks above
  // are no measurement.
  std::size_t samples() const { return samples_; }

 private:
  const Structure& s_;
  Config k_;
  DockParams params_;
  DockLoadMap map_;
  MagnetForceMaps magnets_;  // magnet_force_maps, once
  std::vector<Cut> cuts_;
  std::vector<Eigen::Vector3d> cut_points_;
  std::vector<DockPeak> dock_peaks_;
  std::vector<CutPeak> cut_peaks_;
  std::function<void(double, const std::vector<double>&)> per_sample_;
  std::vector<Eigen::Vector3d> forces_;
  std::vector<double> utilisation_;
  std::size_t samples_ = 0;
};

}  // namespace modopt::simulation
