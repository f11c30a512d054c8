// modopt._modopt: the C++ library for Python. Bad input (std::invalid_argument) arrives as
// ValueError with the library's message, any other failure as RuntimeError (pybind11's mapping);
// outcomes such as an infeasible wrench are statuses in the results, never exceptions.
#include "bindings.hpp"

PYBIND11_MODULE(_modopt, m) {
  m.doc() = "modopt: structure configurations for flying modular robots (Gabrich et al., IROS 2021)";
  modopt::python::bind_structure(m);
  modopt::python::bind_simulate(m);
  modopt::python::bind_search(m);
  modopt::python::bind_design(m);
}
