#pragma once
// Form configuration (paper Def. 4): the grid cells occupied by n docked modules.
// Sources: a JSON file, a text picture, or a built-in spec (line:N, rect:RxC, square:N, ring:N,
// corner:3). Module order is the order of the source; it is the order of every bit string.
#include <optional>
#include <string>
#include <vector>

namespace modopt {

struct Cell {
  int col = 0;  // +x
  int row = 0;  // +y
  bool operator==(const Cell& o) const { return col == o.col && row == o.row; }
};

struct Form {
  std::string name;
  std::vector<Cell> cells;
  std::optional<double> spacing_m;  // unset: the module parameters' spacing
  int size() const { return static_cast<int>(cells.size()); }
};

// Largest form accepted: beyond this a request is a typo, not a structure.
constexpr int kMaxModules = 4096;
// Largest |col| and |row| accepted: a connected form of kMaxModules fits with room to spare, and
// every coordinate difference stays far inside int.
constexpr int kMaxCoordinate = 1000000;

// Loads FILE (at most kMaxInputBytes, text_input.hpp) or SPEC; throws std::invalid_argument with
// a message naming the file, the line where it applies, and the problem.
Form load_form(const std::string& file_or_spec);
// Whether load_form takes source, when no file is at it, as a spec: it has a ':' and no '/'.
bool looks_like_form_spec(const std::string& source);
Form form_from_spec(const std::string& spec);
// JSON: {"name", "description", "spacing_m", "cells": [[col,row], ...]}, each key at most once,
// coordinates integers within ±kMaxCoordinate (a float whose value is one, such as 1.0, too).
Form form_from_json(const std::string& text, const std::string& origin);
// Picture: '#' module, '.' empty, top line = highest row, +x to the right. Optional leading
// lines "name: ..." and "spacing_m: ..." (each at most once). Modules are numbered row by row
// from the top-left. CRLF line ends read like LF.
Form form_from_picture(const std::string& text, const std::string& origin);

// Throws unless the form is non-empty, at most kMaxModules, within ±kMaxCoordinate,
// duplicate-free and edge-connected, and its spacing_m, when given, within the module
// parameter's range (it replaces that parameter).
void validate_form(const Form& form);

// True when every module lies on one grid line (such a form is never fully actuated).
bool is_collinear(const Form& form);
// Fewer than 3 modules or collinear: no configuration has rank 6.
bool never_fully_actuated(const Form& form);
// Human-readable reason for never_fully_actuated, empty otherwise.
std::string actuation_limit_reason(const Form& form);

// Picture with module indices, top row first (for the command line).
std::string draw_form(const Form& form);
// Canonical text of the cells, used to stamp result files.
std::string form_signature(const Form& form);

}  // namespace modopt
