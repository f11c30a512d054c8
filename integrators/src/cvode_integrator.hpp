#pragma once
// CVODE adapter (SUNDIALS 6, the CVODES build: CVODE with quadratures, which integrate the
// effort and the tracking error). Only this file pair sees SUNDIALS.
#include "modopt/integrators/integrator.hpp"

#include <memory>

namespace modopt::integrators {
std::unique_ptr<Integrator> make_cvode_integrator(OdeSystem& system, const Options& options);
}
