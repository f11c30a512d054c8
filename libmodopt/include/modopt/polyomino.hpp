#pragma once
// Candidate forms for structure design: the fixed polyominoes of n cells (edge-connected cell
// sets up to translation; rotations and reflections are distinct, because a task is not
// symmetric under them). Their counts are OEIS A001168: 1, 2, 6, 19, 63, 216, 760, 2725, ...
#include "modopt/form.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace modopt {

// A bounding box a design must fit in (a door, a hangar): at most `cols` cells along x and
// `rows` along y.
struct Extent {
  int cols = 0;
  int rows = 0;
};

// Calls visit once for every fixed polyomino of n cells that fits in max_extent (when given).
// The cells are translated so that the lowest column and row are 0 and listed in picture order
// (top row first, left to right), the module order of a picture file. Redelmeier's algorithm:
// each polyomino is reached exactly once, with O(n) memory. Throws std::invalid_argument unless
// 1 <= n <= kMaxPolyominoCells and the extent (when given) is positive.
void for_each_fixed_polyomino(int n, const std::optional<Extent>& max_extent,
                              const std::function<void(const std::vector<Cell>&)>& visit);

// The number for_each_fixed_polyomino visits.
long long count_fixed_polyominoes(int n, const std::optional<Extent>& max_extent = std::nullopt);

// Beyond this the count (about 4^n) is not enumerable in a design search.
constexpr int kMaxPolyominoCells = 16;

}  // namespace modopt
