// Configuration searches (paper Sec. IV) with the results file of `modopt search --out`.
// The search runs without the GIL. Rows reach Python's thread through on_row, which takes the GIL
// briefly, writes the row, and checks for signals: Ctrl-C then throws error_already_set
// (KeyboardInterrupt) after that row is written; the engine stops and rethrows it, so the file
// holds every row delivered and --resume / resume=True continues it.
#include "bindings.hpp"
#include "convert.hpp"

#include "modopt/search/results_file.hpp"
#include "modopt/field_reader.hpp"
#include "modopt/search/search.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <pybind11/stl.h>

#include <optional>
#include <thread>

namespace modopt::python {
namespace {

py::dict row_dict(const search::Row& r) {
  py::dict d;
  d["bits"] = r.bits;
  d["rank"] = r.rank;
  d["outcome"] = to_string(r.outcome);
  d["reason"] = r.reason;
  d["effort_n_s"] = r.completed() ? number_or_none(r.effort_n_s) : py::object(py::none());
  d["time_reached_s"] = r.time_reached_s;
  d["control_steps"] = r.steps;
  d["wall_time_s"] = r.wall_time_s;
  return d;
}

py::dict progress_dict(const search::Progress& p) {
  py::dict d;
  d["done"] = p.done, d["total"] = p.total;
  d["best_config"] = p.best_config.empty() ? py::object(py::none()) : py::object(py::str(p.best_config));
  d["best_effort"] = number_or_none(p.best_effort);
  d["elapsed_s"] = p.elapsed_s;
  return d;
}

// A task is a trajectory (closed-loop effort) or a wrench set (CSV file of fx..mz).
struct Task {
  std::unique_ptr<Trajectory> trajectory;
  std::unique_ptr<search::Evaluator> evaluator;
};

Task make_task(const Structure& s, py::handle trajectory, py::handle wrenches, const py::kwargs& kwargs) {
  Task task;
  const simulation::Options sim = to_simulation_options(kwargs);
  if (!wrenches.is_none()) {
    for (auto [key, value] : kwargs)  // a wrench set is allocated, not flown
      if (key.cast<std::string>() != "allocator" && key.cast<std::string>() != "allocation")
        throw std::invalid_argument(key.cast<std::string>() + " is not used by a wrench-set task");
    const std::string path = to_path(wrenches, "wrenches");
    task.evaluator = search::make_wrench_set_evaluator(s, search::load_wrench_set(path), sim.allocator, path,
                                                       sim.allocation);
  } else {
    task.trajectory = load_trajectory(to_trajectory(trajectory));
    task.evaluator = search::make_simulate_evaluator(s, *task.trajectory, sim);
  }
  return task;
}

py::dict run(const Structure& s, py::object trajectory, py::object method, py::object threads,
             py::object out, bool resume, bool overwrite, py::object progress, py::object rank_tol, py::object wrenches,
             bool keep_rows, const py::kwargs& kwargs) {
  // Everything is validated before the results file is touched, as on the command line.
  search::Options so;
  so.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  py::dict settings;
  settings["method"] = method, settings["rank_tol"] = rank_tol;
  if (!threads.is_none()) settings["threads"] = threads;
  read_fields(so, PySource(settings, "search"), "search option");
  so.validate();
  const Task task = make_task(s, trajectory, wrenches, kwargs);
  if (resume && out.is_none()) throw std::invalid_argument("resume needs out=FILE");
  std::unique_ptr<search::ResultsWriter> writer;
  std::vector<search::Row> rows;  // only when asked for: without them memory does not grow with 2^n
  if (!out.is_none()) {
    const std::string path = to_path(out, "out");
    writer = std::make_unique<search::ResultsWriter>(path, search::make_stamp(s, *task.evaluator, so), resume, overwrite);
    so.resume_from = [&](const search::RowVisitor& visit) {
      writer->for_each_row([&](const search::Row& r) {
        if (keep_rows) rows.push_back(r);
        visit(r);
      });
    };
  }
  // A signal or an exception of `progress` is raised once the row it came with is written.
  std::optional<py::error_already_set> pending;
  so.on_row = [&](const search::Row& r) {
    if (writer) writer->write(r);
    if (keep_rows) rows.push_back(r);
    py::gil_scoped_acquire gil;
    if (pending) throw *pending;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  if (!progress.is_none()) {
    so.on_progress = [&](const search::Progress& p) {
      py::gil_scoped_acquire gil;
      if (pending) return;
      try {
        progress(progress_dict(p));
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      } catch (py::error_already_set& e) {
        pending.emplace(std::move(e));
      }
    };
  }
  search::Result r;
  {
    py::gil_scoped_release release;
    r = search::run_search(s, *task.evaluator, so);
  }
  if (pending) throw *pending;  // every row was resumed, none new: raise it now
  py::list row_list;
  for (const auto& row : rows) row_list.append(row_dict(row));
  // The keys and values of `modopt search --json`, and the rows.
  py::dict d;
  const bool found = !r.best_config.empty();
  d["best_config"] = found ? py::object(py::str(r.best_config)) : py::object(py::none());
  d["best_effort"] = found ? py::object(py::float_(r.best_effort)) : py::object(py::none());
  d["method"] = search::to_string(r.method);
  d["configurations_total"] = r.configurations_total;
  d["configurations_considered"] = r.configurations_considered;
  d["configurations_simulated"] = r.configurations_simulated;
  d["pruned_singular"] = r.pruned_singular;
  d["pruned_bound"] = r.pruned_bound;
  d["control_steps"] = r.control_steps;
  d["wall_time_s"] = r.wall_time_s;
  d["threads"] = so.threads;
  d["form"] = s.form().name;
  d["task"] = task.evaluator->signature();
  if (keep_rows) d["rows"] = row_list;
  return d;
}

}  // namespace

void bind_search(py::module_& m) {
  static const std::string doc =
      "Find the configuration with the least control effort (paper Sec. IV); releases the GIL.\n\n"
      "trajectory: as in simulate(). method: " + join_names(search::method_names()) + ".\n"
      "threads: worker threads (None: all cores); the result does not depend on it.\n"
      "out: a results file (str, bytes or os.PathLike, as open() takes), the same CSV as\n"
      "`modopt search --out`, written row by row; resume=True continues it (its stamp must match),\n"
      "overwrite=True replaces it (not both).\n"
      "progress: None or a callable taking a dict (done, total, best_config, best_effort [N s],\n"
      "elapsed_s [s]), called on this thread. rank_tol: relative singular-value tolerance of the -rank\n"
      "methods. wrenches: None, or a CSV file of wrenches fx,fy,fz,mx,my,mz (N, N m, in S) as the task\n"
      "instead of the trajectory (then only allocator and allocation apply).\n"
      "rows: True to return every row; False keeps none, so that memory does not grow with 2^n\n"
      "(the rows are in out=).\n"
      "Other keywords are simulation options as in simulate():\n" + field_help(field_docs(simulation::Options{})) +
      "\nReturns the summary of `modopt search --json` (best_config [None if none completed],\n"
      "best_effort [N s], method, configurations_total, ..., task) and, with rows=True, rows: a list of\n"
      "dicts (bits, rank, outcome, reason, effort_n_s [None unless completed], time_reached_s,\n"
      "control_steps, wall_time_s), in the file's order. Ctrl-C raises KeyboardInterrupt after the\n"
      "current row is written; resume=True then completes the file to the uninterrupted result.";
  m.def("search", &run, py::arg("structure"), py::kw_only(), py::arg("trajectory") = "lissajous",
        py::arg("method") = search::to_string(search::Options{}.method), py::arg("threads") = py::none(),
        py::arg("out") = py::none(), py::arg("resume") = false, py::arg("overwrite") = false,
        py::arg("progress") = py::none(), py::arg("rank_tol") = kDefaultRankTol, py::arg("wrenches") = py::none(),
        py::arg("rows") = true, doc.c_str());
}

}  // namespace modopt::python
