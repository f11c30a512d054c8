#include "modopt/sampled_trajectory.hpp"

#include "modopt/fnv1a.hpp"
#include "modopt/params.hpp"
#include "modopt/piecewise_polynomial.hpp"
#include "modopt/text_input.hpp"
#include "modopt/trajectory_file.hpp"
#include "polynomial_trajectory.hpp"
#include "trajectory_spec.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace modopt {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

const std::vector<std::string> kColumns{"t", "x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az", "yaw"};

bool has(const std::map<std::string, std::size_t>& at, const std::string& name) { return at.count(name) != 0; }

// Column name -> field index; checks which columns go together.
std::map<std::string, std::size_t> read_header(const std::string& line, const std::string& where) {
  std::map<std::string, std::size_t> at;
  const auto fields = split_fields(line, ',');
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string name = lowercase(trim(fields[i]));
    if (std::find(kColumns.begin(), kColumns.end(), name) == kColumns.end())
      fail(where + ": unknown column " + quote(name) + " (known: " + join_names(kColumns) + ")");
    if (!at.emplace(name, i).second) fail(where + ": column " + quote(name) + " appears twice");
  }
  for (const char* required : {"t", "x", "y", "z"})
    if (!has(at, required))
      fail(where + ": the header has no column '" + std::string(required) + "' (t, x, y, z are required)");
  for (const char* group : {"v", "a"}) {
    const int count =
        has(at, std::string(group) + "x") + has(at, std::string(group) + "y") + has(at, std::string(group) + "z");
    if (count != 0 && count != 3) fail(where + ": give all of " + group + "x, " + group + "y, " + group + "z or none");
  }
  if (has(at, "ax") && !has(at, "vx")) fail(where + ": accelerations need the velocities vx, vy, vz too");
  return at;
}

std::string content_hash(const std::map<std::string, std::vector<double>>& columns) {
  Fnv1a hash;
  for (const auto& [name, values] : columns) {
    hash.add(name);
    for (const double v : values) hash.add(v);
  }
  return hash.hex();
}

}  // namespace

std::unique_ptr<Trajectory> sampled_trajectory_from_csv(const std::string& text, const std::string& origin) {
  const std::vector<std::string> lines = split_lines(text);
  std::map<std::string, std::size_t> at;
  std::map<std::string, std::vector<double>> columns;
  std::size_t previous_line = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string line = trim(lines[i]);
    if (line.empty() || line[0] == '#') continue;
    const std::string where = origin + ":" + std::to_string(i + 1);
    if (at.empty()) {
      at = read_header(line, where);
      continue;
    }
    const auto fields = split_fields(line, ',');
    if (fields.size() != at.size())
      fail(where + ": " + std::to_string(fields.size()) + " fields, but the header names " + std::to_string(at.size()));
    for (const auto& [name, index] : at) {
      const std::string field = trim(fields[index]);
      if (field.empty()) fail(where + ": column '" + name + "' is empty");
      columns[name].push_back(parse_number(field, where + ": " + name));
    }
    const auto& t = columns["t"];
    if (t.size() > 1 && !(t.back() > t[t.size() - 2]))
      fail(where + ": t = " + format_number(t.back()) + " is not after t = " + format_number(t[t.size() - 2]) +
           " on line " + std::to_string(previous_line));
    if (t.size() > static_cast<std::size_t>(kMaxTrajectorySamples))
      fail(origin + ": more than " + std::to_string(kMaxTrajectorySamples) + " samples");
    previous_line = i + 1;
  }
  if (at.empty()) fail(origin + ": no header line (t,x,y,z[,vx,vy,vz[,ax,ay,az]][,yaw])");
  const std::size_t n = columns["t"].size();
  if (n < 2) fail(origin + ": " + std::to_string(n) + " samples; a task needs at least 2");

  for (const char* name : {"x", "y", "z", "yaw"})
    for (const double v : columns[name]) require_within_reach(v, std::string("column ") + name, origin);
  std::vector<double> t = columns["t"];
  const double t0 = t.front();
  for (double& v : t) v -= t0;
  const double tf = t.back();
  if (tf > kMaxTrajectoryDurationS)
    fail(origin + ": the samples span " + format_number(tf) + " s, beyond the limit of " +
         format_number(kMaxTrajectoryDurationS) + " s");
  const char* interpolation = has(at, "ax") ? "hermite5" : has(at, "vx") ? "hermite3" : "cubic-spline";
  std::vector<PiecewisePolynomial> axes;
  for (const char* axis : {"x", "y", "z"}) {
    const std::string a(axis);
    axes.push_back(has(at, "ax")   ? hermite(t, columns[a], columns["v" + a], columns["a" + a])
                   : has(at, "vx") ? hermite(t, columns[a], columns["v" + a])
                                   : cubic_spline(t, columns[a]));
    require_finite_motion(axes.back(), origin);
  }
  std::optional<PiecewisePolynomial> yaw;
  if (has(at, "yaw")) {
    yaw = cubic_spline(t, columns["yaw"]);
    require_finite_motion(*yaw, origin);
  }
  std::ostringstream signature;
  signature.precision(17);
  signature << "sampled samples=" << n << " fnv1a64=" << content_hash(columns) << " interpolation=" << interpolation
            << " tf=" << tf;
  return std::make_unique<PolynomialTrajectory>(std::move(axes), std::move(yaw), tf, origin, signature.str());
}

}  // namespace modopt
