#include "modopt/json_fields.hpp"

#include "json_input.hpp"

#include <stdexcept>

namespace modopt {

nlohmann::json parse_json_object(const std::string& text, const std::string& origin, const std::string& what) {
  return json_input::parse_object(text, origin, what);
}

namespace {
[[noreturn]] void refuse(const std::string& msg) { throw std::invalid_argument(msg); }
}  // namespace

JsonSource::JsonSource(const nlohmann::json& object, std::string where) : j_(object), where_(std::move(where)) {
  if (!j_.is_object()) refuse(where_ + " must be a JSON object, got " + json_input::excerpt(j_));
}

std::vector<std::string> JsonSource::keys() const {
  std::vector<std::string> keys;
  for (auto it = j_.begin(); it != j_.end(); ++it) keys.push_back(it.key());
  return keys;
}

double JsonSource::number(const std::string& key) const { return json_input::number(j_.at(key), key, where_); }

long long JsonSource::integer(const std::string& key) const {
  const nlohmann::json& v = j_.at(key);
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<unsigned long long>() > 9223372036854775807ULL))
    refuse(where_ + ": \"" + key + "\" must be an integer, got " + json_input::excerpt(v));
  return v.get<long long>();
}

bool JsonSource::flag(const std::string& key) const {
  const nlohmann::json& v = j_.at(key);
  if (!v.is_boolean()) refuse(where_ + ": \"" + key + "\" must be true or false, got " + json_input::excerpt(v));
  return v.get<bool>();
}

std::string JsonSource::text(const std::string& key) const { return json_input::string(j_.at(key), key, where_); }

Eigen::Vector3d JsonSource::vector3(const std::string& key) const {
  return json_input::vector3(j_.at(key), key, where_);
}

bool JsonSource::is_null(const std::string& key) const { return j_.at(key).is_null(); }

JsonSource JsonSource::child(const std::string& key) const {
  return JsonSource(j_.at(key), where_ + ": \"" + key + "\"");
}

}  // namespace modopt
