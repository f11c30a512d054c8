#include "lane_controller.hpp"

#include <algorithm>

namespace modopt::simulation {

constexpr int L = kernels::kLanes;
static_assert(kernels::kControllerStates == kRigidStates, "the kernel's state is the plant's rigid state");
static_assert(sizeof(TrajectoryPoint) == kernels::kReferenceFields * sizeof(double),
              "the kernel reads a TrajectoryPoint as its fields, in their order");

LaneController::LaneController(const Structure& s, const ControllerGains& gains, kernels::SimdLevel level)
    : level_(level), rigid_(kRigidStates * L, 0.0), roll_(s.size() * L, 0.0), roll_rate_(s.size() * L, 0.0) {
  idle_.position = idle_.velocity = idle_.acceleration = Eigen::Vector3d::Zero();
  in_.rigid = rigid_.data();
  for (int l = 0; l < L; ++l) in_.reference[l] = idle_.position.data();
  in_.mass = s.total_mass_kg(), in_.gravity = s.params().gravity_m_s2;
  std::copy(s.inertia().data(), s.inertia().data() + 9, in_.inertia);
  in_.kp = gains.kp, in_.kd = gains.kd, in_.kr = gains.kr, in_.komega = gains.komega;
}

void LaneController::update(ClosedLoopRun* const* runs, const std::vector<int>& lanes, bool* going_on) {
  using namespace kernels;
  for (int l : lanes) {
    if (!loaded_[l]) {
      const double* y = runs[l]->state();
      for (int j = 0; j < kRigidStates; ++j) rigid_[j * L + l] = y[j];
    }
    in_.reference[l] = runs[l]->reference().position.data();
  }
  controller(level_, in_, out_);
  for (int l : lanes) {
    Vector6 wrench;
    for (int r = 0; r < 6; ++r) wrench[r] = out_.wrench[r][l];
    going_on[l] = runs[l]->update_to_allocation(out_.position_error[l], out_.attitude_cosine[l], wrench);
  }
}

}  // namespace modopt::simulation
