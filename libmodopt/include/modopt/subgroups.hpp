#pragma once
// CreateSubGroups (paper Alg. 2, as read in docs/conventions.md) and the configuration counts of
// Fig. 8. Layer ℓ of module i is max(|x_i|, |y_i|) in grid units about S; layers are visited
// outermost first, and within a layer modules at equal distance to S form one subgroup,
// farthest first. Equalities use a relative tolerance.
#include "modopt/form.hpp"
#include "modopt/structure.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace modopt {

using Subgroups = std::vector<std::vector<int>>;  // module indices, in search order

constexpr double kSubgroupRelTol = 1e-9;

// About the centroid of the cells: S of the form without a payload.
Subgroups create_subgroups(const Form& form, double rel_tol = kSubgroupRelTol);
// About S of the structure, its centre of mass: a payload off the centroid moves the rings, and
// modules symmetric about the centroid but not about S fall into different subgroups. Without a
// payload the form's groups.
Subgroups create_subgroups(const Structure& s, double rel_tol = kSubgroupRelTol);

// A number of configurations that may not fit 64 bits (2^n for large n).
struct ConfigCount {
  std::uint64_t exact = 0;  // valid when fits
  bool fits = true;
  int log2 = 0;  // when !fits, the count is 2^log2
  std::string to_string() const;
};

ConfigCount exhaustive_count(int n);
ConfigCount subgroup_count(const Subgroups& groups);  // Σ 2^|G|

}  // namespace modopt
