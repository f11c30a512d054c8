#include "modopt/output_file.hpp"

#include "modopt/errors.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace modopt {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

std::string link_target(const std::string& path) {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink(path.c_str(), buf.data(), buf.size() - 1);
  return n < 0 ? std::string("?") : std::string(buf.data(), static_cast<std::size_t>(n));
}

}  // namespace

std::string describe_path(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return kind_of(st.st_mode);
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
    return "a dangling symbolic link (to '" + link_target(path) + "')";
  return "";
}

void require_regular_or_absent(const std::string& path, const std::string& what) {
  const std::string kind = describe_path(path);
  if (!kind.empty() && kind != "a regular file")
    throw std::invalid_argument(what + " '" + path + "' is " + kind + ", not a regular file");
}

void throw_open_error(const std::string& what, const std::string& path, int error) {
  const std::string message = what + " '" + path + "': " + std::strerror(error);
  if (error == EROFS || error == ENOSPC || error == EDQUOT || error == EIO) throw IoError(message);
  throw std::invalid_argument(message);
}

AtomicFile::AtomicFile(const std::string& path, bool replace) : path_(path), replace_(replace) {
  require_regular_or_absent(path, "output file");
  if (!replace && !describe_path(path).empty()) throw FileExistsError("'" + path + "' exists", false);
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string pattern = dir + "." + base + ".XXXXXX";
  const int fd = ::mkostemp(pattern.data(), O_CLOEXEC);
  if (fd < 0) throw_open_error("cannot write", path, errno);
  temp_ = pattern;
  const mode_t mask = ::umask(0);  // mkstemp makes 0600; the file gets the mode any other new file would
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  out_.open(temp_, std::ios::trunc);
  if (!out_) {
    ::unlink(temp_.c_str());
    throw IoError("cannot write '" + temp_ + "'");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) ::unlink(temp_.c_str());
}

void AtomicFile::commit() {
  out_.close();
  if (out_.fail()) throw IoError("writing '" + path_ + "' failed (nothing was replaced)");
  if (!replace_ && ::link(temp_.c_str(), path_.c_str()) != 0) {  // link refuses an existing path
    if (errno == EEXIST) throw FileExistsError("'" + path_ + "' exists", false);
    throw_open_error("cannot write", path_, errno);
  }
  if (!replace_) {
    ::unlink(temp_.c_str());
  } else if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    throw_open_error("cannot write", path_, errno);
  }
  committed_ = true;
}

}  // namespace modopt
