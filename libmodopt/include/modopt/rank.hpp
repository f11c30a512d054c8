#pragma once
// Rank and singularity of a structure configuration (paper Sec. III-B, Fig. 3).
// rank(S(k)) is computed from the singular values of A(k) (same rank as S: only zero columns
// differ) with a relative tolerance: σ_i counts when σ_i > rel_tol · σ_max. The diagnosis is a
// basis of the left null space of S (wrench combinations no force distribution can produce),
// brought to reduced row-echelon form so that each vector reads as a pure direction or a coupling.
#include "modopt/structure.hpp"

#include <string>
#include <vector>

namespace modopt {

// The one default of the rank tolerance (command line, searches, studies).
constexpr double kDefaultRankTol = 1e-9;

struct RankOptions {
  double rel_tol = kDefaultRankTol;
  void validate() const;
};

struct RankReport {
  int rank = 0;
  bool singular = true;             // rank < 6
  Vector6 singular_values;          // descending
  double condition_number = 0;      // σ_max / σ_min (infinite when singular)
  double tolerance = 0;             // the rel_tol used
  std::vector<Vector6> lost_basis;  // left null space, one vector per lost dimension
  std::vector<std::string> lost;    // plain words, one per basis vector
};

RankReport analyze_rank(const Matrix6X& allocation, const RankOptions& options = {});
RankReport analyze_rank(const Structure& s, const Config& k, const RankOptions& options = {});
// Fast rank only (no diagnosis), for pruning inside searches.
int structure_rank(const Matrix6X& allocation, double rel_tol);

// "cannot produce Fx", "Mz is tied to Fx and Fy: Mz = 0.038 m·Fx − 0.038 m·Fy", ...
std::string describe_lost_wrench(const Vector6& v);

}  // namespace modopt
