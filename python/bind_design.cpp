// modopt.design(): the form and configuration for n modules and a task, by design::run_design as
// `modopt design` runs it (the same file, stamp and JSON). The design runs without the GIL;
// between forms it takes the GIL to check for signals, so Ctrl-C raises KeyboardInterrupt with
// every finished form in out= and resume=True continues it.
#include "bindings.hpp"
#include "convert.hpp"

#include "modopt/design/design.hpp"
#include "modopt/design/report.hpp"

#include <pybind11/stl.h>

namespace modopt::python {
namespace {

py::dict run(int modules, py::object trajectory, py::object wrenches, const std::string& method, py::object max_extent,
             const std::vector<std::pair<int, int>>& require_cells, bool full_rank, long form_budget,
             double score_slack, long local_budget, long budget, py::object threads, py::object module,
             py::object payload, py::object out, bool resume, bool overwrite, const py::kwargs& kwargs) {
  experiment::Experiment task;
  task.search.threads = threads.is_none() ? experiment::machine_cores() : threads.cast<int>();
  task.search.budget = budget;
  if (!module.is_none()) task.module = to_params(module, {"module", "design()'s module", "design()"});
  if (is_payload_data(payload)) task.payload = payload_text(payload);  // as the experiment keeps a list
  else if (!payload.is_none()) task.payload = to_path(payload, "payload");
  task.simulation = to_simulation_options(kwargs);
  set_task(task, trajectory, wrenches, kwargs);
  design::Options o;
  o.modules = modules;
  o.mode = design::parse_mode(method);
  if (!max_extent.is_none()) {
    const auto [cols, rows] = max_extent.cast<std::pair<int, int>>();
    o.constraints.max_extent = Extent{cols, rows};
  }
  for (const auto& [col, row] : require_cells) o.constraints.required_cells.push_back({col, row});
  o.constraints.full_rank = full_rank;
  o.form_budget = form_budget, o.score_slack = score_slack, o.local_budget = local_budget;
  design::Run run;
  if (!out.is_none()) run.out = to_path(out, "out");
  run.resume = resume, run.overwrite = overwrite;
  run.poll = [] {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  design::Summary s;
  {
    py::gil_scoped_release release;
    s = design::run_design(task, o, run);
  }
  return to_python(design::to_json(s, o));
}

}  // namespace

void bind_design(py::module_& m) {
  m.def("design", &run, py::arg("modules"), py::kw_only(), py::arg("trajectory") = py::none(),
        py::arg("wrenches") = py::none(), py::arg("method") = "fast", py::arg("max_extent") = py::none(),
        py::arg("require_cells") = std::vector<std::pair<int, int>>{}, py::arg("full_rank") = false,
        py::arg("form_budget") = design::kDefaultFormBudget, py::arg("score_slack") = design::kDefaultScoreSlack,
        py::arg("local_budget") = design::kDefaultLocalBudget, py::arg("budget") = 0, py::arg("threads") = py::none(),
        py::arg("module") = py::none(), py::arg("payload") = py::none(), py::arg("out") = py::none(),
        py::arg("resume") = false, py::arg("overwrite") = false,
        "Choose the form and configuration for `modules` modules and a task, as `modopt design` does\n"
        "(docs/design.md); releases the GIL.\n\n"
        "trajectory: as in simulate() (None: lissajous); wrenches: a CSV of wrenches as the task instead (not both).\n"
        "method: 'exact' (exhaustive search of every form), 'fast' (every form screened by the surrogate,\n"
        "previews of its 2n best configurations and flights of the ceil(n/2) best previews, guided\n"
        "search of the best forms, at most form_budget of them; score_slack as --score-slack) or 'local'\n"
        "(a local search over forms from the rectangles and the best smaller shapes grown, screening at\n"
        "most local_budget forms, past the enumerable sizes, then as fast).\n"
        "max_extent: (cols, rows) the form must fit in; require_cells: [(col, row), ...] that must be\n"
        "occupied (from 0 at the form's lowest column and row); full_rank: only rank-6 configurations.\n"
        "budget: guided's configurations per form (0: 6n). module: module parameters (dict).\n"
        "payload: a payload file or a list of point masses as Structure takes, each at a \"cell\"; only\n"
        "the forms holding those cells are candidates.\n"
        "out: the design CSV of `modopt design --out`; resume=True continues it, overwrite=True replaces it.\n"
        "Other keywords are simulation options as in simulate().\n"
        "Returns the dict of `modopt design --json`: best (None if no form completed), designs (best\n"
        "first: cells, bits, effort_n_s, rank, outcome, score, ...), forms_candidate, forms_searched, ...,\n"
        "static_reasons (when no form completed: why, of form static_reasons_form_index; docs/static_feasibility.md).");
}

}  // namespace modopt::python
