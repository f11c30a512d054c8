#pragma once
// The files that modopt writes (results files, time series, drawings). What is at the path is
// checked before anything is written: a FIFO, a device or a directory is refused (writing to a
// FIFO without a reader would block forever), and so is a dangling symbolic link, named as one.
// A file that failed to open is bad input (std::invalid_argument) unless the cause is the
// storage itself (a read-only file system, a full disk, an I/O error), which is IoError.
// AtomicFile writes a whole file at once: into a temporary file in the same directory, renamed
// into place only when complete, so a full disk or a kill never leaves a cut or empty file.
#include <sys/types.h>
#include <memory>
#include <ostream>
#include <string>
#include <utility>

namespace modopt {

class DescriptorBuffer;  // output_file.cpp

// What is at path, for refusals: "" when nothing is, else e.g. "a regular file", "a FIFO",
// "a directory", "a dangling symbolic link (to 'x')".
std::string describe_path(const std::string& path);
// Throws std::invalid_argument unless path names nothing or a regular file (through symlinks).
// `what` names the file in the message ("results file").
void require_regular_or_absent(const std::string& path, const std::string& what);
// Throws the error for a failed open of path with errno `error`: IoError for the storage's
// faults (EROFS, ENOSPC, EDQUOT, EIO), std::invalid_argument otherwise. The message is
// "<what> '<path>': <OS reason>".
[[noreturn]] void throw_open_error(const std::string& what, const std::string& path, int error);

// A signal that ends the process (SIGINT, SIGTERM, SIGHUP) skips destructors, so AtomicFile's
// temporary files would stay behind as hidden files. After this call those signals first remove
// every temporary file still open, then end the process as before (the default action); a signal
// the process was started ignoring stays ignored. For programs (the CLI), not libraries.
void remove_temporary_files_on_termination();
// Removes every AtomicFile temporary file not yet committed: async-signal-safe (unlink(2) only),
// for a signal handler of the program's own that ends the process.
void remove_temporary_files() noexcept;

// While a file that --resume continues is open, a signal that ends the process (after
// remove_temporary_files_on_termination) says on stderr that what it holds is kept and how to
// continue. One note at a time: the latest one constructed.
class ResumeNote {
 public:
  explicit ResumeNote(const std::string& path);
  ~ResumeNote();
  ResumeNote(const ResumeNote&) = delete;
  ResumeNote& operator=(const ResumeNote&) = delete;
};

// The exclusive flock(2) of every file modopt writes, held while it writes it: a second writer of
// the same file (another process, or another writer in this one) is refused instead of
// interleaving rows or replacing the file under the first (results and design files hold it on
// their descriptor; AtomicFile on the file it is about to replace).
class WriteLock {
 public:
  // Locks fd, open on path, which stays the caller's to close (closing releases the lock).
  // Throws std::invalid_argument "<what> '<path>' is being written by another process (it holds
  // the lock)", or "by another writer in this process".
  WriteLock(int fd, const std::string& what, const std::string& path);
  WriteLock(const WriteLock&) = delete;
  WriteLock& operator=(const WriteLock&) = delete;
  ~WriteLock();
  // The lock of the file now at path, opened for it and held until destruction; null when
  // nothing readable is there (nothing to take it from). Throws as the constructor does.
  static std::unique_ptr<WriteLock> of_existing(const std::string& path, const std::string& what);

 private:
  int own_fd_ = -1;                     // of_existing's descriptor
  std::pair<dev_t, ino_t> file_{0, 0};  // registered as written by this process
};

class AtomicFile {
 public:
  // Opens a temporary file beside path; throws as throw_open_error does ("cannot write").
  // With replace false, an existing path is refused now and again when committing. The file it
  // replaces is locked (WriteLock) now and when committing: a file another writer holds is refused.
  AtomicFile(const std::string& path, bool replace);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // removes the temporary file unless committed
  std::ostream& stream() { return out_; }
  // Flushes and renames the temporary file into place; throws IoError if writing failed, with
  // the reason of the first write that failed ("No space left on device").
  void commit();

 private:
  std::string path_, temp_;
  int slot_ = -1;  // in the table that remove_temporary_files() empties; -1 when it was full
  bool replace_, committed_ = false;
  std::unique_ptr<WriteLock> replaced_;  // the lock of the file at path, when there is one
  std::unique_ptr<DescriptorBuffer> buffer_;
  std::ostream out_{nullptr};
};

}  // namespace modopt
