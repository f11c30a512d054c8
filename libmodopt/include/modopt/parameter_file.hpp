#pragma once
// A parameter file: one JSON object overriding the defaults of the module parameters, the
// structure controller gains and the roll loop gains (params.hpp, module_control.hpp), by the
// names of their visit() lists:
//   {"mass_kg", ..., "inertia_kg_m2": [Ixx, Iyy, Izz], "controller": {"kp", ...}, "roll": {"kp", "kd"}}
// (docs/parameters.md lists them). Every key is optional and at most once; an unknown key is
// refused listing the known ones, and the result is checked against every field's range.
#include "modopt/module_control.hpp"
#include "modopt/params.hpp"

#include <string>
#include <vector>

namespace modopt {

struct ParameterSet {
  ModuleParams module;
  ControllerGains controller;
  RollGains roll;
  template <class V>
  void visit(V& v) {
    module.visit(v);
    v(group(controller, "controller", "structure controller gains of eq. (1)-(2)"));
    v(group(roll, "roll", "onboard roll loop gains"));
  }
  // The module's own checks, then every field's range, named as in the file ("controller.kd").
  void validate() const {
    module.validate();
    check_ranges(*this);
  }
};

// The values of `over` with those the text names; throws std::invalid_argument starting with origin.
ParameterSet parameters_from_json(const std::string& text, const std::string& origin, const ParameterSet& over = {});
// The file at path, at most kMaxInputBytes (text_input.hpp), over `over` (a file changes only what
// it names), or, when nothing is at path, the preset of that name (parameter_presets), which is a
// complete set: it replaces `over` whole. Neither: the error lists the presets.
ParameterSet load_parameter_file(const std::string& path_or_preset, const ParameterSet& over = {});

// A parameter file shipped in data/params/NAME.json (docs/parameters.md, Presets), compiled in.
struct ParameterPreset {
  const char* name;
  const char* text;  // the file's text
};
// In name order.
const std::vector<ParameterPreset>& parameter_presets();

}  // namespace modopt
