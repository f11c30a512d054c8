#pragma once
// A parameter file: one JSON object overriding the defaults of the module parameters, the
// structure controller gains and the roll loop gains (params.hpp, module_control.hpp):
//   {"mass_kg", "roll_inertia_kg_m2", "spacing_m", "rotor_offset_m", "rotor_force_max_n",
//    "roll_limit_rad", "gravity_m_s2", "inertia_kg_m2": [Ixx, Iyy, Izz],
//    "controller": {"kp", "kd", "kr", "komega"}, "roll": {"kp", "kd"}}
// Every key is optional and at most once; an unknown key is refused by name, and the result is
// checked by the validate() of each part.
#include "modopt/module_control.hpp"
#include "modopt/params.hpp"

#include <string>

namespace modopt {

struct ParameterSet {
  ModuleParams module;
  ControllerGains controller;
  RollGains roll;
};

// Throws std::invalid_argument starting with origin.
ParameterSet parameters_from_json(const std::string& text, const std::string& origin);
// The file at path, at most kMaxInputBytes (text_input.hpp).
ParameterSet load_parameter_file(const std::string& path);

}  // namespace modopt
