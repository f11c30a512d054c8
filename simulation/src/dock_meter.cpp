#include "dock_meter.hpp"

#include "modopt/simulation/dock_load_recorder.hpp"

namespace modopt::simulation {

DockMeter::DockMeter(const Structure& s, const DockParams& params)
    : s_(s), params_(params), module_loads_(s), map_(s, params), magnets_(magnet_force_maps(s.spacing_m(), params)),
      forces_(s.size()) {}

DockMeter::Worst DockMeter::measure(const Config& k, const std::vector<double>& thrust, const std::vector<double>& roll,
                                    const Eigen::Vector3d& angular_velocity) {
  thrust_vectors(k, thrust, roll, forces_);
  module_loads_.compute(forces_, angular_velocity, loads_);
  map_.dock_wrenches(loads_, wrenches_, work_);
  Worst worst;
  for (std::size_t e = 0; e < wrenches_.size(); ++e) {
    const double u = dock_utilisation(wrenches_[e], magnets_, params_);
    if (worst.dock < 0 || u > worst.utilisation) worst = {static_cast<int>(e), u};
  }
  return worst;
}

std::string DockMeter::name(int dock) const {
  const Dock& d = map_.docks()[dock];
  const Cell a = s_.form().cells[d.first], b = s_.form().cells[d.second];
  return "dock " + std::to_string(d.first) + "-" + std::to_string(d.second) + " between cells (" +
         std::to_string(a.col) + "," + std::to_string(a.row) + ") and (" + std::to_string(b.col) + "," +
         std::to_string(b.row) + ")";
}

}  // namespace modopt::simulation
