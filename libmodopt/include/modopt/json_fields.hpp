#pragma once
// Options structs from and to JSON objects by their visit() lists (fields.hpp): the parameter
// file and experiment files. JSON keys are the field names; a group is a nested object; an unset
// optional number is null. Including this header needs nlohmann_json (modopt::core links it
// privately).
#include "modopt/field_reader.hpp"
#include "modopt/fields.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace modopt {

// The JSON object in text, strictly (a duplicate key or deep nesting is refused); `what` says
// what the object holds. Throws std::invalid_argument starting with origin.
nlohmann::json parse_json_object(const std::string& text, const std::string& origin, const std::string& what);

// A FieldReader source over a JSON object; errors start with `where`.
class JsonSource {
 public:
  // Throws std::invalid_argument unless object is a JSON object.
  JsonSource(const nlohmann::json& object, std::string where);
  std::vector<std::string> keys() const;
  const std::string& where() const { return where_; }
  double number(const std::string& key) const;
  long long integer(const std::string& key) const;
  bool flag(const std::string& key) const;
  std::string text(const std::string& key) const;
  Eigen::Vector3d vector3(const std::string& key) const;
  bool is_null(const std::string& key) const;
  JsonSource child(const std::string& key) const;  // where: <where>: "<key>"

 private:
  const nlohmann::json& j_;
  std::string where_;
};

namespace fields_detail {

// Every field (stamped or not) as a JSON value under its name; groups as objects.
class JsonWriter {
 public:
  template <class T>
  void operator()(const Field<T>& f) {
    if constexpr (std::is_same_v<T, std::optional<double>>)
      out[f.name] = f.value ? nlohmann::json(*f.value) : nlohmann::json();
    else if constexpr (std::is_same_v<T, Eigen::Vector3d>) out[f.name] = {f.value[0], f.value[1], f.value[2]};
    else out[f.name] = f.value;
  }
  template <class E>
  void operator()(const Choice<E>& c) {
    out[c.name] = c.text();
  }
  template <class S>
  void operator()(const Group<S>& g) {
    JsonWriter inner;
    visit_copy(g.value, inner);
    out[g.name] = inner.out;
  }
  nlohmann::json out = nlohmann::json::object();
};

}  // namespace fields_detail

// The fields of s as one JSON object; read_fields(s, JsonSource(j, ...), ...) reads it back.
template <class S>
nlohmann::json fields_to_json(const S& s) {
  fields_detail::JsonWriter w;
  visit_copy(s, w);
  return w.out;
}

}  // namespace modopt
