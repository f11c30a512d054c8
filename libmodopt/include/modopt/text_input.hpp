#pragma once
// Strict reading of the text that users hand to modopt: files, numbers and lines. A file is read
// up to a size limit, so an endless stream (/dev/zero, a FIFO) ends in an error instead of a hang
// or exhausted memory; a number is plain decimal, so "0x10", "1.5x", "1e" and "inf" are refused
// instead of half-read. Every function throws std::invalid_argument naming the input and the
// problem; read_text_file throws IoError (errors.hpp) when a file that opened cannot be read.
#include <cstddef>
#include <string>
#include <vector>

namespace modopt {

// Largest input file: every shipped file is a few kB; beyond this a file is a mistake.
constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;  // 16 MiB

// The whole file at path, without a leading UTF-8 byte order mark (spreadsheets write one).
// `what` names it in errors ("form file"): missing, a directory, unreadable, or larger than
// max_bytes. Pipes and devices are read up to max_bytes too; a FIFO
// without a writer reads as empty instead of blocking. A pipe read again (the same pipe, by its
// inode) gives its first read's text, as a file would, not the nothing a drained pipe holds.
std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes = kMaxInputBytes);
// True when something (a file, a directory, a device) exists at path.
bool path_exists(const std::string& path);

// A finite decimal number: [+-]digits[.digits][(e|E)[+-]digits] (".5" and "5." too), nothing
// else around it. Errors read "<what>: '<text>' is not a finite decimal number" or "... is out of range".
double parse_number(const std::string& text, const std::string& what);

// Lines of text split at '\n', each without a trailing '\r' (CRLF reads like LF). A final line
// without '\n' counts; the empty remainder after a final '\n' does not.
std::vector<std::string> split_lines(const std::string& text);
// Fields split at sep, empty ones kept: "1,2," has three fields, the last empty.
std::vector<std::string> split_fields(const std::string& text, char sep);
// text without leading and trailing spaces and tabs.
std::string trim(const std::string& text);
// text with ASCII letters in lower case (column names are read in any case).
std::string lowercase(std::string text);
// True when text ends with suffix (".json" picks the reader of a file).
bool ends_with(const std::string& text, const std::string& suffix);
// True when the first character of text that is not white space is '{' (a JSON object, whatever
// the file's name).
bool starts_like_json(const std::string& text);
// text for an error message, in single quotes: at most 64 characters, control and non-ASCII bytes
// written as \xNN.
std::string quote(const std::string& text);

}  // namespace modopt
