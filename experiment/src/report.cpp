#include "modopt/experiment/report.hpp"

#include <cmath>

namespace modopt::experiment {

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

namespace {
void add_margins(const RunSummary& r, nlohmann::json& j) {
  j["peak_rotor_use"] = number_or_null(r.peak_rotor_use);
  j["peak_roll_rad"] = number_or_null(r.peak_roll_rad);
  j["saturated_rotor_updates"] = r.saturated_rotor_updates;
  j["peak_dock_utilisation"] = number_or_null(r.peak_dock_utilisation);
}
}  // namespace

nlohmann::json to_json(const search::Row& r) {
  nlohmann::json j = {{"bits", r.bits},
                      {"rank", r.rank},
                      {"outcome", to_string(r.run.outcome)},
                      {"reason", r.run.reason},
                      {"effort_n_s", r.run.completed() ? number_or_null(r.run.effort_n_s) : nlohmann::json()},
                      {"time_reached_s", r.run.time_reached_s},
                      {"control_steps", r.run.steps},
                      {"wall_time_s", r.wall_time_s}};
  add_margins(r.run, j);
  return j;
}

search::ResultsStamp flight_stamp(const Structure& s, const std::string& config, const Trajectory& trajectory,
                                  const simulation::Options& options) {
  search::ResultsStamp stamp = search::structure_stamp(s);
  stamp.fields.push_back({"config", config});
  stamp.fields.push_back({"trajectory", trajectory.signature()});
  stamp.fields.push_back({"simulation", options.describe()});
  return stamp;
}

nlohmann::json to_json(const search::ResultsStamp& stamp) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, value] : stamp.fields) j[key] = value;
  return j;
}

nlohmann::json to_json(const search::Result& r, const Structure& s, const search::ResultsStamp& stamp, int threads) {
  const bool found = !r.best_config.empty();
  const nlohmann::json identity = to_json(stamp);
  return {{"best_config", found ? nlohmann::json(r.best_config) : nlohmann::json()},
          {"best_effort", r.best_effort ? nlohmann::json(*r.best_effort) : nlohmann::json()},
          {"method", search::to_string(r.method)},
          {"configurations_total", to_json(r.configurations_total)},
          {"configurations_total_means", search::configurations_total_meaning(r.method)},
          {"configurations_considered", r.configurations_considered},
          {"configurations_simulated", r.configurations_simulated},
          {"pruned_singular", r.pruned_singular},
          {"pruned_bound", r.pruned_bound},
          {"control_steps", r.control_steps},
          {"wall_time_s", r.wall_time_s},
          {"threads", threads},
          {"form", s.form().name},
          {"task", identity.value("task", "")},
          {"stamp", identity},
          {"failures", to_json(r.failures)},
          {"static_reasons", to_json(r.static_reasons)},
          {"message", r.message.empty() ? nlohmann::json() : nlohmann::json(r.message)}};
}

nlohmann::json to_json(const simulation::Result& r, const Structure& s, const Config& k, const Trajectory& trajectory,
                       const simulation::Options& options) {
  // A run stopped at t = 0 tracked nothing: its errors are null, not a perfect 0.
  const auto tracking = [flown = r.time_reached_s > 0](double error) {
    return flown ? nlohmann::json(error) : nlohmann::json();
  };
  nlohmann::json j = {
      {"outcome", to_string(r.outcome)},
      {"reason", r.reason},
      {"effort_n_s", number_or_null(r.effort_n_s)},  // NaN unless completed (RunSummary::finish)
      {"partial_effort_n_s", number_or_null(r.partial_effort_n_s)},
      {"rms_position_error_m", tracking(r.rms_position_error_m)},
      {"max_position_error_m", tracking(r.max_position_error_m)},
      {"max_attitude_error_rad", tracking(r.max_attitude_error_rad)},
      {"simulated_time_s", r.time_reached_s},
      {"control_steps", r.steps},
      {"wall_time_s", r.wall_time_s},
      {"allocation_time_s", r.allocation_time_s},
      {"integration_time_s", r.integration_time_s},
      {"rhs_evaluations", r.integrator_stats.rhs_evals},
      {"integrator_steps", r.integrator_stats.steps},
      {"static_reasons", to_json(r.completed() ? std::vector<StaticShortfall>()
                                               : static_shortfalls(s,
                                                                   feed_forward_wrenches(s, options.gains, trajectory,
                                                                                         1.0 / options.control_rate_hz),
                                                                   DemandKind::trajectory, &k))},
      {"config", to_string(k)},
      {"trajectory", trajectory.name()},
      {"trajectory_duration_s", trajectory.duration_s()},
      {"stamp", to_json(flight_stamp(s, to_string(k), trajectory, options))},
      {"integrator", options.integrator.describe()},
      {"allocator", allocation::to_string(options.allocator)},
      {"control_rate_hz", options.control_rate_hz},
      {"parameters",
       {{"n", s.size()},
        {"mass_kg", s.params().mass_kg},
        {"gravity_m_s2", s.params().gravity_m_s2},
        {"spacing_m", s.spacing_m()},
        {"rotor_force_max_n", s.params().rotor_force_max_n},
        {"roll_limit_rad", s.params().roll_limit_rad}}}};
  add_margins(r, j);
  return j;
}

}  // namespace modopt::experiment
