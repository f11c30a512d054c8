#pragma once
// One flight with the load on every dock recorded (docs/dock_loads.md): the one path of
// `modopt loads`, `modopt draw --loads` and Python's `modopt.loads`.
#include "modopt/config.hpp"
#include "modopt/simulation/dock_load_recorder.hpp"
#include "modopt/trajectory.hpp"

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace modopt::experiment {

struct DockSeries {
  std::vector<double> times_s;      // one per control update
  std::vector<double> utilisation;  // row-major: updates x docks
};

struct DockFlight {
  simulation::Result result;
  std::unique_ptr<simulation::DockLoadRecorder> recorder;  // peaks per dock and per cut
  std::shared_ptr<DockSeries> series;                      // shared with the recorder's callback
};

// Flies k of s along the trajectory; the docks' magnets are `dock`. Throws std::invalid_argument
// for bad input (configuration, dock parameters); a run that fails is its outcome.
DockFlight fly_with_dock_loads(const Structure& s, const Config& k, const Trajectory& trajectory,
                               const simulation::Options& options, const DockParams& dock);

// "3-4 (1,0)-(2,0)": module indices and cells; "between columns 0 and 1".
std::string dock_name(const Structure& s, const Dock& d);
std::string cut_name(const Cut& c);

// Per dock (modules, cells, peak utilisation, its time, the wrench then) and per cut, the worst
// dock and the peak: the object of `modopt loads --json`. A run that stopped before its first
// control update has them all null.
nlohmann::json dock_loads_to_json(const Structure& s, const simulation::DockLoadRecorder& recorder);

// The whole object of `modopt loads --json` and Python's modopt.loads: dock_loads_to_json with the
// flight's outcome, reason and simulated_time_s, the configuration, the trajectory's name and the
// docks' magnets (dock_parameters).
nlohmann::json loads_to_json(const Structure& s, const Config& k, const Trajectory& trajectory,
                             const DockFlight& flight, const DockParams& dock);

// `modopt draw --loads` and Python's draw(loads=...): k flown along the trajectory with the given
// simulation settings (the command line's gains of --params; Python's defaults) and the
// structure's own magnets.
struct DrawnLoads {
  std::vector<double> dock_utilisation;  // each dock's peak, DrawOptions' colours; empty: nothing measured
  nlohmann::json summary;                // trajectory, outcome, worst_dock, peak_utilisation
  std::string failure;                   // why the flight did not complete and what the colours show; "" when it did
};
DrawnLoads loads_for_drawing(const Structure& s, const Config& k, const Trajectory& trajectory,
                             const simulation::Options& options);

}  // namespace modopt::experiment
