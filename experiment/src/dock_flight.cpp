#include "modopt/experiment/dock_flight.hpp"

#include "modopt/json_fields.hpp"
#include "modopt/params.hpp"

#include <limits>

namespace modopt::experiment {

DockFlight fly_with_dock_loads(const Structure& s, const Config& k, const Trajectory& trajectory,
                               const simulation::Options& options, const DockParams& dock) {
  dock.validate();
  DockFlight f;
  f.series = std::make_shared<DockSeries>();
  f.recorder = std::make_unique<simulation::DockLoadRecorder>(
      s, k, dock, [series = f.series](double t, const std::vector<double>& u) {
        series->times_s.push_back(t);
        series->utilisation.insert(series->utilisation.end(), u.begin(), u.end());
      });
  simulation::require_task_spans_a_control_period(trajectory, options);
  simulation::Simulator sim(s, trajectory, options);
  f.result = sim.run(k, std::numeric_limits<double>::infinity(), f.recorder.get());
  return f;
}

std::string dock_name(const Structure& s, const Dock& d) {
  const Cell a = s.form().cells[d.first], b = s.form().cells[d.second];
  return std::to_string(d.first) + "-" + std::to_string(d.second) + " (" + std::to_string(a.col) + "," +
         std::to_string(a.row) + ")-(" + std::to_string(b.col) + "," + std::to_string(b.row) + ")";
}

std::string cut_name(const Cut& c) {
  return std::string(c.between_columns ? "between columns " : "between rows ") + std::to_string(c.index) + " and " +
         std::to_string(c.index + 1);
}

nlohmann::json dock_loads_to_json(const Structure& s, const simulation::DockLoadRecorder& rec) {
  // A run stopped before its first control update measured no load: every peak is null, not 0.
  const auto measured = [flown = rec.samples() > 0](const nlohmann::json& value) {
    return flown ? value : nlohmann::json();
  };
  nlohmann::json docks = nlohmann::json::array(), cuts = nlohmann::json::array();
  for (std::size_t e = 0; e < rec.docks().size(); ++e) {
    const Dock& d = rec.docks()[e];
    const auto& p = rec.dock_peaks()[e];
    docks.push_back(
        {{"modules", {d.first, d.second}},
         {"cells",
          {{s.form().cells[d.first].col, s.form().cells[d.first].row},
           {s.form().cells[d.second].col, s.form().cells[d.second].row}}},
         {"peak_utilisation", measured(p.utilisation)},
         {"time_s", measured(p.time_s)},
         {"wrench_at_peak", measured({p.wrench[0], p.wrench[1], p.wrench[2], p.wrench[3], p.wrench[4], p.wrench[5]})}});
  }
  for (std::size_t c = 0; c < rec.cuts().size(); ++c) {
    const auto& p = rec.cut_peaks()[c];
    cuts.push_back({{"line", cut_name(rec.cuts()[c])},
                    {"docks", rec.cuts()[c].docks.size()},
                    {"peak_force_n", measured(p.force_n)},
                    {"force_time_s", measured(p.force_time_s)},
                    {"peak_moment_n_m", measured(p.moment_n_m)},
                    {"moment_time_s", measured(p.moment_time_s)}});
  }
  const int worst = rec.worst_dock();
  return {{"docks", docks},
          {"cuts", cuts},
          {"worst_dock", worst < 0 ? nlohmann::json() : measured(worst)},
          {"peak_utilisation", measured(rec.peak_utilisation())}};
}

nlohmann::json loads_to_json(const Structure& s, const Config& k, const Trajectory& trajectory,
                             const DockFlight& flight, const DockParams& dock) {
  nlohmann::json j = dock_loads_to_json(s, *flight.recorder);
  j["outcome"] = to_string(flight.result.outcome);
  j["reason"] = flight.result.reason;
  j["simulated_time_s"] = flight.result.time_reached_s;
  j["config"] = to_string(k);
  j["trajectory"] = trajectory.name();
  j["dock_parameters"] = fields_to_json(dock);
  return j;
}

DrawnLoads loads_for_drawing(const Structure& s, const Config& k, const Trajectory& trajectory,
                             const simulation::Options& options) {
  const DockFlight flight = fly_with_dock_loads(s, k, trajectory, options, s.params().dock);
  const simulation::Result& r = flight.result;
  DrawnLoads d;
  if (flight.recorder->samples() > 0)  // else the docks stay uncoloured: nothing was measured
    for (const auto& peak : flight.recorder->dock_peaks()) d.dock_utilisation.push_back(peak.utilisation);
  const nlohmann::json measured = dock_loads_to_json(s, *flight.recorder);
  d.summary = {{"trajectory", trajectory.name()},
               {"outcome", to_string(r.outcome)},
               {"worst_dock", measured["worst_dock"]},
               {"peak_utilisation", measured["peak_utilisation"]}};
  if (!r.completed())
    d.failure =
        "the flight along " + trajectory.name() + " stopped at t = " + format_number(r.time_reached_s) + " s, " +
        to_string(r.outcome) + (r.reason.empty() ? "" : ": " + r.reason) + "; " +
        (d.dock_utilisation.empty() ? "the docks are not coloured" : "the docks show the loads of the time flown only");
  return d;
}

}  // namespace modopt::experiment
