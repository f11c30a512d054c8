#pragma once
// Results as JSON, once for every front end: the command line's --json prints these objects and
// Python's dicts are made from them (python/convert.cpp), so the keys and values cannot drift.
// A number that is not finite, or an effort that does not exist, is null (None).
#include "modopt/config.hpp"
#include "modopt/search/results_file.hpp"
#include "modopt/search/search.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/static_feasibility.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <nlohmann/json.hpp>

namespace modopt::experiment {

// null for NaN and infinities (JSON has neither).
nlohmann::json number_or_null(double x);

// One results row: bits, rank, outcome, reason, effort_n_s (null unless completed),
// time_reached_s, control_steps, wall_time_s and the margins (peak_rotor_use, peak_roll_rad,
// saturated_rotor_updates, peak_dock_utilisation; null when not measured).
nlohmann::json to_json(const search::Row& row);

// The stamp of a flight's time series (`simulate --out`, `loads --out`): the structure's lines of
// a results stamp, then the configuration, the trajectory and the simulation settings, each at
// full precision (docs/simulate_output.md).
search::ResultsStamp flight_stamp(const Structure& s, const std::string& config, const Trajectory& trajectory,
                                  const simulation::Options& options);
// A stamp as one JSON object of its lines, {"form": ..., "module": ..., ...}: what identifies the
// experiment of a result, as its file's stamp does.
nlohmann::json to_json(const search::ResultsStamp& stamp);

// The summary of a search of s whose results file has `stamp`: best_config and best_effort (null
// when none completed), method, counts (numbers; configurations_total_means says what
// configurations_total counts), control_steps, wall_time_s, threads, form, task (the stamp's
// task line), stamp, failures and static_reasons.
nlohmann::json to_json(const search::Result& r, const Structure& s, const search::ResultsStamp& stamp, int threads);

// The summary of one flight of configuration k along `trajectory`, with its margins as a row's
// and its flight_stamp; a run that did not complete has its static_reasons (k's bounds that the
// trajectory exceeds, static_feasibility.hpp).
nlohmann::json to_json(const simulation::Result& r, const Structure& s, const Config& k, const Trajectory& trajectory,
                       const simulation::Options& options);

// A count as a JSON number: exact when it fits 64 bits, else 2^log2 as a double.
nlohmann::json to_json(const ConfigCount& c);
// failed, by_outcome, by_reason, earliest_failure and longest_run ({config, time_reached_s} or null).
nlohmann::json to_json(const search::FailureSummary& f);
// One object per reason: quantity, unit, asked, available, at_s (null: all the time), message.
nlohmann::json to_json(const std::vector<StaticShortfall>& reasons);

}  // namespace modopt::experiment
