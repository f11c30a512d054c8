#pragma once
// What every fuzz target shares: the input as text, given to one parser. Refusing an input with
// std::invalid_argument is a parser's job; any other exception, a crash, a hang or a sanitizer
// report is a finding, and so is an accepted input that breaks a promise of the parser's header.
#include "modopt/form.hpp"
#include "modopt/structure.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace modopt::fuzz {

// Aborts, which libFuzzer reports with the input, unless the promise holds.
inline void require(bool holds, const char* promise) {
  if (holds) return;
  std::fprintf(stderr, "broken promise: %s\n", promise);
  std::abort();
}

template <class Parse>
int run(const std::uint8_t* data, std::size_t size, Parse parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse(text);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

// What every accepted form promises (form.hpp), and the structure built on it (structure.hpp).
inline void check_form(const Form& form) {
  validate_form(form);
  require(form.size() >= 1 && form.size() <= kMaxModules, "1 to kMaxModules modules");
  for (const Cell& c : form.cells)
    require(c.col >= -kMaxCoordinate && c.col <= kMaxCoordinate && c.row >= -kMaxCoordinate && c.row <= kMaxCoordinate,
            "coordinates within ±kMaxCoordinate");
  require(!draw_form(form).empty() && !form_signature(form).empty(), "a drawing and a signature");
  const Structure s(form, ModuleParams{});
  for (const auto& r : s.positions()) require(r.allFinite(), "finite module positions");
  require(s.inertia().allFinite(), "a finite structure inertia");
}

}  // namespace modopt::fuzz
