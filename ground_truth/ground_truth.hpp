#pragma once
// Stored exhaustive ground truth (data/ground_truth/): `modopt search --method exhaustive --out`
// results files, gzipped. A file is used only when its stamp is exactly the stamp of the search
// asked for (form, module, task, method), so a stale or misplaced file is refused instead of
// silently giving a wrong optimum. A library of its own (not installed), so that the tests read
// the files without linking the studies (benchmarks/), which write them too.
#include "modopt/search/results_file.hpp"

#include <string>
#include <vector>

namespace modopt::ground_truth {

// Rows of a stored results file (.csv or .csv.gz). Throws std::invalid_argument naming the file
// and the first stamp field that differs from `expected` ("task is ..., expected ..."), or the
// malformed line.
std::vector<search::Row> read(const std::string& path, const search::ResultsStamp& expected);

// Compresses `from` into `to` (gzip) and removes `from`; throws IoError when I/O fails.
void gzip_file(const std::string& from, const std::string& to);

}  // namespace modopt::ground_truth
