#include "flight_stamp.hpp"

namespace modopt::cli {

search::ResultsStamp flight_stamp(const Structure& s, const std::string& config, const Trajectory& trajectory,
                                  const simulation::Options& options) {
  search::ResultsStamp stamp = search::structure_stamp(s);
  stamp.fields.push_back({"config", config});
  stamp.fields.push_back({"trajectory", trajectory.signature()});
  stamp.fields.push_back({"simulation", options.describe()});
  return stamp;
}

}  // namespace modopt::cli
