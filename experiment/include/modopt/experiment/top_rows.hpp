#pragma once
// The K completed configurations of least effort of a search (`modopt search --top K`, Python's
// search(top=K)) and whether the effort tells them apart at all: an effort is only as accurate as
// the integrator that computed it (effort_accuracy), so configurations closer than that are a tie.
#include "modopt/experiment/effort_accuracy.hpp"
#include "modopt/experiment/experiment.hpp"
#include "modopt/search/search.hpp"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace modopt::experiment {

// The k completed rows of least effort seen so far (ties by bits), holding only those.
class TopRows {
 public:
  explicit TopRows(std::size_t k) : k_(k) {}
  void add(const search::Row& row);
  const std::vector<search::Row>& rows() const { return rows_; }  // least effort first

 private:
  std::size_t k_;
  std::vector<search::Row> rows_;
};

// Which runs a top list ranks. A method that stops runs at a bound (exhaustive-bound) or flies a
// part of the space (subgroup, guided, the -rank methods) ranks only the runs it flew to the end:
// its rank 1 is its best, but a stopped or unflown configuration may lie between its ranks or
// within the effort's accuracy of its best.
struct TopScope {
  long stopped_at_bound = 0;        // worse than the best by an amount not measured
  long flown = 0;                   // configurations simulated
  bool every_configuration = true;  // flown == 2^n
};
TopScope top_scope(const search::Result& r, int modules);

// How many of `top` (from the best) lie within the accuracy of the best effort.
int within_accuracy(const std::vector<search::Row>& top, double relative);

// {"configurations": [rows as to_json], "effort_accuracy_relative", "effort_accuracy_source",
//  "within_accuracy_of_best", "ranks_among", "configurations_flown", "stopped_at_bound"}.
nlohmann::json top_json(const std::vector<search::Row>& top, const EffortAccuracy& accuracy, const TopScope& scope);

}  // namespace modopt::experiment
