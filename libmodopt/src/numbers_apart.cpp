#include "modopt/numbers_apart.hpp"

#include <cstdio>

namespace modopt {
namespace {

std::string with_digits(double x, int digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return text;
}

}  // namespace

std::pair<std::string, std::string> numbers_apart(double a, double b, int digits) {
  // 17 significant digits tell any two distinct doubles apart.
  for (int d = digits; d < 17; ++d) {
    std::pair<std::string, std::string> out{with_digits(a, d), with_digits(b, d)};
    if (out.first != out.second || a == b) return out;
  }
  return {with_digits(a, 17), with_digits(b, 17)};
}

}  // namespace modopt
