#include "modopt/experiment/experiment.hpp"

#include "modopt/form.hpp"
#include "modopt/json_fields.hpp"
#include "modopt/payload.hpp"
#include "modopt/text_input.hpp"
#include "modopt/trajectory.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <utility>

namespace modopt::experiment {

namespace {

// The dotted names of the settings in j (fields_to_json) whose values differ from defaults'.
void changed_settings(const nlohmann::json& j, const nlohmann::json& defaults, const std::string& prefix,
                      std::vector<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const nlohmann::json& d = defaults.at(it.key());
    if (it->is_object()) changed_settings(*it, d, prefix + it.key() + ".", out);
    else if (*it != d) out.push_back(prefix + it.key());
  }
}

// A setting the task never uses would change nothing: one changed from its default is refused.
void refuse_unused_settings(const Experiment& e) {
  std::vector<std::string> changed;
  changed_settings(fields_to_json(e.simulation), fields_to_json(simulation::Options{}), "", changed);
  if (e.wrenches.empty()) {
    try {
      simulation::refuse_unused(e.simulation.integrator.scheme, changed);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(std::string("simulation.") + error.what());
    }
    return;
  }
  if (e.trajectory != Experiment{}.trajectory)
    throw std::invalid_argument(
        "trajectory " + quote(e.trajectory) +
        " is not used by a wrench-set task (wrenches): the task is a trajectory or a wrench set");
  for (const std::string& name : changed)
    if (name != "allocator" && name.rfind("allocation.", 0) != 0)
      throw std::invalid_argument("simulation." + name +
                                  " is not used by a wrench-set task (wrenches); of the simulation settings only "
                                  "allocator and allocation apply to it");
}

// e once validate() takes it; its refusal starts with origin.
Experiment validated(Experiment e, const std::string& origin) {
  try {
    e.validate();
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(origin + ": " + error.what());
  }
  return e;
}

// path from dir unless it is absolute.
std::string from(const std::string& dir, const std::string& path) {
  return path.empty() || path.front() == '/' ? path : (std::filesystem::path(dir) / path).string();
}

}  // namespace

void Experiment::validate() const {
  check_ranges(*this);  // first, so that a range error names the field by its path
  module.validate();
  simulation.validate();
  search.validate();
  refuse_unused_settings(*this);
}

int machine_cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

Experiment machine_defaults() {
  Experiment e;
  e.search.threads = machine_cores();
  return e;
}

Structure make_structure(const Experiment& e) {
  return Structure(load_form(e.form), e.module, e.payload.empty() ? Payload{} : load_payload(e.payload));
}

simulation::Options as_flown(simulation::Options o) {
  o.dock_loads = o.measures_docks();
  return o;
}

Experiment as_run(Experiment e, const Structure& s) {
  e.simulation = as_flown(std::move(e.simulation));
  e.module.spacing_m = s.spacing_m();
  return e;
}

Experiment read_experiment(const std::string& text, const std::string& origin, Experiment defaults) {
  nlohmann::json j = parse_json_object(text, origin, "an experiment file is a JSON object of settings");
  if (j.contains("payload") && j["payload"].is_array()) j["payload"] = j["payload"].dump();  // the list, inline
  // One mass not in a list: the payload reader's refusal, as --payload gives it, not "must be a string".
  if (j.contains("payload") && j["payload"].is_object()) payload_from_json(j["payload"].dump(), origin + ": payload");
  read_fields(defaults, JsonSource(j, origin), "setting");
  return defaults;
}

Experiment experiment_from_json(const std::string& text, const std::string& origin, Experiment defaults) {
  return validated(read_experiment(text, origin, std::move(defaults)), origin);
}

Experiment read_experiment_file(const std::string& path, Experiment defaults) {
  return with_paths_from(read_experiment(read_text_file(path, "experiment file"), path, std::move(defaults)),
                         std::filesystem::absolute(path).parent_path().string());
}

Experiment load_experiment(const std::string& path, Experiment defaults) {
  return validated(read_experiment_file(path, std::move(defaults)), path);
}

Experiment with_paths_from(Experiment e, const std::string& dir) {
  if (const std::string form = from(dir, e.form); path_exists(form) || !looks_like_form_spec(e.form)) e.form = form;
  if (const std::string trajectory = from(dir, e.trajectory);
      path_exists(trajectory) || looks_like_trajectory_file(e.trajectory))
    e.trajectory = trajectory;
  if (!is_payload_list(e.payload)) e.payload = from(dir, e.payload);
  e.wrenches = from(dir, e.wrenches);
  return e;
}

nlohmann::json experiment_fields(const Experiment& e) {
  nlohmann::json j = fields_to_json(e);
  if (is_payload_list(e.payload)) {  // written back as the list it was read from
    const nlohmann::json list = nlohmann::json::parse(e.payload, nullptr, /*allow_exceptions=*/false);
    if (!list.is_discarded()) j["payload"] = list;
  }
  return j;
}

Experiment with_absolute_paths(Experiment e) {
  return with_paths_from(std::move(e), std::filesystem::current_path().string());
}

std::string experiment_to_json(const Experiment& e) { return experiment_fields(with_absolute_paths(e)).dump(2) + "\n"; }

}  // namespace modopt::experiment
