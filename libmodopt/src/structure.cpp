#include "modopt/structure.hpp"

#include <Eigen/Geometry>
#include <algorithm>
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

// Point mass m at p (z = 0) about the origin: m diag(y², x², x² + y²), the paper's I_S terms.
Eigen::Vector3d planar_inertia(double m, const Eigen::Vector3d& p) {
  return m * Eigen::Vector3d(p.y() * p.y(), p.x() * p.x(), p.x() * p.x() + p.y() * p.y());
}

}  // namespace

Structure::Structure(Form form, ModuleParams params, Payload payload)
    : form_(std::move(form)), params_(params), payload_(std::move(payload)) {
  validate_form(form_);  // a form's own spacing among it: it replaces the module parameter's
  params_.validate();
  validate_payload(payload_);
  if (form_.spacing_m) params_.spacing_m = *form_.spacing_m;  // params() carries what the form flies with
  const int n = size();
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& c : form_.cells) centroid += Eigen::Vector2d(c.col, c.row);
  centroid /= n;
  const auto from_centroid = [&](const Cell& c) {
    const Eigen::Vector2d p = params_.spacing_m * (Eigen::Vector2d(c.col, c.row) - centroid);
    return Eigen::Vector3d(p.x(), p.y(), 0.0);
  };
  // The modules' own centre of mass is the centroid; the payload moves it.
  total_mass_kg_ = params_.mass_kg * n + payload_.mass_kg();
  Eigen::Vector3d payload_moment = Eigen::Vector3d::Zero();
  payload_positions_.resize(payload_.masses.size());
  for (std::size_t j = 0; j < payload_.masses.size(); ++j) {
    const PointMass& m = payload_.masses[j];
    if (m.cell && std::find(form_.cells.begin(), form_.cells.end(), *m.cell) == form_.cells.end())
      refuse_geometry(form_, "payload mass " + std::to_string(j) + ": cell [" + std::to_string(m.cell->col) + ", " +
                                 std::to_string(m.cell->row) + "] is not a cell of the form");
    payload_positions_[j] = m.cell ? from_centroid(*m.cell) : m.position_m;
    payload_moment += m.mass_kg * payload_positions_[j];
  }
  centre_of_mass_offset_ = payload_moment / total_mass_kg_;
  positions_.resize(n);
  inertia_ = n * params_.inertia_kg_m2.asDiagonal().toDenseMatrix();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = from_centroid(form_.cells[i]) - centre_of_mass_offset_;
    const double distance = std::hypot(p.x(), p.y());  // p.norm() would overflow first
    if (!(distance <= kMaxModuleDistanceM)) {          // also catches inf and NaN
      std::ostringstream msg;
      msg << "module " << i << " lies " << distance << " m from the centre of mass with spacing_m " << params_.spacing_m
          << "; the limit is " << kMaxModuleDistanceM << " m";
      refuse_geometry(form_, msg.str());
    }
    positions_[i] = p;
    inertia_.diagonal() += planar_inertia(params_.mass_kg, p);
  }
  for (std::size_t j = 0; j < payload_.masses.size(); ++j) {
    const PointMass& m = payload_.masses[j];
    payload_positions_[j] -= centre_of_mass_offset_;
    inertia_.diagonal() += m.inertia_kg_m2 + planar_inertia(m.mass_kg, payload_positions_[j]);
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
    } else {  // M_i y-axis = +y_S: force (0,1,0), moment r × (0,1,0) = (0, 0, x)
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
