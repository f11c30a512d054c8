#include "modopt/plant.hpp"

#include "modopt/roll_trig.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace modopt {

using namespace state;

RigidBodyState rigid_state(const double* y) {
  RigidBodyState x;
  x.position = Eigen::Map<const Eigen::Vector3d>(y + kPosition);
  x.velocity = Eigen::Map<const Eigen::Vector3d>(y + kVelocity);
  x.attitude = Eigen::Quaterniond(y[kAttitude], y[kAttitude + 1], y[kAttitude + 2], y[kAttitude + 3])
                   .normalized()
                   .toRotationMatrix();
  x.angular_velocity = Eigen::Map<const Eigen::Vector3d>(y + kAngularVelocity);
  return x;
}

void set_rigid_state(const RigidBodyState& x, double* y) {
  Eigen::Map<Eigen::Vector3d>(y + kPosition) = x.position;
  Eigen::Map<Eigen::Vector3d>(y + kVelocity) = x.velocity;
  const Eigen::Quaterniond q(x.attitude);
  y[kAttitude] = q.w(), y[kAttitude + 1] = q.x(), y[kAttitude + 2] = q.y(), y[kAttitude + 3] = q.z();
  Eigen::Map<Eigen::Vector3d>(y + kAngularVelocity) = x.angular_velocity;
}

Plant::Plant(const Structure& s, const Config& k, const RollGains& roll_gains) : Plant(s, k, roll_gains, nullptr) {}

Plant::Plant(const Structure& s, const Config& k, const RollGains& roll_gains, const Trajectory& reference)
    : Plant(s, k, roll_gains, &reference) {}

Plant::Plant(const Structure& s, const Config& k, const RollGains& roll_gains, const Trajectory* reference)
    : s_(s), gains_(roll_gains), mixer_(s.params()), reference_(reference), n_(s.size()), geometry_(s.size()),
      commands_(s.size()) {
  roll_gains.validate();
  inertia_inv_ = s.inertia().inverse();
  set_config(k);
}

void Plant::set_config(const Config& k) {
  require_config_size(k, n_);
  k_ = k;
  for (int i = 0; i < n_; ++i) geometry_[i] = {s_.positions()[i].x(), s_.positions()[i].y(), thrust_axis(k_[i])};
}

MixResult Plant::mix(int i, double roll, double roll_rate, double sin_roll, double cos_roll) const {
  const ModuleCommand& c = commands_[i];
  return mixer_.mix(thrust_along(c.fy(), c.fz(), sin_roll, cos_roll),
                    roll_acceleration(gains_, roll - c.roll(), roll_rate));
}

// mix's applied forces as a saturated pair: the right-hand side needs no commanded forces and no count.
Plant::ModuleForce Plant::module_force(int i, double roll, double roll_rate) const {
  const ModuleCommand& c = commands_[i];
  double sn, cs;
  detail::roll_sincos(c, roll, sn, cs);
  const SaturatedPair f = mixer_.saturate(
      mixer_.command(thrust_along(c.fy(), c.fz(), sn, cs), roll_acceleration(gains_, roll - c.roll(), roll_rate)));
  return {f.thrust() * thrust_direction(geometry_[i].axis, sn, cs),
          f.roll_moment(mixer_.rotor_offset_m()) / s_.params().roll_inertia_kg_m2, f.norm2()};
}

void Plant::rigid_rhs(const double* y, const Eigen::Vector3d& f, const Eigen::Vector3d& m, double* out) const {
  const Eigen::Quaterniond q(y[kAttitude], y[kAttitude + 1], y[kAttitude + 2], y[kAttitude + 3]);
  const Eigen::Vector3d w(y[kAngularVelocity], y[kAngularVelocity + 1], y[kAngularVelocity + 2]);
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  Eigen::Map<Eigen::Vector3d>(out + kPosition) = Eigen::Map<const Eigen::Vector3d>(y + kVelocity);
  Eigen::Map<Eigen::Vector3d>(out + kVelocity) =
      r * f / s_.total_mass_kg() - Eigen::Vector3d(0, 0, s_.params().gravity_m_s2);
  // q̇ = ½ q ⊗ (0, Ω)
  out[kAttitude] = -0.5 * (q.x() * w.x() + q.y() * w.y() + q.z() * w.z());
  out[kAttitude + 1] = 0.5 * (q.w() * w.x() + q.y() * w.z() - q.z() * w.y());
  out[kAttitude + 2] = 0.5 * (q.w() * w.y() + q.z() * w.x() - q.x() * w.z());
  out[kAttitude + 3] = 0.5 * (q.w() * w.z() + q.x() * w.y() - q.y() * w.x());
  const Eigen::Matrix3d& is = s_.inertia();
  Eigen::Map<Eigen::Vector3d>(out + kAngularVelocity) = inertia_inv_ * (m - w.cross(is * w));
}

Plant::ModuleSums Plant::module_sums(const double* y, double* ydot) const {
  ModuleSums sums;
  for (int i = 0; i < n_; ++i) {
    const ModuleForce mf = module_force(i, y[roll(i)], y[roll_rate(i)]);
    sums.force += mf.force;
    sums.moment += moment_about_centre(geometry_[i], mf.force);
    sums.rotor_norm2 += mf.rotor_norm2;
    if (ydot) ydot[roll(i)] = y[roll_rate(i)], ydot[roll_rate(i)] = mf.roll_accel;
  }
  return sums;
}

void Plant::rhs_and_quadratures(double t, const double* y, double* ydot, double* qdot) const {
  rhs_and_quadratures(qdot ? reference_position(t) : Eigen::Vector3d(Eigen::Vector3d::Zero()), y, ydot, qdot);
}

void Plant::rhs_and_quadratures(const Eigen::Vector3d& reference, const double* y, double* ydot, double* qdot) const {
  const ModuleSums sums = module_sums(y, ydot);
  if (ydot) rigid_rhs(y, sums.force, sums.moment, ydot);
  if (qdot) {
    qdot[0] = std::sqrt(sums.rotor_norm2);
    qdot[1] = error_rate(reference, y);
  }
}

Eigen::Vector3d Plant::reference_position(double t) const {
  return reference_ ? reference_->position(t) : Eigen::Vector3d::Zero();
}

double Plant::error_rate(const Eigen::Vector3d& reference, const double* y) const {
  return reference_ ? (Eigen::Map<const Eigen::Vector3d>(y + kPosition) - reference).squaredNorm() : 0.0;
}

void Plant::rhs(double t, const double* y, double* ydot) const { rhs_and_quadratures(t, y, ydot, nullptr); }

void Plant::quadratures(double t, const double* y, double* qdot) const { rhs_and_quadratures(t, y, nullptr, qdot); }

RotorUse Plant::rotor_use(const double* y) const {
  RotorUse use;
  use.peak_force_n = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_; ++i) {
    double sn, cs;
    detail::roll_sincos(commands_[i], y[roll(i)], sn, cs);
    const MixResult m = mix(i, y[roll(i)], y[roll_rate(i)], sn, cs);
    use.saturated += m.saturated;
    use.peak_force_n = std::max(use.peak_force_n, m.commanded.maxCoeff());
  }
  return use;
}

void Plant::jacobian_pattern(std::vector<int>& colptr, std::vector<int>& rowind) const {
  colptr.assign(1, 0);
  rowind.clear();
  for (int c = 0; c < kRigidStates; ++c) {
    for (int r = 0; r < kRigidStates; ++r) rowind.push_back(r);
    colptr.push_back(static_cast<int>(rowind.size()));
  }
  for (int i = 0; i < n_; ++i) {
    for (int v = 0; v < 2; ++v) {
      for (int r = 0; r < 3; ++r) rowind.push_back(kVelocity + r);
      for (int r = 0; r < 3; ++r) rowind.push_back(kAngularVelocity + r);
      rowind.push_back(roll(i));
      rowind.push_back(roll_rate(i));
      colptr.push_back(static_cast<int>(rowind.size()));
    }
  }
}

void Plant::jacobian_values(double, const double* y, double* values) const {
  // Rigid block: the module forces do not depend on rigid states, so central differences of the
  // O(1) rigid right-hand side with the force sums held fixed.
  const ModuleSums sums = module_sums(y, nullptr);
  double yp[kRigidStates], fp[kRigidStates], fm[kRigidStates];
  std::copy(y, y + kRigidStates, yp);
  int k = 0;
  for (int c = 0; c < kRigidStates; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(y[c]));
    yp[c] = y[c] + h;
    rigid_rhs(yp, sums.force, sums.moment, fp);
    yp[c] = y[c] - h;
    rigid_rhs(yp, sums.force, sums.moment, fm);
    yp[c] = y[c];
    for (int r = 0; r < kRigidStates; ++r) values[k++] = (fp[r] - fm[r]) / (2 * h);
  }
  // Module columns, analytic. The roll PD and eq. (7) are linear, so their own formulas give
  // the derivatives; a saturated rotor contributes nothing.
  const double ix = s_.params().roll_inertia_kg_m2, nm = s_.total_mass_kg();
  const double daccel[2] = {roll_acceleration(gains_, 1, 0), roll_acceleration(gains_, 0, 1)};  // ∂/∂φ, ∂/∂φ̇
  const Eigen::Matrix3d r = rigid_state(y).attitude;
  for (int i = 0; i < n_; ++i) {
    const ModuleCommand& c = commands_[i];
    const double phi = y[roll(i)], rate = y[roll_rate(i)];
    double sn, cs;
    detail::roll_sincos(c, phi, sn, cs);
    const MixResult mixed = mix(i, phi, rate, sn, cs);
    const double dthrust_cmd = thrust_along(c.fy(), c.fz(), cs, -sn);  // ∂/∂φ
    const ThrustAxis axis = geometry_[i].axis;
    const Eigen::Vector3d dir = thrust_direction(axis, sn, cs), ddir = thrust_direction(axis, cs, -sn);
    for (int v = 0; v < 2; ++v) {
      RotorForces drotor = rotor_forces(mixer_.command(v == 0 ? dthrust_cmd : 0.0, daccel[v]));
      for (int j = 0; j < 4; ++j)
        if (mixed.applied[j] != mixed.commanded[j]) drotor[j] = 0;
      const Eigen::Vector3d dforce = rotor_thrust(drotor) * dir + (v == 0 ? mixed.thrust() : 0.0) * ddir;
      const Eigen::Vector3d dacc = r * dforce / nm;
      const Eigen::Vector3d dalpha = inertia_inv_ * moment_about_centre(geometry_[i], dforce);
      for (int q = 0; q < 3; ++q) values[k++] = dacc[q];
      for (int q = 0; q < 3; ++q) values[k++] = dalpha[q];
      values[k++] = v == 1 ? 1.0 : 0.0;  // ∂φ̇/∂(φ, φ̇)
      values[k++] = rotor_roll_moment(drotor, mixer_.rotor_offset_m()) / ix;
    }
  }
}

}  // namespace modopt
