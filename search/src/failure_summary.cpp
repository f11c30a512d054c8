#include "modopt/search/failure_summary.hpp"

#include "modopt/search/search.hpp"

#include <cstring>

namespace modopt::search {
namespace {

bool starts_with(const std::string& s, std::size_t at, const char* prefix) {
  return s.compare(at, std::strlen(prefix), prefix) == 0;
}
bool in_number(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E'; }

// The end of the number after `prefix` starting at `at`, else `at`.
std::size_t end_of_number_after(const std::string& s, std::size_t at, const char* prefix) {
  if (!starts_with(s, at, prefix)) return at;
  std::size_t i = at + std::strlen(prefix);
  const std::size_t digits = i;
  while (i < s.size() && in_number(s[i])) ++i;
  return i > digits ? i : at;
}

// The end of " at t = <number> s" or " from t = <number> s" starting at `at`, else `at`. No
// character of a number is a space, so the longest number is the only one " s" can follow.
std::size_t end_of_time(const std::string& s, std::size_t at) {
  for (const char* prefix : {" at t = ", " from t = "})
    if (const std::size_t i = end_of_number_after(s, at, prefix); i != at && starts_with(s, i, " s")) return i + 2;
  return at;
}

// The end of "<word> <digits>" starting at `at`, else `at`: the dual active set's certificate
// names its constraint by index ("inequality 12 cannot hold with the active ones"), which differs
// between configurations and says nothing about why.
std::size_t end_of_index(const std::string& s, std::size_t at, const char* word) {
  if (!starts_with(s, at, word)) return at;
  std::size_t i = at + std::strlen(word);
  if (i >= s.size() || s[i] != ' ') return at;
  const std::size_t digits = ++i;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
  return i > digits ? i : at;
}

}  // namespace

// A scan, not std::regex: this runs on the thread that writes the rows, once per failed
// configuration, where std::regex_replace took longer than writing the row.
std::string reason_class(const std::string& reason) {
  // The simulator's, integrators' and SUNDIALS' times, dock utilisations, and the wrench set's row
  // numbers (evaluator.cpp).
  std::string out;
  out.reserve(reason.size());
  for (std::size_t i = 0; i < reason.size();) {
    if (const std::size_t end = end_of_time(reason, i); end != i) i = end;
    else if (starts_with(reason, i, " at the end")) i += 11;
    // A dock overload's utilisation differs from run to run, and so do the digits of its limit
    // (printed with as many as tell the two apart); its class is the dock ("dock 0-1 at
    // utilisation 0.0213 (limit 0.02)" is "dock 0-1 beyond its utilisation limit").
    else if (const std::size_t load = end_of_number_after(reason, i, " at utilisation "); load != i) {
      out += " beyond its utilisation limit", i = load;
      if (const std::size_t limit = end_of_number_after(reason, i, " (limit ");
          limit != i && starts_with(reason, limit, ")"))
        i = limit + 1;
    }
    // SUNDIALS' "CV_TOO_MUCH_WORK (At t = 0.005, mxstep steps taken ...", from the "=" on.
    else if (const std::size_t time = end_of_number_after(reason, i, "At t = "); time != i)
      out += "At t", i = time;
    else if (const std::size_t index = end_of_index(reason, i, "inequality"); index != i)
      out += "an inequality", i = index;
    else if (const std::size_t index = end_of_index(reason, i, "equality"); index != i) out += "an equality", i = index;
    else out += reason[i++];
  }
  if (starts_with(out, 0, "wrench ")) {
    std::size_t i = 7;
    while (i < out.size() && out[i] >= '0' && out[i] <= '9') ++i;
    if (i > 7 && i < out.size() && out[i] == ' ') out.erase(7, i + 1 - 7);
  }
  return out;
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
