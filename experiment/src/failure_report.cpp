// The JSON of why runs failed (report.hpp): a search's failure summary and the static reasons.
#include "modopt/experiment/report.hpp"

#include <cmath>

namespace modopt::experiment {
namespace {

nlohmann::json run_or_null(const std::string& config, double time_reached_s) {
  if (config.empty()) return nlohmann::json();
  return {{"config", config}, {"time_reached_s", time_reached_s}};
}

}  // namespace

nlohmann::json to_json(const ConfigCount& c) {
  return c.fits ? nlohmann::json(c.exact) : nlohmann::json(std::ldexp(1.0, c.log2));
}

nlohmann::json to_json(const search::FailureSummary& f) {
  return {{"failed", f.failed},
          {"by_outcome", f.by_outcome},
          {"by_reason", f.by_reason},
          {"earliest_failure", run_or_null(f.earliest_config, f.earliest_failure_s)},
          {"longest_run", run_or_null(f.longest_config, f.longest_run_s)}};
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
