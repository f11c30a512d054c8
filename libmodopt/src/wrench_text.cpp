#include "modopt/wrench_text.hpp"

#include "modopt/text_input.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace modopt {
namespace {

// The wrench in one line of text; errors start with where.
Vector6 wrench_fields(const std::string& text, const std::string& where) {
  const std::vector<std::string> fields = split_fields(text, ',');
  if (fields.size() != 6)
    throw std::invalid_argument(where + ": expected 6 comma-separated numbers fx,fy,fz,mx,my,mz, got " +
                                std::to_string(fields.size()) + " fields");
  Vector6 w;
  for (int i = 0; i < 6; ++i) w[i] = parse_number(trim(fields[i]), where + ": " + wrench_name(i));
  return w;
}

bool is_name(const std::string& field) {
  std::string lower = field;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  const auto ok = [](unsigned char c) { return std::isalnum(c) || c == '_'; };
  return !field.empty() && std::isalpha(static_cast<unsigned char>(field[0])) &&
         std::all_of(field.begin(), field.end(), ok) && lower != "inf" && lower != "infinity" && lower != "nan";
}

bool is_header(const std::string& line) {
  const std::vector<std::string> fields = split_fields(line, ',');
  return fields.size() == 6 &&
         std::all_of(fields.begin(), fields.end(), [](const std::string& f) { return is_name(trim(f)); });
}

}  // namespace

Vector6 parse_wrench(const std::string& text) { return wrench_fields(text, "wrench " + quote(text)); }

std::vector<Vector6> wrench_set_from_csv(const std::string& text, const std::string& origin) {
  std::vector<Vector6> out;
  bool first = true;
  const std::vector<std::string> lines = split_lines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string line = trim(lines[i]);
    if (line.empty() || line[0] == '#') continue;
    const bool header = first && is_header(line);
    first = false;
    if (!header) out.push_back(wrench_fields(line, origin + ":" + std::to_string(i + 1)));
  }
  if (out.empty()) throw std::invalid_argument(origin + ": no wrenches");
  return out;
}

}  // namespace modopt
