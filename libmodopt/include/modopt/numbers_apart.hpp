#pragma once
// Two numbers that a message compares ("asks 0.0981 N; the limit is 0.0981 N" must not happen when
// they differ): each printed with the fewest significant digits, from `digits` up to 17, that tell
// them apart. Equal numbers print with `digits`.
#include <string>
#include <utility>

namespace modopt {

std::pair<std::string, std::string> numbers_apart(double a, double b, int digits);

}  // namespace modopt
