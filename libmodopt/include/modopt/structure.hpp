#pragma once
// Structure model (paper Sec. II and eq. (4)-(5)): module positions about the centre of mass,
// the structure inertia I_S, the 6x3n structure matrix S(k) = P̄ R̄ Ī_c and the 6x2n allocation
// matrix A(k) (S with the zero x-force columns dropped). Immutable once built.
//
// Wrench order: (Fx, Fy, Fz, Mx, My, Mz) in frame S. Allocation variables
// x = (Fy_0, Fz_0, ..., Fy_{n-1}, Fz_{n-1}) in newtons, each in its module frame M_i.
#include "modopt/config.hpp"
#include "modopt/form.hpp"
#include "modopt/params.hpp"
#include "modopt/payload.hpp"

#include <Eigen/Core>
#include <vector>

namespace modopt {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

class Structure {
 public:
  // Uses form.spacing_m when set (params() then carries it), else params.spacing_m. Validates
  // both, and the payload (its cells must be cells of the form). S sits at the centre of mass
  // of modules and payload.
  Structure(Form form, ModuleParams params, Payload payload = {});

  const Form& form() const { return form_; }
  const ModuleParams& params() const { return params_; }
  int size() const { return form_.size(); }
  double spacing_m() const { return params_.spacing_m; }
  // r_i in S, metres (z = 0): from the centre of mass, payload included.
  const std::vector<Eigen::Vector3d>& positions() const { return positions_; }
  // I_S = n I + m Σ diag(y_i², x_i², x_i² + y_i²) + Σ_j (I_j + m_j diag(y_j², x_j², x_j² + y_j²))
  // over the payload masses j, kg m² (products of inertia omitted, as in the paper's I_S).
  const Eigen::Matrix3d& inertia() const { return inertia_; }
  // n m plus the payload's mass.
  double total_mass_kg() const { return total_mass_kg_; }
  const Payload& payload() const { return payload_; }
  // Position of payload mass j in S (from the centre of mass), metres.
  const std::vector<Eigen::Vector3d>& payload_positions() const { return payload_positions_; }
  // The centre of mass seen from the centroid of the module cells (zero without a payload), metres.
  const Eigen::Vector3d& centre_of_mass_offset() const { return centre_of_mass_offset_; }

 private:
  Form form_;
  ModuleParams params_;
  Payload payload_;
  double total_mass_kg_;
  Eigen::Vector3d centre_of_mass_offset_;
  std::vector<Eigen::Vector3d> positions_, payload_positions_;
  Eigen::Matrix3d inertia_;
};

// Module orientation in S: Rz(k π/2).
Eigen::Matrix3d module_rotation(std::uint8_t k);
// S(k), 6 x 3n, eq. (4)-(5).
Matrix6X structure_matrix(const Structure& s, const Config& k);
// A(k), 6 x 2n: columns (Fy_i, Fz_i) of S(k).
Matrix6X allocation_matrix(const Structure& s, const Config& k);
// Same, written into a preallocated 6 x 2n matrix (no allocation; used in the search loops).
void fill_allocation_matrix(const Structure& s, const Config& k, Matrix6X& a);

const char* wrench_name(int row);  // "Fx", ..., "Mz"

}  // namespace modopt
