#include "suite.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace modopt::study {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

}  // namespace

void check_keys(const nlohmann::json& object, const std::vector<std::string>& known, const std::string& where) {
  for (const auto& [key, value] : object.items())
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string names;
      for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
      fail(where, "unknown key \"" + key + "\" (known: " + names + ")");
    }
}

Suite load_suite(const std::string& path, const std::string& mode, const std::string& expected_study,
                 const std::vector<std::string>& known) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot read the suite file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    fail(path, std::string("malformed JSON: ") + e.what());
  }
  if (!j.is_object()) fail(path, "a suite is a JSON object");
  if (!j.contains("study") || !j["study"].is_string()) fail(path, "missing \"study\"");
  Suite s;
  s.path = path;
  s.study = j["study"];
  s.mode = mode;
  if (s.study != expected_study)
    fail(path, "this suite drives the study '" + s.study + "', not '" + expected_study + "'");
  if (mode != "full" && mode != "quick" && mode != "tiny")
    fail(path, "unknown mode '" + mode + "' (full, quick, tiny)");
  if (!j.contains("full") || !j["full"].is_object()) fail(path, "missing the \"full\" parameters object");
  check_keys(j, {"study", "description", "full", "quick", "tiny"}, path);
  std::vector<std::string> parameters = known;
  parameters.push_back("parameters");
  for (const char* m : {"full", "quick", "tiny"})
    if (j.contains(m) && j[m].is_object()) check_keys(j[m], parameters, path + " (\"" + m + "\")");
  s.params = j["full"];
  if (mode != "full") {
    if (!j.contains(mode) || !j[mode].is_object()) fail(path, "no \"" + mode + "\" overrides");
    s.params.merge_patch(j[mode]);
  }
  return s;
}

std::string Suite::resolve(const std::string& name) const {
  namespace fs = std::filesystem;
  const bool file_like = name.find('/') != std::string::npos || name.find(".json") != std::string::npos ||
                         name.find(".txt") != std::string::npos || name.find(".csv") != std::string::npos;
  if (!file_like || fs::path(name).is_absolute()) return name;
  return (fs::path(path).parent_path() / name).lexically_normal().string();
}

const nlohmann::json& Suite::at(const std::string& key) const {
  if (!params.contains(key)) fail(path, "mode '" + mode + "' has no parameter \"" + key + "\"");
  return params.at(key);
}

std::string string_in(const nlohmann::json& o, const std::string& key, const std::string& where) {
  if (!o.contains(key)) fail(where, "missing \"" + key + "\"");
  if (!o[key].is_string() || o[key].get<std::string>().empty())
    fail(where, "\"" + key + "\" must be a non-empty string");
  return o[key];
}

double number_in(const nlohmann::json& o, const std::string& key, const std::string& where) {
  if (!o.contains(key)) fail(where, "missing \"" + key + "\"");
  if (!o[key].is_number()) fail(where, "\"" + key + "\" must be a number");
  return o[key].get<double>();
}

std::vector<std::string> strings_in(const nlohmann::json& o, const std::string& key, const std::string& where) {
  if (!o.contains(key)) fail(where, "missing \"" + key + "\"");
  const auto& v = o[key];
  if (!v.is_array() || v.empty()) fail(where, "\"" + key + "\" must be a non-empty list of strings");
  std::vector<std::string> out;
  for (const auto& e : v) {
    if (!e.is_string()) fail(where, "\"" + key + "\" must be a non-empty list of strings");
    out.push_back(e);
  }
  return out;
}

std::string Suite::string(const std::string& key) const { return string_in(params, key, path); }

double Suite::number(const std::string& key) const { return number_in(params, key, path); }

namespace {
int as_count(const nlohmann::json& v, const std::string& key, const std::string& where) {
  if (!v.is_number_integer() || v.get<long>() < 1 || v.get<long>() > 1000000000)
    fail(where, "\"" + key + "\" must be a positive integer");
  return v.get<int>();
}
}  // namespace

int Suite::count(const std::string& key) const { return as_count(at(key), key, path); }

std::vector<int> counts_in(const nlohmann::json& o, const std::string& key, const std::string& where) {
  if (!o.contains(key) || !o[key].is_array() || o[key].empty())
    fail(where, "\"" + key + "\" must be a non-empty list of positive integers");
  std::vector<int> out;
  for (const auto& v : o[key]) out.push_back(as_count(v, key, where));
  return out;
}

std::vector<Run> runs_of(const Suite& suite, const std::vector<std::string>& entry_keys) {
  const auto& runs = suite.at("runs");
  if (!runs.is_array() || runs.empty()) fail(suite.path, "\"runs\" must be a non-empty list");
  std::vector<Run> out;
  for (const auto& r : runs) {
    Run run;
    run.where = suite.path + " (a run)";
    std::vector<std::string> known = {"name", "trajectory", "forms"};
    known.insert(known.end(), entry_keys.begin(), entry_keys.end());
    check_keys(r, known, run.where);
    run.name = string_in(r, "name", run.where);
    run.trajectory = string_in(r, "trajectory", run.where);
    run.forms = strings_in(r, "forms", run.where);
    run.entry = r;
    out.push_back(run);
  }
  return out;
}

std::vector<std::string> Suite::strings(const std::string& key) const { return strings_in(params, key, path); }

}  // namespace modopt::study
