// parse_row (a results file's rows, read on --resume): an accepted row writes back as a row that
// reads the same, and only a completed row has an effort.
#include "modopt/search/results_row.hpp"
#include "fuzz_support.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return modopt::fuzz::run(data, size, [](const std::string& text) {
    const modopt::search::Row row = modopt::search::parse_row(text);
    modopt::fuzz::require(row.run.completed() == std::isfinite(row.run.effort_n_s), "an effort exactly when completed");
    const modopt::search::Row again = modopt::search::parse_row(modopt::search::format_row(row));
    modopt::fuzz::require(modopt::search::format_row(again) == modopt::search::format_row(row),
                          "a row reads back from its own text");
  });
}
