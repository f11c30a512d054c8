#pragma once
// The kinds of "could not run" that callers tell apart (the command line maps them to exit codes):
// bad input is std::invalid_argument everywhere; a failed read or write of a file that was valid
// to open (a full disk, a lost lock) is IoError.
#include <stdexcept>
#include <string>

namespace modopt {

class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace modopt
