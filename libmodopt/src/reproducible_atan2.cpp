#include "modopt/reproducible_atan2.hpp"

#include "modopt/reproducible_atan2_body.hpp"

namespace modopt {

double reproducible_atan2(double y, double x) { return detail::reproducible_atan2_ops<detail::ScalarOps>(y, x); }

}  // namespace modopt
