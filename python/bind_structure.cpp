// Forms, structures and the static analyses: rank (Sec. III-B), subgroups (Alg. 2), allocation (eq. 6).
#include "bindings.hpp"
#include "convert.hpp"

#include "modopt/allocation/allocator.hpp"
#include "modopt/rank.hpp"
#include "modopt/roll_delivery.hpp"
#include "modopt/structure.hpp"
#include "modopt/subgroups.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace modopt::python {
namespace {

static_assert(sizeof(Cell) == 2 * sizeof(int), "Form.cells views Cell as two ints");
static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "Structure.positions views Vector3d as 3 doubles");

py::dict rank_dict(const Structure& s, py::handle config, double rank_tol) {
  const Config k = to_config(config, s.size());
  RankOptions options;
  options.rel_tol = rank_tol;
  options.validate();
  const RankReport r = analyze_rank(s, k, options);
  std::vector<double> basis;
  for (const auto& v : r.lost_basis) basis.insert(basis.end(), v.data(), v.data() + 6);
  py::dict d;
  d["config"] = to_string(k);
  d["rank"] = r.rank;
  d["singular"] = r.singular;
  d["singular_values"] = owning_array(std::vector<double>(r.singular_values.data(), r.singular_values.data() + 6), {6});
  d["condition_number"] = r.condition_number;
  d["tolerance"] = r.tolerance;
  d["lost"] = r.lost;
  d["lost_basis"] = owning_array(std::move(basis), {static_cast<py::ssize_t>(r.lost_basis.size()), 6});
  return d;
}

// A 6-vector as a (6,) float64 array.
py::array_t<double> wrench_array(const Vector6& w) {
  return owning_array(std::vector<double>(w.data(), w.data() + 6), {6});
}

// The keys of `modopt allocate --json` (cmd_allocate.cpp), numpy arrays for its lists.
py::dict allocate_dict(const Structure& s, py::handle config, py::handle wrench, const std::string& allocator) {
  const Config k = to_config(config, s.size());
  const Vector6 w = to_wrench(wrench);
  const auto limits = allocation::ForceLimits::from(s.params());
  auto alloc = allocation::make_allocator(allocation::parse_backend(allocator), limits);
  const Matrix6X a = allocation_matrix(s, k);
  alloc->set_matrix(a);
  allocation::Result r;
  {
    py::gil_scoped_release release;
    alloc->solve(w, r);
  }
  const int n = s.size();
  const bool ok = r.status == Outcome::completed;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const RollDelivery delivery =
      ok ? deliver_with_roll_limit(a, r.forces, w, s.params().roll_limit_rad) : RollDelivery{};
  std::vector<double> forces(2 * n, nan), thrust(n, nan), roll(n, nan), positions(2 * n);
  for (int i = 0; i < n; ++i) {
    if (ok) {
      forces[2 * i] = r.forces[2 * i], forces[2 * i + 1] = r.forces[2 * i + 1];
      roll[i] = delivery.roll[i], thrust[i] = delivery.thrust[i];
    }
    positions[2 * i] = s.positions()[i].x(), positions[2 * i + 1] = s.positions()[i].y();
  }
  py::dict bounds;
  if (alloc->uses_cone()) {
    bounds["thrust_max"] = limits.thrust_max, bounds["tan_roll_max"] = limits.tan_roll_max, bounds["fz_min"] = 0.0;
  } else {
    bounds["fy_max"] = limits.fy_max, bounds["fz_min"] = limits.fz_min, bounds["fz_max"] = limits.fz_max;
  }
  py::dict d;
  d["config"] = to_string(k);
  d["status"] = to_string(r.status);
  d["message"] = r.message;
  d["forces"] = owning_array(std::move(forces), {n, 2});
  d["thrust"] = owning_array(std::move(thrust), {n});
  d["roll"] = owning_array(std::move(roll), {n});
  d["objective"] = number_or_none(r.objective);
  d["residual"] = number_or_none(r.residual);
  d["iterations"] = r.iterations;
  d["allocator"] = alloc->name();
  d["bounds"] = bounds;
  d["positions_m"] = owning_array(std::move(positions), {n, 2});
  if (ok) {
    py::dict limit;
    limit["clamped_modules"] = delivery.clamped;
    limit["delivered_wrench"] = wrench_array(delivery.wrench);
    limit["shortfall"] = wrench_array(delivery.shortfall);
    limit["shortfall_norm"] = delivery.shortfall.norm();
    d["roll_limit"] = limit;
  }
  return d;
}

}  // namespace

void bind_structure(py::module_& m) {
  py::class_<Form>(m, "Form", "A form (paper Def. 4): the grid cells of n docked modules, in module order.")
      .def_readonly("name", &Form::name, "The form's name (str).")
      .def_property_readonly("n", &Form::size, "Number of modules (int).")
      .def_readonly("spacing_m", &Form::spacing_m,
                    "Grid pitch in metres from the form file; 0 means the module parameters' spacing_m.")
      .def_property_readonly(
          "cells",
          [](py::object self) {
            const Form& f = self.cast<const Form&>();
            return read_only_view<int>(&f.cells.data()->col, {f.size(), 2},
                                       {static_cast<py::ssize_t>(sizeof(Cell)), sizeof(int)}, self);
          },
          "(n, 2) int32 read-only view: grid (col, row) of module i, col along +x and row along +y of S.")
      .def_property_readonly(
          "never_fully_actuated", [](const Form& f) { return !actuation_limit_reason(f).empty(); },
          "True when no configuration of the form reaches rank 6, whatever k (bool; `modopt form --json`).")
      .def_property_readonly("reason", &actuation_limit_reason,
                             "Why it is never fully actuated, or '' (str; `modopt form --json`'s reason).")
      .def("draw", &draw_form, "The top view as text, with module indices (str).")
      .def("__repr__",
           [](const Form& f) { return "modopt.Form('" + f.name + "', n=" + std::to_string(f.size()) + ")"; });

  m.def(
      "load_form", [](py::handle spec_or_path) { return to_form(spec_or_path); }, py::arg("spec_or_path"),
      "Load and validate a form.\n\n"
      "spec_or_path: a JSON or picture file (str or os.PathLike), or a spec line:N, rect:RxC, square:N,\n"
      "ring:N, corner:N. Raises ValueError naming the problem (not connected, duplicate cells, ...).");

  py::class_<Structure>(m, "Structure",
                        "A form with module parameters (paper Sec. II): positions about the centre of mass S,\n"
                        "inertia I_S, and the matrices S(k) and A(k). Wrench order (Fx, Fy, Fz, Mx, My, Mz) in S.")
      .def(py::init([](py::handle form, py::handle params, py::handle payload) {
             return Structure(to_form(form), to_params(params), to_payload(payload));
           }),
           py::arg("form"), py::arg("params") = py::none(), py::kw_only(), py::arg("payload") = py::none(),
           "form: a modopt.Form, a form file or a spec. params: None (the defaults) or a dict of module\n"
           "parameter fields in SI units, e.g. {\"mass_kg\": 0.05}: mass_kg, roll_inertia_kg_m2, spacing_m,\n"
           "rotor_offset_m, rotor_force_max_n, roll_limit_rad, gravity_m_s2, inertia_kg_m2 ([Ixx, Iyy, Izz]),\n"
           "dock; or a preset name (crazyflie-modquad, paper) or a parameter file, as --params takes.\n"
           "payload: None, a payload file, or a list of point masses {\"mass_kg\", \"cell\": (col, row) or\n"
           "\"position_m\": (x, y, 0), optional \"inertia_kg_m2\": (Ixx, Iyy, Izz)} (docs/payload.md); the\n"
           "centre of mass, positions, mass and inertia then include it.")
      .def_property_readonly("form", &Structure::form, "The modopt.Form (a copy).")
      .def_property_readonly("n", &Structure::size, "Number of modules (int).")
      .def_property_readonly(
          "params", [](const Structure& s) { return params_dict(s.params()); },
          "The module parameters as a dict (SI units).")
      .def_property_readonly("spacing_m", &Structure::spacing_m, "Grid pitch in metres.")
      .def_property_readonly("mass_kg", &Structure::total_mass_kg, "Total mass n m plus the payload, in kg.")
      .def_property_readonly(
          "centre_of_mass_offset",
          [](const Structure& s) {
            const Eigen::Vector3d& c = s.centre_of_mass_offset();
            return py::make_tuple(c.x(), c.y(), c.z());
          },
          "The centre of mass seen from the centroid of the module cells, metres (zero without a payload).")
      .def_property_readonly(
          "positions",
          [](py::object self) {
            const Structure& s = self.cast<const Structure&>();
            return read_only_view<double>(s.positions().data()->data(), {s.size(), 3},
                                          {static_cast<py::ssize_t>(sizeof(Eigen::Vector3d)), sizeof(double)}, self);
          },
          "(n, 3) float64 read-only view: r_i, module i's position in S in metres (z = 0).")
      .def_property_readonly(
          "inertia",
          [](py::object self) {
            const Structure& s = self.cast<const Structure&>();
            return read_only_view<double>(s.inertia().data(), {3, 3}, {sizeof(double), 3 * sizeof(double)}, self);
          },
          "(3, 3) float64 read-only view: I_S in kg m^2, in S.")
      .def(
          "matrix",
          [](const Structure& s, py::handle config) { return structure_matrix(s, to_config(config, s.size())); },
          py::arg("config"),
          "S(k) of eq. (4)-(5): (6, 3n) float64; column 3i + j is module i's force component j (x, y, z\n"
          "in its frame M_i, newtons) and row r the wrench component r in S (N, N m).\n"
          "config: a bit string, a list of 0/1 or an int/bool array of n bits (k_i = 1: perpendicular).")
      .def(
          "allocation_matrix",
          [](const Structure& s, py::handle config) { return allocation_matrix(s, to_config(config, s.size())); },
          py::arg("config"), "A(k): (6, 2n) float64, the columns (Fy_i, Fz_i) of S(k). config as in matrix().")
      .def("__repr__", [](const Structure& s) {
        return "modopt.Structure('" + s.form().name + "', n=" + std::to_string(s.size()) + ")";
      });

  m.def("rank", &rank_dict, py::arg("structure"), py::arg("config"), py::arg("rank_tol") = kDefaultRankTol,
        "Rank and singularity of S(k) (paper Sec. III-B) from the singular values of A(k).\n\n"
        "config: bit string, list of 0/1 or int/bool array of n bits. rank_tol (as in search() and\n"
        "`--rank-tol`): sigma_i counts when sigma_i > rank_tol sigma_max. Returns a dict: rank (int),\n"
        "singular (bool), singular_values ((6,) float64, descending), condition_number (float, inf\n"
        "when singular), tolerance, lost (list of str, the wrenches S(k) cannot produce, in words),\n"
        "lost_basis ((6 - rank, 6) float64, left null space in row-echelon form, wrench order Fx..Mz),\n"
        "config (str).");

  m.def(
      "subgroups",
      [](py::handle form) {
        return py::isinstance<Structure>(form) ? create_subgroups(form.cast<const Structure&>())
                                               : create_subgroups(to_form(form));
      },
      py::arg("form"),
      "The subgroups of Alg. 2 in search order (list[list[int]] of module indices), as the SubGroup\n"
      "search takes them. form: a modopt.Structure (rings about its centre of mass, which a payload\n"
      "moves), or a modopt.Form, a form file or a spec (rings about the centroid of the cells).");

  m.def("allocate", &allocate_dict, py::arg("structure"), py::arg("config"), py::arg("wrench"),
        py::arg("allocator") = allocation::to_string(allocation::kDefaultBackend),
        "Distribute a wrench over the modules: the QP of eq. (6).\n\n"
        "wrench: 6 numbers (fx, fy, fz, mx, my, mz) in S, in N and N m. allocator: active-set, ipopt or\n"
        "ipopt-cone. Returns a dict: status (\"completed\", \"infeasible\", ...; an infeasible wrench is a\n"
        "status, not an exception), message, forces ((n, 2) float64: (Fy_i, Fz_i) in M_i, newtons; NaN\n"
        "unless completed), thrust ((n,) N, along the desired roll), roll ((n,) rad, desired roll),\n"
        "objective (1/2 |x|^2, N^2), residual, iterations, allocator, bounds, positions_m ((n, 2) m: r_i\n"
        "from the centre of mass), config, and when completed roll_limit: clamped_modules (the modules\n"
        "whose roll the limit clamps), delivered_wrench ((6,): what the thrusts along the clamped rolls\n"
        "give), shortfall ((6,): wrench minus it) and shortfall_norm. The keys of `modopt allocate --json`.");
}

}  // namespace modopt::python
