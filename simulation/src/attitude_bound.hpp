#pragma once
// Where the tracking check's acos can be left out (ClosedLoopRun's batched control update): the
// attitude error is glibc's acos(clamp(c, −1, 1)) of the cosine c from the controller kernel, and
// it decides the check (error ≤ the threshold θ) and the run's maximal attitude error.
// glibc does not promise acos monotone to the last bit, so no cosine is ranked by acos's own
// results. But |d acos/dc| = 1/√(1 − c²) ≥ 1 on [−1, 1], so cosines m apart have true
// arccosines at least m apart, and glibc keeps acos within a few ulp of the true value (its
// manual's accuracy goal; an ulp of a value up to π is 2⁻⁵¹ ≈ 4.4e-16). With m = 1e-9, far
// above those errors and the roundings of cos θ + m: a cosine at least m above cos θ (θ taken
// in [0, π]) passes the check, and one at least m above a cosine whose acos is the maximum
// cannot raise it. Then the acos changes nothing but the observer's sample.
#include <algorithm>
#include <cmath>
#include <limits>

namespace modopt::simulation {

class AttitudeBound {
 public:
  static constexpr double kMargin = 1e-9;
  explicit AttitudeBound(double max_attitude_error_rad)
      : passes_from_(max_attitude_error_rad >= 0 ? std::cos(std::min(max_attitude_error_rad, M_PI)) + kMargin
                                                 : std::numeric_limits<double>::infinity()) {
    start();
  }
  // A new run, whose maximum is 0 = acos(1).
  void start() { skip_from_ = std::max(passes_from_, 1.0 + kMargin); }
  // True when acos(clamp(cosine, −1, 1)) is certain to pass the check and not to raise the
  // maximum (false for NaN).
  bool certain(double cosine) const { return cosine >= skip_from_; }
  // The acos at `cosine` was taken and is now the maximum.
  void maximum_at(double cosine) { skip_from_ = std::max(passes_from_, std::clamp(cosine, -1.0, 1.0) + kMargin); }

 private:
  double passes_from_;  // cos θ + m; infinite (never) for a negative or NaN θ
  double skip_from_;
};

}  // namespace modopt::simulation
