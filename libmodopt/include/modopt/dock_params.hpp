#pragma once
// The magnets of one dock, at the four corners of the shared cage face, and their strength
// (docs/dock_loads.md, "Capacity"; the defaults are assumptions, said there). Part of the module
// parameters (`dock` in a --params file).
#include "modopt/fields.hpp"

#include <string>

namespace modopt {

struct DockParams {
  double cage_height_m = 0.04;   // vertical distance between the upper and lower magnets
  double magnet_pull_n = 1.0;    // normal force at which one magnet lets go
  double magnet_friction = 0.3;  // shear one magnet holds per newton of pull capacity
  template <class V>
  void visit(V& v) {
    v(field(cage_height_m, "cage_height_m", "m", "vertical distance between a dock's upper and lower magnets",
            Range::closed(1e-3, 10)));
    v(field(magnet_pull_n, "magnet_pull_n", "N", "normal force at which one dock magnet lets go",
            Range::closed(1e-6, 1e6)));
    v(field(magnet_friction, "magnet_friction", "", "shear one magnet holds per newton of its pull",
            Range::closed(1e-3, 10)));
  }
  void validate() const { check_ranges(*this); }                   // throws std::invalid_argument naming the field
  std::string describe() const { return describe_fields(*this); }  // every field at full precision, for stamps
  // The defaults: results files from before the docks were modelled imply them (not stamped).
  bool is_default() const { return describe() == DockParams{}.describe(); }
};

}  // namespace modopt
