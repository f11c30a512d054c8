#include "ground_truth.hpp"

#include "modopt/errors.hpp"

#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace modopt::ground_truth {
namespace {

struct GzCloser {
  void operator()(gzFile f) const { gzclose(f); }
};
using Gz = std::unique_ptr<std::remove_pointer_t<gzFile>, GzCloser>;

// gzread also reads an uncompressed file as it is.
std::vector<std::string> read_lines(const std::string& path) {
  Gz in(gzopen(path.c_str(), "rb"));
  if (!in) throw std::invalid_argument("ground truth '" + path + "' cannot be opened");
  std::vector<std::string> lines(1);
  char buf[1 << 14];
  for (int got; (got = gzread(in.get(), buf, sizeof buf)) > 0;)
    for (int i = 0; i < got; ++i)
      if (buf[i] == '\n') lines.emplace_back();
      else lines.back() += buf[i];
  if (lines.back().empty()) lines.pop_back();
  return lines;
}

}  // namespace

std::vector<search::Row> read(const std::string& path, const search::ResultsStamp& expected) {
  const std::vector<std::string> lines = read_lines(path);
  std::size_t at = 0;
  if (lines.empty() || lines[0].rfind("# modopt search results", 0) != 0)
    throw std::invalid_argument("ground truth '" + path + "' is not a modopt search results file");
  ++at;
  for (const auto& [key, value] : expected.fields) {
    const std::string prefix = "# " + key + ": ";
    if (at >= lines.size() || lines[at].rfind(prefix, 0) != 0)
      throw std::invalid_argument("ground truth '" + path + "' has no stamp field '" + key + "' where expected");
    const std::string found = lines[at].substr(prefix.size());
    if (found != value)
      throw std::invalid_argument("ground truth '" + path + "' does not match: its " + key + " is '" + found +
                                  "', expected '" + value + "'");
    ++at;
  }
  if (at >= lines.size() ||
      (lines[at] != search::kResultsColumns && lines[at] != search::kResultsColumnsWithoutMargins))
    throw std::invalid_argument("ground truth '" + path + "' has no column line after its stamp");
  std::vector<search::Row> rows;
  for (++at; at < lines.size(); ++at) {
    try {
      rows.push_back(search::parse_row(lines[at]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("ground truth '" + path + "' line " + std::to_string(at + 1) + ": " + e.what());
    }
  }
  return rows;
}

void gzip_file(const std::string& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw IoError("cannot read '" + from + "'");
  {
    Gz out(gzopen(to.c_str(), "wb9"));
    if (!out) throw IoError("cannot write '" + to + "'");
    char buf[1 << 14];
    while (in.read(buf, sizeof buf) || in.gcount() > 0)
      if (gzwrite(out.get(), buf, static_cast<unsigned>(in.gcount())) != in.gcount())
        throw IoError("cannot write '" + to + "'");
  }
  std::remove(from.c_str());
}

}  // namespace modopt::ground_truth
