#include "modopt/config.hpp"

#include "modopt/text_input.hpp"

#include <stdexcept>

namespace modopt {
namespace {

void require_enumerable(long long n) {
  if (n < 0 || n > kMaxEnumerableModules)
    throw std::invalid_argument("configurations of " + std::to_string(n) + " modules cannot be enumerated (0 to " +
                                std::to_string(kMaxEnumerableModules) + " modules)");
}

}  // namespace

Config parse_config(const std::string& text, int n) {
  if (n < 0 || text.size() != static_cast<std::size_t>(n))
    throw std::invalid_argument("configuration " + quote(text) + " has " + std::to_string(text.size()) +
                                " bits but the form has " + std::to_string(n) + " modules");
  Config k(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '0' && text[i] != '1')
      throw std::invalid_argument("configuration " + quote(text) + ": bit " + std::to_string(i) + " is " +
                                  quote(std::string(1, text[i])) + ", expected 0 or 1");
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
  require_enumerable(n);
  if (index >> n != 0)
    throw std::invalid_argument("configuration index " + std::to_string(index) + " is not below 2^" +
                                std::to_string(n));
  Config k(n);
  for (int i = 0; i < n; ++i) k[i] = (index >> (n - 1 - i)) & 1U;
  return k;
}

std::uint64_t config_index(const Config& k) {
  require_enumerable(static_cast<long long>(k.size()));
  std::uint64_t index = 0;
  for (auto bit : k) index = (index << 1) | (bit != 0);
  return index;
}

void require_config_size(const Config& k, int n) {
  if (static_cast<int>(k.size()) != n)
    throw std::invalid_argument("configuration has " + std::to_string(k.size()) + " bits but the form has " +
                                std::to_string(n) + " modules");
}

}  // namespace modopt
