#include "modopt/experiment/run.hpp"

#include "modopt/form.hpp"
#include "modopt/text_input.hpp"

#include <stdexcept>

namespace modopt::experiment {

void validate_search(const Experiment& e) {
  e.validate();
  if (!e.config.empty())
    throw std::invalid_argument("config " + quote(e.config) +
                                " is not used by search: a search considers the configurations of its method; "
                                "config is the one simulate flies");
}

PreparedSearch prepare_search(const Experiment& e) {
  validate_search(e);
  if (e.form.empty()) throw std::invalid_argument("the experiment has no form (a file or spec such as rect:2x5)");
  return prepare_search(e, make_structure(e));
}

PreparedSearch prepare_search(const Experiment& e, const Structure& structure) {
  validate_search(e);
  PreparedSearch p;
  p.structure = std::make_unique<Structure>(structure);
  p.options = e.search;
  // The default budget given by its number is the default: the same rows, so the same stamp.
  search::Options by_default = p.options;
  by_default.budget = 0;
  if (p.options.budget == search::guided_budget(by_default, structure.size())) p.options.budget = 0;
  search::check_search_size(p.options.method, structure.size());  // before a file or an estimate
  if (!e.wrenches.empty()) {
    p.evaluator = search::make_wrench_set_evaluator(*p.structure, search::load_wrench_set(e.wrenches),
                                                    e.simulation.allocator, e.wrenches, e.simulation.allocation);
  } else {
    p.trajectory = load_trajectory(e.trajectory);
    p.evaluator = search::make_simulate_evaluator(*p.structure, *p.trajectory, as_flown(e.simulation));
  }
  return p;
}

search::Result run_search(const PreparedSearch& p, const SearchRun& run) {
  if (run.resume && run.out.empty()) throw std::invalid_argument("resume needs a results file");
  search::Options so = p.options;
  so.remote = run.remote;
  so.on_progress = run.on_progress;
  so.on_phase = run.on_phase;
  so.poll = run.poll;
  std::unique_ptr<search::ResultsWriter> writer;
  if (!run.out.empty()) {
    writer = std::make_unique<search::ResultsWriter>(run.out, p.stamp(), run.resume, run.overwrite);
    so.resume_from = [&](const search::RowVisitor& visit) {
      writer->for_each_row([&](const search::Row& r) {
        if (run.on_resumed_row) run.on_resumed_row(r);
        visit(r);
      });
    };
  }
  so.on_row = [&](const search::Row& r) {
    if (writer) writer->write(r);
    if (run.on_row) run.on_row(r);
  };
  if (run.before_run) run.before_run(writer ? writer->resumed_rows() : 0);
  return search::run_search(*p.structure, *p.evaluator, so);
}

}  // namespace modopt::experiment
