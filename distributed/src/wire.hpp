#pragma once
// The messages of a distributed search and their bytes. Both ends run the same build on the same
// kind of machine, so numbers travel in native byte order; rows travel as the results file's
// text (format_row), which keeps every double exactly (17 digits).
#include "modopt/search/remote.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace modopt::distributed {

enum Tag : int {
  kHello = 1,  // rank → 0, once: setup succeeded (threads, stamp) or failed (message)
  kRequest,    // rank → 0: it wants a chunk
  kGrant,      // 0 → rank: a chunk
  kRows,       // rank → 0: a chunk's raw rows (and effort curves, when bounded)
  kError,      // rank → 0: an item failed
  kStop,       // 0 → rank: the job ends
  kBye,        // rank → 0: it has stopped and sent everything
};

struct Hello {
  bool ok = false;
  int threads = 0;
  int batch = 1;     // the evaluator's batch_size(): the items a thread evaluates at once
  std::string text;  // the stamp, or the setup error
};

struct Grant {
  std::uint64_t batch = 0;
  bool skip_singular = false, bounded = false, lockstep = false;  // the batch's (search::WorkQueue)
  double bound = 0;                                               // valid for every item of the chunk
  double incumbent = 0;  // valid for every item not yet delivered, this chunk's and earlier ones
  std::vector<search::WorkQueue::Item> items;
};

struct EvaluatedItem {
  std::uint64_t position = 0;
  search::Row row;
  search::Evaluation eval;  // its curve and step only (bounded batches)
};

struct Rows {
  std::uint64_t batch = 0;
  bool with_curves = false;
  std::vector<EvaluatedItem> items;
};

struct ItemError {
  std::uint64_t batch = 0, position = 0;
  std::string message;
};

// Decoders throw std::runtime_error for a malformed message.
std::string encode(const Hello& m);
std::string encode(const Grant& m);
std::string encode(const Rows& m);
std::string encode(const ItemError& m);
Hello decode_hello(const std::string& bytes);
Grant decode_grant(const std::string& bytes);
Rows decode_rows(const std::string& bytes);
ItemError decode_error(const std::string& bytes);

}  // namespace modopt::distributed
