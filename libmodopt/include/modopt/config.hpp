#pragma once
// Module configuration k ∈ {0,1}^n (paper Def. 3) written as a bit string: character i is k_i,
// '0' parallel and '1' perpendicular (R_Mi = Rz(k_i π/2)). Enumeration order and tie-breaking
// use the lexicographic order of the string, i.e. k_0 is the most significant bit.
#include <cstdint>
#include <string>
#include <vector>

namespace modopt {

using Config = std::vector<std::uint8_t>;

// Throws std::invalid_argument unless text has exactly n characters, each '0' or '1'.
Config parse_config(const std::string& text, int n);
std::string to_string(const Config& k);
// The index-th configuration in lexicographic order (n <= 62).
Config config_from_index(std::uint64_t index, int n);
std::uint64_t config_index(const Config& k);

}  // namespace modopt
