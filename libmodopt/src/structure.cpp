#include "modopt/structure.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace modopt {
namespace {

// Farthest a module may sit from the centre of mass: 10 km is no flying structure, and below it
// m r² and the moments r × F stay far from overflow.
constexpr double kMaxModuleDistanceM = 1e4;

[[noreturn]] void refuse_geometry(const Form& form, const std::string& problem) {
  throw std::invalid_argument("form '" + form.name + "': " + problem);
}

}  // namespace

Structure::Structure(Form form, ModuleParams params) : form_(std::move(form)), params_(params) {
  validate_form(form_);
  params_.validate();
  spacing_m_ = form_.spacing_m.value_or(params_.spacing_m);
  const int n = size();
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& c : form_.cells) centroid += Eigen::Vector2d(c.col, c.row);
  centroid /= n;
  positions_.resize(n);
  inertia_ = n * params_.inertia_kg_m2.asDiagonal().toDenseMatrix();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = spacing_m_ * (Eigen::Vector2d(form_.cells[i].col, form_.cells[i].row) - centroid);
    const double distance = std::hypot(p.x(), p.y());  // p.norm() would overflow first
    if (!(distance <= kMaxModuleDistanceM)) {        // also catches inf and NaN
      std::ostringstream msg;
      msg << "module " << i << " lies " << distance << " m from the centre of mass with spacing_m " << spacing_m_
          << "; the limit is " << kMaxModuleDistanceM << " m";
      refuse_geometry(form_, msg.str());
    }
    positions_[i] = Eigen::Vector3d(p.x(), p.y(), 0.0);
    inertia_.diagonal() += params_.mass_kg * Eigen::Vector3d(p.y() * p.y(), p.x() * p.x(), p.squaredNorm());
  }
  if (!inertia_.allFinite())
    refuse_geometry(form_, "the structure inertia overflows (mass_kg or inertia_kg_m2 too large)");
}

Eigen::Matrix3d module_rotation(std::uint8_t k) {
  return Eigen::AngleAxisd(k ? M_PI / 2 : 0.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Matrix6X structure_matrix(const Structure& s, const Config& k) {
  const int n = s.size();
  require_config_size(k, n);
  Matrix6X out(6, 3 * n);
  const Eigen::Matrix3d ic = Eigen::Vector3d(0, 1, 1).asDiagonal();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& r = s.positions()[i];
    Eigen::Matrix3d hat;
    hat << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
    const Eigen::Matrix3d rc = module_rotation(k[i]) * ic;
    out.block<3, 3>(0, 3 * i) = rc;
    out.block<3, 3>(3, 3 * i) = hat * rc;
  }
  return out;
}

void fill_allocation_matrix(const Structure& s, const Config& k, Matrix6X& a) {
  const int n = s.size();
  // Closed form of S's (Fy, Fz) columns: Fy along ±y or -x of S, Fz along z (docs/conventions.md).
  a.setZero(6, 2 * n);
  for (int i = 0; i < n; ++i) {
    const double x = s.positions()[i].x(), y = s.positions()[i].y();
    if (k[i]) {  // M_i y-axis = -x_S: force (-1,0,0), moment r × (-1,0,0) = (0, 0, y)
      a(0, 2 * i) = -1.0;
      a(5, 2 * i) = y;
    } else {     // M_i y-axis = +y_S: force (0,1,0), moment r × (0,1,0) = (0, 0, x)
      a(1, 2 * i) = 1.0;
      a(5, 2 * i) = x;
    }
    a(2, 2 * i + 1) = 1.0;  // r × e3 = (y, -x, 0)
    a(3, 2 * i + 1) = y;
    a(4, 2 * i + 1) = -x;
  }
}

Matrix6X allocation_matrix(const Structure& s, const Config& k) {
  require_config_size(k, s.size());
  Matrix6X a;
  fill_allocation_matrix(s, k, a);
  return a;
}

const char* wrench_name(int row) {
  static const char* names[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  return names[row];
}

}  // namespace modopt
