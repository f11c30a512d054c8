#include "modopt/form.hpp"

#include "json_input.hpp"
#include "modopt/params.hpp"
#include "modopt/text_input.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <sstream>
#include <stdexcept>

namespace modopt {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

int parse_count(const std::string& text, const std::string& spec) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    fail("bad form spec " + quote(spec) + ": " + quote(text) + " is not a positive integer");
  if (text.size() > 6) fail("bad form spec " + quote(spec) + ": size " + text + " is absurd");
  const int value = std::stoi(text);
  if (value <= 0) fail("bad form spec " + quote(spec) + ": sizes must be at least 1");
  return value;
}

void require_size(long long n, const std::string& spec) {
  if (n > kMaxModules)
    fail("bad form spec " + quote(spec) + ": " + std::to_string(n) + " modules exceeds the limit of " +
         std::to_string(kMaxModules));
}

Form rectangle(int rows, int cols, const std::string& name) {
  Form f;
  f.name = name;
  for (int r = rows - 1; r >= 0; --r)  // top row first, like a picture
    for (int c = 0; c < cols; ++c) f.cells.push_back({c, r});
  return f;
}

std::string cell_range_text() { return "within ±" + std::to_string(kMaxCoordinate); }

bool coordinate_in_range(long long x) { return x >= -kMaxCoordinate && x <= kMaxCoordinate; }

void require_module_count(const Form& f, const std::string& origin) {
  if (f.size() > kMaxModules) fail(origin + ": more than " + std::to_string(kMaxModules) + " modules");
}

}  // namespace

Form form_from_spec(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) fail("bad form spec " + quote(spec));
  const std::string kind = spec.substr(0, colon), arg = spec.substr(colon + 1);
  if (kind == "line") {
    const int n = parse_count(arg, spec);
    require_size(n, spec);
    return rectangle(1, n, spec);
  }
  if (kind == "rect") {
    const auto x = arg.find('x');
    if (x == std::string::npos) fail("bad form spec " + quote(spec) + ": expected rect:RxC (rows x columns)");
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
    if (n % 2 == 0) fail("bad form spec " + quote(spec) + ": corner:N needs an odd N");
    Form f;
    f.name = spec;
    const int arm = (n - 1) / 2;
    for (int r = arm; r >= 1; --r) f.cells.push_back({0, r});
    for (int c = 0; c <= arm; ++c) f.cells.push_back({c, 0});
    return f;
  }
  fail("unknown form spec kind " + quote(kind) + " (expected line:N, rect:RxC, square:N, ring:N, corner:N or a file)");
}

Form form_from_json(const std::string& text, const std::string& origin) {
  const nlohmann::json j = json_input::parse_object(text, origin, "a form file is a JSON object with a \"cells\" list");
  Form f;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    if (key == "name") {
      f.name = json_input::string(*it, key, origin);
    } else if (key == "spacing_m") {
      f.spacing_m = json_input::number(*it, key, origin);
      if (*f.spacing_m <= 0) fail(origin + ": \"spacing_m\" must be a finite positive number");
    } else if (key == "cells") {
      if (!it->is_array()) fail(origin + ": \"cells\" must be a list of [col,row] pairs");
      int index = 0;
      for (const auto& c : *it) {
        const std::string where = origin + ": cell " + std::to_string(index++);
        if (!c.is_array() || c.size() != 2) fail(where + " must be a [col,row] pair, got " + json_input::excerpt(c));
        f.cells.push_back({json_input::grid_coordinate(c[0], kMaxCoordinate, where),
                           json_input::grid_coordinate(c[1], kMaxCoordinate, where)});
        require_module_count(f, origin);
      }
    } else if (key == "description") {
      json_input::string(*it, key, origin);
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
  const std::vector<std::string> lines = split_lines(text);
  // Header lines first, each at most once; every line after them is a row of the picture.
  std::size_t first_row = 0;
  bool named = false, spaced = false;
  for (; first_row < lines.size(); ++first_row) {
    const std::string& line = lines[first_row];
    const std::string where = origin + ": line " + std::to_string(first_row + 1);
    if (line.rfind("name:", 0) == 0) {
      if (named) fail(where + ": a second \"name:\" line");
      named = true;
      f.name = trim(line.substr(5));
    } else if (line.rfind("spacing_m:", 0) == 0) {
      if (spaced) fail(where + ": a second \"spacing_m:\" line");
      spaced = true;
      const std::string value = trim(line.substr(10));
      f.spacing_m = parse_number(value, where + ": spacing_m");
      if (*f.spacing_m <= 0) fail(where + ": spacing_m must be a finite positive number, got " + quote(value));
    } else if (const std::size_t colon = line.find(':'); colon != std::string::npos) {
      // A picture row holds only '#', '.' and blanks: anything with a colon is a header, or a typo of one.
      fail(where + ": unknown header " + quote(trim(line.substr(0, colon))) + " (known: name, spacing_m)");
    } else {
      break;
    }
  }
  std::size_t end = lines.size();
  while (end > first_row && trim(lines[end - 1]).empty()) --end;
  for (std::size_t li = first_row; li < end; ++li) {
    const std::string& row = lines[li];
    const std::size_t grid_row = end - 1 - li;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const char ch = row[c];
      if (ch == '#') {
        if (c > kMaxCoordinate || grid_row > kMaxCoordinate)  // before the cast to int
          fail(origin + ": line " + std::to_string(li + 1) + ": a module at column " + std::to_string(c) + ", row " +
               std::to_string(grid_row) + " is not " + cell_range_text());
        f.cells.push_back({static_cast<int>(c), static_cast<int>(grid_row)});
        require_module_count(f, origin);
      } else if (ch != '.' && ch != ' ' && ch != '\t') {
        fail(origin + ": line " + std::to_string(li + 1) + " has " + quote(std::string(1, ch)) +
             "; a picture uses '#' for a module and '.' for an empty cell");
      }
    }
  }
  if (f.name.empty()) f.name = origin;
  return f;
}

bool looks_like_form_spec(const std::string& source) {
  return source.find(':') != std::string::npos && source.find('/') == std::string::npos;
}

Form load_form(const std::string& source) {
  if (source.empty()) fail("empty form name: give a file or a spec such as rect:2x5");
  Form f;
  if (path_exists(source)) {
    const std::string text = read_text_file(source, "form file");
    const bool json = ends_with(lowercase(source), ".json") || starts_like_json(text);
    f = json ? form_from_json(text, source) : form_from_picture(text, source);
  } else if (looks_like_form_spec(source)) {
    f = form_from_spec(source);
  } else {
    fail("cannot read form file '" + source + "': it does not exist (and it is not a spec such as rect:2x5)");
  }
  validate_form(f);
  return f;
}

void validate_form(const Form& form) {
  const std::string who = "form '" + form.name + "'";
  if (form.spacing_m) {  // it replaces the module parameter, within that parameter's range
    ModuleParams spaced;
    spaced.spacing_m = *form.spacing_m;
    try {
      spaced.validate();
    } catch (const std::invalid_argument& e) {
      fail(who + ": its " + e.what() + " (a form's spacing_m replaces the module parameter)");
    }
  }
  if (form.cells.empty()) fail(who + " has no modules");
  if (form.size() > kMaxModules) fail(who + " exceeds " + std::to_string(kMaxModules) + " modules");
  for (int i = 0; i < form.size(); ++i) {
    const Cell& c = form.cells[i];
    if (!coordinate_in_range(c.col) || !coordinate_in_range(c.row))
      fail(who + ": module " + std::to_string(i) + " at [" + std::to_string(c.col) + "," + std::to_string(c.row) +
           "] is not " + cell_range_text());
  }
  std::map<std::pair<int, int>, int> index;
  for (int i = 0; i < form.size(); ++i) {
    const auto key = std::make_pair(form.cells[i].col, form.cells[i].row);
    const auto [it, inserted] = index.emplace(key, i);
    if (!inserted)
      fail(who + ": modules " + std::to_string(it->second) + " and " + std::to_string(i) + " share the cell [" +
           std::to_string(key.first) + "," + std::to_string(key.second) + "]");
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
    fail(who + " is not one edge-connected piece: module " + std::to_string(first) + " is not docked to module 0");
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
