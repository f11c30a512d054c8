#pragma once
// Module configuration k ∈ {0,1}^n (paper Def. 3) written as a bit string: character i is k_i,
// '0' parallel and '1' perpendicular (R_Mi = Rz(k_i π/2)). Enumeration order and tie-breaking
// use the lexicographic order of the string, i.e. k_0 is the most significant bit.
#include <cstdint>
#include <string>
#include <vector>

namespace modopt {

using Config = std::vector<std::uint8_t>;

// Largest n whose 2^n configurations have an index (an unsigned 64-bit count with room to spare).
constexpr int kMaxEnumerableModules = 62;

// Throws std::invalid_argument unless text has exactly n characters, each '0' or '1'.
Config parse_config(const std::string& text, int n);
std::string to_string(const Config& k);
// Throws std::invalid_argument("configuration has 9 bits but the form has 10 modules") unless k has n bits.
void require_config_size(const Config& k, int n);
// The index-th configuration in lexicographic order; throws unless 0 <= n <= kMaxEnumerableModules
// and index < 2^n.
Config config_from_index(std::uint64_t index, int n);
// Inverse of config_from_index; throws for more than kMaxEnumerableModules bits.
std::uint64_t config_index(const Config& k);

}  // namespace modopt
