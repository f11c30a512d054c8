#include "modopt/plant.hpp"

#include "roll_trig.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace modopt {
namespace {
// Index helpers into y.
constexpr int kP = 0, kV = 3, kQ = 6, kW = 10;
int roll_index(int i) { return kRigidStates + 2 * i; }

// Thrust direction of a module in S for roll φ: R_Mi (0, −sin φ, cos φ).
Eigen::Vector3d thrust_direction(std::uint8_t k, double s, double c) {
  return k ? Eigen::Vector3d(s, 0, c) : Eigen::Vector3d(0, -s, c);
}
Eigen::Vector3d thrust_direction_derivative(std::uint8_t k, double s, double c) {
  return k ? Eigen::Vector3d(c, 0, -s) : Eigen::Vector3d(0, -c, -s);
}

}  // namespace

ModuleCommand ModuleCommand::for_force(double fy, double fz, double roll_limit_rad) {
  ModuleCommand c;
  c.fy_ = fy;
  c.fz_ = fz;
  c.roll_ = desired_roll(fy, fz, roll_limit_rad);
  const double norm = std::sqrt(fy * fy + fz * fz);
  if (norm > 0 && std::abs(c.roll_) < roll_limit_rad) {
    c.sin_roll_ = -fy / norm;
    c.cos_roll_ = fz / norm;
  } else {
    c.sin_roll_ = std::sin(c.roll_);
    c.cos_roll_ = std::cos(c.roll_);
  }
  return c;
}

ModuleCommand ModuleCommand::with_roll(double fy, double fz, double roll) {
  ModuleCommand c;
  c.fy_ = fy;
  c.fz_ = fz;
  c.roll_ = roll;
  c.sin_roll_ = std::sin(roll);
  c.cos_roll_ = std::cos(roll);
  return c;
}

RigidBodyState rigid_state(const double* y) {
  RigidBodyState x;
  x.position = Eigen::Map<const Eigen::Vector3d>(y + kP);
  x.velocity = Eigen::Map<const Eigen::Vector3d>(y + kV);
  x.attitude = Eigen::Quaterniond(y[kQ], y[kQ + 1], y[kQ + 2], y[kQ + 3]).normalized().toRotationMatrix();
  x.angular_velocity = Eigen::Map<const Eigen::Vector3d>(y + kW);
  return x;
}

void set_rigid_state(const RigidBodyState& x, double* y) {
  Eigen::Map<Eigen::Vector3d>(y + kP) = x.position;
  Eigen::Map<Eigen::Vector3d>(y + kV) = x.velocity;
  const Eigen::Quaterniond q(x.attitude);
  y[kQ] = q.w(), y[kQ + 1] = q.x(), y[kQ + 2] = q.y(), y[kQ + 3] = q.z();
  Eigen::Map<Eigen::Vector3d>(y + kW) = x.angular_velocity;
}

Plant::Plant(const Structure& s, const Config& k, const RollGains& roll_gains, const Trajectory* reference)
    : s_(s), gains_(roll_gains), reference_(reference), n_(s.size()), commands_(s.size()) {
  roll_gains.validate();
  inertia_inv_ = s.inertia().inverse();
  set_config(k);
}

void Plant::set_config(const Config& k) {
  if (static_cast<int>(k.size()) != n_) throw std::invalid_argument("configuration size does not match the form");
  k_ = k;
  // The split scheme's per-module geometry: position and thrust direction in S,
  // k = 1 (sin φ, 0, cos φ), k = 0 (0, −sin φ, cos φ).
  SplitWorkspace& w = split_;
  for (auto* v : {&w.e0, &w.e1, &w.sin_ref, &w.cos_ref, &w.fy, &w.fz, &w.px, &w.py, &w.kx, &w.ky}) v->resize(n_);
  for (int i = 0; i < n_; ++i) {
    w.px[i] = s_.positions()[i].x();
    w.py[i] = s_.positions()[i].y();
    w.kx[i] = k_[i] ? 1.0 : 0.0;
    w.ky[i] = k_[i] ? 0.0 : -1.0;
  }
}

MixResult Plant::mix(int i, double roll, double roll_rate, double sin_roll, double cos_roll) const {
  const ModuleParams& p = s_.params();
  const ModuleCommand& c = commands_[i];
  return mix_rotors(-c.fy() * sin_roll + c.fz() * cos_roll,  // thrust_along_roll
                    roll_moment(p, gains_, c.roll(), roll, roll_rate), p);
}

Plant::ModuleForce Plant::module_force(int i, double roll, double roll_rate) const {
  const ModuleParams& p = s_.params();
  double sn, cs;
  detail::roll_sincos(commands_[i], roll, sn, cs);
  const MixResult m = mix(i, roll, roll_rate, sn, cs);
  return {m.thrust() * thrust_direction(k_[i], sn, cs), m.roll_moment(p.rotor_offset_m) / p.roll_inertia_kg_m2,
          m.applied.squaredNorm()};
}

void Plant::rigid_rhs(const double* y, const Eigen::Vector3d& f, const Eigen::Vector3d& m, double* out) const {
  const Eigen::Quaterniond q(y[kQ], y[kQ + 1], y[kQ + 2], y[kQ + 3]);
  const Eigen::Vector3d w(y[kW], y[kW + 1], y[kW + 2]);
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  Eigen::Map<Eigen::Vector3d>(out + kP) = Eigen::Map<const Eigen::Vector3d>(y + kV);
  Eigen::Map<Eigen::Vector3d>(out + kV) =
      r * f / s_.total_mass_kg() - Eigen::Vector3d(0, 0, s_.params().gravity_m_s2);
  // q̇ = ½ q ⊗ (0, Ω)
  out[kQ] = -0.5 * (q.x() * w.x() + q.y() * w.y() + q.z() * w.z());
  out[kQ + 1] = 0.5 * (q.w() * w.x() + q.y() * w.z() - q.z() * w.y());
  out[kQ + 2] = 0.5 * (q.w() * w.y() + q.z() * w.x() - q.x() * w.z());
  out[kQ + 3] = 0.5 * (q.w() * w.z() + q.x() * w.y() - q.y() * w.x());
  const Eigen::Matrix3d& is = s_.inertia();
  Eigen::Map<Eigen::Vector3d>(out + kW) = inertia_inv_ * (m - w.cross(is * w));
}

void Plant::sum_forces(const double* y, Eigen::Vector3d& f, Eigen::Vector3d& m) const {
  f.setZero();
  m.setZero();
  for (int i = 0; i < n_; ++i) {
    const ModuleForce mf = module_force(i, y[roll_index(i)], y[roll_index(i) + 1]);
    f += mf.force;
    m += s_.positions()[i].cross(mf.force);
  }
}

void Plant::rhs_and_quadratures(double t, const double* y, double* ydot, double* qdot) const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
  double u2 = 0;
  for (int i = 0; i < n_; ++i) {
    const int j = roll_index(i);
    const ModuleForce mf = module_force(i, y[j], y[j + 1]);
    f += mf.force;
    m += s_.positions()[i].cross(mf.force);
    u2 += mf.rotor_norm2;
    if (ydot) ydot[j] = y[j + 1], ydot[j + 1] = mf.roll_accel;
  }
  if (ydot) rigid_rhs(y, f, m, ydot);
  if (qdot) {
    qdot[0] = std::sqrt(u2);
    qdot[1] = error_rate(reference_position(t), y);
  }
}

Eigen::Vector3d Plant::reference_position(double t) const {
  return reference_ ? reference_->position(t) : Eigen::Vector3d::Zero();
}

double Plant::error_rate(const Eigen::Vector3d& reference, const double* rigid) const {
  return reference_ ? (Eigen::Map<const Eigen::Vector3d>(rigid + kP) - reference).squaredNorm() : 0.0;
}

void Plant::rhs(double t, const double* y, double* ydot) const { rhs_and_quadratures(t, y, ydot, nullptr); }

void Plant::quadratures(double t, const double* y, double* qdot) const { rhs_and_quadratures(t, y, nullptr, qdot); }

int Plant::saturated_rotors(const double* y) const {
  int count = 0;
  for (int i = 0; i < n_; ++i) {
    const double roll = y[roll_index(i)];
    double sn, cs;
    detail::roll_sincos(commands_[i], roll, sn, cs);
    count += mix(i, roll, y[roll_index(i) + 1], sn, cs).saturated;
  }
  return count;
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
      for (int r : {kV, kV + 1, kV + 2, kW, kW + 1, kW + 2}) rowind.push_back(r);
      rowind.push_back(roll_index(i));
      rowind.push_back(roll_index(i) + 1);
      colptr.push_back(static_cast<int>(rowind.size()));
    }
  }
}

void Plant::jacobian_values(double, const double* y, double* values) const {
  // Rigid block: the module forces do not depend on rigid states, so central differences of the
  // O(1) rigid right-hand side with the force sums held fixed.
  Eigen::Vector3d f, m;
  sum_forces(y, f, m);
  double yp[kRigidStates], fp[kRigidStates], fm[kRigidStates];
  std::copy(y, y + kRigidStates, yp);
  int k = 0;
  for (int c = 0; c < kRigidStates; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(y[c]));
    yp[c] = y[c] + h;
    rigid_rhs(yp, f, m, fp);
    yp[c] = y[c] - h;
    rigid_rhs(yp, f, m, fm);
    yp[c] = y[c];
    for (int r = 0; r < kRigidStates; ++r) values[k++] = (fp[r] - fm[r]) / (2 * h);
  }
  // Module columns, analytic (piecewise: a saturated rotor contributes nothing).
  const ModuleParams& p = s_.params();
  const Eigen::Matrix3d r = rigid_state(y).attitude;
  const double d = p.rotor_offset_m, ix = p.roll_inertia_kg_m2, nm = s_.total_mass_kg();
  const double yj[4] = {d, d, -d, -d};
  for (int i = 0; i < n_; ++i) {
    const ModuleCommand& c = commands_[i];
    const double roll = y[roll_index(i)], rate = y[roll_index(i) + 1];
    double sn, cs;
    detail::roll_sincos(c, roll, sn, cs);
    const MixResult mixed = mix(i, roll, rate, sn, cs);
    const double dthrust_cmd = -c.fy() * cs - c.fz() * sn;
    const double dmoment[2] = {-ix * gains_.kp, -ix * gains_.kd};  // ∂M_x/∂φ, ∂M_x/∂φ̇
    const Eigen::Vector3d dir = thrust_direction(k_[i], sn, cs), ddir = thrust_direction_derivative(k_[i], sn, cs);
    for (int v = 0; v < 2; ++v) {
      double dthrust = 0, dmx = 0;
      for (int j = 0; j < 4; ++j) {
        if (mixed.applied[j] != mixed.commanded[j]) continue;  // saturated
        const double dfj = (v == 0 ? dthrust_cmd / 4 : 0.0) + dmoment[v] / (4 * yj[j]);
        dthrust += dfj;
        dmx += yj[j] * dfj;
      }
      const Eigen::Vector3d dforce = dthrust * dir + (v == 0 ? mixed.thrust() : 0.0) * ddir;
      const Eigen::Vector3d dacc = r * dforce / nm;
      const Eigen::Vector3d dalpha = inertia_inv_ * s_.positions()[i].cross(dforce);
      for (int q = 0; q < 3; ++q) values[k++] = dacc[q];
      for (int q = 0; q < 3; ++q) values[k++] = dalpha[q];
      values[k++] = v == 1 ? 1.0 : 0.0;  // ∂φ̇/∂(φ, φ̇)
      values[k++] = dmx / ix;
    }
  }
}

}  // namespace modopt
