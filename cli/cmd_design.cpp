// `modopt design`: which form and which configuration for n modules and a task (design.hpp).
#include "commands.hpp"
#include "common.hpp"
#include "modopt/design/design.hpp"
#include "modopt/design/report.hpp"
#include "modopt/draw.hpp"
#include "modopt/errors.hpp"
#include "modopt/experiment/report.hpp"
#include "modopt/output_file.hpp"
#include "modopt/payload.hpp"
#include "modopt/text_input.hpp"
#include "outcome_text.hpp"

#include <sys/stat.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <regex>

namespace modopt::cli {
namespace {

struct DesignCliOptions {
  FormOptions form;  // only its --json
  ParamOptions params;
  SimulationCliOptions sim;
  std::optional<std::string> wrenches, max_extent;
  std::vector<std::string> required_cells;
  std::string method = "fast", out, draw_best;
  int modules = 0, top = 10;
  std::optional<int> threads;
  std::optional<long> budget, form_budget, local_budget;
  std::optional<double> score_slack;
  bool full_rank = false, svg = false, resume = false, overwrite = false;
};

// "COLSxROWS" and "c,r": two whole numbers from 0 to 999999, or a message naming the option and
// what is wrong with the text.
std::pair<int, int> number_pair(const std::string& text, char separator, const std::string& option) {
  const std::string shape = "A" + std::string(1, separator) + "B";
  const std::vector<std::string> fields = split_fields(text, separator);
  if (fields.size() != 2)
    throw std::invalid_argument(option + " expects two whole numbers " + shape + ", got '" + text + "'");
  std::pair<int, int> numbers;
  for (int i = 0; i < 2; ++i) {
    const std::string& field = fields[i];
    const std::string digits = !field.empty() && field.front() == '-' ? field.substr(1) : field;
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument(option + " expects two whole numbers " + shape + ", got '" + text + "'");
    if (digits.size() != field.size())
      throw std::invalid_argument(option + " counts from 0 (columns and rows from the form's lowest), got '" + text +
                                  "'");
    if (digits.size() > 6) throw std::invalid_argument(option + " takes numbers up to 999999, got '" + text + "'");
    (i == 0 ? numbers.first : numbers.second) = std::stoi(digits);
  }
  return numbers;
}

design::Options design_options(const DesignCliOptions& o) {
  design::Options d;
  d.modules = o.modules;
  d.mode = design::parse_mode(o.method);
  if (o.max_extent) {
    const auto [cols, rows] = number_pair(*o.max_extent, 'x', "--max-extent");
    d.constraints.max_extent = Extent{cols, rows};
  }
  for (const std::string& c : o.required_cells) {
    const auto [col, row] = number_pair(c, ',', "--require-cell");
    d.constraints.required_cells.push_back({col, row});
  }
  d.constraints.full_rank = o.full_rank;
  if (o.form_budget) d.form_budget = *o.form_budget;
  if (o.local_budget) d.local_budget = *o.local_budget;
  if (o.score_slack) d.score_slack = *o.score_slack;
  d.validate();
  return d;
}

// wrench_set: the efforts are sums of static rotor-force norms (N), not flight integrals (N s).
void print_table(std::ostream& out, const design::Summary& s, int top, bool wrench_set) {
  out << "# " << s.forms_searched << " of " << s.forms_candidate << " forms searched (" << s.forms_resumed
      << " resumed), " << s.configurations_simulated << " configurations simulated, " << std::setprecision(3)
      << s.wall_time_s << " s" << (s.stop_reason.empty() ? "" : "; stopped: ") << s.stop_reason << '\n';
  if (s.local_moves > 0 || !s.local_stop_reason.empty())
    out << "# local search: " << s.forms_screened << " forms screened (and " << s.seed_forms_screened
        << " smaller ones for the seeds), " << s.local_moves << " moves; " << s.local_stop_reason << '\n';
  const bool docks = std::any_of(s.ranked.begin(), s.ranked.end(),
                                 [](const design::Design& d) { return !std::isnan(d.best.run.peak_dock_utilisation); });
  int outcome_column = 12;  // "infeasible" and two spaces; "dock-overload" and others are wider
  for (std::size_t i = 0; i < s.ranked.size() && static_cast<int>(i) < top; ++i)
    outcome_column =
        std::max(outcome_column, static_cast<int>(std::strlen(to_string(s.ranked[i].best.run.outcome))) + 2);
  out << std::left << std::setw(6) << "place" << std::setw(7) << "form" << std::setw(16) << "bits" << std::right
      << std::setw(14) << (wrench_set ? "effort[N]" : "effort[N s]") << std::setw(14)
      << (wrench_set ? "score[N]" : "score[N s]") << std::setw(6) << "rank" << (docks ? "  peak-dock" : "") << "  "
      << std::left << std::setw(outcome_column) << "outcome"
      << "cells (col:row)\n";
  for (std::size_t i = 0; i < s.ranked.size() && static_cast<int>(i) < top; ++i) {
    const design::Design& d = s.ranked[i];
    out << std::left << std::setw(6) << i + 1 << std::setw(7) << d.form_index << std::setw(16) << d.best.bits
        << std::right << std::setprecision(7) << std::setw(14);
    if (d.completed()) out << d.best.run.effort_n_s;
    else out << "-";
    out << std::setw(14);
    if (std::isnan(d.score)) out << "-";
    else out << d.score;
    out << std::setw(6) << d.best.rank;
    if (docks && std::isnan(d.best.run.peak_dock_utilisation)) out << std::setw(11) << "-";
    else if (docks) out << std::setw(11) << std::setprecision(4) << d.best.run.peak_dock_utilisation;
    out << "  " << std::left << std::setw(outcome_column) << to_string(d.best.run.outcome)
        << design::cells_text(d.cells) << '\n';
  }
}

// The design as it flew: the task's module parameters and payload, which place S.
std::string best_svg(const design::Design& d, const experiment::Experiment& task) {
  Form f;
  f.cells = d.cells;
  f.name = "candidate-" + std::to_string(d.form_index);
  const Config k = parse_config(d.best.bits, f.size());
  return draw_svg(Structure(f, task.module, task.payload.empty() ? Payload{} : load_payload(task.payload)), &k);
}

// Without --overwrite or --resume, before the design runs: no design-K.svg (K in 1..top) is in dir
// already, as --out refuses an existing file (the directory is read, not top paths tried).
void refuse_existing_drawings(const std::string& dir, int top) {
  static const std::regex drawing("design-([1-9][0-9]{0,6})\\.svg");
  std::error_code error;  // a directory that does not exist holds none
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    std::smatch place;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, place, drawing) && std::stoi(place[1]) <= top)
      throw FileExistsError("'" + dir + "/" + name + "' exists", false);
  }
}

void draw_best(const design::Summary& s, const experiment::Experiment& task, const std::string& dir, int top,
               bool overwrite) {
  if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) throw_open_error("cannot create directory", dir, errno);
  for (std::size_t i = 0; i < s.ranked.size() && static_cast<int>(i) < top; ++i) {
    if (!s.ranked[i].completed()) break;
    AtomicFile file(dir + "/design-" + std::to_string(i + 1) + ".svg", overwrite);
    file.stream() << best_svg(s.ranked[i], task);
    file.commit();
  }
}

// Why nothing flew (Summary::static_reasons): the bounds of the first-ranked form, or of the form
// first in the search order when none was searched, named then.
void print_static_reasons_of(std::ostream& out, const design::Summary& s, bool wrench_set) {
  if (s.static_reasons_form_index < 0) return;
  const bool searched = !s.ranked.empty();
  const std::string which = searched ? "the first-ranked form"
                                     : "the first form in the search order, " + design::cells_text(s.first_form_cells);
  if (s.static_reasons.empty())
    print_within_static_bounds(out, which + "'s", wrench_set, "the failures listed above say what stopped each form");
  else if (!searched) out << "  the static reasons of " << which << ":\n";
  print_static_reasons(out, experiment::to_json(s.static_reasons));
}

void run(const DesignCliOptions& o) {
  experiment::Experiment task = cli_experiment({}, {}, o.params, o.sim, /*needs_form=*/false, o.wrenches);
  if (o.budget) task.search.budget = *o.budget;
  task.search.threads = o.threads ? *o.threads : experiment::machine_cores();
  const design::Options options = design_options(o);
  // A resumed design redraws its drawings: they are a function of the design file it continues.
  const bool replace_drawings = o.overwrite || o.resume;
  if (!o.draw_best.empty() && !replace_drawings) refuse_existing_drawings(o.draw_best, o.top);
  design::Run run;
  run.out = o.out, run.resume = o.resume, run.overwrite = o.overwrite;
  const design::Summary s = design::run_design(task, options, run);
  if (!o.draw_best.empty()) draw_best(s, task, o.draw_best, o.top, replace_drawings);
  const bool found = !s.ranked.empty() && s.ranked.front().completed();
  // With --svg, stdout is the drawing or nothing: the table of a design that found none goes to stderr.
  std::ostream& text = o.svg ? std::cerr : std::cout;
  if (o.form.json) print_json(design::to_json(s, options));
  else if (o.svg && found) std::cout << best_svg(s.ranked.front(), task);
  else print_table(text, s, o.top, /*wrench_set=*/!task.wrenches.empty());
  if (!found && !o.form.json) print_static_reasons_of(text, s, /*wrench_set=*/!task.wrenches.empty());
  if (!found)
    throw NegativeOutcome("no form completed the task with any configuration searched" +
                          (s.stop_reason.empty() ? std::string() : " (" + s.stop_reason + ")"));
}

}  // namespace

void register_design(CLI::App& app) {
  auto opt = std::make_shared<DesignCliOptions>();
  auto* cmd = app.add_subcommand("design", "choose the form and the configuration for N modules and a task");
  cmd->add_option("--modules", opt->modules,
                  "number of modules N (1-" + std::to_string(design::kMaxDesignModules) + "; --method local: 1-" +
                      std::to_string(design::kMaxLocalModules) + ")")
      ->required();
  cmd->add_flag("--json", opt->form.json, "print the result as JSON");
  add_param_options(*cmd, opt->params);
  add_simulation_options(*cmd, opt->sim);
  cmd->add_option("--wrenches", opt->wrenches, "task as a CSV of wrenches fx,fy,fz,mx,my,mz (instead of a trajectory)");
  cmd->add_option("--method", opt->method,
                  "exact: exhaustive search of every form; fast: every form screened (surrogate, previews of its 2n "
                  "best configurations, flights of the ceil(n/2) best previews), guided search of the best; "
                  "local: a local search over forms from row-filled shapes and the best enumerated shapes "
                  "grown, for sizes past enumeration (up to " +
                      std::to_string(design::kMaxLocalModules) + " modules), then as fast (default fast)");
  cmd->add_option("--max-extent", opt->max_extent, "the form must fit in COLSxROWS cells");
  cmd->add_option("--require-cell", opt->required_cells,
                  "a cell c,r that must be occupied (columns and rows from 0 at the form's lowest); repeatable");
  cmd->add_flag("--full-rank", opt->full_rank, "only full-rank configurations (rank S(k) = 6)");
  cmd->add_option("--form-budget", opt->form_budget,
                  "fast, local: guided search on at most this many forms (default " +
                      std::to_string(design::kDefaultFormBudget) + ")");
  cmd->add_option("--score-slack", opt->score_slack,
                  "fast, local along a trajectory: how far below the least effort/score ratio of the forms "
                  "searched a form may lie and still be searched (default " +
                      shortest_text(design::kDefaultScoreSlack) + ")");
  cmd->add_option(
      "--local-budget", opt->local_budget,
      "local: forms the local search screens at most (default " + std::to_string(design::kDefaultLocalBudget) + ")");
  cmd->add_option("--budget", opt->budget,
                  "fast, local: guided's configurations per form, in [0, " + std::to_string(search::kMaxBudget) +
                      "] (default 0: 6n)");
  cmd->add_option("--threads", opt->threads, "worker threads (default: the cores); the ranking does not depend on it");
  auto* out = cmd->add_option("--out", opt->out, "CSV of the designs, one row per form searched, written as known");
  auto* resume = cmd->add_flag("--resume", opt->resume,
                               "continue an interrupted design in --out (and replace the --draw-best drawings it made)")
                     ->needs(out);
  cmd->add_flag("--overwrite", opt->overwrite, "replace an existing --out file and --draw-best drawings")
      ->excludes(resume);
  cmd->add_option("--top", opt->top, "designs shown in the table and drawn (default 10)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option(
      "--draw-best", opt->draw_best,
      "write design-1.svg ... of the best designs into this directory (existing ones: see --overwrite and --resume)");
  cmd->add_flag("--svg", opt->svg, "print the best design's SVG (modopt draw) instead of the table");
  cmd->callback([opt]() {
    if (opt->method == "exact" && (opt->budget || opt->form_budget || opt->score_slack))
      throw std::invalid_argument("--budget, --form-budget and --score-slack apply to --method fast and local");
    if (opt->method != "local" && opt->local_budget)
      throw std::invalid_argument("--local-budget applies to --method local");
    if (opt->svg && opt->form.json) throw std::invalid_argument("--svg and --json exclude each other");
    if (opt->wrenches && opt->score_slack)
      throw std::invalid_argument("--score-slack is not used by a wrench-set task: its score is its effort");
    if (opt->overwrite && opt->out.empty() && opt->draw_best.empty())
      throw std::invalid_argument("--overwrite applies to --out and --draw-best");
    run(*opt);
  });
}

}  // namespace modopt::cli
