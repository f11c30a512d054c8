#pragma once
// The plant of paper Sec. II (libmodopt/plant.hpp) seen as an ODE by the integrators.
#include "modopt/integrators/integrator.hpp"
#include "modopt/plant.hpp"

#include <limits>

namespace modopt::simulation {

class PlantOde final : public integrators::OdeSystem {
 public:
  // Borrows the plant, which must outlive this view: temporaries are refused.
  explicit PlantOde(const Plant& p) : p_(p) {}
  explicit PlantOde(Plant&&) = delete;
  const Plant& plant() const { return p_; }
  int size() const override { return p_.state_size(); }
  int quadrature_size() const override { return Plant::quadrature_size(); }
  void rhs(double t, const double* y, double* ydot) override { p_.rhs(t, y, ydot); }
  void quadratures(double t, const double* y, double* q) override {
    p_.rhs_and_quadratures(reference_at(t), y, nullptr, q);
  }
  void rhs_and_quadratures(double t, const double* y, double* ydot, double* q) override {
    p_.rhs_and_quadratures(q ? reference_at(t) : Eigen::Vector3d(Eigen::Vector3d::Zero()), y, ydot, q);
  }
  void jacobian_pattern(std::vector<int>& c, std::vector<int>& r) const override { p_.jacobian_pattern(c, r); }
  void jacobian_values(double t, const double* y, double* v) override { p_.jacobian_values(t, y, v); }

 private:
  // p*(t) depends on t alone: evaluations at one time (RK4's two middle stages, a step's end and
  // the next step's start) look it up once.
  const Eigen::Vector3d& reference_at(double t) {
    if (!(t == reference_t_)) reference_t_ = t, reference_ = p_.reference_position(t);
    return reference_;
  }

  const Plant& p_;
  double reference_t_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d reference_ = Eigen::Vector3d::Zero();
};

}  // namespace modopt::simulation
