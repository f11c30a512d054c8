#pragma once
// Reads an options struct from named values by its visit() list (fields.hpp): a JSON object
// (field_json.hpp) or Python keywords (python/convert.cpp) give the same names, the same
// refusals and the same messages. A key that is not a field is refused with the list of the
// known ones; a value of the wrong type is refused naming its key; an integer beyond its field's
// range is refused before it is narrowed. Ranges are checked by the struct's validate() after.
//
// A Source gives, for a key of keys(): number(key) (finite), integer(key), flag(key), text(key),
// vector3(key), is_null(key), child(key) (a nested Source) and where() (the origin for messages);
// each throws std::invalid_argument "<where>: "<key>" must be ..." for a value of another type.
#include "modopt/fields.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

namespace modopt {

template <class Source>
class FieldReader {
 public:
  // what: the noun of the unknown-key message ("parameter", "simulation option").
  FieldReader(const Source& source, std::string what) : source_(source), what_(std::move(what)) {}

  template <class T>
  void operator()(const Field<T>& f) {
    names_.push_back(f.name);
    if (!has(f.name)) return;
    if constexpr (std::is_same_v<T, double>) {
      f.value = source_.number(f.name);
    } else if constexpr (std::is_same_v<T, bool>) {
      f.value = source_.flag(f.name);
    } else if constexpr (std::is_integral_v<T>) {
      const long long x = source_.integer(f.name);
      // The field's range within the type's, so that the value is refused before it is narrowed.
      const Range limits = Range::closed(std::max(f.range.lo, double(std::numeric_limits<T>::min())),
                                         std::min(f.range.hi, double(std::numeric_limits<T>::max())));
      if (!limits.contains(static_cast<double>(x)))
        throw std::invalid_argument(source_.where() + ": \"" + f.name + "\" must lie in " + limits.text() + ", got " +
                                    std::to_string(x));
      f.value = static_cast<T>(x);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      if (source_.is_null(f.name)) f.value.reset();
      else f.value = source_.number(f.name);
    } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      f.value = source_.vector3(f.name);
    } else if constexpr (std::is_same_v<T, std::string>) {
      f.value = source_.text(f.name);
    } else {
      static_assert(sizeof(T) == 0, "a field type FieldReader does not read");
    }
  }
  template <class E>
  void operator()(const Choice<E>& c) {
    names_.push_back(c.name);
    if (has(c.name)) c.value = c.parse(source_.text(c.name));
  }
  template <class S>
  void operator()(const Group<S>& g) {
    names_.push_back(g.name);
    if (!has(g.name)) return;
    const auto inner_source = source_.child(g.name);
    FieldReader<std::decay_t<decltype(inner_source)>> inner(inner_source, what_);
    inner.read(g.value);
  }

  // Reads every key of the source into s; throws for a key that is not one of s's fields.
  template <class S>
  void read(S& s) {
    s.visit(*this);
    for (const std::string& key : source_.keys())
      if (std::find(names_.begin(), names_.end(), key) == names_.end()) {
        std::string known;
        for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
        throw std::invalid_argument(source_.where() + ": unknown " + what_ + " \"" + key + "\" (allowed: " + known +
                                    ")");
      }
  }

 private:
  bool has(const char* name) const {
    const auto keys = source_.keys();
    return std::find(keys.begin(), keys.end(), name) != keys.end();
  }
  const Source& source_;
  std::string what_;
  std::vector<std::string> names_;
};

// Reads source into s (read_fields(s, source, "parameter")).
template <class S, class Source>
void read_fields(S& s, const Source& source, const std::string& what) {
  FieldReader<Source> reader(source, what);
  reader.read(s);
}

}  // namespace modopt
