#pragma once

namespace modopt::test {

// AddressSanitizer makes flights 10-20x slower: the longest property tests take fewer cases under
// it (scripts/test.sh --sanitize), where the memory checks need the code paths and the Release
// suite checks the property on every case.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderSanitizers = true;
#else
constexpr bool kUnderSanitizers = false;
#endif

}  // namespace modopt::test
