#include "lane_commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace modopt::simulation {

constexpr int L = kernels::kLanes;

LaneCommands::LaneCommands(int modules, double roll_limit_rad, kernels::SimdLevel level)
    : n_(modules), roll_limit_rad_(roll_limit_rad), level_(level) {
  for (auto* v : {&fy_, &fz_, &roll_, &sin_roll_, &cos_roll_}) v->assign(modules * L, 0.0);
  exact_.assign(modules * L, 0);
  const double rolls[kFixedRolls] = {roll_limit_rad, -roll_limit_rad, 0.0, -0.0};
  for (int k = 0; k < kFixedRolls; ++k) {
    std::memcpy(&fixed_roll_bits_[k], &rolls[k], sizeof(double));
    fixed_sin_[k] = std::sin(rolls[k]), fixed_cos_[k] = std::cos(rolls[k]);
  }
}

void LaneCommands::set(ClosedLoopRun* const* runs, const std::vector<int>& lanes, const LaneAllocation* allocation) {
  // Every lane set (the lanes are distinct): the fast path's lanes copied whole, then the
  // forces of the lanes it refused over them.
  const bool every_lane = allocation && static_cast<int>(lanes.size()) == L;
  if (every_lane) {
    std::copy_n(allocation->lateral_forces(), n_ * L, fy_.data());
    std::copy_n(allocation->vertical_forces(), n_ * L, fz_.data());
  }
  for (int l : lanes) {
    if (allocation && allocation->forces_in_lanes(l)) {
      if (every_lane) continue;
      const double *fy = allocation->lateral_forces(), *fz = allocation->vertical_forces();
      for (int e = l; e < n_ * L; e += L) fy_[e] = fy[e], fz_[e] = fz[e];
      continue;
    }
    const double* forces = runs[l]->allocation().forces.data();
    for (int i = 0; i < n_; ++i) fy_[i * L + l] = forces[2 * i], fz_[i * L + l] = forces[2 * i + 1];
  }
  // Every lane, in whole registers: the others' commands come out as they were (for_force's of
  // the same forces), and leftovers stay finite.
  kernels::roll_set_points(level_, n_ * L, fy_.data(), fz_.data(), roll_limit_rad_, roll_.data(), sin_roll_.data(),
                           cos_roll_.data(), exact_.data());
  for (int e = 0; e < n_ * L; e += L) {
    int exact = exact_[e];
    for (int l = 1; l < L; ++l) exact &= exact_[e + l];  // 1 where the module is exact in every lane
    if (exact) continue;
    for (int l = 0; l < L; ++l)
      if (!exact_[e + l]) take_sin_cos(e + l);
  }
}

void LaneCommands::take_sin_cos(int e) {
  std::uint64_t bits;
  std::memcpy(&bits, &roll_[e], sizeof(double));
  for (int k = 0; k < kFixedRolls; ++k)
    if (bits == fixed_roll_bits_[k]) {
      sin_roll_[e] = fixed_sin_[k], cos_roll_[e] = fixed_cos_[k];
      return;
    }
  sin_roll_[e] = std::sin(roll_[e]), cos_roll_[e] = std::cos(roll_[e]);
}

void LaneCommands::hold(int lane, const std::vector<ModuleCommand>& commands) {
  for (int i = 0; i < n_; ++i) {
    const ModuleCommand& c = commands[i];
    const int e = i * L + lane;
    fy_[e] = c.fy(), fz_[e] = c.fz(), roll_[e] = c.roll(), sin_roll_[e] = c.sin_roll(), cos_roll_[e] = c.cos_roll();
  }
}

void LaneCommands::write_back(int lane, std::vector<ModuleCommand>& commands) const {
  for (int i = 0; i < n_; ++i) {
    const int e = i * L + lane;
    commands[i] = ModuleCommand::from_set_point(fy_[e], fz_[e], roll_[e], sin_roll_[e], cos_roll_[e]);
  }
}

}  // namespace modopt::simulation
