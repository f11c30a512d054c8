#pragma once
// Ipopt backends ("ipopt": the box of eq. (6); "ipopt-cone": physical per-module limits).
// Ipopt's headers stay inside ipopt_backend.cpp.
#include "modopt/allocation/allocator.hpp"
#include "modopt/allocation/dock_constraints.hpp"

#include <memory>
#include <optional>

namespace modopt::allocation {
// With `docks`, their rows G x ≤ h(ω) are linear constraints of the NLP.
std::unique_ptr<Allocator> make_ipopt_allocator(const ForceLimits& limits, const Options& options, bool cone,
                                                std::optional<DockConstraints> docks = std::nullopt);
}  // namespace modopt::allocation
