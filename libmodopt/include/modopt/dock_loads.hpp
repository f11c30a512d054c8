#pragma once
// Loads on the docks that hold a structure together (the paper's stated future work;
// docs/dock_loads.md derives every step). Given the module forces and the structure's angular
// velocity at one instant, the rigid-body dynamics of Sec. II fix the motion, and each module
// must receive from its docks the wrench that makes it move with the structure (its module
// load). Across a straight cut the transmitted wrench is the sum of one side's module loads
// (exact, Newton–Euler on that side). Per dock, where a cut crosses several docks (a form with
// a cycle), the split follows a compliance model computed once per form: identical docks, each
// four magnets at the corners of the shared cage face acting as equal springs between rigid
// cages. Every frame is S (the structure frame); a dock's own frame is (n, t, z): n from its
// first module to its second, t = z × n along the shared edge, z up.
#include "modopt/dock_params.hpp"
#include "modopt/structure.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <array>
#include <string>
#include <vector>

namespace modopt {

struct Dock {
  int first = 0, second = 0;  // module indices, second = first's neighbour along +n
  Eigen::Vector3d point;      // the middle of the shared face, in S
  Eigen::Matrix3d frame;      // columns n, t, z in S
};

// Every pair of edge-neighbour modules, in the order (first, second) with first < second.
std::vector<Dock> docks_of(const Structure& s);

// The wrench (force in S, N; moment about the module's centre r_i, N m) that the docks must
// apply to each module, given each module's thrust vector in S (N) and the structure's angular
// velocity in S (rad/s). A payload mass loads its carrier (payload_carriers). Gravity loads no
// dock (it pulls every mass in proportion, as the motion does). The loads sum
// to zero, as force and as moment about any point, exactly (docs/dock_loads.md: the paper's I_S
// omits the product of inertia of an asymmetric form; its share is spread over the modules).
// The module that carries each payload mass: the module nearest to it (the lowest index on a
// tie), which for a mass at a cell is that cell's module (docs/payload.md).
std::vector<int> payload_carriers(const Structure& s);

std::vector<Vector6> module_loads(const Structure& s, const std::vector<Eigen::Vector3d>& module_forces,
                                  const Eigen::Vector3d& angular_velocity);

// module_loads for one form at many instants (a flight's control updates): what does not depend
// on the forces (I_S factorised, the omitted product of inertia, the payload carriers) is computed
// once, and `compute` writes into the caller's buffer, allocating nothing once it has its size.
// The same numbers as module_loads, bit for bit (module_loads is one of these, used once).
class ModuleLoads {
 public:
  explicit ModuleLoads(const Structure& s);
  ModuleLoads(Structure&&) = delete;  // holds the structure by reference
  void compute(const std::vector<Eigen::Vector3d>& module_forces, const Eigen::Vector3d& angular_velocity,
               std::vector<Vector6>& loads) const;

 private:
  const Structure& s_;
  Eigen::LDLT<Eigen::Matrix3d> inertia_;  // I_S
  Eigen::Matrix3d omitted_, own_;         // Σ m x y in the xy entries; one module's inertia
  std::vector<int> carriers_;             // payload_carriers
};

// A straight grid line between two columns (along y) or two rows (along x) with modules on both
// sides; `side` holds the modules below it (smaller coordinate).
struct Cut {
  bool between_columns = true;
  int index = 0;  // between column (or row) index and index + 1
  std::vector<int> side;
  std::vector<int> docks;  // indices into docks_of(s) that the line crosses
};
std::vector<Cut> straight_cuts(const Structure& s, const std::vector<Dock>& docks);

// The wrench that the other side applies to `side` (force in S; moment about `point` in S).
Vector6 cut_wrench(const Structure& s, const std::vector<Vector6>& loads, const std::vector<int>& side,
                   const Eigen::Vector3d& point);

// The compliance model: a linear map from module loads to dock wrenches, computed once per form
// (it depends on positions and DockParams, not on the configuration).
class DockLoadMap {
 public:
  DockLoadMap(const Structure& s, const DockParams& params);
  const std::vector<Dock>& docks() const { return docks_; }
  // Per dock: (force; moment about the dock point) that its second module applies to its first,
  // in the dock frame (n, t, z). Force along n > 0 pulls the first module towards the second:
  // the dock holds against a pull (tension); < 0 the faces press together.
  std::vector<Vector6> dock_wrenches(const std::vector<Vector6>& loads) const;
  // The same into `wrenches`, with the solve's vectors in `work`: no allocation once they have
  // their sizes (a flight's control updates). The same numbers, bit for bit.
  struct Workspace {
    Eigen::VectorXd rhs, solved, displacements;
  };
  void dock_wrenches(const std::vector<Vector6>& loads, std::vector<Vector6>& wrenches, Workspace& work) const;

 private:
  std::vector<Dock> docks_;
  int n_ = 0;
  std::vector<Eigen::Matrix<double, 6, 12>> compatibility_;    // per dock, on (first, second)
  std::vector<Eigen::Matrix<double, 6, 6>> stiffness_;         // per dock, in S
  std::vector<Eigen::Matrix<double, 6, 12>> wrench_maps_;      // per dock, stiffness * compatibility
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;  // K with module 0 held
};

// The force (n, t, z) on each of a dock's four magnets as a linear map of the dock wrench, by the
// spring model of DockLoadMap: f_m = F/4 + θ × q_m, θ the dock's rotation under the moment.
std::array<Eigen::Matrix<double, 3, 6>, 4> magnet_force_maps(double spacing_m, const DockParams& params);

// Utilisation of one dock: the largest over its four magnets of tension/pull + shear/(μ pull),
// where the magnet forces follow from the dock wrench by the same spring model. 1: it opens.
double dock_utilisation(const Vector6& dock_wrench, double spacing_m, const DockParams& params);
// The same with the maps of magnet_force_maps computed once (a flight evaluates every dock per step).
using MagnetForceMaps = std::array<Eigen::Matrix<double, 3, 6>, 4>;
double dock_utilisation(const Vector6& dock_wrench, const MagnetForceMaps& maps, const DockParams& params);

}  // namespace modopt
