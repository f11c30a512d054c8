#include "modopt/text_input.hpp"

#include "modopt/errors.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace modopt {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

constexpr char kByteOrderMark[] = "\xEF\xBB\xBF";  // UTF-8's

std::string size_text(std::size_t bytes) {
  const std::size_t mib = std::size_t{1} << 20;
  return bytes % mib == 0 ? std::to_string(bytes / mib) + " MiB" : std::to_string(bytes) + " bytes";
}

// Closes the descriptor on every path out of read_text_file.
struct Descriptor {
  int fd;
  ~Descriptor() { ::close(fd); }
};

// The anonymous pipes read so far, by device and inode (not by path: /dev/fd/N names another pipe
// once N is reused), and their text.
using PipeKey = std::pair<dev_t, ino_t>;
std::map<PipeKey, std::string> pipe_texts;
std::mutex pipe_texts_mutex;

// A pipe or socket without a name, which cannot be opened anew (a named FIFO can: its next writer
// may write again). Linux names them "pipe:[inode]" and "socket:[inode]" under /proc/self/fd.
bool is_anonymous_pipe(int fd) {
  char target[64] = {};
  const std::string link = "/proc/self/fd/" + std::to_string(fd);
  if (::readlink(link.c_str(), target, sizeof target - 1) < 0) return false;
  const std::string name = target;
  return name.rfind("pipe:[", 0) == 0 || name.rfind("socket:[", 0) == 0;
}

std::size_t skip_digits(const std::string& s, std::size_t i) {
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
  return i;
}

// Length of the decimal number at the start of s under the grammar of parse_number, or 0.
std::size_t decimal_length(const std::string& s) {
  std::size_t i = s.empty() || (s[0] != '+' && s[0] != '-') ? 0 : 1;
  const std::size_t int_end = skip_digits(s, i);
  std::size_t end = int_end;
  if (end < s.size() && s[end] == '.') end = skip_digits(s, end + 1);
  if (int_end == i && end <= int_end + 1) return 0;  // no digit before or after the point
  if (end < s.size() && (s[end] == 'e' || s[end] == 'E')) {
    std::size_t e = end + 1;
    if (e < s.size() && (s[e] == '+' || s[e] == '-')) ++e;
    const std::size_t exp_end = skip_digits(s, e);
    if (exp_end == e) return 0;  // "1e": an exponent without digits
    end = exp_end;
  }
  return end;
}

}  // namespace

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const std::string who = "cannot read " + what + " '" + path + "': ";
  // Non-blocking open: a FIFO without a writer would otherwise block here for ever.
  Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) fail(who + (errno == ENOENT ? "it does not exist" : std::strerror(errno)));
  // The file opened, so a failure from here on is an I/O error, not bad input.
  const auto io_failure = [&] { throw IoError(who + std::strerror(errno)); };
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) io_failure();
  if (S_ISDIR(st.st_mode)) fail(who + "it is a directory");
  const std::string too_big = who + "it is larger than the limit of " + size_text(max_bytes);
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > max_bytes) fail(too_big);
  // An anonymous pipe (a process substitution, a piped stdin) gives its bytes to its first reader
  // only, and a command may read an input more than once (design reads the task once per form, on
  // its worker threads): every read of such a pipe after the first is its first read's text. The
  // lock is held through the first read, so that a second thread waits for its text.
  const bool pipe = is_anonymous_pipe(file.fd);
  const PipeKey key{st.st_dev, st.st_ino};
  std::unique_lock<std::mutex> lock(pipe_texts_mutex, std::defer_lock);
  if (pipe) {
    lock.lock();
    if (const auto read_before = pipe_texts.find(key); read_before != pipe_texts.end()) {
      if (read_before->second.size() > max_bytes) fail(too_big);
      return read_before->second;
    }
  }
  // Blocking reads from here on, so a pipe whose writer is still writing is read to its end.
  const int flags = ::fcntl(file.fd, F_GETFL);
  if (flags < 0 || ::fcntl(file.fd, F_SETFL, flags & ~O_NONBLOCK) != 0) io_failure();
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ::ssize_t got = ::read(file.fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) io_failure();
    if (got == 0) break;
    if (text.size() + static_cast<std::size_t>(got) > max_bytes) fail(too_big + " (an endless stream?)");
    text.append(buffer, static_cast<std::size_t>(got));
  }
  if (text.rfind(kByteOrderMark, 0) == 0) text.erase(0, sizeof kByteOrderMark - 1);
  if (pipe) pipe_texts.emplace(key, text);
  return text;
}

bool path_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

double parse_number(const std::string& text, const std::string& what) {
  const std::size_t length = decimal_length(text);
  if (length == 0 || length != text.size()) fail(what + ": " + quote(text) + " is not a finite decimal number");
  const char* first = text.data() + (text[0] == '+');  // from_chars takes no '+'
  double value = 0;
  const auto [end, error] = std::from_chars(first, text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) fail(what + ": " + quote(text) + " is out of range");
  if (error != std::errc() || end != text.data() + text.size())
    fail(what + ": " + quote(text) + " is not a finite decimal number");
  return value;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

std::vector<std::string> split_fields(const std::string& text, char sep) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(sep, start);
    fields.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return fields;
    start = end + 1;
  }
}

std::string trim(const std::string& text) {
  const auto b = text.find_first_not_of(" \t"), e = text.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : text.substr(b, e - b + 1);
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool starts_like_json(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && text[first] == '{';
}

std::string quote(const std::string& text) {
  const std::size_t shown = 64;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < shown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      const char* hex = "0123456789abcdef";
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
  }
  if (text.size() > shown) out += "...";
  return out + "'";
}

}  // namespace modopt
