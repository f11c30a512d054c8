#pragma once
// Wrenches written as text, "fx,fy,fz,mx,my,mz" in frame S (N, N m): alone, as the command
// line's --wrench, or one a line in a CSV file, a search's task wrenches. Each of the 6 fields is
// a finite decimal number (text_input.hpp), spaces around it allowed; nothing else is.
#include "modopt/structure.hpp"

#include <string>
#include <vector>

namespace modopt {

// Throws std::invalid_argument naming the field and the problem.
Vector6 parse_wrench(const std::string& text);
// One wrench a line. Blank lines and lines starting with '#' are skipped; the first other line may
// be a header of 6 column names (a field that starts with a letter, other than "inf" and "nan",
// is a name): fx, fy, fz, mx, my, mz in any order and any case, each once, and the rows are read
// in the header's order; other names are refused. CRLF reads like LF. Throws
// std::invalid_argument naming origin:line, or origin when there is no wrench.
std::vector<Vector6> wrench_set_from_csv(const std::string& text, const std::string& origin);

}  // namespace modopt
