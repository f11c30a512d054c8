#include "modopt/output_file.hpp"

#include "modopt/errors.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <mutex>
#include <set>
#include <stdexcept>
#include <streambuf>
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

// The temporary files open now, for a signal handler: a slot is claimed (busy), its path copied,
// then published (live); the handler unlinks only live slots.
struct TemporaryFileSlot {
  enum State { kFree, kBusy, kLive };
  std::atomic<int> state{kFree};
  char path[4096];
};
static_assert(std::atomic<int>::is_always_lock_free, "read from a signal handler");
TemporaryFileSlot temporary_files[32];

int register_temporary_file(const std::string& path) {
  if (path.size() >= sizeof temporary_files[0].path) return -1;
  for (int i = 0; i < static_cast<int>(std::size(temporary_files)); ++i) {
    int expected = TemporaryFileSlot::kFree;
    if (!temporary_files[i].state.compare_exchange_strong(expected, TemporaryFileSlot::kBusy)) continue;
    std::memcpy(temporary_files[i].path, path.c_str(), path.size() + 1);
    temporary_files[i].state = TemporaryFileSlot::kLive;
    return i;
  }
  return -1;  // more than 32 at once: that one is left to its destructor alone
}

void release_temporary_file(int slot) {
  if (slot >= 0) temporary_files[slot].state = TemporaryFileSlot::kFree;
}

// ResumeNote's text, published by its length (0: none), for the signal handler.
char resume_note[4300];
std::atomic<std::size_t> resume_note_length{0};
static_assert(std::atomic<std::size_t>::is_always_lock_free, "read from a signal handler");

void remove_temporary_files_and_end(int signal) {
  remove_temporary_files();
  if (const std::size_t n = resume_note_length.load()) {
    const ssize_t written = ::write(STDERR_FILENO, resume_note, n);
    static_cast<void>(written);  // nothing to do about a failed write while the process ends
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// The files this process's WriteLocks hold, so that a refusal can say whose lock it met: flock
// conflicts between two descriptors of one process as between two processes.
class WritersHere {
 public:
  using File = std::pair<dev_t, ino_t>;
  static bool holds(int fd) {
    struct stat st {};
    std::lock_guard<std::mutex> lock(mu());
    return ::fstat(fd, &st) == 0 && files().count({st.st_dev, st.st_ino}) > 0;
  }
  static File add(int fd) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) return {0, 0};
    std::lock_guard<std::mutex> lock(mu());
    files().insert({st.st_dev, st.st_ino});
    return {st.st_dev, st.st_ino};
  }
  static void remove(const File& file) {
    std::lock_guard<std::mutex> lock(mu());
    files().erase(file);
  }

 private:
  static std::mutex& mu() {
    static std::mutex m;
    return m;
  }
  static std::set<File>& files() {
    static std::set<File> f;
    return f;
  }
};

}  // namespace

WriteLock::WriteLock(int fd, const std::string& what, const std::string& path) {
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    // Only EWOULDBLOCK means a holder; anything else (ENOLCK, a file system without flock) is I/O.
    if (errno != EWOULDBLOCK) throw IoError("cannot lock " + what + " '" + path + "': " + std::strerror(errno));
    throw std::invalid_argument(
        what + " '" + path + "' is being written by " +
        (WritersHere::holds(fd) ? "another writer in this process" : "another process (it holds the lock)"));
  }
  file_ = WritersHere::add(fd);
}

WriteLock::~WriteLock() {
  if (file_.second != 0) WritersHere::remove(file_);
  if (own_fd_ >= 0) ::close(own_fd_);
}

std::unique_ptr<WriteLock> WriteLock::of_existing(const std::string& path, const std::string& what) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return nullptr;
  try {
    auto lock = std::make_unique<WriteLock>(fd, what, path);
    lock->own_fd_ = fd;
    return lock;
  } catch (...) {
    ::close(fd);
    throw;
  }
}

ResumeNote::ResumeNote(const std::string& path) {
  resume_note_length = 0;
  const std::string text = "\nmodopt: interrupted; what '" + path.substr(0, 4096) +
                           "' holds is kept: the same command with --resume continues it\n";
  std::memcpy(resume_note, text.data(), text.size());
  resume_note_length = text.size();
}

ResumeNote::~ResumeNote() { resume_note_length = 0; }

void remove_temporary_files() noexcept {
  for (TemporaryFileSlot& slot : temporary_files)
    if (slot.state == TemporaryFileSlot::kLive) ::unlink(slot.path);
}

void remove_temporary_files_on_termination() {
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction action {
    }, previous{};
    action.sa_handler = remove_temporary_files_and_end;
    sigemptyset(&action.sa_mask);
    ::sigaction(signal, nullptr, &previous);
    if (previous.sa_handler != SIG_IGN) ::sigaction(signal, &action, nullptr);
  }
}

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

// An output buffer on a descriptor that keeps the errno of its first failed write or close, so
// that a failure says why (a full disk), where std::ofstream says only that it failed.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
  ~DescriptorBuffer() override {
    if (fd_ >= 0) ::close(fd_);
  }
  DescriptorBuffer(const DescriptorBuffer&) = delete;
  DescriptorBuffer& operator=(const DescriptorBuffer&) = delete;
  // Writes what is buffered and closes the descriptor; false (and error()) when anything failed.
  bool close() {
    const bool written = flush();
    const int closed = ::close(fd_);
    fd_ = -1;
    if (closed != 0 && error_ == 0) error_ = errno;
    return written && error_ == 0;
  }
  int error() const { return error_ != 0 ? error_ : EIO; }

 protected:
  int_type overflow(int_type c) override {
    if (!flush()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) sputc(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  int sync() override { return flush() ? 0 : -1; }

 private:
  bool flush() {
    for (const char* p = pbase(); p < pptr() && error_ == 0;) {
      const ::ssize_t wrote = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (wrote < 0 && errno == EINTR) continue;
      if (wrote < 0) error_ = errno;
      else p += wrote;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return error_ == 0;
  }

  int fd_;
  int error_ = 0;
  char buffer_[1 << 16];
};

AtomicFile::AtomicFile(const std::string& path, bool replace) : path_(path), replace_(replace) {
  require_regular_or_absent(path, "output file");
  if (!replace && !describe_path(path).empty()) throw FileExistsError("'" + path + "' exists", false);
  if (replace) replaced_ = WriteLock::of_existing(path, "output file");
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string pattern = dir + "." + base + ".XXXXXX";
  // A termination signal between creating the file and registering it would leave the file
  // behind (seen under heavy load): the signals wait until both are done.
  sigset_t termination, previous;
  sigemptyset(&termination);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&termination, signal);
  ::pthread_sigmask(SIG_BLOCK, &termination, &previous);
  const int fd = ::mkostemp(pattern.data(), O_CLOEXEC);
  const int error = errno;
  if (fd >= 0) slot_ = register_temporary_file(pattern);
  ::pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  if (fd < 0) throw_open_error("cannot write", path, error);
  temp_ = pattern;
  const mode_t mask = ::umask(0);  // mkstemp makes 0600; the file gets the mode any other new file would
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  buffer_ = std::make_unique<DescriptorBuffer>(fd);
  out_.rdbuf(buffer_.get());
}

AtomicFile::~AtomicFile() {
  if (!committed_) ::unlink(temp_.c_str());
  release_temporary_file(slot_);
}

void AtomicFile::commit() {
  if (!buffer_->close() || out_.fail())
    throw IoError("writing '" + path_ + "' failed (nothing was replaced): " + std::strerror(buffer_->error()));
  if (!replace_ && ::link(temp_.c_str(), path_.c_str()) != 0) {  // link refuses an existing path
    if (errno == EEXIST) throw FileExistsError("'" + path_ + "' exists", false);
    throw_open_error("cannot write", path_, errno);
  }
  if (replace_ && !replaced_) replaced_ = WriteLock::of_existing(path_, "output file");  // one made since
  if (!replace_) {
    ::unlink(temp_.c_str());
  } else if (::rename(temp_.c_str(), path_.c_str()) != 0) {
    throw_open_error("cannot write", path_, errno);
  }
  committed_ = true;
  release_temporary_file(slot_);
  slot_ = -1;
}

}  // namespace modopt
