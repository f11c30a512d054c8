// parse_wrench: an accepted wrench is finite, and reads back the same from its own text.
#include "fuzz_support.hpp"
#include "modopt/wrench_text.hpp"

#include <cstdio>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return modopt::fuzz::run(data, size, [](const std::string& text) {
    const modopt::Vector6 w = modopt::parse_wrench(text);
    modopt::fuzz::require(w.allFinite(), "a finite wrench");
    std::string written;
    for (int i = 0; i < 6; ++i) {
      char field[32];
      std::snprintf(field, sizeof field, "%s%.17g", i ? "," : "", w[i]);
      written += field;
    }
    modopt::fuzz::require(modopt::parse_wrench(written) == w, "a wrench reads back from its text");
  });
}
