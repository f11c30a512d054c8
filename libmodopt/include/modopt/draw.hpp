#pragma once
// Top view of a structure as SVG text, for `modopt draw` and for scripts: one cage per module
// (+x right, +y up), the direction in which each module's quadrotor can tilt its force for a
// configuration (along y of S for k_i = 0, along x for k_i = 1), module indices, optionally the x
// and y axes of S at the centre of mass, and optionally the subgroups of Alg. 2 coloured and
// numbered in search order with a legend. The canvas is the structure plus a margin that is only
// as wide as the axes need (and the heading and legend). The text is built here with the standard library only; callers
// write it.
//
// The elements carry marks that tests and scripts can read:
//   cage        <rect class="module" | "module parallel" | "module perpendicular" data-index="i"
//                     [data-subgroup="g"] fill="#rrggbb" .../>   (parallel/perpendicular only with k)
//   force plane <path class="force-plane along-y" | "force-plane along-x" data-index="i" .../>
//   subgroup    <g class="legend-item" data-subgroup="g"><rect class="swatch" fill=.../><text>…</text></g>
//               with the text "<g + 1>. G<m - g> (<size>): <modules>" (search step, then the paper's name)
//   dock        <line class="dock" | "dock worst" data-dock="e" data-utilisation="u" stroke="#rrggbb" .../>
// where g is the position of the subgroup in search order (0 first, as create_subgroups returns)
// and e the index of the dock in docks_of(s) (dock_loads.hpp); the worst dock also gets a ring
// (<circle class="worst-dock" .../>).
#include "modopt/config.hpp"
#include "modopt/structure.hpp"

#include <string>
#include <vector>

namespace modopt {

struct DrawOptions {
  bool show_subgroups = false;  // colour the cages by subgroup and add a legend
  double cage_px = 48.0;        // side of one cage in SVG user units (pixels)
  bool show_axes = true;        // the x and y axes of S at the centre of mass (they cover central labels)
  // Per dock of docks_of(s), its peak utilisation along a flight (DockLoadRecorder): each dock
  // drawn on its shared edge, green at 0 through yellow to red at 1 (opens) and beyond, the worst
  // ringed. Empty: no docks drawn.
  std::vector<double> dock_utilisation;
};

constexpr double kMinCagePx = 8.0, kMaxCagePx = 512.0;

// k == nullptr draws no force planes. Throws std::invalid_argument when k does not have one bit
// (0 or 1) per module, cage_px is outside [kMinCagePx, kMaxCagePx], or dock_utilisation is
// neither empty nor one finite value ≥ 0 per dock.
std::string draw_svg(const Structure& s, const Config* k, const DrawOptions& options = {});

}  // namespace modopt
