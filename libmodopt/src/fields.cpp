#include "modopt/fields.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace modopt {
namespace {

std::string bound_text(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return shortest_text(x);
}

}  // namespace

std::string Range::text() const {
  return std::string(lo_closed ? "[" : "(") + bound_text(lo) + ", " + bound_text(hi) + (hi_closed ? "]" : ")");
}

std::string full_precision(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string shortest_text(double x) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x || std::isnan(x)) break;
  }
  if (std::strchr(text, 'e') && x == std::floor(x) && std::fabs(x) < 1e16) std::snprintf(text, sizeof text, "%.0f", x);
  return text;
}

namespace fields_detail {

void out_of_range(const std::string& name, const Range& range, double value) {
  throw std::invalid_argument(name + " must lie in " + range.text() + ", got " + shortest_text(value));
}

std::string value_text(double x) { return full_precision(x); }

std::string value_text(const Eigen::Vector3d& x) {
  return "(" + full_precision(x[0]) + "," + full_precision(x[1]) + "," + full_precision(x[2]) + ")";
}

}  // namespace fields_detail

std::string field_help(const std::vector<FieldDoc>& docs, const std::string& indent) {
  std::string out;
  for (const FieldDoc& d : docs) {
    out += indent + d.name + (d.unit.empty() ? "" : " [" + d.unit + "]") + ": " + d.description + " (" +
           (d.range.empty() ? "" : (d.kind == "name" ? "one of " : "") + d.range + ", ") + "default " +
           d.default_value + ")\n";
  }
  return out;
}

std::string field_table(const std::vector<FieldDoc>& docs) {
  std::string out = "| name | unit | kind | default | valid | description |\n|---|---|---|---|---|---|\n";
  for (const FieldDoc& d : docs)
    out += "| `" + d.name + "` | " + d.unit + " | " + d.kind + " | " + d.default_value + " | " + d.range + " | " +
           d.description + " |\n";
  return out;
}

}  // namespace modopt
