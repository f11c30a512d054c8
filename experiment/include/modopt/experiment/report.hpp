#pragma once
// Results as JSON, once for every front end: the command line's --json prints these objects and
// Python's dicts are made from them (python/convert.cpp), so the keys and values cannot drift.
// A number that is not finite, or an effort that does not exist, is null (None).
#include "modopt/config.hpp"
#include "modopt/search/search.hpp"
#include "modopt/simulation/simulator.hpp"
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

// The summary of a search of s with `task` its evaluator's signature: best_config and
// best_effort (null when none completed), method, counts, control_steps, wall_time_s, threads,
// form and task.
nlohmann::json to_json(const search::Result& r, const Structure& s, const std::string& task, int threads);

// The summary of one flight of configuration k along `trajectory`, with its margins as a row's.
nlohmann::json to_json(const simulation::Result& r, const Structure& s, const Config& k, const Trajectory& trajectory,
                       const simulation::Options& options);

}  // namespace modopt::experiment
