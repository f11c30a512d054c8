// One results row as text and back: RFC 4180 cells, plain decimal numbers, full precision. On
// its own so that the fuzz target builds it without the rest of the search.
#include "modopt/search/results_row.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace modopt::search {
namespace {

std::string number(double x, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

// RFC 4180: a cell holding a comma, a quote or a line break is quoted, its quotes doubled.
std::string quoted(const std::string& c) {
  if (c.find_first_of(",\"\r\n") == std::string::npos) return c;
  std::string out = "\"";
  for (char ch : c) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c != '"') cells.back() += c;
      else if (i + 1 < line.size() && line[i + 1] == '"') cells.back() += '"', ++i;
      else in_quotes = false;
    } else if (c == '"' && cells.back().empty()) {
      in_quotes = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c == '"') {
      throw std::invalid_argument("a quote inside an unquoted cell");
    } else {
      cells.back() += c;
    }
  }
  if (in_quotes) throw std::invalid_argument("an unterminated quoted cell");
  return cells;
}

// Decimal numbers only: no blanks, hex, "inf" or trailing characters.
double strict_double(const std::string& s, const char* what) {
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos)
    throw std::invalid_argument(std::string(what) + " '" + s + "' is not a decimal number");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v))
    throw std::invalid_argument(std::string(what) + " '" + s + "' is not a finite number");
  return v;
}

long strict_long(const std::string& s, const char* what) {
  if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument(std::string(what) + " '" + s + "' is not a non-negative integer");
  return std::stol(s);
}

// Empty when not measured (NaN).
std::string measured(double x) { return std::isnan(x) ? "" : number(x, 17); }
double measured(const std::string& cell, const char* what) {
  return cell.empty() ? std::numeric_limits<double>::quiet_NaN() : strict_double(cell, what);
}

Row parse_cells(const std::vector<std::string>& c) {
  Row r;
  r.bits = c[0];
  if (r.bits.empty() || r.bits.find_first_not_of("01") != std::string::npos)
    throw std::invalid_argument("bits '" + r.bits + "' is not a bit string");
  r.rank = static_cast<int>(strict_long(c[1], "rank"));
  if (r.rank > 6) throw std::invalid_argument("rank " + c[1] + " exceeds 6");
  r.run.outcome = parse_outcome(c[2]);
  if (r.run.outcome == Outcome::not_run) throw std::invalid_argument("a row cannot be 'not-run'");
  r.run.reason = c[3];
  if (r.run.completed() != !c[4].empty())
    throw std::invalid_argument(r.run.completed() ? "a completed row has no effort"
                                                  : "a row that did not complete has an effort");
  r.run.effort_n_s = r.run.completed() ? strict_double(c[4], "effort") : std::numeric_limits<double>::quiet_NaN();
  r.run.time_reached_s = strict_double(c[5], "time reached");
  r.run.steps = strict_long(c[6], "control steps");
  r.wall_time_s = strict_double(c.back(), "wall time");
  if (r.run.time_reached_s < 0 || r.wall_time_s < 0 || (r.run.completed() && r.run.effort_n_s < 0))
    throw std::invalid_argument("a negative time or effort");
  if (c.size() == kRowCells) {
    r.run.peak_rotor_use = measured(c[7], "peak rotor use");
    r.run.peak_roll_rad = measured(c[8], "peak roll");
    r.run.saturated_rotor_updates = strict_long(c[9], "saturated rotor updates");
    r.run.peak_dock_utilisation = measured(c[10], "peak dock utilisation");
  }
  return r;
}

}  // namespace

std::string format_row(const Row& r, bool margins) {
  std::string line = r.bits + ',' + std::to_string(r.rank) + ',' + to_string(r.run.outcome) + ',' +
                     quoted(r.run.reason) + ',' + (r.run.completed() ? number(r.run.effort_n_s, 17) : "") + ',' +
                     number(r.run.time_reached_s, 17) + ',' + std::to_string(r.run.steps) + ',';
  if (margins)  // before the wall time, which stays the last column
    line += measured(r.run.peak_rotor_use) + ',' + measured(r.run.peak_roll_rad) + ',' +
            std::to_string(r.run.saturated_rotor_updates) + ',' + measured(r.run.peak_dock_utilisation) + ',';
  return line + number(r.wall_time_s, 6);
}

Row parse_row(const std::string& line) {
  const auto c = split_csv(line);
  if (c.size() != kRowCells && c.size() != kRowCellsWithoutMargins)
    throw std::invalid_argument("expected " + std::to_string(kRowCells) + " cells (or " +
                                std::to_string(kRowCellsWithoutMargins) + " without margins), found " +
                                std::to_string(c.size()));
  return parse_cells(c);
}

Row parse_row(const std::string& line, bool margins) {
  const auto c = split_csv(line);
  const std::size_t expected = margins ? kRowCells : kRowCellsWithoutMargins;
  if (c.size() != expected)
    throw std::invalid_argument("expected " + std::to_string(expected) + " cells, found " + std::to_string(c.size()));
  return parse_cells(c);
}

}  // namespace modopt::search
