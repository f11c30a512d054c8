#pragma once
// Why a search's runs failed, to answer "why did nothing fly": the rows that did not complete,
// counted by outcome and by reason class (the reason without its time, wrench number or
// certificate's constraint index, so runs that failed the same way count together), and the earliest failure and the
// longest run among them. Rows are canonical, so the summary does not depend on the thread or rank count.
#include "modopt/outcome.hpp"

#include <map>
#include <optional>
#include <string>

namespace modopt::search {

struct Row;

// "allocation infeasible at t = 1.230000 s: wrench outside ..." -> "allocation infeasible: wrench outside ...";
// "... inequality 12 cannot hold ..." -> "... an inequality cannot hold ...".
std::string reason_class(const std::string& reason);

// A configuration's run and how far it got: time_reached_s (a wrench set: wrenches allocated).
struct FailedRun {
  std::string config;
  double time_reached_s = 0;
};

struct FailureSummary {
  // Reason classes kept apart; the rest count under kOtherReasons.
  static constexpr std::size_t kMaxReasonClasses = 16;
  static constexpr const char* kOtherReasons = "other reasons";

  long failed = 0;                         // rows not completed, pruning included
  std::map<std::string, long> by_outcome;  // outcome name -> rows
  std::map<std::string, long> by_reason;   // reason class -> rows
  // Among the rows that ran and failed (not pruned, not stopped at the bound): the one that
  // failed earliest and the one that got furthest (ties: the first row); none without such rows.
  std::optional<FailedRun> earliest_failure, longest_run;

  void add(const Row& row);
};

}  // namespace modopt::search
