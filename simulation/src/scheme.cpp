#include "modopt/simulation/scheme.hpp"

#include "modopt/params.hpp"

#include <stdexcept>

namespace modopt::simulation {

const char* to_string(Scheme s) {
  switch (s) {
    case Scheme::split: return "split";
    case Scheme::rk4: return "rk4";
    case Scheme::cvode: return "cvode";
    case Scheme::cvode_bdf: return "cvode-bdf";
    case Scheme::cvode_dense: return "cvode-dense";
    case Scheme::cvode_klu: return "cvode-klu";
  }
  return "?";
}

std::vector<std::string> scheme_names() {
  std::vector<std::string> names;
  for (int s = 0; s <= static_cast<int>(kLastScheme); ++s) names.push_back(to_string(static_cast<Scheme>(s)));
  return names;
}

Scheme parse_scheme(const std::string& name) {
  for (int s = 0; s <= static_cast<int>(kLastScheme); ++s)
    if (name == to_string(static_cast<Scheme>(s))) return static_cast<Scheme>(s);
  throw std::invalid_argument("unknown integrator '" + name + "' (known: " + join_names(scheme_names()) + ")");
}

}  // namespace modopt::simulation
