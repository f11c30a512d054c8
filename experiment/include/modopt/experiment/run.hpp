#pragma once
// An experiment's search from set-up to result, in one place for the command line and Python
// (as Ceres has one Solve): prepare_search checks everything and builds the structure, task and
// evaluator without touching a file; run_search opens the results file (stamp, refusals, resume),
// streams the resumed rows into the search without holding them, writes each new row as it is
// known, and returns the result. Memory does not grow with 2^n unless a caller keeps the rows.
#include "modopt/experiment/experiment.hpp"
#include "modopt/search/evaluator.hpp"
#include "modopt/search/results_file.hpp"
#include "modopt/search/search.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <functional>
#include <memory>
#include <string>

namespace modopt::experiment {

struct PreparedSearch {
  std::unique_ptr<Structure> structure;
  std::unique_ptr<Trajectory> trajectory;  // null for a wrench-set task
  std::unique_ptr<search::Evaluator> evaluator;
  search::Options options;  // the experiment's settings, no callbacks
  search::ResultsStamp stamp() const { return search::make_stamp(*structure, *evaluator, options); }
};

// e.validate(), and the setting a search does not use refused once given: config, the
// configuration simulate flies (a search considers the configurations of its method).
void validate_search(const Experiment& e);

// Throws std::invalid_argument for bad input (no form, a bad file, a payload off the form, a
// setting out of range, one validate_search refuses, a method past its size limit):
// --print-experiment refuses what the run refuses by calling it.
PreparedSearch prepare_search(const Experiment& e);
// The same on a structure already built (Python's modopt.Structure): e.form and e.module unused.
PreparedSearch prepare_search(const Experiment& e, const Structure& structure);

struct SearchRun {
  std::string out;  // results file; empty: none
  bool resume = false, overwrite = false;
  search::RemoteWorkers* remote = nullptr;
  // Each row taken from the results file (resume), and each new row once it is written.
  std::function<void(const search::Row&)> on_resumed_row, on_row;
  std::function<void(const search::Progress&)> on_progress;
  std::function<void(const search::PhaseProgress&)> on_phase;  // search::Options::on_phase
  std::function<void()> poll;                                  // search::Options::poll: during work that emits no rows
  // Once the results file is open, before anything is evaluated: the rows it already holds.
  std::function<void(long resumed_rows)> before_run;
};

// Throws std::invalid_argument for a refused results file, IoError for failed I/O, and what a
// callback throws (after every row before it was delivered).
search::Result run_search(const PreparedSearch& prepared, const SearchRun& run);

}  // namespace modopt::experiment
