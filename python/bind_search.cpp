// Configuration searches (paper Sec. IV) with the results file of `modopt search --out`.
// The search runs without the GIL. Rows reach Python's thread through on_row, which takes the GIL
// briefly, writes the row, and checks for signals: Ctrl-C then throws error_already_set
// (KeyboardInterrupt) after that row is written; the engine stops and rethrows it, so the file
// holds every row delivered and --resume / resume=True continues it.
#include "bindings.hpp"
#include "convert.hpp"

#include "modopt/experiment/report.hpp"
#include "modopt/experiment/run.hpp"
#include "modopt/experiment/top_rows.hpp"
#include "modopt/field_reader.hpp"
#include "modopt/search/search.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <optional>

namespace modopt::python {
namespace {

py::dict progress_dict(const search::Progress& p) {
  py::dict d;
  d["done"] = p.done, d["total"] = p.total;
  d["best_config"] = p.best_config.empty() ? py::object(py::none()) : py::object(py::str(p.best_config));
  d["best_effort"] = p.best_effort ? py::object(py::float_(*p.best_effort)) : py::object(py::none());
  d["elapsed_s"] = p.elapsed_s;
  d["phase"] = py::none();
  return d;
}

// guided's work before its first flight: done and total in that phase's own units.
py::dict phase_dict(const search::PhaseProgress& p) {
  py::dict d;
  d["done"] = p.done, d["total"] = p.total;
  d["best_config"] = py::none(), d["best_effort"] = py::none();
  d["elapsed_s"] = p.elapsed_s;
  d["phase"] = p.phase;
  return d;
}

// None, or the K of `modopt search --top K`: an int of at least 1.
std::optional<std::size_t> to_top(py::handle top) {
  if (top.is_none()) return std::nullopt;
  if (!py::isinstance<py::int_>(top) || py::isinstance<py::bool_>(top) || top.cast<long long>() < 1)
    throw std::invalid_argument("top must be None or a whole number of at least 1, got " +
                                py::repr(top).cast<std::string>());
  return top.cast<std::size_t>();
}

// Runs the prepared search of experiment e with the results file `out` (None: none): the summary
// of `modopt search --json` (with top: its "top") and, if keep_rows, every row (resumed and new) in
// the file's order. on_row (None or a callable) gets each of those rows as a dict once it is
// written, under the GIL.
py::dict run_prepared(const experiment::Experiment& e, const experiment::PreparedSearch& p, py::object out, bool resume,
                      bool overwrite, py::object progress, py::handle top_count, bool keep_rows, py::object on_row) {
  // Refused before the results file is touched, as the command line refuses --overwrite without --out.
  if (overwrite && out.is_none()) throw std::invalid_argument("overwrite needs out=FILE");
  for (const auto& [name, callback] : {std::pair<const char*, py::handle>{"progress", progress}, {"on_row", on_row}})
    if (!callback.is_none() && !PyCallable_Check(callback.ptr()))
      throw py::type_error(std::string(name) + " must be None or a callable, got " +
                           py::repr(callback).cast<std::string>().substr(0, 80));
  const std::optional<std::size_t> top_k = to_top(top_count);
  experiment::TopRows top(top_k.value_or(0));
  experiment::SearchRun run;
  if (!out.is_none()) run.out = to_path(out, "out");
  run.resume = resume, run.overwrite = overwrite;
  if (resume && out.is_none()) throw std::invalid_argument("resume needs out=FILE");
  std::vector<search::Row> rows;  // only when asked for: without them memory does not grow with 2^n
  // Both run while the search holds no GIL.
  const auto hand_over = [&](const search::Row& r) {
    if (keep_rows) rows.push_back(r);
    top.add(r);
    if (on_row.is_none()) return;
    py::gil_scoped_acquire gil;
    on_row(to_python(experiment::to_json(r)));
  };
  run.on_resumed_row = hand_over;
  // A signal or an exception of `progress` or on_row is raised once the row it came with is written.
  std::optional<py::error_already_set> pending;
  run.on_row = [&](const search::Row& r) {
    hand_over(r);
    py::gil_scoped_acquire gil;
    if (pending) throw *pending;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  // Ctrl-C during work that emits no rows (guided's screening) is seen here, and so is an
  // exception of `progress` during guided's phases before its first row.
  run.poll = [&pending] {
    py::gil_scoped_acquire gil;
    if (pending) throw *pending;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  if (!progress.is_none()) {
    const auto report = [&](const py::dict& d) {
      py::gil_scoped_acquire gil;
      if (pending) return;
      try {
        progress(d);
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      } catch (py::error_already_set& e) {
        pending.emplace(std::move(e));
      }
    };
    run.on_progress = [report](const search::Progress& pr) {  // report by value: it ends with this block
      py::gil_scoped_acquire gil;
      report(progress_dict(pr));
    };
    run.on_phase = [report](const search::PhaseProgress& ph) {
      py::gil_scoped_acquire gil;
      report(phase_dict(ph));
    };
  }
  search::Result r;
  {
    py::gil_scoped_release release;
    r = experiment::run_search(p, run);
  }
  if (pending) throw *pending;  // every row was resumed, none new: raise it now
  py::dict d = to_python(experiment::to_json(r, *p.structure, p.stamp(), p.options.threads));
  if (keep_rows) {
    py::list row_list;
    for (const auto& row : rows) row_list.append(to_python(experiment::to_json(row)));
    d["rows"] = row_list;
  }
  if (top_k)
    d["top"] = to_python(experiment::top_json(top.rows(), experiment::effort_accuracy(p, e.simulation, top.rows()),
                                              experiment::top_scope(r, p.structure->size())));
  return d;
}

// search()'s own keywords, in its signature's order.
const std::vector<std::string> kSearchKeywords = {"trajectory", "method",   "threads",  "out",    "resume",
                                                  "overwrite",  "progress", "rank_tol", "budget", "wrenches",
                                                  "top",        "rows",     "on_row"};

// A keyword that is neither search()'s nor a simulation option is named as an unknown search
// option, with both lists (it was told "unknown simulation option", listing only those).
void refuse_unknown_keywords(const py::kwargs& kwargs) {
  std::vector<std::string> simulation_keywords;
  for (const FieldDoc& d : field_docs(simulation::Options{})) {
    const std::string top = d.name.substr(0, d.name.find('.'));
    if (std::find(simulation_keywords.begin(), simulation_keywords.end(), top) == simulation_keywords.end())
      simulation_keywords.push_back(top);
  }
  for (const auto& item : kwargs) {
    const std::string name = py::str(item.first).cast<std::string>();
    if (std::find(simulation_keywords.begin(), simulation_keywords.end(), name) == simulation_keywords.end())
      throw std::invalid_argument("unknown search option \"" + name +
                                  "\" (search keywords: " + join_names(kSearchKeywords) +
                                  "; simulation options: " + join_names(simulation_keywords) + ")");
  }
}

py::dict run(const Structure& s, py::object trajectory, py::object method, py::object threads, py::object out,
             bool resume, bool overwrite, py::object progress, py::object rank_tol, py::object budget,
             py::object wrenches, py::object top, bool keep_rows, py::object on_row, const py::kwargs& kwargs) {
  // Everything is validated before the results file is touched, as on the command line.
  refuse_unknown_keywords(kwargs);
  experiment::Experiment e = experiment::machine_defaults();
  py::dict settings;
  settings["method"] = method, settings["rank_tol"] = rank_tol, settings["budget"] = budget;
  if (!threads.is_none()) settings["threads"] = threads;
  read_fields(e.search, PySource(settings, "search"), "search option");
  e.simulation = to_simulation_options(kwargs);
  set_task(e, trajectory, wrenches, kwargs);
  return run_prepared(e, experiment::prepare_search(e, s), out, resume, overwrite, progress, top, keep_rows, on_row);
}

experiment::Experiment experiment_from_dict(py::handle d) {
  const std::string text = json_text(d, "experiment");  // numpy values as in Structure's payload
  // Its relative paths are taken now, as --print-experiment writes them: a later chdir changes nothing.
  return experiment::with_absolute_paths(
      experiment::experiment_from_json(text, "experiment", experiment::machine_defaults()));
}

}  // namespace

void bind_search(py::module_& m) {
  static const std::string doc =
      "Find the configuration with the least control effort (paper Sec. IV); releases the GIL.\n\n"
      "trajectory: as in simulate() (None: lissajous). method: " +
      join_names(search::method_names()) +
      ".\n"
      "threads: worker threads (None: all cores); the result does not depend on it.\n"
      "out: a results file (str, bytes or os.PathLike, as open() takes), the same CSV as\n"
      "`modopt search --out`, written row by row; resume=True continues it (its stamp must match),\n"
      "overwrite=True replaces it (not both).\n"
      "progress: None or a callable taking a dict (done, total, best_config, best_effort [N s]; both None\n"
      "until a configuration completed; elapsed_s [s]; phase: None while configurations are flown, and\n"
      "guided's 'screening', 'coarse previews' or 'previews' before, with done and total in that phase's\n"
      "units), called on this thread. rank_tol: relative singular-value "
      "tolerance of the -rank\n"
      "methods. budget: guided and guided-rank consider at most this many configurations (0: 6n).\n"
      "wrenches: None, or a CSV file of wrenches fx,fy,fz,mx,my,mz (N, N m, in S) as the task\n"
      "instead of the trajectory (then only allocator and allocation apply; a trajectory too is refused).\n"
      "top: None, or K >= 1 for the result's \"top\" of `modopt search --top K --json`: the K completed\n"
      "configurations of least effort, which of them the effort's accuracy cannot order, and which runs\n"
      "they rank (configurations, effort_accuracy_relative, within_accuracy_of_best, ranks_among, ...).\n"
      "rows: True to return every row; False keeps none, so that memory does not grow with 2^n\n"
      "(the rows are in out=); \"iterator\" gives a generator of the rows as they are written, whose\n"
      "return value (StopIteration.value) is the summary. on_row: None or a callable given each row (resumed ones too) "
      "as it is written.\n"
      "Other keywords are simulation options as in simulate() (a dotted name is a dict: gains={\"kp\": 12}):\n" +
      field_help(field_docs(simulation::Options{})) +
      "\nReturns the summary of `modopt search --json` (best_config [None if none completed],\n"
      "best_effort [N s, None if none completed], method, configurations_total [int] and configurations_total_means, "
      "..., task,\n"
      "failures: rows not completed by outcome and reason, earliest_failure, longest_run; static_reasons:\n"
      "when none completed, the task's demand beyond the static bounds, docs/static_feasibility.md)\n"
      "and, with rows=True, rows: a list of\n"
      "dicts (bits, rank, outcome, reason, effort_n_s [None unless completed], time_reached_s,\n"
      "control_steps, the margins peak_rotor_use, peak_roll_rad [rad], saturated_rotor_updates and\n"
      "peak_dock_utilisation [None without dock loads; docs/results.md], wall_time_s), in the file's\n"
      "order. Ctrl-C raises KeyboardInterrupt after the current row is written; resume=True then\n"
      "completes the file to the uninterrupted result.";
  m.def("search", &run, py::arg("structure"), py::kw_only(), py::arg("trajectory") = py::none(),
        py::arg("method") = search::to_string(search::Options{}.method), py::arg("threads") = py::none(),
        py::arg("out") = py::none(), py::arg("resume") = false, py::arg("overwrite") = false,
        py::arg("progress") = py::none(), py::arg("rank_tol") = kDefaultRankTol, py::arg("budget") = 0,
        py::arg("wrenches") = py::none(), py::arg("top") = py::none(), py::arg("rows") = true,
        py::arg("on_row") = py::none(), doc.c_str());

  py::class_<experiment::Experiment>(m, "Experiment",
                                     "A whole experiment (form, module parameters, task, simulation and search\n"
                                     "settings), the JSON object of `modopt search --experiment FILE`; its keys are\n"
                                     "listed in docs/parameters.md and by `modopt search --help`.")
      .def(
          py::init([](py::object d) { return d.is_none() ? experiment::machine_defaults() : experiment_from_dict(d); }),
          py::arg("settings") = py::none(),
          "From a dict of settings (as to_dict() gives); None: the defaults. Without search.threads, the\n"
          "cores, as `modopt search --experiment` takes them. A relative file path is taken from the current\n"
          "directory now, as --print-experiment writes it.")
      .def_static(
          "from_file",
          [](py::object path) {
            return experiment::load_experiment(to_path(path, "path"), experiment::machine_defaults());
          },
          py::arg("path"), "Reads an experiment file (str, bytes or os.PathLike).")
      .def("__repr__",
           [](const experiment::Experiment& e) {
             return "modopt.Experiment(" + experiment::experiment_fields(e).dump() + ")";
           })
      .def(
          "to_dict", [](const experiment::Experiment& e) { return to_python(experiment::experiment_fields(e)); },
          "Every setting as a dict (what `modopt search --print-experiment` prints; a payload given as a list\n"
          "is that list of dicts).")
      .def(
          "search",
          [](const experiment::Experiment& e, py::object out, bool resume, bool overwrite, py::object progress,
             py::object top, bool keep_rows, py::object on_row) {
            return run_prepared(e, experiment::prepare_search(e), out, resume, overwrite, progress, top, keep_rows,
                                on_row);
          },
          py::kw_only(), py::arg("out") = py::none(), py::arg("resume") = false, py::arg("overwrite") = false,
          py::arg("progress") = py::none(), py::arg("top") = py::none(), py::arg("rows") = true,
          py::arg("on_row") = py::none(),
          "Runs the experiment's search as modopt.search() does, with the same results file and stamp\n"
          "as `modopt search --experiment FILE --out OUT`.");
}

}  // namespace modopt::python
