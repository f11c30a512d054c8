#include "json_input.hpp"

#include "modopt/text_input.hpp"

#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <vector>

namespace modopt::json_input {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

}  // namespace

nlohmann::json parse_value(const std::string& text, const std::string& origin) {
  using event = nlohmann::json::parse_event_t;
  std::vector<std::set<std::string>> keys;  // the keys seen so far in each open object
  const auto check = [&](int depth, event e, nlohmann::json& parsed) {
    if (depth > kMaxJsonDepth) fail(origin + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    if (e == event::object_start) keys.emplace_back();
    if (e == event::object_end) keys.pop_back();
    if (e == event::key && !keys.back().insert(parsed.get<std::string>()).second)
      fail(origin + ": duplicate key \"" + parsed.get<std::string>() + "\"");
    return true;
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text, check);
  } catch (const nlohmann::json::exception& e) {
    // nlohmann quotes the token it read, which may be the whole file: keep the head.
    fail(origin + ": malformed JSON (" + std::string(e.what()).substr(0, 200) + ")");
  }
  return j;
}

nlohmann::json parse_object(const std::string& text, const std::string& origin, const std::string& what) {
  nlohmann::json j = parse_value(text, origin);
  if (!j.is_object()) fail(origin + ": " + what);
  return j;
}

double number(const nlohmann::json& value, const std::string& key, const std::string& origin) {
  if (!value.is_number()) fail(origin + ": \"" + key + "\" must be a number, got " + excerpt(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(origin + ": \"" + key + "\" is not finite");
  return x;
}

Eigen::Vector3d vector3(const nlohmann::json& value, const std::string& key, const std::string& origin) {
  if (!value.is_array() || value.size() != 3)
    fail(origin + ": \"" + key + "\" must be a list of 3 numbers, got " + excerpt(value));
  return {number(value[0], key, origin), number(value[1], key, origin), number(value[2], key, origin)};
}

std::string string(const nlohmann::json& value, const std::string& key, const std::string& origin) {
  if (!value.is_string()) fail(origin + ": \"" + key + "\" must be a string, got " + excerpt(value));
  return value.get<std::string>();
}

int grid_coordinate(const nlohmann::json& v, int limit, const std::string& origin) {
  const std::string range = "within ±" + std::to_string(limit);
  if (v.is_number_float()) {
    const double x = v.get<double>();
    if (x != std::floor(x) || std::abs(x) > limit)
      fail(origin + ": coordinate " + excerpt(v) + " is not an integer grid index " + range);
    return static_cast<int>(x);
  }
  if (!v.is_number_integer()) fail(origin + ": coordinate must be an integer, got " + excerpt(v));
  const bool in_range = v.is_number_unsigned() ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(limit)
                                               : v.get<std::int64_t>() >= -limit && v.get<std::int64_t>() <= limit;
  if (!in_range) fail(origin + ": coordinate " + v.dump() + " is not " + range);
  return v.get<int>();
}

std::string excerpt(const nlohmann::json& value) {
  // dump() can produce a long text and emits invalid UTF-8 as an error: replace it instead.
  return quote(value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace modopt::json_input
