#include "common.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace modopt::cli {

void add_form_options(CLI::App& app, FormOptions& options) {
  app.add_option("--form", options.form,
                 "form: a .json or picture file, or a spec line:N, rect:RxC, square:N, ring:N, corner:N")
      ->required();
  app.add_flag("--json", options.json, "print one JSON object on stdout");
}

void add_param_options(CLI::App& app, ParamOptions& options) {
  app.add_option("--params", options.params_file,
                 "JSON file overriding module parameters (mass_kg, roll_inertia_kg_m2, spacing_m, "
                 "rotor_offset_m, rotor_force_max_n, roll_limit_rad, gravity_m_s2, inertia_kg_m2)");
}

ModuleParams load_params(const ParamOptions& options) {
  ModuleParams p;
  if (options.params_file.empty()) return p;
  std::ifstream in(options.params_file);
  if (!in) throw std::invalid_argument("cannot read parameter file '" + options.params_file + "'");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(options.params_file + ": malformed JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw std::invalid_argument(options.params_file + ": expected a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    auto number = [&]() {
      if (!it->is_number()) throw std::invalid_argument(options.params_file + ": \"" + key + "\" must be a number");
      return it->get<double>();
    };
    if (key == "mass_kg") p.mass_kg = number();
    else if (key == "roll_inertia_kg_m2") p.roll_inertia_kg_m2 = number();
    else if (key == "spacing_m") p.spacing_m = number();
    else if (key == "rotor_offset_m") p.rotor_offset_m = number();
    else if (key == "rotor_force_max_n") p.rotor_force_max_n = number();
    else if (key == "roll_limit_rad") p.roll_limit_rad = number();
    else if (key == "gravity_m_s2") p.gravity_m_s2 = number();
    else if (key == "inertia_kg_m2") {
      if (!it->is_array() || it->size() != 3 || !(*it)[0].is_number() || !(*it)[1].is_number() || !(*it)[2].is_number())
        throw std::invalid_argument(options.params_file + ": \"inertia_kg_m2\" must be [Ixx, Iyy, Izz]");
      p.inertia_kg_m2 = {(*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>()};
    } else {
      throw std::invalid_argument(options.params_file + ": unknown parameter \"" + key + "\"");
    }
  }
  p.validate();
  return p;
}

void add_simulation_options(CLI::App& app, SimulationCliOptions& o) {
  app.add_option("--trajectory", o.trajectory,
                 "lissajous, lissajous-paper, hover, helix, yaw (NAME:SECONDS sets the duration) or a JSON file")
      ->capture_default_str();
  app.add_option("--integrator", o.integrator,
                 join_names(simulation::scheme_names()) + " (split: exact roll loops + RK4 per control period)")
      ->capture_default_str();
  app.add_option("--allocator", o.allocator, "active-set (exact, default), ipopt, ipopt-cone")->capture_default_str();
  app.add_option("--rate", o.rate_hz, "control rate in Hz (zero-order hold)")->capture_default_str();
  app.add_option("--rtol", o.rel_tol, "CVODE relative tolerance")->capture_default_str();
  app.add_option("--atol", o.abs_tol, "CVODE absolute tolerance")->capture_default_str();
  app.add_option("--rk4-step", o.rk4_step_s, "RK4 step in seconds")->capture_default_str();
  app.add_option("--split-substeps", o.split_substeps, "split: RK4 steps per control period")->capture_default_str();
}

simulation::Options simulation_options(const SimulationCliOptions& o) {
  simulation::Options s;
  s.integrator.scheme = simulation::parse_scheme(o.integrator);
  s.integrator.settings.rel_tol = o.rel_tol;
  s.integrator.settings.abs_tol = o.abs_tol;
  s.integrator.settings.rk4_step_s = o.rk4_step_s;
  s.integrator.split_substeps = o.split_substeps;
  s.allocator = o.allocator;
  s.control_rate_hz = o.rate_hz;
  s.validate();
  return s;
}

Structure load_structure(const FormOptions& form, const ParamOptions& params) {
  return Structure(load_form(form.form), load_params(params));
}

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << '\n'; }

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

}  // namespace modopt::cli
