#pragma once
// A benchmark suite: a JSON file in data/suites/ that names the study it drives and holds its
// parameters under "full", with "quick" and "tiny" objects merged over them (RFC 7386 merge
// patch). Relative file names inside a suite are relative to the suite file, so a suite runs
// from any working directory. The effective parameters stamp every CSV the study writes.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace modopt::study {

struct Suite {
  std::string path, study, mode;
  nlohmann::json params;  // effective: full with the mode's overrides

  // A form spec ("square:6"), a trajectory name ("lissajous") or "NAME:SECONDS" passes through;
  // anything naming a file is resolved against the suite's directory.
  std::string resolve(const std::string& file_or_name) const;
  // Typed access that names the suite and key when the value is missing or of the wrong type.
  const nlohmann::json& at(const std::string& key) const;
  std::string string(const std::string& key) const;
  double number(const std::string& key) const;
  int count(const std::string& key) const;  // an integer ≥ 1
  std::vector<std::string> strings(const std::string& key) const;
};

// One entry of a suite's "runs" list: forms flown along one trajectory; the study reads its own
// lists from `entry` (integrators, methods, threads, ...).
struct Run {
  std::string name, trajectory, where;
  std::vector<std::string> forms;
  nlohmann::json entry;
};
// Each entry may hold name, trajectory, forms and the study's `entry_keys`, nothing else.
std::vector<Run> runs_of(const Suite& suite, const std::vector<std::string>& entry_keys);

// Modes: "full", "quick", "tiny". Throws std::invalid_argument naming the file and the problem
// (unreadable, malformed JSON, a different study, an unknown mode, a key of "full", "quick" or
// "tiny" that is not in `known` nor "parameters": a misspelt optional key would else be ignored).
Suite load_suite(const std::string& path, const std::string& mode, const std::string& expected_study,
                 const std::vector<std::string>& known);

// Throws std::invalid_argument naming `where`, the first key of `object` not in `known`, and the
// known keys.
void check_keys(const nlohmann::json& object, const std::vector<std::string>& known, const std::string& where);

// The same typed access for the objects inside a suite's lists ("runs": [{...}, ...]).
std::string string_in(const nlohmann::json& object, const std::string& key, const std::string& where);
double number_in(const nlohmann::json& object, const std::string& key, const std::string& where);
std::vector<std::string> strings_in(const nlohmann::json& object, const std::string& key, const std::string& where);
std::vector<int> counts_in(const nlohmann::json& object, const std::string& key, const std::string& where);

}  // namespace modopt::study
