#include "modopt/params.hpp"

#include <cmath>
#include <stdexcept>

namespace modopt {

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

void require_positive(double value, const std::string& name) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(name + " must be a finite positive number (got " + format_number(value) + ")");
}

double ModuleParams::fy_max_n() const { return fz_max_n() * std::sin(roll_limit_rad); }

std::string ModuleParams::describe() const { return describe_fields(*this); }

}  // namespace modopt
