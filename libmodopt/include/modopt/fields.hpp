#pragma once
// One list of the fields of each options struct, after Drake's Serialize/DRAKE_NVP: a struct's
//   template <class V> void visit(V& v) { v(field(mass_kg, "mass_kg", "kg", "module mass", Range::positive())); ... }
// names every setting once, with its unit, a one-line description and its valid range. What is
// said about a setting anywhere is derived from that list: the range checks and their messages
// (check_ranges), the results stamp (describe_fields, values_tuple), the readers of JSON files
// and of Python keywords (FieldReader), the help texts and docs/parameters.md (field_docs). A new
// setting is one line in its struct's visit().
//
// A field is a number (double, int, long, optionally unset), a 3-vector, a flag, a text, or a choice
// among an enum's names; a group is a nested struct with its own visit() (the controller gains
// inside the simulation options), read from a nested object.
#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace modopt {

// The values a number may take, each end open or closed; an infinite end is always open.
struct Range {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_closed = false, hi_closed = false;
  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range closed_open(double lo, double hi) { return {lo, hi, true, false}; }
  // False for NaN and, on a finite-bounded range, for infinities.
  bool contains(double x) const {
    return (lo_closed ? x >= lo : x > lo) && (hi_closed ? x <= hi : x < hi) && !std::isnan(x);
  }
  std::string text() const;  // "(0, inf)", "[1, 1000]"
};

// "x" at full precision ("%.17g"): every digit a double needs to read back the same (stamps).
std::string full_precision(double x);
// The shortest text that reads back as x ("0.00125", "1e-08"), for help texts.
std::string shortest_text(double x);
// The text with each decimal number in it (one with a point or an exponent) at its shortest text
// ("mass_kg=0.029999999999999999 cell=1,0" -> "mass_kg=0.03 cell=1,0"): a stamp as a message quotes
// it. Integers, and digits inside a word ("kg_m2", "v2"), are left as they are.
std::string shortest_numbers(const std::string& text);

template <class T>
struct Field {
  T& value;
  const char* name;         // the key in files and Python, and the name in messages
  const char* unit;         // SI unit, "" for a pure number
  const char* description;  // one line
  Range range;              // numbers only
  bool stamped;             // false for settings that do not change an answer (solver output)
};

template <class T>
Field<T> field(T& value, const char* name, const char* unit, const char* description, Range range = {},
               bool stamped = true) {
  return {value, name, unit, description, range, stamped};
}

// One of an enum's names; names() lists them in enumerator order, parse() throws for others.
template <class E>
struct Choice {
  E& value;
  const char* name;
  const char* description;
  std::vector<std::string> (*names)();
  E (*parse)(const std::string&);
  std::string text() const { return names()[static_cast<std::size_t>(value)]; }
};

template <class E>
Choice<E> choice(E& value, const char* name, const char* description, std::vector<std::string> (*names)(),
                 E (*parse)(const std::string&)) {
  return {value, name, description, names, parse};
}

template <class S>
struct Group {
  S& value;
  const char* name;
  const char* description;
  bool stamped;  // false: left out of the stamp (a group whose values earlier files imply)
};

template <class S>
Group<S> group(S& value, const char* name, const char* description, bool stamped = true) {
  return {value, name, description, stamped};
}

// visit() on a copy: the visitors below that only read take const structs.
template <class S, class V>
void visit_copy(const S& s, V& v) {
  S copy = s;
  copy.visit(v);
}

namespace fields_detail {

[[noreturn]] void out_of_range(const std::string& name, const Range& range, double value);

// Range checks: throws std::invalid_argument("<prefix><name> must lie in <range>, got <value>").
class RangeCheck {
 public:
  explicit RangeCheck(std::string prefix) : prefix_(std::move(prefix)) {}
  template <class T>
  void operator()(const Field<T>& f) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      check(f, static_cast<double>(f.value));
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      if (f.value) check(f, *f.value);
    } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      for (int i = 0; i < 3; ++i) check(f, f.value[i]);
    }
  }
  template <class E>
  void operator()(const Choice<E>&) {}
  template <class S>
  void operator()(const Group<S>& g) {
    RangeCheck inner(prefix_ + g.name + ".");
    g.value.visit(inner);
  }

 private:
  template <class T>
  void check(const Field<T>& f, double x) {
    if (!f.range.contains(x)) out_of_range(prefix_ + f.name, f.range, x);
  }
  std::string prefix_;
};

std::string value_text(double x);
inline std::string value_text(int x) { return std::to_string(x); }
inline std::string value_text(long x) { return std::to_string(x); }
inline std::string value_text(bool x) { return x ? "1" : "0"; }
inline std::string value_text(const std::optional<double>& x) { return x ? value_text(*x) : "unset"; }
inline std::string value_text(const std::string& x) { return x; }
std::string value_text(const Eigen::Vector3d& x);

// "name=value name=value ..." of the stamped fields.
class Describe {
 public:
  template <class T>
  void operator()(const Field<T>& f) {
    if (f.stamped) add(f.name, value_text(f.value));
  }
  template <class E>
  void operator()(const Choice<E>& c) {
    add(c.name, c.text());
  }
  template <class S>
  void operator()(const Group<S>& g) {
    if (!g.stamped) return;
    Describe inner;
    visit_copy(g.value, inner);
    add(g.name, "[" + inner.text + "]");
  }
  std::string text;

 private:
  void add(const char* name, const std::string& value) { text += (text.empty() ? "" : " ") + (name + ("=" + value)); }
};

// "(v1,v2,...)" of the stamped fields.
class Tuple {
 public:
  template <class T>
  void operator()(const Field<T>& f) {
    if (f.stamped) text += (text.empty() ? "" : ",") + value_text(f.value);
  }
  std::string text;
};

}  // namespace fields_detail

// Throws std::invalid_argument naming the first field (prefixed) outside its range.
template <class S>
void check_ranges(const S& s, const std::string& prefix = "") {
  fields_detail::RangeCheck check(prefix);
  visit_copy(s, check);
}

// Every stamped field as "name=value", space separated, numbers at full precision.
template <class S>
std::string describe_fields(const S& s) {
  fields_detail::Describe d;
  visit_copy(s, d);
  return d.text;
}

// The stamped values alone, "(v1,v2,...)", for structs whose stamp names the struct once.
template <class S>
std::string values_tuple(const S& s) {
  fields_detail::Tuple t;
  visit_copy(s, t);
  return "(" + t.text + ")";
}

// One line of documentation per field, groups flattened with dotted names ("gains.kp").
struct FieldDoc {
  std::string name, unit, kind, default_value, range, description;
};

namespace fields_detail {

class Docs {
 public:
  explicit Docs(std::string prefix, std::vector<FieldDoc>& out) : prefix_(std::move(prefix)), out_(out) {}
  template <class T>
  void operator()(const Field<T>& f) {
    std::string range =
        f.range.lo == -std::numeric_limits<double>::infinity() && f.range.hi == std::numeric_limits<double>::infinity()
            ? ""
            : f.range.text();
    out_.push_back({prefix_ + f.name, f.unit, kind<T>(), default_text(f.value), range, f.description});
  }
  template <class E>
  void operator()(const Choice<E>& c) {
    std::string known;
    for (const auto& n : c.names()) known += (known.empty() ? "" : ", ") + n;
    out_.push_back({prefix_ + c.name, "", "name", c.text(), known, c.description});
  }
  template <class S>
  void operator()(const Group<S>& g) {
    Docs inner(prefix_ + g.name + ".", out_);
    visit_copy(g.value, inner);
  }

 private:
  template <class T>
  static const char* kind() {
    if constexpr (std::is_same_v<T, bool>) return "flag";
    else if constexpr (std::is_integral_v<T>) return "integer";
    else if constexpr (std::is_same_v<T, Eigen::Vector3d>) return "3 numbers";
    else if constexpr (std::is_same_v<T, std::string>) return "text";
    else return "number";
  }
  static std::string default_text(double x) { return shortest_text(x); }
  static std::string default_text(int x) { return std::to_string(x); }
  static std::string default_text(long x) { return std::to_string(x); }
  static std::string default_text(bool x) { return x ? "true" : "false"; }
  static std::string default_text(const std::optional<double>& x) { return x ? shortest_text(*x) : "unset"; }
  static std::string default_text(const std::string& x) { return x.empty() ? "none" : "\"" + x + "\""; }
  static std::string default_text(const Eigen::Vector3d& x) {
    return "[" + shortest_text(x[0]) + ", " + shortest_text(x[1]) + ", " + shortest_text(x[2]) + "]";
  }
  std::string prefix_;
  std::vector<FieldDoc>& out_;
};

}  // namespace fields_detail

// The fields of s (its current values as defaults), in visit() order.
template <class S>
std::vector<FieldDoc> field_docs(const S& s) {
  std::vector<FieldDoc> docs;
  fields_detail::Docs d("", docs);
  visit_copy(s, d);
  return docs;
}

// "name [unit]: description (range, default D)", one line per field, for help texts.
std::string field_help(const std::vector<FieldDoc>& docs, const std::string& indent = "  ");
// The same as a Markdown table (docs/parameters.md).
std::string field_table(const std::vector<FieldDoc>& docs);

}  // namespace modopt
