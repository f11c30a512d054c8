#include "modopt/experiment/top_rows.hpp"

#include "modopt/experiment/report.hpp"
#include "modopt/subgroups.hpp"

#include <algorithm>

namespace modopt::experiment {
namespace {

bool better(const search::Row& a, const search::Row& b) {
  return a.run.effort_n_s != b.run.effort_n_s ? a.run.effort_n_s < b.run.effort_n_s : a.bits < b.bits;
}

// "every configuration", "runs flown to completion" (the bound stopped some), "configurations flown".
const char* ranks_among(const TopScope& scope) {
  if (scope.stopped_at_bound) return "runs flown to completion";
  return scope.every_configuration ? "every configuration" : "configurations flown";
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

int within_accuracy(const std::vector<search::Row>& top, double relative) {
  if (top.empty()) return 0;
  const double best = top.front().run.effort_n_s;
  return static_cast<int>(std::count_if(
      top.begin(), top.end(), [&](const search::Row& r) { return r.run.effort_n_s - best <= relative * best; }));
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

}  // namespace modopt::experiment
