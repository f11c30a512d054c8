#include "lane_controller.hpp"

#include <algorithm>

namespace modopt::simulation {

constexpr int L = kernels::kLanes;
static_assert(kernels::kControllerStates == kRigidStates, "the kernel's state is the plant's rigid state");

LaneController::LaneController(const Structure& s, const ControllerGains& gains, kernels::SimdLevel level)
    : level_(level), rigid_(kRigidStates * L, 0.0), reference_(kernels::kReferenceFields * L, 0.0),
      roll_(s.size() * L, 0.0), roll_rate_(s.size() * L, 0.0) {
  in_.rigid = rigid_.data(), in_.reference = reference_.data();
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
    const TrajectoryPoint& ref = runs[l]->reference();
    double* to = reference_.data() + l;
    for (int c = 0; c < 3; ++c) {
      to[(kReferencePosition + c) * L] = ref.position[c], to[(kReferenceVelocity + c) * L] = ref.velocity[c];
      to[(kReferenceAcceleration + c) * L] = ref.acceleration[c];
      to[(kReferenceAngularVelocity + c) * L] = ref.angular_velocity[c];
      to[(kReferenceAngularAcceleration + c) * L] = ref.angular_acceleration[c];
    }
    for (int e = 0; e < 9; ++e) to[(kReferenceAttitude + e) * L] = ref.attitude.data()[e];
  }
  controller(level_, in_, out_);
  for (int l : lanes) {
    Vector6 wrench;
    for (int r = 0; r < 6; ++r) wrench[r] = out_.wrench[r][l];
    going_on[l] = runs[l]->update_to_allocation(out_.position_error[l], out_.attitude_cosine[l], wrench);
  }
}

}  // namespace modopt::simulation
