#include "modopt/polyomino.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace modopt {
namespace {

// Redelmeier (1981). Cells grow from the origin into the half plane row > 0 or (row = 0 and
// col >= 0): the origin is each polyomino's first cell in (row, col) order, so every polyomino
// has exactly one placement. A cell once offered to a branch ("seen") is not
// offered again below it; that is what makes every polyomino appear once.
class Enumerator {
 public:
  Enumerator(int n, const std::optional<Extent>& extent, const std::function<void(const std::vector<Cell>&)>& visit)
      : n_(n), width_(2 * n - 1), extent_(extent), visit_(visit), seen_(static_cast<std::size_t>(width_ * n), 0) {}

  void run() {
    mark({0, 0});
    grow({{0, 0}});
  }

 private:
  bool inside(const Cell& c) const {
    return c.row >= 0 && c.row < n_ && c.col > -n_ && c.col < n_ && (c.row > 0 || c.col >= 0);
  }
  std::size_t index(const Cell& c) const { return static_cast<std::size_t>(c.row * width_ + c.col + n_ - 1); }
  void mark(const Cell& c) { seen_[index(c)] = 1; }

  bool fits() const {
    if (!extent_) return true;
    int cmin = 0, cmax = 0, rmax = 0;  // the origin is in every polyomino and row >= 0
    for (const Cell& c : cells_)
      cmin = std::min(cmin, c.col), cmax = std::max(cmax, c.col), rmax = std::max(rmax, c.row);
    return cmax - cmin < extent_->cols && rmax < extent_->rows;  // a bounding box only grows
  }

  void grow(std::vector<Cell> untried) {
    while (!untried.empty()) {
      const Cell c = untried.back();
      untried.pop_back();
      cells_.push_back(c);
      if (fits()) {
        if (static_cast<int>(cells_.size()) == n_) {
          emit();
        } else {
          std::vector<Cell> next = untried;
          std::vector<Cell> offered;
          for (const Cell d :
               {Cell{c.col + 1, c.row}, Cell{c.col - 1, c.row}, Cell{c.col, c.row + 1}, Cell{c.col, c.row - 1}})
            if (inside(d) && !seen_[index(d)]) mark(d), offered.push_back(d), next.push_back(d);
          grow(std::move(next));
          for (const Cell& d : offered) seen_[index(d)] = 0;
        }
      }
      cells_.pop_back();
    }
  }

  void emit() {
    std::vector<Cell> out = cells_;
    int cmin = out[0].col;
    for (const Cell& c : out) cmin = std::min(cmin, c.col);
    for (Cell& c : out) c.col -= cmin;
    std::sort(out.begin(), out.end(),
              [](const Cell& a, const Cell& b) { return a.row != b.row ? a.row > b.row : a.col < b.col; });
    visit_(out);
  }

  int n_;
  int width_;
  std::optional<Extent> extent_;
  const std::function<void(const std::vector<Cell>&)>& visit_;
  std::vector<char> seen_;
  std::vector<Cell> cells_;
};

}  // namespace

void for_each_fixed_polyomino(int n, const std::optional<Extent>& max_extent,
                              const std::function<void(const std::vector<Cell>&)>& visit) {
  if (n < 1 || n > kMaxPolyominoCells)
    throw std::invalid_argument("a design has " + std::to_string(n) + " modules; polyominoes are enumerated for 1 to " +
                                std::to_string(kMaxPolyominoCells) + " cells");
  if (max_extent && (max_extent->cols < 1 || max_extent->rows < 1))
    throw std::invalid_argument("the extent " + std::to_string(max_extent->cols) + "x" +
                                std::to_string(max_extent->rows) + " must be at least 1x1");
  Enumerator(n, max_extent, visit).run();
}

long long count_fixed_polyominoes(int n, const std::optional<Extent>& max_extent) {
  long long count = 0;
  for_each_fixed_polyomino(n, max_extent, [&](const std::vector<Cell>&) { ++count; });
  return count;
}

}  // namespace modopt
