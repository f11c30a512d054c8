#include "convert.hpp"

#include "modopt/allocation/allocator.hpp"

#include <cmath>
#include <stdexcept>

namespace modopt::python {
namespace {

// The scalar fields of ModuleParams, by the names of the command line's --params file.
const std::vector<std::pair<const char*, double ModuleParams::*>>& scalar_params() {
  static const std::vector<std::pair<const char*, double ModuleParams::*>> fields = {
      {"mass_kg", &ModuleParams::mass_kg},
      {"roll_inertia_kg_m2", &ModuleParams::roll_inertia_kg_m2},
      {"spacing_m", &ModuleParams::spacing_m},
      {"rotor_offset_m", &ModuleParams::rotor_offset_m},
      {"rotor_force_max_n", &ModuleParams::rotor_force_max_n},
      {"roll_limit_rad", &ModuleParams::roll_limit_rad},
      {"gravity_m_s2", &ModuleParams::gravity_m_s2}};
  return fields;
}

double to_number(py::handle value, const std::string& what) {
  if (!py::isinstance(value, py::module_::import("numbers").attr("Real")))
    throw std::invalid_argument(what + " must be a number");
  return value.cast<double>();
}

}  // namespace

Config to_config(py::handle value, int n) {
  if (py::isinstance<py::str>(value)) return parse_config(value.cast<std::string>(), n);
  const py::array a = py::module_::import("numpy").attr("asarray")(value);
  const char kind = a.dtype().kind();
  if (a.ndim() != 1 || (kind != 'b' && kind != 'i' && kind != 'u'))
    throw std::invalid_argument("a configuration is a bit string, a list of 0/1 or a 1-D integer or bool array");
  const auto bits = a.attr("astype")("int64").cast<py::array_t<long long>>();
  std::string text;
  for (py::ssize_t i = 0; i < bits.size(); ++i) {
    const long long b = bits.at(i);
    // parse_config names the first bad bit; a value that is not one digit is named here.
    if (b < 0 || b > 9)
      throw std::invalid_argument("configuration bit " + std::to_string(i) + " is " + std::to_string(b) +
                                  ", expected 0 or 1");
    text += static_cast<char>('0' + b);
  }
  return parse_config(text, n);
}

Form to_form(py::handle value) {
  if (py::isinstance<Form>(value)) return value.cast<Form>();
  if (py::isinstance<py::str>(value) || py::isinstance(value, py::module_::import("os").attr("PathLike")))
    return load_form(py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>());
  throw std::invalid_argument("a form is a modopt.Form, a form file or a spec (line:N, rect:RxC, square:N, ...)");
}

ModuleParams to_params(py::handle value) {
  ModuleParams p;
  if (value.is_none()) return p;
  if (!py::isinstance<py::dict>(value)) throw std::invalid_argument("params must be a dict of module parameters or None");
  for (auto [key, item] : value.cast<py::dict>()) {
    const std::string name = py::str(key);
    const std::string what = "params: \"" + name + "\"";
    bool known = false;
    for (const auto& [field, member] : scalar_params())
      if (name == field) p.*member = to_number(item, what), known = true;
    if (name == "inertia_kg_m2") {
      const py::list xyz = py::module_::import("builtins").attr("list")(item);
      if (xyz.size() != 3) throw std::invalid_argument(what + " must be [Ixx, Iyy, Izz]");
      p.inertia_kg_m2 = {to_number(xyz[0], what), to_number(xyz[1], what), to_number(xyz[2], what)};
      known = true;
    }
    if (!known) throw std::invalid_argument("params: unknown parameter \"" + name + "\"");
  }
  p.validate();
  return p;
}

py::dict params_dict(const ModuleParams& p) {
  py::dict d;
  for (const auto& [field, member] : scalar_params()) d[field] = p.*member;
  d["inertia_kg_m2"] = py::make_tuple(p.inertia_kg_m2.x(), p.inertia_kg_m2.y(), p.inertia_kg_m2.z());
  return d;
}

simulation::Options to_simulation_options(const py::kwargs& options) {
  simulation::Options s;
  for (auto [key, item] : options) {
    const std::string name = py::str(key);
    if (name == "integrator") {
      s.integrator.scheme = simulation::parse_scheme(item.cast<std::string>());
    } else if (name == "allocator") {
      s.allocator = allocation::parse_backend(item.cast<std::string>());
    } else if (name == "control_rate_hz") {
      s.control_rate_hz = to_number(item, "control_rate_hz");
    } else if (name == "gains") {
      if (!py::isinstance<py::dict>(item)) throw std::invalid_argument("gains must be a dict of kp, kd, kr, komega");
      for (auto [gain, g] : item.cast<py::dict>()) {
        const std::string gname = py::str(gain);
        double* field = gname == "kp" ? &s.gains.kp : gname == "kd" ? &s.gains.kd : gname == "kr" ? &s.gains.kr
                      : gname == "komega" ? &s.gains.komega : nullptr;
        if (!field) throw std::invalid_argument("unknown gain \"" + gname + "\"; known: kp, kd, kr, komega");
        *field = to_number(g, "gain " + gname);
      }
    } else {
      throw std::invalid_argument("unknown simulation option \"" + name +
                                  "\"; known: integrator, allocator, control_rate_hz, gains");
    }
  }
  s.validate();
  return s;
}

Vector6 to_wrench(py::handle value) {
  const auto w = py::module_::import("numpy").attr("asarray")(value, "float64").cast<py::array_t<double>>();
  if (w.ndim() != 1 || w.size() != 6)
    throw std::invalid_argument("a wrench is 6 numbers fx,fy,fz,mx,my,mz (got shape " +
                                py::str(w.attr("shape")).cast<std::string>() + ")");
  Vector6 out;
  for (int i = 0; i < 6; ++i) {
    out[i] = w.at(i);
    if (!std::isfinite(out[i])) throw std::invalid_argument("wrench component " + std::to_string(i) + " is not finite");
  }
  return out;
}

py::object number_or_none(double x) { return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none()); }

}  // namespace modopt::python
