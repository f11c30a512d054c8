#include "modopt/subgroups.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace modopt {
namespace {

bool close(double a, double b, double rel_tol, double scale) { return std::abs(a - b) <= rel_tol * scale; }

// The cells' centroid, in grid units.
std::pair<double, double> centroid(const Form& form) {
  double cx = 0, cy = 0;
  for (const auto& c : form.cells) cx += c.col, cy += c.row;
  return {cx / form.size(), cy / form.size()};
}

// Alg. 2 about the point (cx, cy) in grid units: square rings about it need not follow the grid.
Subgroups subgroups_about(const Form& form, double cx, double cy, double rel_tol) {
  const int n = form.size();
  std::vector<double> layer(n), dist(n);
  double scale = 1.0;
  for (int i = 0; i < n; ++i) {
    const double x = form.cells[i].col - cx, y = form.cells[i].row - cy;
    layer[i] = std::max(std::abs(x), std::abs(y));
    dist[i] = std::hypot(x, y);
    scale = std::max(scale, dist[i]);
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Sort by layer then distance, both descending, ties by index; equal-within-tolerance values
  // must compare equal so that the grouping below sees them adjacent.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (!close(layer[a], layer[b], rel_tol, scale)) return layer[a] > layer[b];
    if (!close(dist[a], dist[b], rel_tol, scale)) return dist[a] > dist[b];
    return false;
  });
  Subgroups groups;
  for (int idx = 0; idx < n; ++idx) {
    const int i = order[idx];
    if (idx > 0) {
      const int prev = groups.back().front();
      if (close(layer[i], layer[prev], rel_tol, scale) && close(dist[i], dist[prev], rel_tol, scale)) {
        groups.back().push_back(i);
        continue;
      }
    }
    groups.push_back({i});
  }
  for (auto& g : groups) std::sort(g.begin(), g.end());
  return groups;
}

}  // namespace

Subgroups create_subgroups(const Form& form, double rel_tol) {
  if (form.cells.empty()) return {};
  const auto [cx, cy] = centroid(form);
  return subgroups_about(form, cx, cy, rel_tol);
}

Subgroups create_subgroups(const Structure& s, double rel_tol) {
  // S is the centroid moved by the payload (centre_of_mass_offset, metres, zero without one, so that
  // the unloaded groups are the form's to the bit).
  const auto [cx, cy] = centroid(s.form());
  const Eigen::Vector3d& c = s.centre_of_mass_offset();
  return subgroups_about(s.form(), cx + c.x() / s.spacing_m(), cy + c.y() / s.spacing_m(), rel_tol);
}

std::string ConfigCount::to_string() const { return fits ? std::to_string(exact) : "2^" + std::to_string(log2); }

ConfigCount exhaustive_count(int n) {
  ConfigCount c;
  if (n < 64) {
    c.exact = std::uint64_t{1} << n;
  } else {
    c.fits = false;
  }
  c.log2 = n;
  return c;
}

ConfigCount subgroup_count(const Subgroups& groups) {
  ConfigCount c;
  for (const auto& g : groups) {
    if (g.size() >= 63)
      throw std::overflow_error("a subgroup of " + std::to_string(g.size()) + " modules has 2^" +
                                std::to_string(g.size()) + " settings, more than a 64-bit count holds");
    c.exact += std::uint64_t{1} << g.size();
  }
  return c;
}

}  // namespace modopt
