#include "modopt/experiment/experiment.hpp"

#include "modopt/form.hpp"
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

Structure make_structure(const Experiment& e) {
  return Structure(load_form(e.form), e.module, e.payload.empty() ? Payload{} : load_payload(e.payload));
}

Experiment experiment_from_json(const std::string& text, const std::string& origin) {
  nlohmann::json j = parse_json_object(text, origin, "an experiment file is a JSON object of settings");
  if (j.contains("payload") && j["payload"].is_array()) j["payload"] = j["payload"].dump();  // the list, inline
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

std::string experiment_to_json(const Experiment& e) {
  nlohmann::json j = fields_to_json(e);
  if (!trim(e.payload).empty() && trim(e.payload).front() == '[') {  // written back as the list it was read from
    const nlohmann::json list = nlohmann::json::parse(e.payload, nullptr, /*allow_exceptions=*/false);
    if (!list.is_discarded()) j["payload"] = list;
  }
  return j.dump(2) + "\n";
}

}  // namespace modopt::experiment
