// form_from_json: a JSON form, then the checks every accepted form must pass.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return modopt::fuzz::run(
      data, size, [](const std::string& text) { modopt::fuzz::check_form(modopt::form_from_json(text, "fuzz.json")); });
}
