#pragma once
// The static surrogate (Evaluator::surrogate): Σ over wrenches of dt · ‖u‖ of each wrench's
// static distribution, +inf when one cannot be allocated. One set_matrix (one factorisation) per
// configuration; then the allocator's fast path (interior_path.hpp) for every wrench at once,
// part by part, and the exact solver only for the parts whose minimum-norm solution leaves the
// box. What the fast path accepted is handed back through solve_forces_found, so each wrench
// gets solve_forces's distribution and the warm start of the wrench before it, as a solve per
// wrench would.
#include "modopt/allocation/allocator.hpp"
#include "modopt/outcome.hpp"
#include "modopt/structure.hpp"

#include <vector>

namespace modopt::search {

// ‖u‖ of a static distribution: each module's thrust ‖F_i‖ split evenly over its 4 rotors.
double static_rotor_norm(const Eigen::VectorXd& forces);

// Adds a static distribution's margins to r (the first call sets them): each rotor at ‖F_i‖/4
// against f_max, and the roll atan2(|Fy_i|, Fz_i) each module is asked, which the box of eq. (6)
// lets pass the roll limit (the module itself stops at it).
void add_static_margins(const Eigen::VectorXd& forces, const ModuleParams& module, RunSummary& r);

// static_cost's storage, reused from configuration to configuration.
struct StaticCostBuffers {
  Matrix6X a;
  allocation::Result result;
  struct Part {                        // the fast path's values for every wrench, the wrench the inner index
    std::vector<double> w, lambda;     // 3 x J
    std::vector<double> x;             // n x J
    std::vector<double> accepted;      // J: 1 where the fast path holds
  } part[2];                           // vertical, lateral (interior_path.hpp)
  std::vector<double> scale, squares;  // J, J (Σ x² over both parts)
};

double static_cost(const Structure& s, allocation::Allocator& alloc, const Config& k, const std::vector<Vector6>& ws,
                   double dt, StaticCostBuffers& buffers);

}  // namespace modopt::search
