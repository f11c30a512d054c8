#include "modopt/payload.hpp"

#include "json_input.hpp"
#include "modopt/fields.hpp"
#include "modopt/params.hpp"
#include "modopt/text_input.hpp"

#include <cmath>
#include <stdexcept>

namespace modopt {
namespace {

[[noreturn]] void refuse(const std::string& where, const std::string& problem) {
  throw std::invalid_argument(where + ": " + problem);
}

std::string mass_name(std::size_t i) { return "payload mass " + std::to_string(i); }

// Integers, or floats whose value is one (1.0), as a form's cells take them.
Cell read_cell(const nlohmann::json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    refuse(where, "\"cell\" must be [col, row], two integers, got " + json_input::excerpt(v));
  const std::string cell = where + ": \"cell\"";
  return {json_input::grid_coordinate(v[0], kMaxCoordinate, cell),
          json_input::grid_coordinate(v[1], kMaxCoordinate, cell)};
}

PointMass read_mass(const nlohmann::json& v, const std::string& where) {
  if (!v.is_object())
    refuse(where, "must be an object {\"mass_kg\", \"cell\" or \"position_m\"}, got " + json_input::excerpt(v));
  PointMass m;
  bool has_mass = false, has_position = false;
  for (const auto& [key, value] : v.items()) {
    if (key == "mass_kg") {
      m.mass_kg = json_input::number(value, key, where), has_mass = true;
    } else if (key == "cell") {
      m.cell = read_cell(value, where);
    } else if (key == "position_m") {
      m.position_m = json_input::vector3(value, key, where), has_position = true;
    } else if (key == "inertia_kg_m2") {
      m.inertia_kg_m2 = json_input::vector3(value, key, where);
    } else {
      refuse(where, "unknown field \"" + key + "\" (known: mass_kg, cell, position_m, inertia_kg_m2)");
    }
  }
  if (!has_mass) refuse(where, "has no \"mass_kg\"");
  if (m.cell.has_value() == has_position) refuse(where, "needs exactly one of \"cell\" and \"position_m\"");
  return m;
}

}  // namespace

double Payload::mass_kg() const {
  double sum = 0;
  for (const PointMass& m : masses) sum += m.mass_kg;
  return sum;
}

std::string Payload::describe() const {
  std::string out;
  for (const PointMass& m : masses) {
    if (!out.empty()) out += "; ";
    out += "mass_kg=" + full_precision(m.mass_kg);
    out += m.cell ? " cell=" + std::to_string(m.cell->col) + "," + std::to_string(m.cell->row)
                  : " position_m=" + fields_detail::value_text(m.position_m);
    out += " inertia_kg_m2=" + fields_detail::value_text(m.inertia_kg_m2);
  }
  return out;
}

void validate_payload(const Payload& p) {
  for (std::size_t i = 0; i < p.masses.size(); ++i) {
    const PointMass& m = p.masses[i];
    const std::string where = mass_name(i);
    if (!(m.mass_kg > 0 && m.mass_kg <= kMaxPayloadMassKg))
      refuse(where,
             "mass_kg must lie in (0, " + shortest_text(kMaxPayloadMassKg) + "], got " + shortest_text(m.mass_kg));
    for (int a = 0; a < 3; ++a)
      if (!(m.inertia_kg_m2[a] >= 0 && m.inertia_kg_m2[a] <= kMaxPayloadInertiaKgM2))
        refuse(where, "inertia_kg_m2 must lie in [0, " + shortest_text(kMaxPayloadInertiaKgM2) + "], got " +
                          shortest_text(m.inertia_kg_m2[a]));
    if (m.cell) continue;
    if (!m.position_m.allFinite()) refuse(where, "position_m must be finite");
    if (m.position_m.z() != 0)
      refuse(where, "position_m z must be 0 (got " + shortest_text(m.position_m.z()) +
                        "): a mass off the plane of the modules would couple lateral forces into roll and pitch, "
                        "which the allocation does not model");
    if (!(std::hypot(m.position_m.x(), m.position_m.y()) <= kMaxPayloadDistanceM))
      refuse(where, "position_m lies farther than " + format_number(kMaxPayloadDistanceM) + " m from the centroid");
  }
}

Payload payload_from_json(const std::string& text, const std::string& origin) {
  const nlohmann::json j = json_input::parse_value(text, origin);
  if (!j.is_array()) {
    const std::string type = j.type_name();
    refuse(origin, "a payload is a JSON list of masses ({\"mass_kg\", \"cell\" or \"position_m\"}, each); got " +
                       std::string(type == "object" || type == "array" ? "an " : "a ") + type);
  }
  Payload p;
  for (std::size_t i = 0; i < j.size(); ++i) p.masses.push_back(read_mass(j[i], origin + ": " + mass_name(i)));
  try {
    validate_payload(p);
  } catch (const std::invalid_argument& e) {
    refuse(origin, e.what());
  }
  return p;
}

bool is_payload_list(const std::string& file_or_list) {
  const std::string text = trim(file_or_list);
  return !text.empty() && (text.front() == '[' || text.front() == '{');
}

Payload load_payload(const std::string& file_or_list) {
  if (is_payload_list(file_or_list)) return payload_from_json(trim(file_or_list), "payload");
  return payload_from_json(read_text_file(file_or_list, "payload file"), file_or_list);
}

}  // namespace modopt
