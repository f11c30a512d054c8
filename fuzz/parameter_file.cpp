// parameters_from_json: what it accepts passes every part's validate().
#include "modopt/parameter_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return modopt::fuzz::run(data, size, [](const std::string& text) {
    const modopt::ParameterSet p = modopt::parameters_from_json(text, "fuzz.json");
    try {
      p.module.validate();
      p.controller.validate();
      p.roll.validate();
    } catch (const std::invalid_argument&) {
      modopt::fuzz::require(false, "accepted parameters validate");
    }
  });
}
