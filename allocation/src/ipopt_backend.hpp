#pragma once
// Ipopt backends ("ipopt": the box of eq. (6); "ipopt-cone": physical per-module limits).
// Ipopt's headers stay inside ipopt_backend.cpp.
#include "modopt/allocation/allocator.hpp"

#include <memory>

namespace modopt::allocation {
std::unique_ptr<Allocator> make_ipopt_allocator(const ForceLimits& limits, const Options& options, bool cone);
}
