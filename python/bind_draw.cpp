// modopt.draw: the SVG of `modopt draw` as a string, with the same options.
#include "bindings.hpp"
#include "convert.hpp"

#include "modopt/draw.hpp"
#include "modopt/experiment/dock_flight.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <optional>

namespace modopt::python {
namespace {

std::string draw(py::handle structure, py::handle config, bool subgroups, double cage_px, bool axes, py::handle loads) {
  // The drawing is in cage sides: a form (or spec, or file) needs no module parameters.
  const Structure s = py::isinstance<Structure>(structure) ? structure.cast<Structure>()
                                                           : Structure(to_form(structure), ModuleParams{});
  std::optional<Config> k;
  if (!config.is_none()) k = to_config(config, s.size());
  DrawOptions options;
  options.show_subgroups = subgroups;
  options.cage_px = cage_px;
  options.show_axes = axes;
  std::string failure;
  if (!loads.is_none()) {
    if (!k) throw std::invalid_argument("loads needs config: the configuration to fly");
    const auto trajectory = load_trajectory(to_trajectory(loads));
    experiment::DrawnLoads flown;
    {
      py::gil_scoped_release release;
      flown = experiment::loads_for_drawing(s, *k, *trajectory, simulation::Options{});
    }
    options.dock_utilisation = std::move(flown.dock_utilisation);
    failure = std::move(flown.failure);
  }
  std::string svg = draw_svg(s, k ? &*k : nullptr, options);
  // The command line prints the drawing and exits non-zero; here the drawing is returned with a warning.
  if (!failure.empty() && PyErr_WarnEx(PyExc_RuntimeWarning, failure.c_str(), 1) != 0) throw py::error_already_set();
  return svg;
}

}  // namespace

void bind_draw(py::module_& m) {
  m.def("draw", &draw, py::arg("structure"), py::arg("config") = py::none(), py::kw_only(),
        py::arg("subgroups") = false, py::arg("cage_px") = DrawOptions{}.cage_px, py::arg("axes") = true,
        py::arg("loads") = py::none(),
        "Top view of the structure as SVG text, the same as `modopt draw` (docs/cli.md).\n\n"
        "structure: a modopt.Structure, a Form, a form file or a spec. config: None (no force planes) or\n"
        "n bits as rank() takes them; each module's arrow is the direction its force tilts (along y of S\n"
        "for k_i = 0, along x for k_i = 1). subgroups: colour the subgroups of Alg. 2, numbered in search\n"
        "order. cage_px: side of one cage in pixels. axes: draw the x and y axes of S at the centre of\n"
        "mass. loads: None, or a trajectory (as loads() takes it) to fly config along at the default\n"
        "simulation settings, colouring every dock by its peak utilisation and ringing the worst\n"
        "(`modopt draw --loads`; the structure's own module parameters, payload and magnets; a form or\n"
        "spec flies with the default parameters). A flight that did not complete gives a RuntimeWarning\n"
        "saying what the colours show. Returns a str; bad input raises ValueError.");
}

}  // namespace modopt::python
