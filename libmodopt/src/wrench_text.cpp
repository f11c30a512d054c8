#include "modopt/wrench_text.hpp"

#include "modopt/text_input.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>

namespace modopt {
namespace {

// Field j of a line holds component column[j] of the wrench (0 Fx, ..., 5 Mz).
using Columns = std::array<int, 6>;
constexpr Columns kInOrder = {0, 1, 2, 3, 4, 5};

// The wrench in one line of text; errors start with where.
Vector6 wrench_fields(const std::string& text, const std::string& where, const Columns& column = kInOrder) {
  const std::vector<std::string> fields = split_fields(text, ',');
  if (fields.size() != 6)
    throw std::invalid_argument(where + ": expected 6 comma-separated numbers fx,fy,fz,mx,my,mz, got " +
                                std::to_string(fields.size()) + " fields");
  Vector6 w;
  for (int j = 0; j < 6; ++j) w[column[j]] = parse_number(trim(fields[j]), where + ": " + wrench_name(column[j]));
  return w;
}

bool is_name(const std::string& field) {
  const std::string lower = lowercase(field);
  const auto ok = [](unsigned char c) { return std::isalnum(c) || c == '_'; };
  return !field.empty() && std::isalpha(static_cast<unsigned char>(field[0])) &&
         std::all_of(field.begin(), field.end(), ok) && lower != "inf" && lower != "infinity" && lower != "nan";
}

bool is_header(const std::string& line) {
  const std::vector<std::string> fields = split_fields(line, ',');
  return fields.size() == 6 &&
         std::all_of(fields.begin(), fields.end(), [](const std::string& f) { return is_name(trim(f)); });
}

// The component each header column names, in any order; a header that is not the six names once
// each is refused, since reading its columns as fx,fy,fz,mx,my,mz would silently swap them.
Columns header_columns(const std::string& line, const std::string& where) {
  const std::vector<std::string> fields = split_fields(line, ',');
  Columns column{};
  std::array<bool, 6> seen{};
  for (int j = 0; j < 6; ++j) {
    const std::string name = lowercase(trim(fields[j]));
    int c = 0;
    while (c < 6 && lowercase(wrench_name(c)) != name) ++c;
    if (c == 6)
      throw std::invalid_argument(where + ": unknown column " + quote(trim(fields[j])) +
                                  " (known: fx, fy, fz, mx, my, mz)");
    if (seen[c]) throw std::invalid_argument(where + ": column " + quote(trim(fields[j])) + " appears twice");
    seen[c] = true;
    column[j] = c;
  }
  return column;
}

}  // namespace

Vector6 parse_wrench(const std::string& text) { return wrench_fields(text, "wrench " + quote(text)); }

std::vector<Vector6> wrench_set_from_csv(const std::string& text, const std::string& origin) {
  std::vector<Vector6> out;
  bool first = true;
  Columns column = kInOrder;
  const std::vector<std::string> lines = split_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string line = trim(lines[i]), where = origin + ":" + std::to_string(i + 1);
    if (line.empty() || line[0] == '#') continue;
    const bool header = first && is_header(line);
    first = false;
    if (header) column = header_columns(line, where);
    else out.push_back(wrench_fields(line, where, column));
  }
  if (out.empty()) throw std::invalid_argument(origin + ": no wrenches");
  return out;
}

}  // namespace modopt
