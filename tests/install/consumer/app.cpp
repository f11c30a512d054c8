// Built against an installed modopt: find_package(modopt) and modopt::search must be enough.
#include "modopt/search/search.hpp"

#include <iostream>

int main() {
  const auto groups = modopt::create_subgroups(modopt::load_form("rect:2x5"));
  std::cout << "subgroups " << groups.size() << '\n';
  return groups.size() == 3 ? 0 : 1;
}
