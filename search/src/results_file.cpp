#include "modopt/search/results_file.hpp"

#include "modopt/errors.hpp"
#include "modopt/fields.hpp"
#include "modopt/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace modopt::search {

const char* const kResultsColumnsWithoutMargins =
    "bits,rank,outcome,reason,effort_n_s,time_reached_s,control_steps,wall_time_s";
const char* const kResultsColumns =
    "bits,rank,outcome,reason,effort_n_s,time_reached_s,control_steps,peak_rotor_use,peak_roll_rad,"
    "saturated_rotor_updates,peak_dock_utilisation,wall_time_s";

namespace {

const char* const kMagic = "# modopt search results v2";
constexpr std::size_t kMaxLine = 1 << 16;

std::string stamp_line(const std::pair<std::string, std::string>& f) { return "# " + f.first + ": " + f.second; }

std::string error_text(const std::string& what, const std::string& path) {
  return what + " '" + path + "': " + std::strerror(errno);
}

// The lines of a file region, read with pread: the descriptor's offset, where rows are appended,
// is left alone, and at most one buffer (plus a line) is held whatever the file's size.
class LineReader {
 public:
  LineReader(int fd, off_t begin, off_t end, const std::string& path) : fd_(fd), end_(end), base_(begin), path_(path) {}
  // The next line without its newline; false at the end or at a last line without a newline
  // (cut short by a kill). A line longer than kMaxLine is returned cut, for the caller to refuse.
  bool next(std::string& line) {
    for (;;) {
      const std::size_t nl = buf_.find('\n', at_);
      if (nl != std::string::npos || buf_.size() - at_ > kMaxLine) {
        const std::size_t stop = nl != std::string::npos ? nl : buf_.size();
        line.assign(buf_, at_, stop - at_);
        at_ = std::min(buf_.size(), stop + 1);
        return true;
      }
      if (!fill()) return false;
    }
  }
  off_t offset() const { return base_ + static_cast<off_t>(at_); }  // just past the last line returned

 private:
  bool fill() {
    buf_.erase(0, at_);
    base_ += static_cast<off_t>(at_);
    at_ = 0;
    const off_t from = base_ + static_cast<off_t>(buf_.size());
    if (from >= end_) return false;
    char chunk[1 << 16];
    ssize_t got;
    do got = ::pread(fd_, chunk, static_cast<std::size_t>(std::min<off_t>(sizeof chunk, end_ - from)), from);
    while (got < 0 && errno == EINTR);
    if (got < 0) throw IoError(error_text("cannot read results file", path_));
    if (got == 0) return false;
    buf_.append(chunk, static_cast<std::size_t>(got));
    return true;
  }
  int fd_;
  off_t end_, base_;  // base_: the file offset of buf_[0]
  std::string buf_;
  std::size_t at_ = 0;
  const std::string& path_;
};

// A stamp value's settings, "key=value" words by name in order; a group's ("docks=(loads=0
// limit=0.3)") under its owner's name ("docks.loads"), a bare word the value of the setting before
// it at its depth or of its group's owner, and words before any setting under `lead`. A "("
// after a space is an aside of the enclosing group ("integrator=[split substeps=2 (rk4
// h=0.00125 where rotors saturate)]": "integrator.h", not "integrator.substeps.h").
std::vector<std::pair<std::string, std::string>> settings_of(const std::string& text, const std::string& lead) {
  std::vector<std::pair<std::string, std::string>> settings{{lead, ""}};
  std::vector<std::size_t> owners{0};  // the setting each open group belongs to
  std::vector<int> depth_of{0};
  std::string word;
  const auto append = [&](std::string& value, const std::string& w) { value += (value.empty() ? "" : " ") + w; };
  const auto take = [&] {
    if (word.empty()) return;
    const std::size_t eq = word.find('=');
    const int depth = static_cast<int>(owners.size()) - 1;
    if (eq != std::string::npos && eq > 0) {
      const std::string prefix = depth > 0 ? settings[owners.back()].first + "." : "";
      settings.push_back({prefix + word.substr(0, eq), word.substr(eq + 1)});
      depth_of.push_back(depth);
    } else {
      append(settings[depth_of.back() == depth ? settings.size() - 1 : owners.back()].second, word);
    }
    word.clear();
  };
  char before = ' ';
  for (char c : text) {
    if (c == ' ' || c == '[' || c == '(' || c == ']' || c == ')') take();
    else word += c;
    if (c == '[' || c == '(') owners.push_back(c == '(' && before == ' ' ? owners.back() : settings.size() - 1);
    if ((c == ']' || c == ')') && owners.size() > 1) owners.pop_back();
    before = c;
  }
  take();
  return settings;
}

// "name: file A, this search B" for each setting that differs, in the file's order, at most three.
std::string differing_settings(const std::string& file, const std::string& ours, const std::string& lead,
                               const std::string& run) {
  const auto in_file = settings_of(file, lead), here = settings_of(ours, lead);
  const auto find = [](const std::vector<std::pair<std::string, std::string>>& list, const std::string& name) {
    for (const auto& [key, value] : list)
      if (key == name) return value.empty() ? std::string("(none)") : value;
    return std::string("none");
  };
  std::vector<std::string> names;
  for (const auto* list : {&in_file, &here})
    for (const auto& entry : *list)
      if (std::find(names.begin(), names.end(), entry.first) == names.end()) names.push_back(entry.first);
  std::string said;
  int count = 0;
  for (const std::string& name : names) {
    const std::string a = find(in_file, name), b = find(here, name);
    if (a == b || (a == "none" && b == "(none)") || (a == "(none)" && b == "none")) continue;  // a group's owner
    if (++count > 3) return said + "; ...";
    said += (said.empty() ? "" : "; ") + name + ": file " + shortest_numbers(a.substr(0, 80)) + ", " + run + " " +
            shortest_numbers(b.substr(0, 80));
  }
  return said;
}

// A stamp value as this version writes it: a task line written before a dock limit implied the
// dock loads said "docks=(loads=0 limit=U)" for the runs now stamped loads=1 (the same rows), so
// such a file resumes. A line with loads=0 has a limit: without one no docks are stamped.
std::string as_stamped_now(std::string value) {
  const std::string before = " docks=(loads=0 limit=";
  if (const std::size_t at = value.find(before); at != std::string::npos)
    value.replace(at, before.size(), " docks=(loads=1 limit=");
  return value;
}

}  // namespace

std::string stamp_line_mismatch(const std::string& line, const std::pair<std::string, std::string>& field,
                                const std::string& run) {
  const std::string prefix = "# " + field.first + ": ";
  if (line.compare(0, prefix.size(), prefix) != 0) {
    // The payload line is the one stamp line a file may lack (an unloaded structure's).
    const std::string payload = "# payload: ";
    if (line.compare(0, payload.size(), payload) == 0)
      return "was written with a payload (" + shortest_numbers(line.substr(payload.size(), 200)) + "); " + run +
             " carries none";
    if (field.first == "payload")
      return "was written without a payload; " + run + " carries one (" +
             shortest_numbers(field.second.substr(0, 200)) + ")";
    return "has no '" + field.first + "' stamp line where expected (found \"" + line.substr(0, 200) + "\")";
  }
  const std::string value = line.substr(prefix.size());
  if (as_stamped_now(value) == field.second) return "";
  const std::string settings = differing_settings(value, field.second, field.first, run);
  // The stamp's numbers at full precision, quoted as the user wrote them (0.03, not 0.029999999999999999).
  return "was written for a different " + field.first + (settings.empty() ? "" : ": " + settings) +
         " (file: " + shortest_numbers(value) + "; " + run + ": " + shortest_numbers(field.second) + ")";
}

ResultsStamp structure_stamp(const Structure& s) {
  char spacing[40];
  std::snprintf(spacing, sizeof spacing, "%.17g", s.spacing_m());
  ResultsStamp stamp{{{"form", form_signature(s.form())},
                      {"modules", std::to_string(s.size())},
                      {"spacing_m", spacing},
                      {"module", s.params().describe()}}};
  // Only a loaded structure has the line, so the files of unloaded runs keep their stamp.
  if (!s.payload().empty()) stamp.fields.push_back({"payload", s.payload().describe()});
  return stamp;
}

std::string stamp_text(const ResultsStamp& stamp) {
  std::string text;
  for (const auto& f : stamp.fields) text += stamp_line(f) + "\n";
  return text;
}

ResultsStamp make_stamp(const Structure& s, const Evaluator& evaluator, const Options& options) {
  ResultsStamp stamp = structure_stamp(s);
  stamp.fields.push_back({"task", evaluator.signature()});
  stamp.fields.push_back({"method", options.describe()});
  return stamp;
}

ResultsWriter::ResultsWriter(const std::string& path, const ResultsStamp& stamp, bool resume, bool overwrite)
    : path_(path), note_(path) {
  if (resume && overwrite)
    throw std::invalid_argument(
        "resume and overwrite exclude each other (resume continues the file, overwrite replaces it)");
  require_regular_or_absent(path, "results file");  // a FIFO would block; a dangling link is named
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  // A new file is created exclusively, so an existing one (or one another search creates after
  // the stat) is refused here.
  const int create = resume || overwrite ? O_CREAT : O_CREAT | O_EXCL;
  fd_.fd = ::open(path.c_str(), (resume ? O_RDWR : O_WRONLY) | create | O_CLOEXEC, 0644);
  if (fd_.fd < 0 && errno == EEXIST) throw FileExistsError("results file '" + path + "' exists", true);
  if (fd_.fd < 0) throw_open_error("cannot open results file", path, errno);  // EROFS, ENOSPC: IoError
  lock_.emplace(fd_.fd, "results file", path);
  std::string header = kMagic + std::string("\n");
  header += stamp_text(stamp);
  header += std::string(kResultsColumns) + "\n";

  if (resume && exists && st.st_size > 0) {
    LineReader in(fd_.fd, 0, st.st_size, path);
    std::string line;
    auto refuse = [&](const std::string& why) { throw std::invalid_argument("cannot resume: '" + path + "' " + why); };
    if (!in.next(line) || line != kMagic) refuse("is not a modopt search results file (v2)");
    for (const auto& f : stamp.fields) {
      if (!in.next(line)) refuse("ends inside its stamp");
      if (const std::string why = stamp_line_mismatch(line, f, "this search"); !why.empty()) refuse(why);
    }
    if (!in.next(line) || (line != kResultsColumns && line != kResultsColumnsWithoutMargins))
      refuse("has no column header after its stamp");
    margins_ = line == kResultsColumns;
    rows_begin_ = rows_end_ = in.offset();
    const std::size_t modules =
        stamp.fields.size() > 1 ? static_cast<std::size_t>(std::stoul(stamp.fields[1].second)) : 0;
    long number_of_line = static_cast<long>(stamp.fields.size()) + 2;
    while (in.next(line)) {  // every row is checked here; for_each_row reads them again
      ++number_of_line;
      try {
        if (line.size() > kMaxLine)
          throw std::invalid_argument("a line longer than the limit of " + std::to_string(kMaxLine) + " characters");
        const Row r = parse_row(line, margins_);
        if (modules && r.bits.size() != modules)
          throw std::invalid_argument("bits '" + r.bits + "' do not have " + std::to_string(modules) + " modules");
      } catch (const std::invalid_argument& e) {
        refuse("has a malformed row at line " + std::to_string(number_of_line) + " (" + e.what() +
               "): " + line.substr(0, 200));
      }
      rows_end_ = in.offset();
      ++resumed_;
    }
    if (::ftruncate(fd_.fd, rows_end_) != 0 || ::lseek(fd_.fd, 0, SEEK_END) < 0)  // drop a partial last row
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

void ResultsWriter::for_each_row(const RowVisitor& visit) const {
  LineReader in(fd_.fd, rows_begin_, rows_end_, path_);
  for (std::string line; in.next(line);) visit(parse_row(line, margins_));
}

std::vector<Row> ResultsWriter::rows() const {
  std::vector<Row> rows;
  for_each_row([&](const Row& r) { rows.push_back(r); });
  return rows;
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

void ResultsWriter::write(const Row& r) { write_text(format_row(r, margins_) + "\n"); }

}  // namespace modopt::search
