// modopt._modopt: the C++ library for Python. Bad input (std::invalid_argument) arrives as
// ValueError with the library's message, any other failure as RuntimeError (pybind11's mapping);
// outcomes such as an infeasible wrench are statuses in the results, never exceptions. An output
// that exists names the keywords that replace or continue it.
#include "bindings.hpp"

#include "modopt/errors.hpp"

PYBIND11_MODULE(_modopt, m) {
  m.doc() = "modopt: structure configurations for flying modular robots (Gabrich et al., IROS 2021)";
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const modopt::FileExistsError& e) {
      const std::string remedy = e.resumable ? ": pass overwrite=True to replace it or resume=True to continue it"
                                             : ": pass overwrite=True to replace it";
      PyErr_SetString(PyExc_ValueError, (e.what() + remedy).c_str());
    }
  });
  modopt::python::bind_structure(m);
  modopt::python::bind_simulate(m);
  modopt::python::bind_search(m);
  modopt::python::bind_draw(m);
  modopt::python::bind_design(m);
}
