#pragma once
// A payload: point masses (a gripper, a battery, a parcel), each with an optional inertia about
// its own centre, carried rigidly by the structure (docs/payload.md). A payload file is a JSON
// list of masses:
//   [{"mass_kg": 0.02, "cell": [1, 0]}, {"mass_kg": 0.01, "position_m": [0.05, -0.02, 0],
//     "inertia_kg_m2": [1e-6, 1e-6, 2e-6]}]
// A mass sits at the centre of a cell of the form (`cell`, [col, row]) or at a position
// (`position_m`, metres in the axes of S from the centroid of the module cells, z = 0).
// Structure (structure.hpp) moves the centre of mass and the inertia with it.
#include "modopt/form.hpp"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace modopt {

struct PointMass {
  double mass_kg = 0;
  std::optional<Cell> cell;                                 // set: at this cell's centre
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();     // when cell is unset
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d::Zero();  // diagonal, about its centre, axes of S
};

struct Payload {
  std::vector<PointMass> masses;
  bool empty() const { return masses.empty(); }
  double mass_kg() const;
  // Every mass at full precision ("mass_kg=0.02 cell=1,0 inertia_kg_m2=(0,0,0); ..."), for stamps.
  std::string describe() const;
};

// Largest mass and inertia of one payload mass (the module limits, params.hpp), and largest
// distance from the centroid (the structure's limit on module distances).
constexpr double kMaxPayloadMassKg = 1e3, kMaxPayloadInertiaKgM2 = 1e3, kMaxPayloadDistanceM = 1e4;

// Throws std::invalid_argument naming the mass and the field: a mass outside (0, 1000] kg, a
// negative or non-finite inertia, a position off the plane of the modules (z != 0: the decoupled
// allocation of docs/conventions.md needs every mass in that plane) or too far away. Whether a
// cell is in the form is checked by Structure.
void validate_payload(const Payload& p);
// The payload of a JSON list's text; throws std::invalid_argument starting with origin.
Payload payload_from_json(const std::string& text, const std::string& origin);
// A payload file (at most kMaxInputBytes), or, when spec starts with '[', the list itself (with
// '{', one mass not in a list, refused as such rather than looked for as a file).
Payload load_payload(const std::string& file_or_list);
// Whether load_payload takes file_or_list as JSON text (it starts with '[' or '{'), not a file.
bool is_payload_list(const std::string& file_or_list);

}  // namespace modopt
