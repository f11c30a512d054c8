// A trajectory given as arrays becomes the sampled trajectory of the same samples as a CSV file
// (sampled_trajectory.hpp): the arrays are written as that CSV's text with 17 significant
// digits, which read back as the same doubles, so the flight is the same bit for bit.
#include "trajectory_arrays.hpp"

#include "modopt/sampled_trajectory.hpp"

#include <cstdio>
#include <stdexcept>

namespace modopt::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The array at key with `columns` values per sample (0: a vector of n), checked.
Array column_block(const py::dict& d, const char* key, py::ssize_t n, int columns) {
  const Array a = Array::ensure(d[key]);
  if (!a) throw std::invalid_argument(std::string("trajectory[\"") + key + "\"] is not an array of numbers");
  const bool ok =
      columns == 0 ? a.ndim() == 1 && a.shape(0) == n : a.ndim() == 2 && a.shape(0) == n && a.shape(1) == columns;
  if (!ok) {
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
    throw std::invalid_argument(std::string("trajectory[\"") + key + "\"] must have shape (" + std::to_string(n) +
                                (columns ? ", " + std::to_string(columns) : std::string(",")) + "), got (" + shape +
                                ")");
  }
  return a;
}

}  // namespace

bool is_trajectory_arrays(py::handle value) { return py::isinstance<py::dict>(value); }

std::unique_ptr<Trajectory> trajectory_from_arrays(py::handle value) {
  const py::dict d = py::reinterpret_borrow<py::dict>(value);
  static const char* const known[] = {"t", "p", "v", "a", "yaw"};
  for (auto [key, _] : d) {
    const std::string k = py::str(key);
    bool found = false;
    for (const char* name : known) found = found || k == name;
    if (!found) throw std::invalid_argument("trajectory: unknown key '" + k + "' (known: t, p, v, a, yaw)");
  }
  if (!d.contains("t") || !d.contains("p")) throw std::invalid_argument("trajectory: arrays need \"t\" and \"p\"");
  if (d.contains("a") && !d.contains("v"))
    throw std::invalid_argument("trajectory: \"a\" needs \"v\" (the samples' velocities)");
  const Array t = Array::ensure(d["t"]);
  if (!t || t.ndim() != 1) throw std::invalid_argument("trajectory[\"t\"] must be a 1-D array of times");
  const py::ssize_t n = t.shape(0);
  std::vector<std::pair<Array, int>> blocks = {{column_block(d, "p", n, 3), 3}};
  std::string text = "t,x,y,z";
  if (d.contains("v")) blocks.push_back({column_block(d, "v", n, 3), 3}), text += ",vx,vy,vz";
  if (d.contains("a")) blocks.push_back({column_block(d, "a", n, 3), 3}), text += ",ax,ay,az";
  if (d.contains("yaw")) blocks.push_back({column_block(d, "yaw", n, 0), 1}), text += ",yaw";
  text += '\n';
  char number[32];
  for (py::ssize_t i = 0; i < n; ++i) {
    std::snprintf(number, sizeof number, "%.17g", t.at(i));
    text += number;
    for (const auto& [a, columns] : blocks)
      for (int c = 0; c < columns; ++c) {
        std::snprintf(number, sizeof number, ",%.17g", a.data()[i * columns + c]);
        text += number;
      }
    text += '\n';
  }
  // NaN and inf print as "nan" and "inf", which the CSV reader refuses with the sample's line;
  // the origin says how a line maps back to the arrays (line 1 is the header).
  return sampled_trajectory_from_csv(text, "trajectory arrays (line k is sample k - 2, from 0)");
}

}  // namespace modopt::python
