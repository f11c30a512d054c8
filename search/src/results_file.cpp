#include "modopt/search/results_file.hpp"

#include "modopt/errors.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <limits>
#include <stdexcept>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace modopt::search {

const char* const kResultsColumns =
    "bits,rank,outcome,reason,effort_n_s,time_reached_s,control_steps,wall_time_s";

namespace {

const char* const kMagic = "# modopt search results v2";
constexpr std::size_t kMaxLine = 1 << 16;

std::string stamp_line(const std::pair<std::string, std::string>& f) { return "# " + f.first + ": " + f.second; }

std::string error_text(const std::string& what, const std::string& path) {
  return what + " '" + path + "': " + std::strerror(errno);
}

}  // namespace

ResultsStamp make_stamp(const Structure& s, const Evaluator& evaluator, const Options& options) {
  char spacing[40];
  std::snprintf(spacing, sizeof spacing, "%.17g", s.spacing_m());
  return {{{"form", form_signature(s.form())},
           {"modules", std::to_string(s.size())},
           {"spacing_m", spacing},
           {"module", s.params().describe()},
           {"task", evaluator.signature()},
           {"method", options.describe()}}};
}

ResultsWriter::ResultsWriter(const std::string& path, const ResultsStamp& stamp, bool resume, bool overwrite)
    : path_(path) {
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode)) throw std::invalid_argument("results file '" + path + "' is not a regular file");
  if (exists && !resume && !overwrite)
    throw std::invalid_argument("results file '" + path + "' exists: pass --resume to continue it or --overwrite");
  fd_.fd = ::open(path.c_str(), (resume ? O_RDWR : O_WRONLY) | O_CREAT | O_CLOEXEC, 0644);
  if (fd_.fd < 0) throw std::invalid_argument(error_text("cannot open results file", path));
  if (::flock(fd_.fd, LOCK_EX | LOCK_NB) != 0) {
    throw std::invalid_argument("results file '" + path + "' is being written by another process (it holds the lock)");
  }
  std::string header = kMagic + std::string("\n");
  for (const auto& f : stamp.fields) header += stamp_line(f) + "\n";
  header += std::string(kResultsColumns) + "\n";

  off_t good = 0;
  if (resume && exists && st.st_size > 0) {
    FILE* in = ::fdopen(::dup(fd_.fd), "r");
    if (!in) throw IoError(error_text("cannot read results file", path));
    std::string text;
    char buf[1 << 16];
    std::size_t got;
    while ((got = std::fread(buf, 1, sizeof buf, in)) > 0) text.append(buf, got);
    const bool read_failed = std::ferror(in);
    std::fclose(in);
    if (read_failed) throw IoError(error_text("cannot read results file", path));
    std::size_t pos = 0;
    auto next_line = [&](std::string& line) {
      const std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) return false;  // no newline: a line cut short by a kill
      line = text.substr(pos, end - pos);
      pos = end + 1;
      return true;
    };
    std::string line;
    auto refuse = [&](const std::string& why) {
      throw std::invalid_argument("cannot resume: '" + path + "' " + why);
    };
    if (!next_line(line) || line != kMagic) refuse("is not a modopt search results file (v2)");
    for (const auto& f : stamp.fields) {
      const std::string expected = stamp_line(f), prefix = "# " + f.first + ": ";
      if (!next_line(line)) refuse("ends inside its stamp");
      if (line.compare(0, prefix.size(), prefix) != 0)
        refuse("has no '" + f.first + "' stamp line where expected (found \"" + line.substr(0, 200) + "\")");
      if (line != expected)
        refuse("was written for a different " + f.first + " (file: " + line.substr(prefix.size()) +
               "; this search: " + f.second + ")");
    }
    if (!next_line(line) || line != kResultsColumns) refuse("has no column header after its stamp");
    good = static_cast<off_t>(pos);
    const std::size_t modules = stamp.fields.size() > 1 ? static_cast<std::size_t>(std::stoul(stamp.fields[1].second)) : 0;
    int number_of_line = static_cast<int>(stamp.fields.size()) + 2;
    while (next_line(line)) {
      ++number_of_line;
      try {
        if (line.size() > kMaxLine) throw std::invalid_argument("line too long");
        Row r = parse_row(line);
        if (modules && r.bits.size() != modules)
          throw std::invalid_argument("bits '" + r.bits + "' do not have " + std::to_string(modules) + " modules");
        rows_.push_back(std::move(r));
      } catch (const std::invalid_argument& e) {
        refuse("has a malformed row at line " + std::to_string(number_of_line) + " (" + e.what() + "): " +
               line.substr(0, 200));
      }
      good = static_cast<off_t>(pos);
    }
    if (::ftruncate(fd_.fd, good) != 0 || ::lseek(fd_.fd, 0, SEEK_END) < 0)  // drop a partial last row
      throw IoError(error_text("cannot truncate results file", path));
  } else {
    if (::ftruncate(fd_.fd, 0) != 0) throw IoError(error_text("cannot truncate results file", path));
    try {
      write_text(header);
    } catch (const IoError&) {
      ::unlink(path.c_str());  // no zero-byte or headless file left behind
      throw;
    }
  }
}

ResultsWriter::Descriptor::~Descriptor() {
  if (fd >= 0) ::close(fd);  // releases the lock
}

void ResultsWriter::write_text(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_.fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw IoError(error_text("writing results file failed:", path_));
    done += static_cast<std::size_t>(n);
  }
}

void ResultsWriter::write(const Row& r) { write_text(format_row(r) + "\n"); }

}  // namespace modopt::search
