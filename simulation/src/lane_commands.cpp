#include "lane_commands.hpp"

namespace modopt::simulation {

LaneCommands::LaneCommands(int modules, double roll_limit_rad, kernels::SimdLevel level)
    : n_(modules), roll_limit_rad_(roll_limit_rad), level_(level) {
  const int size = modules * kernels::kLanes;  // whole registers, as the kernel reads them
  for (auto* v : {&fy_, &fz_, &roll_, &sin_roll_, &cos_roll_}) v->assign(size, 0.0);
  exact_.assign(size, 0);
}

void LaneCommands::set(ClosedLoopRun* const* runs, const std::vector<int>& lanes) {
  const int count = static_cast<int>(lanes.size()) * n_;
  for (std::size_t k = 0; k < lanes.size(); ++k) {
    const double* forces = runs[lanes[k]]->allocation().forces.data();
    for (int i = 0; i < n_; ++i) fy_[k * n_ + i] = forces[2 * i], fz_[k * n_ + i] = forces[2 * i + 1];
  }
  kernels::roll_set_points(level_, count, fy_.data(), fz_.data(), roll_limit_rad_, roll_.data(), sin_roll_.data(),
                           cos_roll_.data(), exact_.data());
  for (std::size_t k = 0; k < lanes.size(); ++k) {
    std::vector<ModuleCommand>& commands = runs[lanes[k]]->commands();
    for (int i = 0; i < n_; ++i) {
      const int e = static_cast<int>(k) * n_ + i;
      commands[i] = exact_[e] ? ModuleCommand::from_set_point(fy_[e], fz_[e], roll_[e], sin_roll_[e], cos_roll_[e])
                              : ModuleCommand::with_roll(fy_[e], fz_[e], roll_[e]);  // for_force's sin and cos
    }
  }
}

}  // namespace modopt::simulation
