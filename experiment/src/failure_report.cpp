// The JSON of why runs failed (report.hpp): a search's failure summary and the static reasons.
#include "modopt/experiment/report.hpp"

#include <cmath>

namespace modopt::experiment {
namespace {

nlohmann::json run_or_null(const std::optional<search::FailedRun>& run) {
  if (!run) return nlohmann::json();
  return {{"config", run->config}, {"time_reached_s", run->time_reached_s}};
}

}  // namespace

nlohmann::json to_json(const ConfigCount& c) {
  return c.fits ? nlohmann::json(c.exact) : nlohmann::json(std::ldexp(1.0, c.log2));
}

nlohmann::json to_json(const search::FailureSummary& f) {
  return {{"failed", f.failed},
          {"by_outcome", f.by_outcome},
          {"by_reason", f.by_reason},
          {"earliest_failure", run_or_null(f.earliest_failure)},
          {"longest_run", run_or_null(f.longest_run)}};
}

nlohmann::json to_json(const std::vector<StaticShortfall>& reasons) {
  nlohmann::json out = nlohmann::json::array();
  for (const StaticShortfall& r : reasons)
    out.push_back({{"quantity", r.quantity},
                   {"unit", r.unit},
                   {"asked", r.asked},
                   {"available", r.available},
                   {"at_s", number_or_null(r.at_s)},
                   {"message", r.message}});
  return out;
}

}  // namespace modopt::experiment
