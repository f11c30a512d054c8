#pragma once
// A design's results file: one row per form searched, written (and handed to the kernel) as each
// form's search ends, after a stamp of "# key: value" lines as in search results files
// (search/results_file.hpp): the modules, module parameters, task and design settings at full
// precision. --resume checks every stamp line, naming the first that differs, drops a last row
// cut short by a kill, and continues. The writer holds an exclusive lock on the file.
//
// Columns: form_index, cells ("col:row ..."), surrogate and score (empty in exact mode),
// configurations_considered, configurations_simulated, search_wall_time_s, then the best row's
// columns of a search results file (search::kResultsColumns: bits, rank, outcome, reason,
// effort_n_s, time_reached_s, control_steps, the margins with peak_dock_utilisation, wall_time_s).
#include "modopt/design/design.hpp"
#include "modopt/output_file.hpp"
#include "modopt/search/results_file.hpp"

#include <optional>
#include <string>
#include <vector>

namespace modopt::design {

extern const std::string kDesignColumns;

class DesignFile {
 public:
  // As search::ResultsWriter: resume = false needs a new file unless overwrite; resume = true
  // continues a file with the same stamp (a missing one is started). Throws std::invalid_argument
  // for a refused file, IoError when I/O fails.
  DesignFile(const std::string& path, const search::ResultsStamp& stamp, bool resume, bool overwrite);
  DesignFile(const DesignFile&) = delete;
  DesignFile& operator=(const DesignFile&) = delete;
  ~DesignFile();
  const std::vector<Design>& resumed() const { return resumed_; }  // in file order
  void write(const Design& d);                                     // throws IoError when the write fails

 private:
  std::string path_;
  ResumeNote note_;  // an interrupted CLI says that --resume continues the file
  int fd_ = -1;
  std::optional<WriteLock> lock_;  // on fd_
  std::vector<Design> resumed_;
};

// One row as written (no newline), and its inverse (throws std::invalid_argument).
std::string format_design(const Design& d);
Design parse_design(const std::string& line);

}  // namespace modopt::design
