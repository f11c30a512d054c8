#include "modopt/parameter_file.hpp"

#include "json_input.hpp"
#include "modopt/text_input.hpp"

#include <map>
#include <stdexcept>
#include <vector>

namespace modopt {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

using Fields = std::map<std::string, double*>;

[[noreturn]] void unknown(const std::string& where, const std::string& key, std::vector<std::string> allowed) {
  fail(where + ": unknown parameter \"" + key + "\" (allowed: " + join_names(allowed) + ")");
}

std::vector<std::string> names_of(const Fields& fields) {
  std::vector<std::string> names;
  for (const auto& field : fields) names.push_back(field.first);
  return names;
}

// The numbers of a nested object ("controller", "roll"), each into the field its key names.
void read_object(const nlohmann::json& value, const Fields& fields, const std::string& where) {
  if (!value.is_object()) fail(where + " must be a JSON object, got " + json_input::excerpt(value));
  for (auto it = value.begin(); it != value.end(); ++it) {
    const auto field = fields.find(it.key());
    if (field == fields.end()) unknown(where, it.key(), names_of(fields));
    *field->second = json_input::number(*it, it.key(), where);
  }
}

// Runs a part's validate() and names the origin in its error.
template <class Part>
void validate(const Part& part, const std::string& where) {
  try {
    part.validate();
  } catch (const std::invalid_argument& e) {
    fail(where + ": " + e.what());
  }
}

}  // namespace

ParameterSet parameters_from_json(const std::string& text, const std::string& origin) {
  const nlohmann::json j = json_input::parse_object(text, origin, "a parameter file is a JSON object of parameters");
  ParameterSet p;
  ModuleParams& m = p.module;
  ControllerGains& c = p.controller;
  const Fields scalars{{"mass_kg", &m.mass_kg},
                       {"roll_inertia_kg_m2", &m.roll_inertia_kg_m2},
                       {"spacing_m", &m.spacing_m},
                       {"rotor_offset_m", &m.rotor_offset_m},
                       {"rotor_force_max_n", &m.rotor_force_max_n},
                       {"roll_limit_rad", &m.roll_limit_rad},
                       {"gravity_m_s2", &m.gravity_m_s2}};
  const std::string controller = origin + ": \"controller\"", roll = origin + ": \"roll\"";
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    if (key == "controller") {
      read_object(*it, {{"kp", &c.kp}, {"kd", &c.kd}, {"kr", &c.kr}, {"komega", &c.komega}}, controller);
    } else if (key == "roll") {
      read_object(*it, {{"kp", &p.roll.kp}, {"kd", &p.roll.kd}}, roll);
    } else if (key == "inertia_kg_m2") {
      m.inertia_kg_m2 = json_input::vector3(*it, key, origin);
    } else if (const auto field = scalars.find(key); field != scalars.end()) {
      *field->second = json_input::number(*it, key, origin);
    } else {
      std::vector<std::string> allowed = names_of(scalars);
      allowed.insert(allowed.end(), {"inertia_kg_m2", "controller", "roll"});
      unknown(origin, key, allowed);
    }
  }
  validate(m, origin);
  validate(c, controller);
  validate(p.roll, roll);
  return p;
}

ParameterSet load_parameter_file(const std::string& path) {
  return parameters_from_json(read_text_file(path, "parameter file"), path);
}

}  // namespace modopt
