// bench_design: the structure design of modopt design (design/) for each number of modules along
// each task of the suite: the best form and configuration of fast mode, and of exact mode where
// the suite's "exact_max_modules" allows, the gap between them, forms screened, probed and
// searched, configurations simulated, wall and CPU time; local mode for the suite's
// "local_modules" (past enumeration); and the best rectangle of the same n (the most square
// r x c = n, searched exhaustively) against the best form. With "designs_dir", each row's designs
// (every form searched, design_file.hpp) go to DIR/TASK-N-MODE.csv.
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/design/design.hpp"
#include "modopt/experiment/run.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>

namespace {

using namespace modopt;

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// The most square rectangle of n cells (a line when n is prime): its exhaustive optimum.
std::pair<std::string, double> best_rectangle(const experiment::Experiment& task, int n) {
  int rows = 1;
  for (int r = 1; r * r <= n; ++r)
    if (n % r == 0) rows = r;
  experiment::Experiment e = task;
  e.search.method = search::Method::exhaustive_bound;
  e.form = "rect:" + std::to_string(rows) + "x" + std::to_string(n / rows);
  const experiment::PreparedSearch p = experiment::prepare_search(e);
  const search::Result r = search::run_search(*p.structure, *p.evaluator, p.options);
  return {e.form, r.best_effort.value_or(NAN)};
}

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  std::vector<int> modules = study::counts_in(suite.params, "modules", suite.path);
  // A suite may leave local mode out (a run of chosen rows).
  const std::vector<int> local_modules = suite.params.contains("local_modules")
                                             ? study::counts_in(suite.params, "local_modules", suite.path)
                                             : std::vector<int>{};
  modules.insert(modules.end(), local_modules.begin(), local_modules.end());
  const int exact_max = suite.count("exact_max_modules"), threads = suite.count("threads");
  // A suite may keep every row's designs (one results file per row, design_file.hpp) in a directory.
  const std::string designs_dir = suite.params.contains("designs_dir")
                                      ? suite.resolve(study::string_in(suite.params, "designs_dir", suite.path))
                                      : "";
  if (!designs_dir.empty()) std::filesystem::create_directories(designs_dir);
  const nlohmann::json& tasks = suite.at("tasks");
  for (const auto& t : tasks) study::check_keys(t, {"name", "trajectory", "wrenches"}, suite.path + " (a task)");
  const ParameterSet parameters = study::parameters_of(suite);
  study::CsvWriter csv(ctx.out, suite,
                       {"task",
                        "n",
                        "mode",
                        "forms_candidate",
                        "forms_screened",
                        "forms_probed",
                        "local_moves",
                        "forms_searched",
                        "stop_reason",
                        "configurations_simulated",
                        "best_form_index",
                        "best_cells",
                        "best_bits",
                        "best_rank",
                        "best_effort_n_s",
                        "effort_per_module_n_s",
                        "exact_effort_n_s",
                        "gap_percent",
                        "rectangle",
                        "rectangle_effort_n_s",
                        "rectangle_excess_percent",
                        "screen_wall_s",
                        "wall_s",
                        "cpu_s"});
  long done = 0;
  const long total = static_cast<long>(tasks.size() * modules.size());
  for (const auto& t : tasks) {
    const std::string name = study::string_in(t, "name", suite.path);
    experiment::Experiment task;
    task.module = parameters.module;
    task.simulation = study::simulation_options_of(suite);
    task.search.threads = threads;
    if (t.contains("wrenches")) task.wrenches = suite.resolve(study::string_in(t, "wrenches", suite.path));
    else task.trajectory = suite.resolve(study::string_in(t, "trajectory", suite.path));
    for (int n : modules) {
      const auto [rectangle, rectangle_effort] = best_rectangle(task, n);
      double exact_effort = NAN;
      const bool local = std::find(local_modules.begin(), local_modules.end(), n) != local_modules.end();
      for (const design::Mode mode : {design::Mode::exact, design::Mode::fast, design::Mode::local}) {
        if ((mode == design::Mode::exact && n > exact_max) || (mode == design::Mode::local) != local) continue;
        design::Options o;
        o.modules = n;
        o.mode = mode;
        const double cpu_start = cpu_seconds();
        design::Run files;
        if (!designs_dir.empty()) {
          files.out = designs_dir + "/" + name + "-" + std::to_string(n) + "-" + design::to_string(mode) + ".csv";
          files.overwrite = true;
        }
        const design::Summary s = design::run_design(task, o, files);
        const double cpu = cpu_seconds() - cpu_start;
        const design::Design* best = !s.ranked.empty() && s.ranked.front().completed() ? &s.ranked.front() : nullptr;
        const double effort = best ? best->best.run.effort_n_s : NAN;
        if (mode == design::Mode::exact) exact_effort = effort;
        csv.row({name,
                 study::cell(n),
                 design::to_string(mode),
                 study::cell(s.forms_candidate),
                 study::cell(s.forms_screened),
                 study::cell(s.forms_probed),
                 study::cell(s.local_moves),
                 study::cell(s.forms_searched),
                 s.stop_reason,
                 study::cell(s.configurations_simulated),
                 best ? study::cell(best->form_index) : "",
                 best ? design::cells_text(best->cells) : "",
                 best ? best->best.bits : "",
                 best ? study::cell(best->best.rank) : "",
                 study::cell(effort),
                 study::cell(effort / n),
                 study::cell(exact_effort),
                 study::cell(100 * (effort - exact_effort) / exact_effort),
                 rectangle,
                 study::cell(rectangle_effort),
                 study::cell(100 * (rectangle_effort - effort) / effort),
                 study::cell(s.screen_wall_time_s),
                 study::cell(s.wall_time_s),
                 study::cell(cpu)});
      }
      ctx.progress(++done, total, name + " n = " + std::to_string(n));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{"bench_design",
                              "Structure design (form and configuration) per number of modules and task: fast against "
                              "exact mode, forms and configurations searched, time; writes long-format CSV.",
                              {"designs_dir", "exact_max_modules", "local_modules", "modules", "tasks", "threads"},
                              {}};
  return study::run_study(argc, argv, spec, run);
}
