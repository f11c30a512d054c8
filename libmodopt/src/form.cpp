#include "modopt/form.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <queue>
#include <set>
#include <sstream>
#include <stdexcept>

namespace modopt {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

int parse_count(const std::string& text, const std::string& spec) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    fail("bad form spec '" + spec + "': '" + text + "' is not a positive integer");
  if (text.size() > 6) fail("bad form spec '" + spec + "': size " + text + " is absurd");
  const int value = std::stoi(text);
  if (value <= 0) fail("bad form spec '" + spec + "': sizes must be at least 1");
  return value;
}

void require_size(long long n, const std::string& spec) {
  if (n > kMaxModules)
    fail("bad form spec '" + spec + "': " + std::to_string(n) + " modules exceeds the limit of " +
         std::to_string(kMaxModules));
}

Form rectangle(int rows, int cols, const std::string& name) {
  Form f;
  f.name = name;
  for (int r = rows - 1; r >= 0; --r)  // top row first, like a picture
    for (int c = 0; c < cols; ++c) f.cells.push_back({c, r});
  return f;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot read form file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int json_int(const nlohmann::json& v, const std::string& where) {
  if (v.is_number_integer()) {
    const auto x = v.get<long long>();
    if (x < -1000000 || x > 1000000) fail(where + ": coordinate " + std::to_string(x) + " is absurd");
    return static_cast<int>(x);
  }
  if (v.is_number_float()) fail(where + ": coordinate " + v.dump() + " is not an integer grid index");
  fail(where + ": coordinate must be an integer, got " + v.dump());
}

}  // namespace

Form form_from_spec(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) fail("bad form spec '" + spec + "'");
  const std::string kind = spec.substr(0, colon), arg = spec.substr(colon + 1);
  if (kind == "line") {
    const int n = parse_count(arg, spec);
    require_size(n, spec);
    return rectangle(1, n, spec);
  }
  if (kind == "rect") {
    const auto x = arg.find('x');
    if (x == std::string::npos) fail("bad form spec '" + spec + "': expected rect:RxC (rows x columns)");
    const int rows = parse_count(arg.substr(0, x), spec), cols = parse_count(arg.substr(x + 1), spec);
    require_size(1LL * rows * cols, spec);
    return rectangle(rows, cols, spec);
  }
  if (kind == "square") {
    const int n = parse_count(arg, spec);
    require_size(1LL * n * n, spec);
    return rectangle(n, n, spec);
  }
  if (kind == "ring") {
    const int n = parse_count(arg, spec);
    require_size(1LL * n * n, spec);
    if (n < 3) return rectangle(n, n, spec);  // a 1x1 or 2x2 ring is the full square
    Form f;
    f.name = spec;
    for (int r = n - 1; r >= 0; --r)
      for (int c = 0; c < n; ++c)
        if (r == 0 || c == 0 || r == n - 1 || c == n - 1) f.cells.push_back({c, r});
    return f;
  }
  if (kind == "corner") {
    const int n = parse_count(arg, spec);  // an L with two arms of (n+1)/2 modules
    require_size(n, spec);
    if (n % 2 == 0) fail("bad form spec '" + spec + "': corner:N needs an odd N");
    Form f;
    f.name = spec;
    const int arm = (n - 1) / 2;
    for (int r = arm; r >= 1; --r) f.cells.push_back({0, r});
    for (int c = 0; c <= arm; ++c) f.cells.push_back({c, 0});
    return f;
  }
  fail("unknown form spec kind '" + kind + "' (expected line:N, rect:RxC, square:N, ring:N, corner:N or a file)");
}

Form form_from_json(const std::string& text, const std::string& origin) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    fail(origin + ": malformed JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object()) fail(origin + ": a form file is a JSON object with a \"cells\" list");
  Form f;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    if (key == "name") {
      if (!it->is_string()) fail(origin + ": \"name\" must be a string");
      f.name = it->get<std::string>();
    } else if (key == "spacing_m") {
      if (!it->is_number()) fail(origin + ": \"spacing_m\" must be a number");
      f.spacing_m = it->get<double>();
      if (!std::isfinite(f.spacing_m) || f.spacing_m <= 0)
        fail(origin + ": \"spacing_m\" must be a finite positive number");
    } else if (key == "cells") {
      if (!it->is_array()) fail(origin + ": \"cells\" must be a list of [col,row] pairs");
      int index = 0;
      for (const auto& c : *it) {
        const std::string where = origin + ": cell " + std::to_string(index++);
        if (!c.is_array() || c.size() != 2) fail(where + " must be a [col,row] pair, got " + c.dump());
        f.cells.push_back({json_int(c[0], where), json_int(c[1], where)});
        if (f.size() > kMaxModules) fail(origin + ": more than " + std::to_string(kMaxModules) + " modules");
      }
    } else if (key == "description") {
      if (!it->is_string()) fail(origin + ": \"description\" must be a string");
    } else {
      fail(origin + ": unknown field \"" + key + "\" (allowed: name, description, spacing_m, cells)");
    }
  }
  if (!j.contains("cells")) fail(origin + ": missing \"cells\"");
  if (f.name.empty()) f.name = origin;
  return f;
}

Form form_from_picture(const std::string& text, const std::string& origin) {
  Form f;
  std::vector<std::string> rows;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (header && line.rfind("name:", 0) == 0) {
      f.name = trim(line.substr(5));
      continue;
    }
    if (header && line.rfind("spacing_m:", 0) == 0) {
      const std::string value = line.substr(10);
      char* end = nullptr;
      f.spacing_m = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || !std::isfinite(f.spacing_m) || f.spacing_m <= 0)
        fail(origin + ": spacing_m must be a finite positive number, got '" + value + "'");
      continue;
    }
    header = false;
    rows.push_back(line);
  }
  while (!rows.empty() && rows.back().find_first_not_of(" \t") == std::string::npos) rows.pop_back();
  const int height = static_cast<int>(rows.size());
  for (int li = 0; li < height; ++li) {
    for (int c = 0; c < static_cast<int>(rows[li].size()); ++c) {
      const char ch = rows[li][c];
      if (ch == '#') {
        f.cells.push_back({c, height - 1 - li});
        if (f.size() > kMaxModules) fail(origin + ": more than " + std::to_string(kMaxModules) + " modules");
      } else if (ch != '.' && ch != ' ' && ch != '\t') {
        fail(origin + ": line " + std::to_string(li + 1) + " has '" + std::string(1, ch) +
             "'; a picture uses '#' for a module and '.' for an empty cell");
      }
    }
  }
  if (f.name.empty()) f.name = origin;
  return f;
}

Form load_form(const std::string& source) {
  if (source.empty()) fail("empty form name: give a file or a spec such as rect:2x5");
  std::ifstream probe(source);
  Form f;
  if (probe.good()) {
    const std::string text = read_file(source);
    f = ends_with(source, ".json") ? form_from_json(text, source) : form_from_picture(text, source);
  } else if (source.find(':') != std::string::npos && source.find('/') == std::string::npos) {
    f = form_from_spec(source);
  } else {
    fail("cannot read form file '" + source + "' (and it is not a spec such as rect:2x5)");
  }
  validate_form(f);
  return f;
}

void validate_form(const Form& form) {
  const std::string who = "form '" + form.name + "'";
  if (form.cells.empty()) fail(who + " has no modules");
  if (form.size() > kMaxModules) fail(who + " exceeds " + std::to_string(kMaxModules) + " modules");
  std::map<std::pair<int, int>, int> index;
  for (int i = 0; i < form.size(); ++i) {
    const auto key = std::make_pair(form.cells[i].col, form.cells[i].row);
    const auto [it, inserted] = index.emplace(key, i);
    if (!inserted)
      fail(who + ": modules " + std::to_string(it->second) + " and " + std::to_string(i) +
           " share the cell [" + std::to_string(key.first) + "," + std::to_string(key.second) + "]");
  }
  std::vector<bool> seen(form.size(), false);
  std::queue<int> todo;
  todo.push(0);
  seen[0] = true;
  int reached = 1;
  while (!todo.empty()) {
    const Cell c = form.cells[todo.front()];
    todo.pop();
    const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const auto it = index.find({c.col + dc[k], c.row + dr[k]});
      if (it != index.end() && !seen[it->second]) {
        seen[it->second] = true;
        ++reached;
        todo.push(it->second);
      }
    }
  }
  if (reached != form.size()) {
    int first = 0;
    while (seen[first]) ++first;
    fail(who + " is not one edge-connected piece: module " + std::to_string(first) +
         " is not docked to module 0");
  }
}

bool is_collinear(const Form& form) {
  const auto& c = form.cells;
  const bool same_row = std::all_of(c.begin(), c.end(), [&](const Cell& x) { return x.row == c[0].row; });
  const bool same_col = std::all_of(c.begin(), c.end(), [&](const Cell& x) { return x.col == c[0].col; });
  return same_row || same_col;  // an edge-connected form on one line is axis-aligned
}

bool never_fully_actuated(const Form& form) { return form.size() < 3 || is_collinear(form); }

std::string actuation_limit_reason(const Form& form) {
  if (form.size() < 3) return "fewer than 3 modules: at most 2n < 6 independent forces";
  if (is_collinear(form)) return "all modules lie on one line: no moment about that line";
  return "";
}

std::string draw_form(const Form& form) {
  int cmin = form.cells[0].col, cmax = cmin, rmin = form.cells[0].row, rmax = rmin;
  for (const auto& c : form.cells) {
    cmin = std::min(cmin, c.col), cmax = std::max(cmax, c.col);
    rmin = std::min(rmin, c.row), rmax = std::max(rmax, c.row);
  }
  std::map<std::pair<int, int>, int> at;
  for (int i = 0; i < form.size(); ++i) at[{form.cells[i].col, form.cells[i].row}] = i;
  const int width = static_cast<int>(std::to_string(form.size() - 1).size()) + 1;
  std::ostringstream out;
  for (int r = rmax; r >= rmin; --r) {
    for (int c = cmin; c <= cmax; ++c) {
      const auto it = at.find({c, r});
      std::string s = it == at.end() ? "." : std::to_string(it->second);
      out << std::string(width - s.size(), ' ') << s;
    }
    out << '\n';
  }
  return out.str();
}

std::string form_signature(const Form& form) {
  std::ostringstream out;
  for (const auto& c : form.cells) out << '[' << c.col << ',' << c.row << ']';
  return out.str();
}

}  // namespace modopt
