#pragma once
// The kinds of "could not run" that callers tell apart (the command line maps them to exit codes):
// bad input is std::invalid_argument everywhere; a failed read or write of a file that was valid
// to open (a full disk, a lost lock) is IoError. An output that exists is FileExistsError, bad
// input whose remedy each front end names in its own words (--overwrite, overwrite=True).
#include <stdexcept>
#include <string>

namespace modopt {

class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& what) : std::runtime_error(what) {}
};

class FileExistsError : public std::invalid_argument {
 public:
  // resumable: the file can also be continued (a results file), not only replaced.
  FileExistsError(const std::string& what, bool resumable) : std::invalid_argument(what), resumable(resumable) {}
  bool resumable;
};

}  // namespace modopt
