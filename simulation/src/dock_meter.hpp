#pragma once
// The peak dock utilisation of a run at its control updates (Options::measures_docks): the same
// loads as DockLoadRecorder, with only the worst dock kept. The compliance model is factorised
// once per form, when the simulator is built, and a measurement allocates nothing.
#include "modopt/config.hpp"
#include "modopt/dock_loads.hpp"

#include <string>
#include <vector>

namespace modopt::simulation {

class DockMeter {
 public:
  DockMeter(const Structure& s, const DockParams& params);
  struct Worst {
    int dock = -1;  // -1: no docks (a single module)
    double utilisation = 0;
  };
  // Module i of k thrusting thrust[i] along its roll roll[i], the structure turning at
  // angular_velocity (in S).
  Worst measure(const Config& k, const std::vector<double>& thrust, const std::vector<double>& roll,
                const Eigen::Vector3d& angular_velocity);
  // "dock 3-4 between cells (1,0) and (2,0)"
  std::string name(int dock) const;

 private:
  const Structure& s_;
  DockParams params_;
  ModuleLoads module_loads_;
  DockLoadMap map_;
  MagnetForceMaps magnets_;  // magnet_force_maps, once
  // The buffers of every update, so that measuring allocates nothing.
  std::vector<Eigen::Vector3d> forces_;
  std::vector<Vector6> loads_, wrenches_;
  DockLoadMap::Workspace work_;
};

}  // namespace modopt::simulation
