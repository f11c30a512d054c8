#include "outcome_text.hpp"

#include "margins_text.hpp"
#include "modopt/experiment/report.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace modopt::cli {
namespace {

struct Column {
  std::string header, value;
  bool left = false;
};

std::string text(double x, int precision) {
  std::ostringstream s;
  s << std::setprecision(precision) << x;
  return s.str();
}

void print_columns(std::ostream& out, const std::vector<Column>& columns) {
  for (int line = 0; line < 2; ++line) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const Column& col = columns[c];
      out << (c ? "  " : "") << (col.left ? std::left : std::right)
          << std::setw(static_cast<int>(std::max(col.header.size(), col.value.size())))
          << (line ? col.value : col.header);
    }
    out << std::right << '\n';
  }
}

// "infeasible 30, diverged 6", most frequent first.
std::vector<std::pair<std::string, long>> by_count(const std::map<std::string, long>& counts) {
  std::vector<std::pair<std::string, long>> v(counts.begin(), counts.end());
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return v;
}

// time_reached_s of a run: "2.5 s", or for a wrench set "3 wrenches allocated".
std::string reached(double t, bool wrench_set) { return text(t, 4) + (wrench_set ? " wrenches allocated" : " s"); }

void print_failures(std::ostream& out, const search::Result& r, bool wrench_set) {
  const search::FailureSummary& f = r.failures;
  if (r.configurations_considered == 0) return;  // the message says why
  out << "no configuration completed the task: " << f.failed << " of " << r.configurations_considered
      << " considered failed\n  by outcome        ";
  const auto outcomes = by_count(f.by_outcome);
  for (std::size_t j = 0; j < outcomes.size(); ++j)
    out << (j ? ", " : "") << outcomes[j].first << ' ' << outcomes[j].second;
  out << '\n';
  bool first = true;
  auto reasons = by_count(f.by_reason);
  std::stable_partition(reasons.begin(), reasons.end(),
                        [](const auto& r) { return r.first != search::FailureSummary::kOtherReasons; });
  for (const auto& [reason, count] : reasons) {
    out << (first ? "  by reason         " : "                    ") << std::setw(6) << count << "  "
        << (reason.empty() ? "(no reason given)" : reason) << '\n';
    first = false;
  }
  if (!f.earliest_failure) return;
  if (f.earliest_failure->time_reached_s == f.longest_run->time_reached_s)
    out << "  reached           every run stopped at " << reached(f.earliest_failure->time_reached_s, wrench_set)
        << '\n';
  else
    out << "  earliest failure  " << f.earliest_failure->config << " at "
        << reached(f.earliest_failure->time_reached_s, wrench_set) << "; the longest run, " << f.longest_run->config
        << ", reached " << reached(f.longest_run->time_reached_s, wrench_set) << '\n';
}

}  // namespace

void print_static_reasons(std::ostream& out, const nlohmann::json& reasons) {
  for (const auto& reason : reasons) out << "  static reason     " << reason["message"].get<std::string>() << '\n';
}

void print_within_static_bounds(std::ostream& out, const std::string& whose, bool wrench_set,
                                const std::string& pointer) {
  out << "  static reason     none: the task is within " << whose
      << " static bounds (docs/static_feasibility.md), which leave out how forces and moments couple through the "
         "modules' positions"
      << (wrench_set ? "" : ", the closed loop's tracking") << " and the dock limits; " << pointer << "\n";
}

void print_search_table(std::ostream& out, const search::Result& r, const Structure& s, bool wrench_set,
                        const SearchMargins& margins) {
  const bool found = !r.best_config.empty();
  const std::string form = s.form().name.substr(0, s.form().name.find(' '));
  print_columns(out, {{"method", search::to_string(r.method), true},
                      {"form", form, true},
                      {"best config", found ? r.best_config : "none", true},
                      // a wrench set's effort is Σ‖u‖ over its wrenches (N)
                      {wrench_set ? "effort [N]" : "effort [N s]", found ? text(*r.best_effort, 6) : "-"},
                      {"configurations [a]", r.configurations_total.to_string()},
                      {"considered", std::to_string(r.configurations_considered)},
                      {"simulated", std::to_string(r.configurations_simulated)},
                      {"pruned singular", std::to_string(r.pruned_singular)},
                      {"pruned by bound", std::to_string(r.pruned_bound)},
                      {"control steps", std::to_string(r.control_steps)},
                      {"wall [s]", text(r.wall_time_s, 3)}});
  out << "[a] configurations in the method's space: " << search::configurations_total_meaning(r.method) << '\n';
  if (found) {
    if (margins.best) print_margins(out, margins.best->run, s.params(), wrench_set);
    if (margins.top)
      print_top(out, *margins.top, margins.accuracy, experiment::top_scope(r, s.size()), wrench_set,
                s.params().roll_limit_rad);
    return;
  }
  if (!r.message.empty()) out << r.message << '\n';
  print_failures(out, r, wrench_set);
  // A -rank method that pruned every configuration flew none: the message says so.
  const bool all_pruned = search::prunes_singular(r.method) && r.pruned_singular == r.configurations_considered;
  if (r.static_reasons.empty() && !all_pruned)
    print_within_static_bounds(out, "the best configuration's", wrench_set,
                               "the failures listed above say what stopped each configuration");
  print_static_reasons(out, experiment::to_json(r.static_reasons));
}

}  // namespace modopt::cli
