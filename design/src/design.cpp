// run_design: the candidates, in the mode's order, each searched by modopt::search (design.hpp).
#include "modopt/design/design.hpp"

#include "local_search.hpp"
#include "modopt/design/design_file.hpp"
#include "modopt/experiment/run.hpp"
#include "screen.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace modopt::design {

const char* to_string(Mode m) {
  switch (m) {
    case Mode::exact: return "exact";
    case Mode::fast: return "fast";
    case Mode::local: return "local";
  }
  return "?";
}

Mode parse_mode(const std::string& name) {
  for (const Mode m : {Mode::exact, Mode::fast, Mode::local})
    if (name == to_string(m)) return m;
  throw std::invalid_argument("unknown design method '" + name + "' (known: exact, fast, local)");
}

namespace {
std::string number_text(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
}  // namespace

void Options::validate() const {
  const int most = mode == Mode::local ? kMaxLocalModules : kMaxDesignModules;
  if (modules < 1 || modules > most)
    throw std::invalid_argument(
        "modules must lie in [1, " + std::to_string(most) + "]" + (mode == Mode::local ? " in local mode" : "") +
        ", got " + std::to_string(modules) +
        (mode != Mode::local && modules > most ? " (beyond, --method local searches over forms)" : ""));
  if (constraints.max_extent && (constraints.max_extent->cols < 1 || constraints.max_extent->rows < 1))
    throw std::invalid_argument("the maximum extent must be at least 1x1 cells");
  for (const Cell& c : constraints.required_cells)
    if (c.col < 0 || c.row < 0 || c.col >= modules || c.row >= modules)
      throw std::invalid_argument("required cell " + std::to_string(c.col) + "," + std::to_string(c.row) +
                                  " lies outside every form of " + std::to_string(modules) +
                                  " modules (columns and rows count from 0)");
  if (form_budget < 1) throw std::invalid_argument("the form budget must be at least 1 form");
  if (local_budget < 1) throw std::invalid_argument("the local budget must be at least 1 form");
  if (!(score_slack >= 0 && score_slack < 1))
    throw std::invalid_argument("the score slack must lie in [0, 1), got " + std::to_string(score_slack));
}

std::string Options::describe() const {
  std::string d = std::string(to_string(mode)) + " modules " + std::to_string(modules);
  if (mode != Mode::exact)
    d += " form_budget " + std::to_string(form_budget) + " score_slack " + number_text(score_slack);
  if (mode == Mode::local) d += " local_budget " + std::to_string(local_budget);
  return d + " " + constraints.describe();
}

bool ranks_before(const Design& a, const Design& b) {
  if (a.completed() != b.completed()) return a.completed();
  if (a.completed() && a.best.run.effort_n_s != b.best.run.effort_n_s)
    return a.best.run.effort_n_s < b.best.run.effort_n_s;
  return a.form_index < b.form_index;
}

namespace {

search::Method form_method(Mode mode, bool full_rank) {
  if (mode == Mode::exact) return full_rank ? search::Method::exhaustive_rank : search::Method::exhaustive;
  return full_rank ? search::Method::guided_rank : search::Method::guided;
}

// The task of one form's search: the experiment's, with the mode's method.
experiment::Experiment form_task(const experiment::Experiment& task, search::Method method) {
  experiment::Experiment e = task;
  e.search.method = method;
  if (search::is_exact(method) || method == search::Method::exhaustive_rank) e.search.budget = 0;  // refused there
  return e;
}

// The stamp of a design: as a search's (search::make_stamp) but for every form of n modules; the
// payload only when there is one, as there.
search::ResultsStamp design_stamp(const experiment::Experiment& task, const Payload& payload, const Options& o,
                                  const Form& first) {
  const experiment::Experiment e = form_task(task, form_method(o.mode, o.constraints.full_rank));
  const experiment::PreparedSearch p = experiment::prepare_search(e, candidate_structure(e, payload, first));
  search::ResultsStamp stamp{{{"modules", std::to_string(o.modules)},
                              {"spacing_m", number_text(p.structure->spacing_m())},
                              {"module", task.module.describe()}}};
  if (!payload.empty()) stamp.fields.push_back({"payload", payload.describe()});
  stamp.fields.push_back({"task", p.evaluator->signature()});
  stamp.fields.push_back({"design", o.describe()});
  if (o.mode != Mode::exact)  // how forms are scored: a file of another probe ranks them otherwise
    stamp.fields.push_back({"probe", "flights=ceil(n/2) of least preview among previews=2n of least surrogate"});
  stamp.fields.push_back({"search", p.options.describe()});
  return stamp;
}

// One form's search: its best row, or the run that flew longest when none completed. The probe
// is one of the form's configurations too: the row keeps it when the search found nothing better,
// so a form's effort never exceeds its score.
Design search_form(const experiment::Experiment& task, const Payload& payload, search::Method method, const Form& form,
                   long index, const Screening* screening, const std::function<void()>& poll) {
  const experiment::Experiment e = form_task(task, method);
  const auto start = std::chrono::steady_clock::now();
  const experiment::PreparedSearch p = experiment::prepare_search(e, candidate_structure(e, payload, form));
  search::Options so = p.options;
  std::vector<search::Row> rows;
  so.on_row = [&](const search::Row& r) { rows.push_back(r); };
  so.poll = poll;
  const search::Result r = search::run_search(*p.structure, *p.evaluator, so);
  Design d;
  d.form_index = index;
  d.cells = form.cells;
  d.surrogate = screening ? screening->surrogate : std::nan("");
  d.score = screening ? screening->score() : std::nan("");
  d.configurations_considered = r.configurations_considered;
  // The form's flights, each once: the probe's, and the search's that the probe had not flown.
  d.configurations_simulated = r.configurations_simulated;
  if (screening) {
    const auto reflown = std::count_if(rows.begin(), rows.end(), [&](const search::Row& row) {
      return row.run.outcome != Outcome::pruned_singular &&
             std::find(screening->probed.begin(), screening->probed.end(), row.bits) != screening->probed.end();
    });
    d.configurations_simulated += screening->probes - reflown;
  }
  auto chosen = std::max_element(rows.begin(), rows.end(), [](const search::Row& a, const search::Row& b) {
    return a.run.time_reached_s < b.run.time_reached_s;  // the first of the longest flights
  });
  if (!r.best_config.empty())
    chosen = std::find_if(rows.begin(), rows.end(), [&](const search::Row& row) {
      return row.bits == r.best_config && row.run.outcome == Outcome::completed;
    });
  if (chosen == rows.end()) throw std::logic_error("the search of " + cells_text(form.cells) + " returned no rows");
  d.best = *chosen;
  if (screening && screening->probe && screening->probe->run.completed() &&
      (!d.completed() || screening->probe->run.effort_n_s < d.best.run.effort_n_s))
    d.best = *screening->probe;
  d.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

// fast and local mode: the forms by score (ties by index); the unscored forms (exact mode) in index order.
std::vector<long> search_order(const std::vector<Screening>& screenings, std::size_t forms) {
  std::vector<long> order(forms);
  std::iota(order.begin(), order.end(), 0L);
  if (!screenings.empty())
    std::stable_sort(order.begin(), order.end(),
                     [&](long a, long b) { return screenings[a].score() < screenings[b].score(); });
  return order;
}

// The payload of a design: its masses at cells, which every candidate must hold.
Payload design_payload(const experiment::Experiment& task, int modules) {
  if (task.payload.empty()) return {};
  const Payload payload = load_payload(task.payload);
  for (const PointMass& m : payload.masses) {
    if (!m.cell)
      throw std::invalid_argument(
          "a design's payload masses must sit at cells: a position_m is measured from the centroid of the form's "
          "cells, which moves from candidate to candidate, so it names no one place on them");
    if (m.cell->col < 0 || m.cell->row < 0 || m.cell->col >= modules || m.cell->row >= modules)
      throw std::invalid_argument("payload cell " + std::to_string(m.cell->col) + "," + std::to_string(m.cell->row) +
                                  " lies outside every form of " + std::to_string(modules) +
                                  " modules (columns and rows count from 0)");
  }
  return payload;
}

// The designer's constraints with the payload's cells required, each cell once and in (row, col)
// order: the same constraints given in another order or twice are the same design (its stamp).
Options with_payload_cells(Options o, const Payload& payload) {
  std::vector<Cell>& cells = o.constraints.required_cells;
  for (const PointMass& m : payload.masses) cells.push_back(*m.cell);
  const auto before = [](const Cell& a, const Cell& b) { return std::tie(a.row, a.col) < std::tie(b.row, b.col); };
  std::sort(cells.begin(), cells.end(), before);
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return o;
}

// Why nothing flew: the static bounds of the first-ranked form, or, when no form was searched (no
// form's surrogate finds a configuration feasible), of the form first in the search order.
void add_static_reasons(const experiment::Experiment& task, const Payload& payload, Summary& s) {
  const bool searched = !s.ranked.empty();
  if ((searched && s.ranked.front().completed()) || (!searched && s.first_form_cells.empty())) return;
  Form f;
  f.cells = searched ? s.ranked.front().cells : s.first_form_cells;
  s.static_reasons_form_index = searched ? s.ranked.front().form_index : s.first_form_index;
  f.name = "candidate-" + std::to_string(s.static_reasons_form_index);
  s.static_reasons =
      experiment::prepare_search(task, candidate_structure(task, payload, f)).evaluator->static_shortfalls();
}

}  // namespace

Summary run_design(const experiment::Experiment& given, const Options& options, const Run& run) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  // The task with the mode's method throughout (screening too): the budget is guided's.
  const experiment::Experiment task = form_task(given, form_method(options.mode, options.constraints.full_rank));
  task.validate();
  if (run.resume && run.out.empty()) throw std::invalid_argument("resume needs a design file");
  if (!task.form.empty()) throw std::invalid_argument("a design searches the forms itself: give no form");
  const Payload payload = design_payload(task, options.modules);
  const Options o = with_payload_cells(options, payload);

  Summary summary;
  std::vector<Form> forms;
  std::vector<Screening> screenings;
  if (o.mode != Mode::local) {
    forms = candidate_forms(o.modules, o.constraints);
    if (forms.empty())
      throw std::invalid_argument("no form of " + std::to_string(o.modules) + " modules meets the constraints (" +
                                  o.constraints.describe() + ")");
  }
  std::unique_ptr<DesignFile> file;
  if (!run.out.empty())
    file = std::make_unique<DesignFile>(
        run.out, design_stamp(task, payload, o, o.mode == Mode::local ? first_start(o) : forms.front()), run.resume,
        run.overwrite);
  const auto screen_start = std::chrono::steady_clock::now();
  if (o.mode == Mode::local) {
    Visited v = descend(task, payload, o, run.poll);
    forms = std::move(v.forms), screenings = std::move(v.screenings);
    summary.local_moves = v.moves;
    summary.seed_forms_screened = v.seed_forms_screened;
    summary.configurations_probed += v.seed_configurations_probed;
    summary.local_stop_reason = v.stop_reason;
  } else if (o.mode == Mode::fast) {
    screenings = screen_forms(task, payload, forms, o.constraints.full_rank, task.search.threads, run.poll);
  }
  if (o.mode != Mode::exact) {
    summary.forms_screened = static_cast<long>(forms.size());
    for (const Screening& sc : screenings) {
      summary.forms_probed += sc.probe ? 1 : 0;
      summary.configurations_probed += sc.probes;
    }
    summary.screen_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - screen_start).count();
  }
  summary.forms_candidate = static_cast<long>(forms.size());
  const std::vector<long> order = search_order(screenings, forms.size());
  if (!order.empty()) summary.first_form_index = order.front(), summary.first_form_cells = forms[order.front()].cells;
  std::vector<Design> rows = file ? file->resumed() : std::vector<Design>{};
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (i >= order.size() || rows[i].form_index != order[i] || rows[i].cells != forms[order[i]].cells)
      throw std::invalid_argument(
          "cannot resume: '" + run.out + "' row " + std::to_string(i + 1) + " is form " +
          std::to_string(rows[i].form_index) + " (" + cells_text(rows[i].cells) + "), where this design searches " +
          (i < order.size() ? "form " + std::to_string(order[i]) : std::string("no more forms")));
  summary.forms_resumed = static_cast<long>(rows.size());

  // fast and local mode stop once no remaining form can win. For a wrench set the score is the
  // form's optimum, so once it reaches the best effort. Along a trajectory the score is a simulated
  // effort of the form, an upper bound on its optimum; ratio, the least effort / score of the forms
  // searched (at most 1), says how far a form's optimum has come below its score, and the search
  // stops once score * (ratio - score_slack) reaches the best effort, a calibrated guess. The form
  // budget caps both (docs/design.md).
  const bool score_is_effort = !task.wrenches.empty();
  double best = std::numeric_limits<double>::infinity(), ratio = std::numeric_limits<double>::infinity();
  const search::Method method = form_method(o.mode, o.constraints.full_rank);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Screening* screening = screenings.empty() ? nullptr : &screenings[order[i]];
    if (screening) {
      const double score = screening->score();
      if (static_cast<long>(i) >= o.form_budget) {
        summary.stop_reason = "form budget of " + std::to_string(o.form_budget) + " forms spent";
        break;
      }
      if ((std::isfinite(best) || score_is_effort) && std::isinf(screening->surrogate)) {  // certain for a wrench set
        summary.stop_reason = "no remaining form has a configuration the surrogate finds feasible";
        break;
      }
      const double floor = score_is_effort ? 1.0 : ratio - o.score_slack;
      if (std::isfinite(best) && std::isfinite(floor) && std::isfinite(score) && score * floor >= best) {
        summary.stop_reason = "no remaining form's score can beat the best effort";
        break;
      }
    }
    if (i == rows.size()) {
      if (run.poll) run.poll();
      rows.push_back(search_form(task, payload, method, forms[order[i]], order[i], screening, run.poll));
      if (file) file->write(rows.back());
      if (run.on_design) run.on_design(rows.back());
    }
    const Design& d = rows[i];
    if (d.completed()) {
      best = std::min(best, d.best.run.effort_n_s);
      if (std::isfinite(d.score) && d.score > 0) ratio = std::min(ratio, d.best.run.effort_n_s / d.score);
    }
  }
  summary.forms_searched = static_cast<long>(rows.size());
  // Every flight once: a searched form's row counts its probe's (search_form), the forms screened
  // but not searched only their probes, and local mode's seeds theirs.
  summary.configurations_simulated = summary.configurations_probed;
  for (std::size_t i = 0; i < rows.size(); ++i)
    summary.configurations_simulated +=
        rows[i].configurations_simulated - (screenings.empty() ? 0 : screenings[order[i]].probes);
  std::sort(rows.begin(), rows.end(), ranks_before);
  summary.ranked = std::move(rows);
  add_static_reasons(task, payload, summary);
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace modopt::design
