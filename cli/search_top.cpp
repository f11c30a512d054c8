#include "search_top.hpp"

#include "modopt/experiment/report.hpp"
#include "modopt/subgroups.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace modopt::cli {
namespace {

bool better(const search::Row& a, const search::Row& b) {
  return a.run.effort_n_s != b.run.effort_n_s ? a.run.effort_n_s < b.run.effort_n_s : a.bits < b.bits;
}

std::string cell(double x, int precision) {
  if (std::isnan(x)) return "-";
  std::ostringstream s;
  s << std::setprecision(precision) << x;
  return s.str();
}

// "every configuration", "runs flown to completion" (the bound stopped some), "configurations flown".
const char* ranks_among(const TopScope& scope) {
  if (scope.stopped_at_bound) return "runs flown to completion";
  return scope.every_configuration ? "every configuration" : "configurations flown";
}

// What the ranks leave out, after "top K": "" when the method flew every configuration to the end.
std::string scope_caption(const TopScope& scope) {
  if (scope.stopped_at_bound)
    return " of the runs flown to completion; the " + std::to_string(scope.stopped_at_bound) +
           " runs stopped at the bound are not ranked";
  if (!scope.every_configuration)
    return " of the " + std::to_string(scope.flown) + " configurations flown; the others are not ranked";
  return " completed configurations";
}

// After the accuracy sentence: what it cannot rule out.
std::string scope_caveat(const TopScope& scope, const EffortAccuracy& accuracy) {
  if (scope.stopped_at_bound)
    return "the " + std::to_string(scope.stopped_at_bound) +
           " runs stopped at the bound are worse than the best by an amount not measured, possibly less than the "
           "effort's accuracy (" +
           cell(accuracy.relative, 2) + " relative); --method exhaustive flies them to the end";
  if (!scope.every_configuration)
    return "this covers only the " + std::to_string(scope.flown) +
           " configurations flown: one not flown may be better or within the effort's accuracy of the best";
  return "";
}

}  // namespace

TopScope top_scope(const search::Result& r, int modules) {
  const ConfigCount space = exhaustive_count(modules);
  return {r.pruned_bound, r.configurations_simulated,
          space.fits && static_cast<std::uint64_t>(r.configurations_simulated) == space.exact};
}

void TopRows::add(const search::Row& row) {
  if (!row.run.completed() || k_ == 0) return;
  if (rows_.size() == k_ && !better(row, rows_.back())) return;
  // A configuration is one row (search methods revisit none), so no duplicate check.
  rows_.insert(std::upper_bound(rows_.begin(), rows_.end(), row, better), row);
  if (rows_.size() > k_) rows_.pop_back();
}

EffortAccuracy effort_accuracy(const experiment::Experiment& e) {
  if (!e.wrenches.empty()) return {0, "wrench set: sums of exact allocations, equal efforts only"};
  const simulation::IntegratorOptions& o = e.simulation.integrator;
  const double control_rate_hz = e.simulation.control_rate_hz;
  // The documented bound, 1e-5 relative against CVODE at rtol 1e-12, is for the defaults: split
  // with 2 substeps of a 200 Hz period, and RK4 at h = 1.25 ms; both are 4th order in the step.
  // Measured: at most 3.5e-6 (split) over 1000 flights of 21 forms along 30 trajectories.
  constexpr double kDefaultError = 1e-5;
  if (o.scheme == simulation::Scheme::split) {
    const double ratio = (200.0 / control_rate_hz) * (2.0 / o.split_substeps);
    return {kDefaultError * std::pow(ratio, 4),
            "split scheme: 1e-5 relative against tight CVODE at 2 substeps of a 200 Hz period (docs/architecture.md), "
            "scaled by step^4"};
  }
  if (o.scheme == simulation::Scheme::rk4)
    return {kDefaultError * std::pow(o.settings.rk4_step_s / 1.25e-3, 4),
            "rk4: 1e-5 relative against tight CVODE at h = 1.25 ms (docs/architecture.md), scaled by step^4"};
  return {o.settings.rel_tol, "cvode: its relative tolerance rel_tol"};
}

int within_accuracy(const std::vector<search::Row>& top, double relative) {
  if (top.empty()) return 0;
  const double best = top.front().run.effort_n_s;
  return static_cast<int>(std::count_if(
      top.begin(), top.end(), [&](const search::Row& r) { return r.run.effort_n_s - best <= relative * best; }));
}

void print_top(std::ostream& out, const std::vector<search::Row>& top, const EffortAccuracy& accuracy,
               const TopScope& scope, bool wrench_set, double roll_limit_rad) {
  const double deg = 180 / M_PI;
  const std::size_t bits = top.empty() ? 13 : std::max<std::size_t>(13, top.front().bits.size());
  // A wrench set's effort is Σ‖u‖ in N, and its runs have no margins (docs/results.md).
  const char* const headers[] = {wrench_set ? "effort (N)" : "effort (N s)",
                                 "vs best (rel)",
                                 "rotor use (f/f_max)",
                                 "peak |roll| (deg)",
                                 "saturated rotor updates",
                                 "dock utilisation"};
  const std::size_t columns = wrench_set ? 2 : std::size(headers);
  const bool partial = scope.stopped_at_bound || !scope.every_configuration;
  const std::string rank = scope.stopped_at_bound ? "rank (completed)" : partial ? "rank (flown)" : "rank";
  const int rank_width = static_cast<int>(std::max<std::size_t>(6, rank.size() + 2));
  out << "top " << top.size() << scope_caption(scope);
  if (!wrench_set)
    out << " (peak |roll| against the roll limit of " << std::setprecision(4) << roll_limit_rad * deg << " deg)";
  out << '\n' << std::left << std::setw(rank_width) << rank << std::setw(bits) << "configuration" << std::right;
  for (std::size_t c = 0; c < columns; ++c) out << "  " << headers[c];
  out << '\n';
  for (std::size_t i = 0; i < top.size(); ++i) {
    const search::Row& r = top[i];
    const double best = top.front().run.effort_n_s;
    const std::string cells[] = {cell(r.run.effort_n_s, 10),
                                 cell((r.run.effort_n_s - best) / best, 3),
                                 cell(r.run.peak_rotor_use, 4),
                                 cell(r.run.peak_roll_rad * deg, 4),
                                 std::to_string(r.run.saturated_rotor_updates),
                                 cell(r.run.peak_dock_utilisation, 4)};
    out << std::left << std::setw(rank_width) << i + 1 << std::setw(bits) << r.bits << std::right;
    for (std::size_t c = 0; c < columns; ++c)
      out << "  " << std::setw(static_cast<int>(std::string(headers[c]).size())) << cells[c];
    out << '\n';
  }
  const int tied = within_accuracy(top, accuracy.relative);
  if (tied > 1)
    out << "the best " << tied << " differ by less than the effort's accuracy (" << cell(accuracy.relative, 2)
        << " relative; " << accuracy.source << "): the effort does not order them\n";
  else if (top.size() > 1)
    out << "the best is ahead of the next " << (partial ? "one ranked " : "") << "by more than the effort's accuracy ("
        << cell(accuracy.relative, 2) << " relative; " << accuracy.source << ")\n";
  const std::string caveat = scope_caveat(scope, accuracy);
  if (!caveat.empty() && (top.size() > 1 || scope.stopped_at_bound)) out << caveat << '\n';
}

nlohmann::json top_json(const std::vector<search::Row>& top, const EffortAccuracy& accuracy, const TopScope& scope) {
  nlohmann::json rows = nlohmann::json::array();
  for (const search::Row& r : top) rows.push_back(experiment::to_json(r));
  return {{"configurations", rows},
          {"effort_accuracy_relative", accuracy.relative},
          {"effort_accuracy_source", accuracy.source},
          {"within_accuracy_of_best", within_accuracy(top, accuracy.relative)},
          {"ranks_among", ranks_among(scope)},
          {"configurations_flown", scope.flown},
          {"stopped_at_bound", scope.stopped_at_bound}};
}

}  // namespace modopt::cli
