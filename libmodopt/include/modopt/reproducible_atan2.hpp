#pragma once
// atan2 with the same bits wherever it runs: std::atan2's value to within 2 ulp (tested
// against long double's atan2l over a dense grid, with std::atan2's zeros, infinities and NaN),
// from plain IEEE operations in a fixed order (reproducible_atan2_body.hpp). glibc chooses its
// atan2 by CPU when the program loads (an FMA variant on CPUs with FMA), so its last bits
// depend on the machine; the module commands' roll set points use this one instead, in the
// scalar engine and in the batched kernels alike.
namespace modopt {

double reproducible_atan2(double y, double x);

}  // namespace modopt
