#include "modopt/design/design_file.hpp"

#include "modopt/errors.hpp"
#include "modopt/fields.hpp"
#include "modopt/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace modopt::design {

const std::string kDesignColumns =
    std::string(
        "form_index,cells,surrogate,score,configurations_considered,configurations_simulated,"
        "search_wall_time_s,") +
    search::kResultsColumns;

namespace {

// v2: the surrogate column, and the header names the search row's margins (v1 wrote them unnamed).
const char* const kMagic = "# modopt design results v2";
constexpr int kPrefixColumns = 7;  // before the search row's columns

std::string number(double x) {
  if (std::isnan(x)) return "";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

double parse_number(const std::string& s, const char* what, bool empty_is_nan) {
  if (s.empty() && empty_is_nan) return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument(std::string(what) + " '" + s + "' is not a decimal number");
  return v;
}

long parse_count(const std::string& s, const char* what) {
  if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument(std::string(what) + " '" + s + "' is not a count");
  return std::atol(s.c_str());
}

std::string read_all(int fd, const std::string& path) {
  std::string text;
  char chunk[1 << 16];
  for (off_t at = 0;;) {
    const ssize_t got = ::pread(fd, chunk, sizeof chunk, at);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw IoError("cannot read design file '" + path + "': " + std::strerror(errno));
    if (got == 0) return text;
    text.append(chunk, static_cast<std::size_t>(got));
    at += got;
  }
}

void write_text(int fd, const std::string& text, const std::string& path) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw IoError("writing design file '" + path + "' failed: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string format_design(const Design& d) {
  return std::to_string(d.form_index) + "," + cells_text(d.cells) + "," + number(d.surrogate) + "," + number(d.score) +
         "," + std::to_string(d.configurations_considered) + "," + std::to_string(d.configurations_simulated) + "," +
         number(d.wall_time_s) + "," + search::format_row(d.best);
}

Design parse_design(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t at = 0;
  for (int i = 0; i < kPrefixColumns; ++i) {
    const std::size_t comma = line.find(',', at);
    if (comma == std::string::npos) throw std::invalid_argument("expected " + kDesignColumns + ", got too few columns");
    cells.push_back(line.substr(at, comma - at));
    at = comma + 1;
  }
  Design d;
  d.form_index = parse_count(cells[0], "form_index");
  d.cells = parse_cells(cells[1]);
  d.surrogate = parse_number(cells[2], "surrogate", true);
  d.score = parse_number(cells[3], "score", true);
  d.configurations_considered = parse_count(cells[4], "configurations_considered");
  d.configurations_simulated = parse_count(cells[5], "configurations_simulated");
  d.wall_time_s = parse_number(cells[6], "search_wall_time_s", false);
  d.best = search::parse_row(line.substr(at), /*margins=*/true);
  if (d.best.bits.size() != d.cells.size())
    throw std::invalid_argument("bits '" + d.best.bits + "' do not have one bit per cell");
  return d;
}

DesignFile::DesignFile(const std::string& path, const search::ResultsStamp& stamp, bool resume, bool overwrite)
    : path_(path), note_(path) {
  if (resume && overwrite)
    throw std::invalid_argument(
        "resume and overwrite exclude each other (resume continues the file, overwrite replaces it)");
  require_regular_or_absent(path, "design file");
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | (resume || overwrite ? 0 : O_EXCL), 0644);
  if (fd_ < 0 && errno == EEXIST)
    throw FileExistsError("design file '" + path + "' exists", /*resumable=*/true);  // each front end names its remedy
  if (fd_ < 0) throw_open_error("cannot open design file", path, errno);
  try {
    lock_.emplace(fd_, "design file", path);
    std::string header = std::string(kMagic) + "\n";
    for (const auto& [key, value] : stamp.fields) header += "# " + key + ": " + value + "\n";
    header += kDesignColumns + "\n";
    const std::string text = resume ? read_all(fd_, path) : std::string();
    if (text.empty()) {
      if (::ftruncate(fd_, 0) != 0)
        throw IoError("cannot truncate design file '" + path + "': " + std::strerror(errno));
      write_text(fd_, header, path);
      return;
    }
    auto refuse = [&](const std::string& why) { throw std::invalid_argument("cannot resume: '" + path + "' " + why); };
    std::size_t at = 0, line_number = 0;
    auto next_line = [&](std::string& line) {  // false at the end or at a last line cut short
      const std::size_t nl = text.find('\n', at);
      if (nl == std::string::npos) return false;
      line = text.substr(at, nl - at);
      at = nl + 1;
      ++line_number;
      return true;
    };
    std::string line;
    if (!next_line(line) || line != kMagic) refuse("is not a modopt design results file (v2)");
    for (const auto& f : stamp.fields) {
      if (!next_line(line)) refuse("ends inside its stamp");
      if (const std::string why = search::stamp_line_mismatch(line, f, "this design"); !why.empty()) refuse(why);
    }
    if (!next_line(line) || line != kDesignColumns) refuse("has no column header after its stamp");
    std::size_t rows_end = at;
    while (next_line(line)) {
      try {
        resumed_.push_back(parse_design(line));
      } catch (const std::invalid_argument& e) {
        refuse("has a malformed row at line " + std::to_string(line_number) + " (" + e.what() + ")");
      }
      rows_end = at;
    }
    if (::ftruncate(fd_, static_cast<off_t>(rows_end)) != 0)  // drops a last row cut short
      throw IoError("cannot truncate design file '" + path + "': " + std::strerror(errno));
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

DesignFile::~DesignFile() { ::close(fd_); }

void DesignFile::write(const Design& d) {
  if (::lseek(fd_, 0, SEEK_END) < 0)
    throw IoError("cannot seek in design file '" + path_ + "': " + std::strerror(errno));
  write_text(fd_, format_design(d) + "\n", path_);
}

}  // namespace modopt::design
