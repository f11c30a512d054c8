#pragma once
// The progress line of `modopt search` on stderr. The rate and the time left come from the rows
// of the last kRecentSeconds, not from the start and not from resumed rows, so they follow a
// search whose configurations get cheaper or dearer as it goes.
#include "modopt/search/search.hpp"

#include <deque>
#include <string>

namespace modopt::cli {

class ProgressMeter {
 public:
  ProgressMeter() = default;
  ProgressMeter(const ProgressMeter&) = delete;
  ProgressMeter& operator=(const ProgressMeter&) = delete;
  // Ends a line left open (a search that stops early, or ends before its upper bound of rows).
  ~ProgressMeter();
  // Redraws at most every kRedrawSeconds, and at the last row.
  void update(const search::Progress& p);
  // A phase before the first row (guided's previews): how far, and the time left at its own rate.
  void phase(const search::PhaseProgress& p);
  // Ends the line when the search stops, whatever its count (guided stops below its upper bound
  // of rows), so that what is printed next starts a line of its own.
  void finish();

 private:
  struct Sample {
    double elapsed_s;
    long evaluated;
  };
  std::deque<Sample> recent_;
  std::string phase_;  // the phase drawn last
  double phase_start_s_ = 0, phase_start_fraction_ = 0;
  int phase_width_ = 0;  // the widest phase line drawn since the last row line
  double last_draw_s_ = -1;
  bool line_open_ = false;
};

}  // namespace modopt::cli
