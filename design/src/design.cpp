// run_design: the candidates, in the mode's order, each searched by modopt::search (design.hpp).
#include "modopt/design/design.hpp"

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

namespace modopt::design {

const char* to_string(Mode m) { return m == Mode::exact ? "exact" : "fast"; }

Mode parse_mode(const std::string& name) {
  if (name == "exact") return Mode::exact;
  if (name == "fast") return Mode::fast;
  throw std::invalid_argument("unknown design method '" + name + "' (known: exact, fast)");
}

namespace {
std::string number_text(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
}  // namespace

void Options::validate() const {
  if (modules < 1 || modules > kMaxDesignModules)
    throw std::invalid_argument("modules must lie in [1, " + std::to_string(kMaxDesignModules) + "], got " +
                                std::to_string(modules));
  if (constraints.max_extent && (constraints.max_extent->cols < 1 || constraints.max_extent->rows < 1))
    throw std::invalid_argument("the maximum extent must be at least 1x1 cells");
  for (const Cell& c : constraints.required_cells)
    if (c.col < 0 || c.row < 0 || c.col >= modules || c.row >= modules)
      throw std::invalid_argument("required cell " + std::to_string(c.col) + "," + std::to_string(c.row) +
                                  " lies outside every form of " + std::to_string(modules) +
                                  " modules (columns and rows count from 0)");
  if (form_budget < 1) throw std::invalid_argument("the form budget must be at least 1 form");
  if (!(score_slack >= 0 && score_slack < 1))
    throw std::invalid_argument("the score slack must lie in [0, 1), got " + std::to_string(score_slack));
}

std::string Options::describe() const {
  return std::string(to_string(mode)) + " modules " + std::to_string(modules) +
         (mode == Mode::fast ? " form_budget " + std::to_string(form_budget) + " score_slack " + number_text(score_slack)
                             : std::string()) + " " +
         constraints.describe();
}

bool ranks_before(const Design& a, const Design& b) {
  if (a.completed() != b.completed()) return a.completed();
  if (a.completed() && a.best.run.effort_n_s != b.best.run.effort_n_s) return a.best.run.effort_n_s < b.best.run.effort_n_s;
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

// The stamp of a design: as a search's (search::make_stamp) but for every form of n modules.
search::ResultsStamp design_stamp(const experiment::Experiment& task, const Options& o, const Form& first) {
  const experiment::Experiment e = form_task(task, form_method(o.mode, o.constraints.full_rank));
  const experiment::PreparedSearch p = experiment::prepare_search(e, Structure(first, e.module));
  return {{{"modules", std::to_string(o.modules)},
           {"spacing_m", number_text(p.structure->spacing_m())},
           {"module", task.module.describe()},
           {"task", p.evaluator->signature()},
           {"design", o.describe()},
           {"search", p.options.describe()}}};
}

// One form's search: its best row, or the run that flew longest when none completed.
Design search_form(const experiment::Experiment& task, search::Method method, const Form& form, long index,
                   double score, const std::function<void()>& poll) {
  const experiment::Experiment e = form_task(task, method);
  const auto start = std::chrono::steady_clock::now();
  const experiment::PreparedSearch p = experiment::prepare_search(e, Structure(form, e.module));
  search::Options so = p.options;
  std::vector<search::Row> rows;
  so.on_row = [&](const search::Row& r) { rows.push_back(r); };
  so.poll = poll;
  const search::Result r = search::run_search(*p.structure, *p.evaluator, so);
  Design d;
  d.form_index = index;
  d.cells = form.cells;
  d.score = score;
  d.configurations_considered = r.configurations_considered;
  d.configurations_simulated = r.configurations_simulated;
  auto chosen = std::max_element(rows.begin(), rows.end(), [](const search::Row& a, const search::Row& b) {
    return a.run.time_reached_s < b.run.time_reached_s;  // the first of the longest flights
  });
  if (!r.best_config.empty())
    chosen = std::find_if(rows.begin(), rows.end(), [&](const search::Row& row) {
      return row.bits == r.best_config && row.run.outcome == Outcome::completed;
    });
  if (chosen == rows.end()) throw std::logic_error("the search of " + cells_text(form.cells) + " returned no rows");
  d.best = *chosen;
  d.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

// fast mode: the forms by score (ties by index); the unscored forms (exact mode) in index order.
std::vector<long> search_order(const std::vector<double>& scores, std::size_t forms) {
  std::vector<long> order(forms);
  std::iota(order.begin(), order.end(), 0L);
  if (!scores.empty())
    std::stable_sort(order.begin(), order.end(), [&](long a, long b) { return scores[a] < scores[b]; });
  return order;
}

}  // namespace

Summary run_design(const experiment::Experiment& task, const Options& o, const Run& run) {
  const auto start = std::chrono::steady_clock::now();
  task.validate();
  o.validate();
  if (run.resume && run.out.empty()) throw std::invalid_argument("resume needs a design file");
  if (!task.form.empty()) throw std::invalid_argument("a design searches the forms itself: give no form");
  if (!task.payload.empty())  // a payload is placed on cells or positions of one form
    throw std::invalid_argument("a design carries no payload yet: it searches forms without one");
  const std::vector<Form> forms = candidate_forms(o.modules, o.constraints);
  if (forms.empty())
    throw std::invalid_argument("no form of " + std::to_string(o.modules) + " modules meets the constraints (" +
                                o.constraints.describe() + ")");
  std::unique_ptr<DesignFile> file;
  if (!run.out.empty())
    file = std::make_unique<DesignFile>(run.out, design_stamp(task, o, forms.front()), run.resume, run.overwrite);

  Summary summary;
  summary.forms_candidate = static_cast<long>(forms.size());
  std::vector<double> scores;
  if (o.mode == Mode::fast) {
    const auto screen_start = std::chrono::steady_clock::now();
    scores = screen_forms(task, forms, o.constraints.full_rank, task.search.threads, run.poll);
    summary.forms_screened = summary.forms_candidate;
    summary.screen_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - screen_start).count();
  }
  const std::vector<long> order = search_order(scores, forms.size());
  std::vector<Design> rows = file ? file->resumed() : std::vector<Design>{};
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (i >= order.size() || rows[i].form_index != order[i] || rows[i].cells != forms[order[i]].cells)
      throw std::invalid_argument("cannot resume: '" + run.out + "' row " + std::to_string(i + 1) + " is form " +
                                  std::to_string(rows[i].form_index) + " (" + cells_text(rows[i].cells) +
                                  "), where this design searches " +
                                  (i < order.size() ? "form " + std::to_string(order[i]) : std::string("no more forms")));
  summary.forms_resumed = static_cast<long>(rows.size());

  // fast mode stops once no remaining form can win: for a wrench set once its score reaches the
  // best effort (the score is the form's optimum); along a trajectory once score * (ratio -
  // score_slack) does, ratio being the least effort / score of the forms searched, a calibrated
  // guess; the form budget caps both (docs/design.md).
  const bool score_is_effort = !task.wrenches.empty();
  double best = std::numeric_limits<double>::infinity(), ratio = std::numeric_limits<double>::infinity();
  const search::Method method = form_method(o.mode, o.constraints.full_rank);
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (o.mode == Mode::fast) {
      const double score = scores[order[i]];
      if (static_cast<long>(i) >= o.form_budget) {
        summary.stop_reason = "form budget of " + std::to_string(o.form_budget) + " forms spent";
        break;
      }
      if ((std::isfinite(best) || score_is_effort) && std::isinf(score)) {  // a wrench set's +inf is certain
        summary.stop_reason = "no remaining form has a configuration the surrogate finds feasible";
        break;
      }
      const double floor = score_is_effort ? 1.0 : ratio - o.score_slack;
      if (std::isfinite(best) && std::isfinite(floor) && score * floor >= best) {
        summary.stop_reason = "no remaining form's score can beat the best effort";
        break;
      }
    }
    if (i == rows.size()) {
      if (run.poll) run.poll();
      rows.push_back(search_form(task, method, forms[order[i]], order[i], scores.empty() ? std::nan("") : scores[order[i]],
                                 run.poll));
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
  for (const Design& d : rows) summary.configurations_simulated += d.configurations_simulated;
  std::sort(rows.begin(), rows.end(), ranks_before);
  summary.ranked = std::move(rows);
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace modopt::design
