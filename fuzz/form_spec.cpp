// form_from_spec: line:N, rect:RxC, square:N, ring:N, corner:N; the form is named after its spec.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return modopt::fuzz::run(data, size, [](const std::string& text) {
    const modopt::Form form = modopt::form_from_spec(text);
    modopt::fuzz::require(form.name == text, "a spec names its form");
    modopt::fuzz::check_form(form);
  });
}
