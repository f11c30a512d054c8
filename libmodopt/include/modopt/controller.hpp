#pragma once
// SE(3) geometric controller of eq. (1)-(2) (Lee et al. [19]): the desired wrench W* in S.
//   F* = n m Rᵀ (r̈* + Kp e_p + Kd e_v + g e3)
//   M* = I_S (KR e_R + KΩ e_Ω + Rᵀ R* Ω̇*) + Ω × I_S Ω,  e_R = ½ (Rᵀ R* − R*ᵀ R)^∨
// with e_Ω = Rᵀ R* Ω* − Ω. For R* constant (Ω* = 0, the paper's trajectories) this is exactly
// eq. (2); the Ω* terms let the yaw trajectory be tracked without lag.
#include "modopt/params.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"

#include <Eigen/Core>

namespace modopt {

struct RigidBodyState {
  Eigen::Vector3d position, velocity;  // world
  Eigen::Matrix3d attitude;            // R: S -> W
  Eigen::Vector3d angular_velocity;    // Ω in S
};

struct TrackingError {
  double position_m = 0;
  double attitude_rad = 0;  // angle of Rᵀ R*
};

Vector6 desired_wrench(const Structure& s, const ControllerGains& gains, const RigidBodyState& x,
                       const TrajectoryPoint& ref);
TrackingError tracking_error(const RigidBodyState& x, const TrajectoryPoint& ref);

}  // namespace modopt
