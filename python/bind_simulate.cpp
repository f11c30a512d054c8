// One closed-loop flight (paper Fig. 4): the summary of `modopt simulate --json` and the time series.
#include "bindings.hpp"
#include "convert.hpp"
#include "trajectory_arrays.hpp"

#include "modopt/experiment/dock_flight.hpp"
#include "modopt/experiment/report.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"
#include "modopt/trajectory_file.hpp"

#include <Eigen/Geometry>
#include <limits>

namespace modopt::python {
namespace {

// Collects every control update into flat row-major buffers, without touching Python (no GIL).
class Series final : public simulation::Observer {
 public:
  std::vector<double> t, position, position_desired, attitude, attitude_error, wrench, thrust, roll, effort;
  void on_sample(const simulation::Sample& s) override {
    t.push_back(s.t);
    position.insert(position.end(), s.state.position.data(), s.state.position.data() + 3);
    position_desired.insert(position_desired.end(), s.reference.position.data(), s.reference.position.data() + 3);
    const Eigen::Quaterniond q(s.state.attitude);
    attitude.insert(attitude.end(), {q.w(), q.x(), q.y(), q.z()});
    attitude_error.push_back(s.attitude_error_rad);
    wrench.insert(wrench.end(), s.wrench.data(), s.wrench.data() + 6);
    thrust.insert(thrust.end(), s.thrust.begin(), s.thrust.end());
    roll.insert(roll.end(), s.roll.begin(), s.roll.end());
    effort.push_back(s.effort);
  }
};

py::dict simulate(const Structure& s, py::handle config, py::handle trajectory_name, const py::kwargs& kwargs) {
  const Config k = to_config(config, s.size());
  const auto trajectory = is_trajectory_arrays(trajectory_name) ? trajectory_from_arrays(trajectory_name)
                                                                : load_trajectory(to_trajectory(trajectory_name));
  const simulation::Options options = to_simulation_options(kwargs);
  simulation::require_task_spans_a_control_period(*trajectory, options);
  simulation::Simulator sim(s, *trajectory, options);
  Series series;
  simulation::Result r;
  {
    py::gil_scoped_release release;
    r = sim.run(k, std::numeric_limits<double>::infinity(), &series);
  }
  // The keys and values of `modopt simulate --json`.
  py::dict d = to_python(experiment::to_json(r, s, k, *trajectory, options));
  // The time series, one row per control update (taken over, not copied).
  const py::ssize_t steps = static_cast<py::ssize_t>(series.t.size()), n = s.size();
  d["t"] = owning_array(std::move(series.t), {steps});
  d["position"] = owning_array(std::move(series.position), {steps, 3});
  d["position_desired"] = owning_array(std::move(series.position_desired), {steps, 3});
  d["attitude"] = owning_array(std::move(series.attitude), {steps, 4});
  d["attitude_error"] = owning_array(std::move(series.attitude_error), {steps});
  d["wrench"] = owning_array(std::move(series.wrench), {steps, 6});
  d["thrust"] = owning_array(std::move(series.thrust), {steps, n});
  d["roll"] = owning_array(std::move(series.roll), {steps, n});
  d["effort"] = owning_array(std::move(series.effort), {steps});
  return d;
}

// The flight of `modopt loads`, through the same code (experiment/dock_flight.hpp).
py::dict loads(const Structure& s, py::handle config, py::handle trajectory_name, const py::kwargs& kwargs) {
  const Config k = to_config(config, s.size());
  const auto trajectory = load_trajectory(to_trajectory(trajectory_name));
  const simulation::Options options = to_simulation_options(kwargs);
  experiment::DockFlight flight;
  {
    py::gil_scoped_release release;
    flight = experiment::fly_with_dock_loads(s, k, *trajectory, options, s.params().dock);
  }
  const simulation::DockLoadRecorder& rec = *flight.recorder;
  py::dict d = to_python(experiment::loads_to_json(s, k, *trajectory, flight, s.params().dock));
  const py::ssize_t steps = static_cast<py::ssize_t>(flight.series->times_s.size());
  const py::ssize_t docks = static_cast<py::ssize_t>(rec.docks().size());
  std::vector<double> peaks, times;
  std::vector<long> modules;
  const double unmeasured = std::numeric_limits<double>::quiet_NaN();  // nothing was flown
  for (std::size_t e = 0; e < rec.docks().size(); ++e) {
    const bool flown = rec.samples() > 0;
    peaks.push_back(flown ? rec.dock_peaks()[e].utilisation : unmeasured);
    times.push_back(flown ? rec.dock_peaks()[e].time_s : unmeasured);
    modules.insert(modules.end(), {rec.docks()[e].first, rec.docks()[e].second});
  }
  d["t"] = owning_array(std::move(flight.series->times_s), {steps});
  d["utilisation"] = owning_array(std::move(flight.series->utilisation), {steps, docks});
  d["dock_modules"] = owning_array(std::move(modules), {docks, 2});
  d["dock_peak_utilisation"] = owning_array(std::move(peaks), {docks});
  d["dock_peak_time_s"] = owning_array(std::move(times), {docks});
  return d;
}

}  // namespace

void bind_simulate(py::module_& m) {
  static const std::string doc =
      "Fly one configuration along a trajectory in closed loop (releases the GIL while it runs).\n\n"
      "config: bit string, list of 0/1 or int/bool array of n bits. trajectory: lissajous,\n"
      "lissajous-paper, hover, helix, yaw (NAME:SECONDS sets the duration), a JSON file (waypoints\n"
      "too) or a CSV of samples (docs/trajectories.md), or a dict of numpy arrays (or sequences)\n"
      "{\"t\": (N,), \"p\": (N, 3), optional \"v\", \"a\": (N, 3), \"yaw\": (N,)}: the same samples as that CSV,\n"
      "flown exactly as the file would be. To fly a function of t, tabulate it into these arrays.\n"
      "Options (keywords; a dotted name is a dict, gains={\"kp\": 12}; a setting the integrator does\n"
      "not use is refused):\n" +
      field_help(field_docs(simulation::Options{})) +
      "\n"
      "Returns the summary of `modopt simulate --json` (outcome, reason, effort_n_s [N s, None unless\n"
      "completed], partial_effort_n_s [N s spent up to simulated_time_s, whatever the outcome], rms/max position error "
      "[m], max_attitude_error_rad, simulated_time_s,\n"
      "control_steps, the margins peak_rotor_use, peak_roll_rad, saturated_rotor_updates,\n"
      "peak_dock_utilisation [None unless dock_loads or dock_limit; docs/results.md], ..., static_reasons: for a run\n"
      "that did not complete, the trajectory's demand beyond configuration k's static bounds,\n"
      "docs/static_feasibility.md) and the time series, one row per control update taken (steps rows):\n"
      "t (steps,) s; position, position_desired (steps, 3) m in the world frame; attitude (steps, 4)\n"
      "quaternion (w, x, y, z) of R: S -> world; attitude_error (steps,) rad, the angle of R^T R*;\n"
      "wrench (steps, 6) W* in S (N, N m); thrust (steps, n) N along each module's roll; roll\n"
      "(steps, n) rad; effort (steps,) N s, the integral of |u| at the start of each update.\n"
      "A diverged or infeasible run is an outcome, not an exception.";
  m.def("simulate", &simulate, py::arg("structure"), py::arg("config"), py::arg("trajectory") = "lissajous",
        doc.c_str());
  m.attr("MAX_TRAJECTORY_SAMPLES") = kMaxTrajectorySamples;  // tabulate refuses more before sampling
  m.def("loads", &loads, py::arg("structure"), py::arg("config"), py::arg("trajectory") = "lissajous",
        "Fly one configuration and record the load on every dock (`modopt loads --json`; docs/dock_loads.md).\n\n"
        "The magnets are the structure's params[\"dock\"]; options as for simulate. Returns the summary\n"
        "of `modopt loads --json` (docks, cuts, worst_dock, peak_utilisation, outcome, config, trajectory,\n"
        "dock_parameters) and arrays: t\n"
        "(steps,) s; utilisation (steps, docks), 1 = the dock opens; dock_modules (docks, 2) the module\n"
        "indices of each dock; dock_peak_utilisation and dock_peak_time_s (docks,). A run stopped\n"
        "before its first control update measured nothing: its peaks are None (NaN in the arrays).");
}

}  // namespace modopt::python
