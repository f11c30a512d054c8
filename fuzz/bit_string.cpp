// parse_config: the first byte picks n (the length of the rest, or one more or less); an accepted
// configuration writes back as its text, and its index gives it back.
#include "fuzz_support.hpp"
#include "modopt/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int n = static_cast<int>(size - 1) + data[0] % 3 - 1;
  return modopt::fuzz::run(data + 1, size - 1, [n](const std::string& bits) {
    const modopt::Config k = modopt::parse_config(bits, n);
    modopt::fuzz::require(modopt::to_string(k) == bits, "a configuration writes back as its text");
    if (n <= modopt::kMaxEnumerableModules)
      modopt::fuzz::require(modopt::config_from_index(modopt::config_index(k), n) == k, "index round trip");
  });
}
