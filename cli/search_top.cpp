#include "search_top.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace modopt::cli {
namespace {

std::string cell(double x, int precision) {
  if (std::isnan(x)) return "-";
  std::ostringstream s;
  s << std::setprecision(precision) << x;
  return s.str();
}

// With its trailing zeros, so that a column of efforts of one magnitude lines up digit for digit.
std::string effort_cell(double x) {
  std::ostringstream s;
  s << std::showpoint << std::setprecision(10) << x;
  return s.str();
}

// What the ranks leave out, after "top K": "" when the method flew every configuration to the end.
std::string scope_caption(const experiment::TopScope& scope) {
  if (scope.stopped_at_bound)
    return " of the runs flown to completion; the " + std::to_string(scope.stopped_at_bound) +
           " runs stopped at the bound are not ranked";
  if (!scope.every_configuration)
    return " of the " + std::to_string(scope.flown) + " configurations flown; the others are not ranked";
  return " completed configurations";
}

// "1e-05 relative; split scheme: ...", or "exact: ..." for a wrench set's efforts.
std::string accuracy_text(const experiment::EffortAccuracy& accuracy) {
  return accuracy.exact() ? "exact: " + accuracy.source : cell(accuracy.relative, 2) + " relative; " + accuracy.source;
}

// After the accuracy sentence: what it cannot rule out. A stopped run's effort passed the bound,
// the least complete effort then known, so it is worse than the best; by how much is measured
// only as well as the effort is.
std::string scope_caveat(const experiment::TopScope& scope, const experiment::EffortAccuracy& accuracy) {
  if (scope.stopped_at_bound && accuracy.exact())
    return "the " + std::to_string(scope.stopped_at_bound) +
           " runs stopped at the bound are worse than the best (their partial sums passed it, and the effort is "
           "exact); --method exhaustive allocates them all";
  if (scope.stopped_at_bound)
    return "the " + std::to_string(scope.stopped_at_bound) +
           " runs stopped at the bound are worse than the best by an amount not measured, possibly less than the "
           "effort's accuracy (" +
           cell(accuracy.relative, 2) + " relative); --method exhaustive flies them to the end";
  if (!scope.every_configuration)
    return "this covers only the " + std::to_string(scope.flown) + " configurations flown: one not flown may be " +
           (accuracy.exact() ? "better than the best or equal to it"
                             : "better or within the effort's accuracy of the best");
  return "";
}

}  // namespace

void print_top(std::ostream& out, const std::vector<search::Row>& top, const experiment::EffortAccuracy& accuracy,
               const experiment::TopScope& scope, bool wrench_set, double roll_limit_rad) {
  const double deg = 180 / M_PI;
  const std::size_t bits = top.empty() ? 13 : std::max<std::size_t>(13, top.front().bits.size());
  // A wrench set's effort is Σ‖u‖ in N; its static margins are in its rows, not here (docs/results.md).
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
    const std::string cells[] = {effort_cell(r.run.effort_n_s),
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
  const int tied = experiment::within_accuracy(top, accuracy.relative);
  const std::string next = partial ? "the next one ranked" : "the next";
  if (tied > 1 && accuracy.exact())
    out << "the best " << tied << " have the same effort (" << accuracy_text(accuracy)
        << "): the effort does not order them\n";
  else if (tied > 1)
    out << "the best " << tied << " differ by less than the effort's accuracy (" << accuracy_text(accuracy)
        << "): the effort does not order them\n";
  else if (top.size() > 1 && accuracy.exact())
    out << "the best has less effort than " << next << " (" << accuracy_text(accuracy) << ")\n";
  else if (top.size() > 1)
    out << "the best is ahead of " << next << " by more than the effort's accuracy (" << accuracy_text(accuracy)
        << ")\n";
  const std::string caveat = scope_caveat(scope, accuracy);
  if (!caveat.empty() && (top.size() > 1 || scope.stopped_at_bound)) out << caveat << '\n';
}

}  // namespace modopt::cli
