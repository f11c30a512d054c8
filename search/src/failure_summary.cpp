#include "modopt/search/failure_summary.hpp"

#include "modopt/search/search.hpp"

#include <regex>

namespace modopt::search {

std::string reason_class(const std::string& reason) {
  // The simulator's and integrators' times, and the wrench set's row numbers (evaluator.cpp).
  static const std::regex time(R"( (at|from) t = [-+0-9.eE]+ s| at the end)"), wrench(R"(^wrench [0-9]+ )");
  return std::regex_replace(std::regex_replace(reason, time, ""), wrench, "wrench ");
}

void FailureSummary::add(const Row& row) {
  if (row.run.completed()) return;
  ++failed;
  ++by_outcome[to_string(row.run.outcome)];
  std::string cls = reason_class(row.run.reason);
  if (!by_reason.count(cls) && by_reason.size() + 1 >= kMaxReasonClasses) cls = kOtherReasons;
  ++by_reason[cls];
  if (row.run.outcome == Outcome::pruned_singular || row.run.outcome == Outcome::stopped_at_bound) return;
  const FailedRun run{row.bits, row.run.time_reached_s};
  if (!earliest_failure || run.time_reached_s < earliest_failure->time_reached_s) earliest_failure = run;
  if (!longest_run || run.time_reached_s > longest_run->time_reached_s) longest_run = run;
}

}  // namespace modopt::search
