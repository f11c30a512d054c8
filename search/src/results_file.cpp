#include "modopt/search/results_file.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace modopt::search {

const char* const kResultsColumns = "bits,rank,status,effort_ns,time_reached_s,control_steps,wall_time_s";

namespace {

const char* const kMagic = "# modopt search results v1";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  return out;
}

double parse_double(const std::string& s) {
  if (s == "inf") return std::numeric_limits<double>::infinity();
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  if (used != s.size()) throw std::invalid_argument(s);
  return v;
}

// Reads stamp and complete rows; returns the byte length of the complete part of the file.
std::uintmax_t read_existing(const std::string& path, const ResultsStamp& stamp, std::vector<Row>& rows) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read results file '" + path + "' to resume");
  const std::string expected[4] = {kMagic, "# form: " + stamp.form, "# task: " + stamp.task,
                                   "# method: " + stamp.method};
  const char* what[4] = {"is not a modopt search results file", "was written for another form",
                         "was written for another task", "was written by another method"};
  std::string line;
  std::uintmax_t good = 0;
  for (int i = 0; i < 4; ++i) {
    if (!std::getline(in, line) || line != expected[i])
      throw std::invalid_argument("cannot resume: '" + path + "' " + what[i] + " (expected \"" + expected[i] +
                                  "\", found \"" + line + "\")");
    good += line.size() + 1;
  }
  if (!std::getline(in, line) || line != kResultsColumns)
    throw std::invalid_argument("cannot resume: '" + path + "' has no column header");
  good += line.size() + 1;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline: a row cut short by a kill; it is redone
    const auto c = split(line);
    try {
      if (c.size() != 7) throw std::invalid_argument("columns");
      Row r;
      r.bits = c[0];
      r.rank = std::stoi(c[1]);
      r.status = parse_row_status(c[2]);
      r.effort = parse_double(c[3]);
      r.time_reached_s = parse_double(c[4]);
      r.steps = std::stol(c[5]);
      r.wall_time_s = parse_double(c[6]);
      rows.push_back(r);
    } catch (const std::exception&) {
      throw std::invalid_argument("cannot resume: '" + path + "' has a malformed row: " + line);
    }
    good += line.size() + 1;
  }
  return good;
}

}  // namespace

ResultsWriter::ResultsWriter(const std::string& path, const ResultsStamp& stamp, bool resume, bool overwrite)
    : path_(path) {
  namespace fs = std::filesystem;
  if (resume && fs::exists(path)) {
    const std::uintmax_t good = read_existing(path, stamp, rows_);
    if (fs::file_size(path) != good) fs::resize_file(path, good);  // drop a partial last row
    out_.open(path, std::ios::app);
  } else {
    if (!resume && fs::exists(path) && !overwrite)
      throw std::invalid_argument("results file '" + path + "' exists: pass --resume to continue it or --overwrite");
    out_.open(path, std::ios::trunc);
    if (out_) {
      out_ << kMagic << "\n# form: " << stamp.form << "\n# task: " << stamp.task << "\n# method: " << stamp.method
           << '\n' << kResultsColumns << '\n';
      out_.flush();
    }
  }
  if (!out_) throw std::invalid_argument("cannot write results file '" + path + "'");
}

void ResultsWriter::write(const Row& r) {
  out_ << r.bits << ',' << r.rank << ',' << to_string(r.status) << ',' << std::setprecision(17) << r.effort << ','
       << r.time_reached_s << ',' << r.steps << ',' << std::setprecision(6) << r.wall_time_s << '\n';
  out_.flush();  // a kill loses nothing written
  if (!out_) throw std::runtime_error("writing results file '" + path_ + "' failed");
}

}  // namespace modopt::search
