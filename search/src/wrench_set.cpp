// A search's task wrenches from a CSV file; the format is wrench_set_from_csv's (wrench_text.hpp).
#include "modopt/search/evaluator.hpp"

#include "modopt/text_input.hpp"
#include "modopt/wrench_text.hpp"

namespace modopt::search {

std::vector<Vector6> load_wrench_set(const std::string& path) {
  return wrench_set_from_csv(read_text_file(path, "wrench file"), path);
}

}  // namespace modopt::search
