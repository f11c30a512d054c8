#include "modopt/experiment/experiment.hpp"

#include "modopt/json_fields.hpp"
#include "modopt/text_input.hpp"

#include <stdexcept>

namespace modopt::experiment {

void Experiment::validate() const {
  check_ranges(*this);  // first, so that a range error names the field by its path
  module.validate();
  simulation.validate();
  search.validate();
}

Experiment experiment_from_json(const std::string& text, const std::string& origin) {
  const nlohmann::json j = parse_json_object(text, origin, "an experiment file is a JSON object of settings");
  Experiment e;
  read_fields(e, JsonSource(j, origin), "setting");
  try {
    e.validate();
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(origin + ": " + error.what());
  }
  return e;
}

Experiment load_experiment(const std::string& path) {
  return experiment_from_json(read_text_file(path, "experiment file"), path);
}

std::string experiment_to_json(const Experiment& e) { return fields_to_json(e).dump(2) + "\n"; }

}  // namespace modopt::experiment
