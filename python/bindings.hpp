#pragma once
// The parts of modopt._modopt, one registration function per area.
#include <pybind11/pybind11.h>

namespace modopt::python {
void bind_structure(pybind11::module_& m);  // Form, Structure, load_form, rank, subgroups, allocate
void bind_simulate(pybind11::module_& m);   // simulate
void bind_search(pybind11::module_& m);     // search
void bind_draw(pybind11::module_& m);       // draw
void bind_design(pybind11::module_& m);     // design
}  // namespace modopt::python
