#include "instances.hpp"

#include "modopt/form.hpp"
#include "modopt/rank.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace modopt::study {

ParameterSet parameters_of(const Suite& suite) {
  if (!suite.params.contains("parameters")) return {};
  return load_parameter_file(suite.resolve(suite.string("parameters")));
}

Structure structure_from(const Suite& suite, const std::string& form) {
  return Structure(load_form(suite.resolve(form)), parameters_of(suite).module);
}

simulation::Options simulation_options_of(const Suite& suite) {
  const ParameterSet p = parameters_of(suite);
  simulation::Options o;
  o.gains = p.controller;
  o.roll_gains = p.roll;
  return o;
}

Config reference_config(const Structure& s, double rank_tol) {
  const int n = s.size();
  auto full_rank = [&](const Config& k) { return structure_rank(allocation_matrix(s, k), rank_tol) == 6; };
  Config k(n);
  for (int i = 0; i < n; ++i) k[i] = (s.form().cells[i].col + s.form().cells[i].row) % 2;
  if (full_rank(k)) return k;
  for (int i = 0; i < n; ++i) k[i] = i % 2;
  if (full_rank(k)) return k;
  if (n <= 20)
    for (std::uint64_t i = 0; i < (std::uint64_t{1} << n); ++i)
      if (full_rank(k = config_from_index(i, n))) return k;
  throw std::invalid_argument("form '" + s.form().name + "' has no full-rank configuration to fly");
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

}  // namespace modopt::study
