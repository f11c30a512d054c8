#pragma once
// Search results as CSV, one row per configuration, written (and flushed) as each is known.
// A header of "# key: value" lines stamps the form, task and method; --resume checks them and
// continues after the last complete row.
#include "modopt/search/search.hpp"

#include <fstream>
#include <string>
#include <vector>

namespace modopt::search {

struct ResultsStamp {
  std::string form, task, method;
};

class ResultsWriter {
 public:
  // resume = false: the file must not exist unless overwrite. resume = true: the file must
  // match `stamp`; its rows are returned by rows() and new rows are appended.
  ResultsWriter(const std::string& path, const ResultsStamp& stamp, bool resume, bool overwrite);
  const std::vector<Row>& rows() const { return rows_; }
  void write(const Row& row);

 private:
  std::string path_;
  std::ofstream out_;
  std::vector<Row> rows_;
};

extern const char* const kResultsColumns;

}  // namespace modopt::search
