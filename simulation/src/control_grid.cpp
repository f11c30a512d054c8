// The control grid of a run (control_grid.hpp).
#include "control_grid.hpp"

#include "modopt/params.hpp"
#include "modopt/simulation/simulator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace modopt::simulation {

long control_steps_for(double duration_s, double rate_hz) {
  const double steps = std::ceil(duration_s * rate_hz - 1e-9);
  if (!(steps <= static_cast<double>(kMaxControlSteps)))
    throw std::invalid_argument("a " + format_number(duration_s) + " s trajectory at " + format_number(rate_hz) +
                                " Hz needs " + format_number(steps) + " control steps (limit " +
                                std::to_string(kMaxControlSteps) + ")");
  return std::max(1L, static_cast<long>(steps));
}

}  // namespace modopt::simulation
