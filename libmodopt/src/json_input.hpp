#pragma once
// Strict JSON for modopt's input files (forms, trajectories, parameters). nlohmann::json alone
// keeps the last of two equal keys and nests without bound; here a duplicate key or nesting
// deeper than kMaxJsonDepth is refused. Errors are std::invalid_argument starting with the origin.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>

namespace modopt::json_input {

// Deeper than any modopt file needs (a form's cells are at depth 3).
constexpr int kMaxJsonDepth = 16;

// The JSON value (of any type) in text.
nlohmann::json parse_value(const std::string& text, const std::string& origin);
// The JSON object in text; `what` says what the object holds ("a form file is a JSON object with ...").
nlohmann::json parse_object(const std::string& text, const std::string& origin, const std::string& what);
// A finite number at key.
double number(const nlohmann::json& value, const std::string& key, const std::string& origin);
// A list of 3 finite numbers at key.
Eigen::Vector3d vector3(const nlohmann::json& value, const std::string& key, const std::string& origin);
// A string at key.
std::string string(const nlohmann::json& value, const std::string& key, const std::string& origin);
// A grid index within ±limit: a JSON integer (signed or unsigned), or a number written as a
// float whose value is such an integer (scripts write 1.0 for 1).
int grid_coordinate(const nlohmann::json& value, int limit, const std::string& origin);
// value as JSON text for an error message, clipped like quote().
std::string excerpt(const nlohmann::json& value);

}  // namespace modopt::json_input
