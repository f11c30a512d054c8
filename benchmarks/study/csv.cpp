#include "csv.hpp"

#include "instances.hpp"

#include "modopt/search/search.hpp"
#include "modopt/simulation/scheme.hpp"
#include "modopt/text_input.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace modopt::study {
namespace {

// RFC 4180: a cell holding a comma, a quote or a newline is quoted, its quotes doubled.
std::string quoted(const std::string& c) {
  if (c.find_first_of(",\"\n") == std::string::npos) return c;
  std::string out = "\"";
  for (char ch : c) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string comma_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

}  // namespace

CsvWriter::CsvWriter(const std::string& path, const Suite& suite, std::vector<std::string> columns)
    : path_(path), out_(path), columns_(std::move(columns)) {
  if (!out_) throw std::invalid_argument(path + ": cannot write the CSV file");
  out_ << "# study: " << suite.study << '\n'
       << "# suite: " << suite.path << '\n'
       << "# mode: " << suite.mode << '\n'
       << "# params: " << suite.params.dump() << '\n'
       << "# module: " << parameters_of(suite).module.describe() << '\n'
       << "# simulation: " << simulation_options_of(suite).describe() << '\n'
       << "# methods: " << comma_list(search::method_names()) << '\n'
       << "# allocators: " << comma_list(allocation::backend_names()) << '\n'
       << "# integrators: " << comma_list(simulation::scheme_names()) << '\n'
       << "# modopt: " << MODOPT_VERSION << '\n'
       << "# hardware_threads: " << std::thread::hardware_concurrency() << '\n';
  for (std::size_t i = 0; i < columns_.size(); ++i) out_ << (i ? "," : "") << columns_[i];
  out_ << '\n' << std::flush;
}

void CsvWriter::row(const std::vector<std::string>& cells) {
  if (cells.size() != columns_.size())
    throw std::logic_error(path_ + ": a row of " + std::to_string(cells.size()) + " cells for " +
                           std::to_string(columns_.size()) + " columns");
  for (std::size_t i = 0; i < cells.size(); ++i) out_ << (i ? "," : "") << quoted(cells[i]);
  out_ << '\n' << std::flush;
  if (!out_) throw std::runtime_error(path_ + ": write failed");
}

namespace {
std::string formatted(double x, const char* format) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}
}  // namespace

std::string cell(double x) { return formatted(x, "%.9g"); }
std::string measured(double x) { return std::isnan(x) ? "" : cell(x); }
std::string cell_exact(double x) { return formatted(x, "%.17g"); }

std::string cell(long x) { return std::to_string(x); }
std::string cell(int x) { return std::to_string(x); }

std::string companion_csv(const std::string& out, const std::string& suffix) {
  return (ends_with(out, ".csv") ? out.substr(0, out.size() - 4) : out) + suffix + ".csv";
}

}  // namespace modopt::study
