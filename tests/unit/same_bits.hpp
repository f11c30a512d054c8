#pragma once
// Bit-for-bit comparison of doubles, for the tests that hold the SIMD kernels to the scalar code.
#include <cstring>
#include <vector>

namespace modopt::test {

// The same bits, or both NaN (a NaN's sign comes from whichever operand the compiler adds first).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (a != a && b != b); }
inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

}  // namespace modopt::test
