#include "margins_text.hpp"

#include <cmath>
#include <iomanip>

namespace modopt::cli {

void print_margins(std::ostream& out, const RunSummary& r, const ModuleParams& module, bool wrench_set) {
  if (std::isnan(r.peak_rotor_use)) {
    out << (wrench_set ? "  margins           none (a row written before a wrench set's rows had them)\n"
                       : "  margins           none (no control update allocated forces)\n");
    return;
  }
  const double deg = 180 / M_PI;
  out << std::setprecision(4) << "  rotor use         peak f/f_max " << r.peak_rotor_use << " (f_max "
      << module.rotor_force_max_n << " N), " << r.saturated_rotor_updates
      << (wrench_set ? " rotors past f_max over the wrenches\n" : " saturated rotor updates\n")
      << (wrench_set ? "  roll              peak |phi| asked " : "  roll              peak |phi| ")
      << r.peak_roll_rad * deg << " deg, limit " << module.roll_limit_rad * deg << " deg (roll_limit_rad)\n";
  // The box of eq. (6) bounds Fy and Fz, not the roll: a module asked past its limit stops there,
  // and the wrench it was given falls short, which a static task cannot correct as a flight does.
  if (wrench_set && r.peak_roll_rad > module.roll_limit_rad)
    out << "                    beyond the limit: the module stops there and the wrench falls short (modopt allocate "
           "says by how much); --allocator ipopt-cone keeps every roll within it\n";
  out << "  dock utilisation  ";
  if (std::isnan(r.peak_dock_utilisation))
    out << (wrench_set ? "not computed (allocation.dock_utilisation_max)\n"
                       : "not computed (--dock-loads or --dock-limit)\n");
  else out << "peak " << r.peak_dock_utilisation << (r.peak_dock_utilisation >= 1 ? " (a dock opens)" : "") << '\n';
}

}  // namespace modopt::cli
