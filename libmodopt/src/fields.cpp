#include "modopt/fields.hpp"

#include <cctype>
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

std::string shortest_numbers(const std::string& text) {
  std::string out;
  auto digit = [&](std::size_t i) { return i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); };
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const bool in_word =
        i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_' || text[i - 1] == '.');
    if (in_word || !(digit(i) || ((c == '-' || c == '+' || c == '.') && digit(i + 1)))) {
      out += text[i++];
      continue;
    }
    char* end = nullptr;
    const double x = std::strtod(text.c_str() + i, &end);
    const std::string number = text.substr(i, static_cast<std::size_t>(end - text.c_str()) - i);
    const bool decimal =
        number.find_first_of(".eE") != std::string::npos && number.find_first_of("xX") == std::string::npos;
    out += decimal ? shortest_text(x) : number;
    i += number.size();
  }
  return out;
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
