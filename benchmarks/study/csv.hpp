#pragma once
// Long-format CSV for the studies: one row per (instance, method, repeat), written and flushed
// as soon as it is known, so an interrupted study keeps every finished row. The file opens with
// "# key: value" lines that stamp the study, the suite, the mode, the effective parameters and
// the machine, then one header line of column names.
#include "suite.hpp"

#include <fstream>
#include <string>
#include <vector>

namespace modopt::study {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, const Suite& suite, std::vector<std::string> columns);
  // One cell per column, in column order; throws std::logic_error on a count mismatch.
  void row(const std::vector<std::string>& cells);

 private:
  std::string path_;
  std::ofstream out_;
  std::vector<std::string> columns_;
};

// Cells: numbers with 9 significant digits ("inf", "nan" kept as such), empty for "not measured".
std::string cell(double x);
std::string cell(long x);
std::string cell(int x);
// A cell, empty when not measured (NaN: nothing compared, no optimum, no limit).
std::string measured(double x);
// A number with 17 significant digits, which reads back as the same double: for cells that
// other cells are computed from (ranks, thresholds).
std::string cell_exact(double x);

// A second CSV beside `out`: "runs.csv" with "_partition" is "runs_partition.csv".
std::string companion_csv(const std::string& out, const std::string& suffix);

}  // namespace modopt::study
