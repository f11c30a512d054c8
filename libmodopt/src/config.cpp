#include "modopt/config.hpp"

#include <stdexcept>

namespace modopt {

Config parse_config(const std::string& text, int n) {
  if (static_cast<int>(text.size()) != n)
    throw std::invalid_argument("configuration '" + text + "' has " + std::to_string(text.size()) +
                                " bits but the form has " + std::to_string(n) + " modules");
  Config k(n);
  for (int i = 0; i < n; ++i) {
    if (text[i] != '0' && text[i] != '1')
      throw std::invalid_argument("configuration '" + text + "': bit " + std::to_string(i) +
                                  " is '" + std::string(1, text[i]) + "', expected 0 or 1");
    k[i] = text[i] == '1';
  }
  return k;
}

std::string to_string(const Config& k) {
  std::string s(k.size(), '0');
  for (std::size_t i = 0; i < k.size(); ++i) s[i] = k[i] ? '1' : '0';
  return s;
}

Config config_from_index(std::uint64_t index, int n) {
  if (n > 62) throw std::invalid_argument("configurations of more than 62 modules cannot be enumerated");
  Config k(n);
  for (int i = 0; i < n; ++i) k[i] = (index >> (n - 1 - i)) & 1U;
  return k;
}

std::uint64_t config_index(const Config& k) {
  std::uint64_t index = 0;
  for (auto bit : k) index = (index << 1) | bit;
  return index;
}

}  // namespace modopt
