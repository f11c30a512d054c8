#pragma once
// Search results as CSV, one row per configuration, written (and flushed) as each is known.
// The file opens with a stamp: "# key: value" lines that identify the experiment exactly (form
// cells and spacing, module parameters, the task with every setting that changes a row at full
// precision and files by content hash, the method and its rank tolerance). --resume checks every
// stamp line and refuses a file whose stamp differs, naming the field; it then continues after
// the last complete row. The rows of a resumed file are checked and counted when it is opened,
// and read again on demand (for_each_row), never all held: a 2^20-row file is about 100 MB. The writer holds an
// exclusive lock on the file, so a second process writing the same file is refused instead of interleaving rows. The
// rows' columns: results_row.hpp.
#include "modopt/output_file.hpp"
#include "modopt/search/results_row.hpp"
#include "modopt/search/search.hpp"

#include <sys/types.h>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace modopt::search {

// Ordered (key, value) pairs; values are single lines.
struct ResultsStamp {
  std::vector<std::pair<std::string, std::string>> fields;
};
// The lines that identify the structure: form, modules, spacing_m, module and, only when it has
// one, payload (the first lines of make_stamp and of a `simulate --out` file).
ResultsStamp structure_stamp(const Structure& s);
// Each field as a "# key: value" line, newline-terminated.
std::string stamp_text(const ResultsStamp& stamp);
// The stamp of a search of `s` with `evaluator` and `options`: structure_stamp, task, method.
ResultsStamp make_stamp(const Structure& s, const Evaluator& evaluator, const Options& options);

// Why a resumed file's stamp line (without its newline) does not stand for `field` of this run's
// stamp, or "" when it does: the payload's presence said plainly, a different value led by the
// settings that differ ("rate_hz: file 200, this search 201"), then both values. `run` names
// this run ("this search", "this design"). Results and design files refuse with it.
std::string stamp_line_mismatch(const std::string& line, const std::pair<std::string, std::string>& field,
                                const std::string& run);

extern const char* const kResultsColumns;
extern const char* const kResultsColumnsWithoutMargins;  // files written before the margins

class ResultsWriter {
 public:
  // resume = false: the file must not exist unless overwrite. resume = true: an existing file
  // must match `stamp` (its rows are read by for_each_row and new rows are appended); a missing
  // one is started; resume and overwrite together are refused. Throws std::invalid_argument for a refused file, IoError
  // when I/O fails.
  ResultsWriter(const std::string& path, const ResultsStamp& stamp, bool resume, bool overwrite);
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  // The rows the file held when it was opened, in file order (Options::resume_from).
  long resumed_rows() const { return resumed_; }
  // False when it resumed a file written before the margins: its rows go on without them.
  bool writes_margins() const { return margins_; }
  void for_each_row(const RowVisitor& visit) const;
  std::vector<Row> rows() const;  // all of them at once, for small searches
  // Appends one row and hands it to the kernel; throws IoError when the write fails.
  void write(const Row& row);

 private:
  void write_text(const std::string& text);
  // Closes (and so unlocks) on every exit, including a constructor that throws.
  struct Descriptor {
    int fd = -1;
    ~Descriptor();
  };
  std::string path_;
  ResumeNote note_;  // an interrupted CLI says that --resume continues the file
  Descriptor fd_;
  std::optional<WriteLock> lock_;        // on fd_, released before it closes
  off_t rows_begin_ = 0, rows_end_ = 0;  // the resumed rows' bytes
  long resumed_ = 0;
  bool margins_ = true;
};

}  // namespace modopt::search
