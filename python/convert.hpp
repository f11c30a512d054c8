#pragma once
// Python values to and from modopt types: configurations, forms, module parameters, simulation
// options, and numpy arrays that own or view C++ memory (no copies).
#include "modopt/config.hpp"
#include "modopt/form.hpp"
#include "modopt/params.hpp"
#include "modopt/simulation/simulator.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace modopt::python {

namespace py = pybind11;

// A bit string, a sequence of 0/1 or a numpy integer or bool array, checked as parse_config does.
Config to_config(py::handle value, int n);
// A Form, or a file or spec for load_form.
Form to_form(py::handle value);
// None (the defaults) or a dict of ModuleParams fields; unknown names and non-numbers are refused.
ModuleParams to_params(py::handle value);
py::dict params_dict(const ModuleParams& p);
// The keyword options of simulate and search: integrator, allocator, control_rate_hz, gains.
simulation::Options to_simulation_options(const py::kwargs& options);
// Six finite numbers (fx, fy, fz, mx, my, mz).
Vector6 to_wrench(py::handle value);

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
