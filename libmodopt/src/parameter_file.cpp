#include "modopt/parameter_file.hpp"

#include "json_input.hpp"
#include "modopt/json_fields.hpp"
#include "modopt/text_input.hpp"

#include <stdexcept>

namespace modopt {

ParameterSet parameters_from_json(const std::string& text, const std::string& origin, const ParameterSet& over) {
  const nlohmann::json j = json_input::parse_object(text, origin, "a parameter file is a JSON object of parameters");
  ParameterSet p = over;
  read_fields(p, JsonSource(j, origin), "parameter");
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(origin + ": " + e.what());
  }
  return p;
}

ParameterSet load_parameter_file(const std::string& path_or_preset, const ParameterSet& over) {
  // A preset name has no '/' and no ".json": such an argument is a path, and a missing file is named as one.
  const bool looks_like_path =
      path_or_preset.find('/') != std::string::npos ||
      (path_or_preset.size() > 5 && path_or_preset.compare(path_or_preset.size() - 5, 5, ".json") == 0);
  if (looks_like_path || path_exists(path_or_preset))
    return parameters_from_json(read_text_file(path_or_preset, "parameter file"), path_or_preset, over);
  std::vector<std::string> names;
  for (const ParameterPreset& p : parameter_presets()) {
    if (path_or_preset == p.name) return parameters_from_json(p.text, "preset '" + path_or_preset + "'");
    names.push_back(p.name);
  }
  throw std::invalid_argument("no parameter file or preset " + quote(path_or_preset) +
                              " (presets: " + join_names(names) + ")");
}

}  // namespace modopt
