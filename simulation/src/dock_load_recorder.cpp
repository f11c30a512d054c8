#include "modopt/simulation/dock_load_recorder.hpp"

#include <algorithm>
#include <cmath>

namespace modopt::simulation {

DockLoadRecorder::DockLoadRecorder(const Structure& s, const Config& k, const DockParams& params,
                                   std::function<void(double, const std::vector<double>&)> per_sample)
    : s_(s), k_(k), params_(params), map_(s, params), magnets_(magnet_force_maps(s.spacing_m(), params)),
      cuts_(straight_cuts(s, map_.docks())), dock_peaks_(map_.docks().size()), cut_peaks_(cuts_.size()),
      per_sample_(std::move(per_sample)), forces_(s.size()), utilisation_(map_.docks().size()) {
  if (static_cast<int>(k_.size()) != s.size())
    throw std::invalid_argument("dock loads: configuration has " + std::to_string(k_.size()) +
                                " bits but the form has " + std::to_string(s.size()) + " modules");
  for (const Cut& cut : cuts_) {
    Eigen::Vector3d middle = Eigen::Vector3d::Zero();
    for (const int e : cut.docks) middle += map_.docks()[e].point;
    cut_points_.push_back(middle / static_cast<double>(cut.docks.size()));
  }
}

void thrust_vectors(const Config& k, const std::vector<double>& thrust, const std::vector<double>& roll,
                    std::vector<Eigen::Vector3d>& out) {
  out.resize(k.size());
  for (std::size_t i = 0; i < k.size(); ++i)
    out[i] = module_rotation(k[i]) * Eigen::Vector3d(0, -std::sin(roll[i]), std::cos(roll[i])) * thrust[i];
}

void DockLoadRecorder::on_sample(const Sample& sample) {
  ++samples_;
  thrust_vectors(k_, sample.thrust, sample.roll, forces_);
  const std::vector<Vector6> loads = module_loads(s_, forces_, sample.state.angular_velocity);
  const std::vector<Vector6> wrenches = map_.dock_wrenches(loads);
  for (std::size_t e = 0; e < wrenches.size(); ++e) {
    utilisation_[e] = dock_utilisation(wrenches[e], magnets_, params_);
    if (utilisation_[e] > dock_peaks_[e].utilisation) dock_peaks_[e] = {utilisation_[e], sample.t, wrenches[e]};
  }
  for (std::size_t c = 0; c < cuts_.size(); ++c) {
    const Vector6 w = cut_wrench(s_, loads, cuts_[c].side, cut_points_[c]);
    CutPeak& peak = cut_peaks_[c];
    const double force = w.head<3>().norm(), moment = w.tail<3>().norm();
    if (force > peak.force_n) peak.force_n = force, peak.force_time_s = sample.t;
    if (moment > peak.moment_n_m) peak.moment_n_m = moment, peak.moment_time_s = sample.t;
  }
  if (per_sample_) per_sample_(sample.t, utilisation_);
}

int DockLoadRecorder::worst_dock() const {
  if (dock_peaks_.empty()) return -1;
  const auto it = std::max_element(dock_peaks_.begin(), dock_peaks_.end(),
                                   [](const DockPeak& a, const DockPeak& b) { return a.utilisation < b.utilisation; });
  return static_cast<int>(it - dock_peaks_.begin());
}

double DockLoadRecorder::peak_utilisation() const {
  const int worst = worst_dock();
  return worst < 0 ? 0.0 : dock_peaks_[worst].utilisation;
}

}  // namespace modopt::simulation
