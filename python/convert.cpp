#include "convert.hpp"

#include "modopt/allocation/allocator.hpp"
#include "modopt/field_reader.hpp"
#include "modopt/parameter_file.hpp"

#include <cmath>
#include <stdexcept>

namespace modopt::python {

namespace {

[[noreturn]] void refuse(const std::string& msg) { throw std::invalid_argument(msg); }

std::string repr_text(py::handle value) { return py::repr(value).cast<std::string>().substr(0, 80); }

// True and numpy.bool_ (only when numpy is loaded already: importing it costs 20 MB).
bool is_bool(py::handle v) {
  if (py::isinstance<py::bool_>(v)) return true;
  const py::dict modules = py::module_::import("sys").attr("modules");
  return modules.contains("numpy") && py::isinstance(v, modules["numpy"].attr("bool_"));
}

}  // namespace

PySource::PySource(py::handle dict, std::string where) : where_(std::move(where)) {
  if (!py::isinstance<py::dict>(dict)) refuse(where_ + " must be a dict, got " + repr_text(dict));
  d_ = py::reinterpret_borrow<py::dict>(dict);
  for (auto [key, item] : d_) {
    if (!py::isinstance<py::str>(key)) refuse(where_ + ": a name must be a str, got " + repr_text(key));
    keys_.push_back(key.cast<std::string>());
  }
}

py::object PySource::at(const std::string& key) const { return d_[py::str(key)]; }

std::string PySource::what(const std::string& key) const { return where_ + ": \"" + key + "\""; }

double PySource::number(const std::string& key) const { return to_number(at(key), what(key)); }

long long PySource::integer(const std::string& key) const {
  const py::object v = at(key);
  if (is_bool(v) || !py::isinstance(v, py::module_::import("numbers").attr("Integral")))
    refuse(what(key) + " must be an integer, got " + repr_text(v));
  int overflow = 0;
  const long long x = PyLong_AsLongLongAndOverflow(py::int_(v).ptr(), &overflow);
  if (overflow != 0) refuse(what(key) + " is out of range, got " + repr_text(v));
  return x;
}

bool PySource::flag(const std::string& key) const {
  const py::object v = at(key);
  if (!is_bool(v)) refuse(what(key) + " must be True or False, got " + repr_text(v));
  return v.cast<bool>();
}

std::string PySource::text(const std::string& key) const {
  const py::object v = at(key);
  if (!py::isinstance<py::str>(v)) refuse(what(key) + " must be a str, got " + repr_text(v));
  return v.cast<std::string>();
}

Eigen::Vector3d PySource::vector3(const std::string& key) const {
  const py::object v = at(key);
  const auto abc = py::module_::import("collections.abc");
  if (py::isinstance<py::str>(v) || py::isinstance<py::bytes>(v) || py::isinstance(v, abc.attr("Mapping")) ||
      !py::isinstance(v, abc.attr("Iterable")))
    refuse(what(key) + " must be a sequence of 3 numbers, got " + repr_text(v));
  const py::list xyz = py::module_::import("builtins").attr("list")(v);
  if (xyz.size() != 3) refuse(what(key) + " must be a sequence of 3 numbers, got " + repr_text(v));
  return {to_number(xyz[0], what(key)), to_number(xyz[1], what(key)), to_number(xyz[2], what(key))};
}

bool PySource::is_null(const std::string& key) const { return at(key).is_none(); }

PySource PySource::child(const std::string& key) const { return PySource(at(key), what(key)); }

double to_number(py::handle value, const std::string& what) {
  if (is_bool(value) || !py::isinstance(value, py::module_::import("numbers").attr("Real")))
    refuse(what + " must be a number, got " + repr_text(value));
  const double x = PyFloat_AsDouble(value.ptr());
  if (x == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    refuse(what + " is out of range, got " + repr_text(value));
  }
  if (!std::isfinite(x)) refuse(what + " is not finite");
  return x;
}

std::string to_path(py::handle value, const std::string& what) {
  if (!py::isinstance<py::str>(value) && !py::isinstance<py::bytes>(value) &&
      !py::isinstance(value, py::module_::import("os").attr("PathLike")))
    throw py::type_error(what + " must be a path (str, bytes or os.PathLike), got " + repr_text(value));
  // The bytes Python's open() would use: os.fsencode of the path.
  const auto os = py::module_::import("os");
  const std::string path = os.attr("fsencode")(os.attr("fspath")(value)).cast<py::bytes>();
  if (path.find('\0') != std::string::npos) refuse(what + ": embedded null byte");
  return path;
}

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

std::string to_trajectory(py::handle value) {
  if (value.is_none()) return experiment::Experiment{}.trajectory;
  return py::isinstance<py::str>(value) ? value.cast<std::string>() : to_path(value, "trajectory");
}

void set_task(experiment::Experiment& e, py::handle trajectory, py::handle wrenches, const py::kwargs& kwargs) {
  if (wrenches.is_none()) {
    if (!trajectory.is_none()) e.trajectory = to_trajectory(trajectory);
    return;
  }
  if (!trajectory.is_none())
    refuse("trajectory and wrenches exclude each other: the task is a trajectory flown or a wrench set allocated");
  for (auto [key, value] : kwargs)  // a wrench set is allocated, not flown
    if (key.cast<std::string>() != "allocator" && key.cast<std::string>() != "allocation")
      refuse(key.cast<std::string>() + " is not used by a wrench-set task");
  e.wrenches = to_path(wrenches, "wrenches");
}

Form to_form(py::handle value) {
  if (py::isinstance<Form>(value)) return value.cast<Form>();
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) ||
      py::isinstance(value, py::module_::import("os").attr("PathLike")))
    return load_form(to_path(value, "form"));
  throw std::invalid_argument("a form is a modopt.Form, a form file or a spec (line:N, rect:RxC, square:N, ...)");
}

// Module parameters hold no gains: gains a caller would drop are refused, not ignored, naming
// where they go.
[[noreturn]] void refuse_gains(const std::string& given, const ParamsKeyword& keyword) {
  throw std::invalid_argument(given + " also sets controller or roll gains, which " + keyword.holder +
                              " does not hold: pass them to " + keyword.gains_go_to +
                              " as the keywords gains={...} and roll_gains={...}");
}

ModuleParams to_params(py::handle value, const ParamsKeyword& keyword) {
  ModuleParams p;
  if (value.is_none()) return p;
  if (!py::isinstance<py::dict>(value)) {  // a preset name or a parameter file, as --params takes
    const std::string name = py::isinstance<py::str>(value) ? value.cast<std::string>() : to_path(value, keyword.name);
    const ParameterSet set = load_parameter_file(name);
    if (describe_fields(set.controller) != describe_fields(ControllerGains{}) ||
        describe_fields(set.roll) != describe_fields(RollGains{}))
      refuse_gains(keyword.name + " '" + name + "'", keyword);
    return set.module;
  }
  const py::dict keys = value.cast<py::dict>();
  if (keys.contains("controller") || keys.contains("roll")) refuse_gains(keyword.name, keyword);
  read_fields(p, PySource(value, keyword.name), "parameter");
  p.validate();
  return p;
}

bool is_payload_data(py::handle value) {
  return py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value) || py::isinstance<py::dict>(value);
}

std::string json_text(py::handle value, const std::string& what) {
  const py::cpp_function plain([what](py::handle o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error(what + ": a value of type " + py::str(py::type::of(o).attr("__name__")).cast<std::string>() +
                         " is not a number, string, list or dict");
  });
  return py::module_::import("json").attr("dumps")(value, py::arg("default") = plain).cast<std::string>();
}

std::string payload_text(py::handle value) { return json_text(value, "payload"); }

Payload to_payload(py::handle value) {
  if (value.is_none()) return {};
  if (is_payload_data(value)) return payload_from_json(payload_text(value), "payload");
  return load_payload(to_path(value, "payload"));
}

namespace {
// Every field as a Python value under its name, in visit() order (3-vectors as tuples).
struct DictWriter {
  template <class T>
  void operator()(const Field<T>& f) {
    if constexpr (std::is_same_v<T, Eigen::Vector3d>) d[f.name] = py::make_tuple(f.value[0], f.value[1], f.value[2]);
    else d[f.name] = f.value;
  }
  template <class S>
  void operator()(const Group<S>& g) {  // a nested dict, as a --params file nests it
    DictWriter inner;
    visit_copy(g.value, inner);
    d[g.name] = inner.d;
  }
  py::dict d;
};
}  // namespace

py::dict params_dict(const ModuleParams& p) {
  DictWriter w;
  visit_copy(p, w);
  return w.d;
}

simulation::Options to_simulation_options(const py::kwargs& options) {
  simulation::Options s;
  const PySource source(options, "simulation options");
  read_fields(s, source, "simulation option");
  simulation::refuse_unused(s.integrator.scheme, source.keys());
  s.validate();
  return experiment::as_flown(s);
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

py::object to_python(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(v.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(v.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(v.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(v.get<double>());
    case nlohmann::json::value_t::string: return py::str(v.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& item : v) out.append(to_python(item));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (auto it = v.begin(); it != v.end(); ++it) out[py::str(it.key())] = to_python(it.value());
      return out;
    }
    default: throw std::logic_error("a JSON value of no Python type");
  }
}

py::object number_or_none(double x) { return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none()); }

}  // namespace modopt::python
