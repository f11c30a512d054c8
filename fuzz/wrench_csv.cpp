// wrench_set_from_csv: an accepted file has at least one wrench, all finite.
#include "fuzz_support.hpp"
#include "modopt/wrench_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return modopt::fuzz::run(data, size, [](const std::string& text) {
    const auto wrenches = modopt::wrench_set_from_csv(text, "fuzz.csv");
    modopt::fuzz::require(!wrenches.empty(), "at least one wrench");
    for (const auto& w : wrenches) modopt::fuzz::require(w.allFinite(), "finite wrenches");
  });
}
