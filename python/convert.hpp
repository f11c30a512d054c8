#pragma once
// Python values to and from modopt types: configurations, forms, module parameters, simulation
// options, and numpy arrays that own or view C++ memory (no copies).
#include "modopt/config.hpp"
#include "modopt/experiment/experiment.hpp"
#include "modopt/form.hpp"
#include "modopt/params.hpp"
#include "modopt/payload.hpp"
#include "modopt/simulation/simulator.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace modopt::python {

namespace py = pybind11;

// A FieldReader source (field_reader.hpp) over a dict of Python values: the same names and
// refusals as a JSON file, with Python's types (True is not a number, a dict is not 3 numbers).
class PySource {
 public:
  PySource(py::handle dict, std::string where);  // throws unless dict is a dict with str keys
  const std::vector<std::string>& keys() const { return keys_; }
  const std::string& where() const { return where_; }
  double number(const std::string& key) const;
  long long integer(const std::string& key) const;
  bool flag(const std::string& key) const;
  std::string text(const std::string& key) const;
  Eigen::Vector3d vector3(const std::string& key) const;
  bool is_null(const std::string& key) const;
  PySource child(const std::string& key) const;

 private:
  py::object at(const std::string& key) const;
  std::string what(const std::string& key) const;  // <where>: "<key>"
  py::dict d_;
  std::string where_;
  std::vector<std::string> keys_;
};

// A finite real number, not a bool; `what` names it in the error.
double to_number(py::handle value, const std::string& what);
// A path as Python's open() takes it (str, bytes or os.PathLike), as the bytes of os.fsencode.
// Throws TypeError for another type.
std::string to_path(py::handle value, const std::string& what);

// A trajectory name or spec (str), or a trajectory file as a path (bytes, os.PathLike); None is
// the experiment's default (lissajous), as search() and design() read it.
std::string to_trajectory(py::handle value);
// The task of search() and design() into e: wrenches (a path) or the trajectory (None: e's own,
// lissajous), not both; a wrench set takes, of the simulation keywords, only allocator and allocation.
void set_task(experiment::Experiment& e, py::handle trajectory, py::handle wrenches, const py::kwargs& kwargs);

// A bit string, a sequence of 0/1 or a numpy integer or bool array, checked as parse_config does.
Config to_config(py::handle value, int n);
// A Form, or a file or spec for load_form.
Form to_form(py::handle value);
// The keyword that takes module parameters, what holds them and where gains go instead.
struct ParamsKeyword {
  std::string name = "params", holder = "a Structure", gains_go_to = "simulate() or search()";
};
// None (the defaults), a preset or parameter file, or a dict of ModuleParams fields
// (ModuleParams::visit); gains among them are refused, naming keyword.gains_go_to.
ModuleParams to_params(py::handle value, const ParamsKeyword& keyword = {});
// None (no payload), a payload file (str or os.PathLike) or a list of dicts (payload.hpp); a
// dict alone is refused as the command line refuses one JSON object.
Payload to_payload(py::handle value);
// Whether value is a payload given as Python data (a list, tuple or dict), not a file.
bool is_payload_data(py::handle value);
// Such data as JSON text; numpy arrays and scalars (cells as np.array, np.int64) by tolist().
std::string payload_text(py::handle value);
// Any Python value as JSON text, numpy numbers and arrays as their values (tolist); `what` names
// it in the TypeError for a value JSON has no form for.
std::string json_text(py::handle value, const std::string& what);
py::dict params_dict(const ModuleParams& p);
// The keyword options of simulate and search: the fields of simulation::Options::visit, with the
// command line's refusal of a setting the integrator does not use.
simulation::Options to_simulation_options(const py::kwargs& options);
// Six finite numbers (fx, fy, fz, mx, my, mz).
Vector6 to_wrench(py::handle value);

// A JSON value as Python's json.loads would give it (numbers exactly, null as None).
py::object to_python(const nlohmann::json& value);

// None for a NaN or infinite number (the command line's JSON null).
py::object number_or_none(double x);

// A numpy array that takes over `data` (row-major, `shape`), without copying it.
template <typename T>
py::array_t<T> owning_array(std::vector<T>&& data, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(data));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), free_when_done);
}

// A read-only view of memory owned by `base` (which the array keeps alive).
template <typename T>
py::array_t<T> read_only_view(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
                              py::handle base) {
  py::array_t<T> view(shape, strides, data, base);
  view.attr("flags").attr("writeable") = false;
  return view;
}

}  // namespace modopt::python
