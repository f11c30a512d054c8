#include "modopt/distributed/coordinator.hpp"

#include "polling.hpp"
#include "wire.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace modopt::distributed {
namespace {

constexpr double kChunkSeconds = 0.1;  // of a rank's threads: long against a message's latency

// The first stamp line where two stamps differ ("key: value" lines).
std::string first_difference(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    const std::size_t ei = std::min(a.find('\n', i), a.size()), ej = std::min(b.find('\n', j), b.size());
    const std::string la = a.substr(i, ei - i), lb = b.substr(j, ej - j);
    if (la != lb) return "its " + lb.substr(0, lb.find(':')) + " differs (rank 0: " + la + "; there: " + lb + ")";
    i = ei + 1, j = ej + 1;
  }
  return "its stamp differs";
}

}  // namespace

Coordinator::Coordinator(const Session& session, const search::WorkerTask* task)
    : session_(session), ranks_(static_cast<std::size_t>(session.size())), outbox_(std::make_unique<Outbox>()) {
  if (task) stamp_ = task->stamp;
  Backoff backoff;
  for (int hellos = 1; hellos < session.size();) {  // in any order; a rank asks for work right after
    Incoming m;
    if (!poll(m)) {
      std::this_thread::sleep_for(backoff.next());
      continue;
    }
    backoff.reset();
    Rank& rank = ranks_[static_cast<std::size_t>(m.source)];
    if (m.tag == kRequest) rank.wants_work = true;
    if (m.tag != kHello) continue;
    const Hello hello = decode_hello(m.bytes);
    rank.threads = hello.threads;
    rank.batch = hello.batch;
    (hello.ok ? rank.stamp : rank.error) = hello.text;
    ++hellos;
  }
}

Coordinator::~Coordinator() { shutdown(); }

void Coordinator::check() const {
  for (std::size_t r = 1; r < ranks_.size(); ++r)
    if (!ranks_[r].error.empty())
      throw std::invalid_argument("rank " + std::to_string(r) + " could not set up the search: " + ranks_[r].error);
  for (std::size_t r = 1; r < ranks_.size(); ++r)
    if (ranks_[r].stamp != stamp_)
      throw std::invalid_argument("rank " + std::to_string(r) +
                                  " set up a different search: " + first_difference(stamp_, ranks_[r].stamp));
}

int Coordinator::threads() const {
  int sum = 0;
  for (std::size_t r = 1; r < ranks_.size(); ++r) sum += ranks_[r].threads;
  return sum;
}

std::size_t Coordinator::chunk_size(const search::WorkQueue& queue, const Rank& rank) const {
  const double t = std::max(1, rank.threads), cost = queue.mean_item_seconds();
  // In lockstep batches each thread runs the evaluator's batch together: a batch per thread at least.
  const double batch = queue.lockstep() ? std::max(1, rank.batch) : 1, lanes = batch > 1 ? batch * t : 1;
  const double by_time = std::max(cost > 0 ? std::ceil(kChunkSeconds * t / cost) : t, lanes);
  const double by_tail =
      std::ceil(static_cast<double>(queue.remaining()) / (2.0 * (queue.local_threads() + threads())));
  const double by_window = std::max<double>(search::kWindowPerThread / 4 * t, lanes);  // two held leave room
  const double size = std::max(1.0, std::min({by_time, by_tail, by_window}));
  // Whole batches where there is more than one, so that no thread runs a remnant of its lanes.
  return static_cast<std::size_t>(size > batch ? std::floor(size / batch) * batch : size);
}

void Coordinator::serve(search::WorkQueue& queue) {
  ++batch_;
  for (auto& rank : ranks_) rank.outstanding = 0;
  Backoff backoff;
  Outbox& outbox = *outbox_;
  for (;;) {
    if (queue.stopping()) return;
    bool active = false;
    for (std::size_t r = 1; r < ranks_.size(); ++r) {
      Rank& rank = ranks_[r];
      if (!rank.wants_work) continue;
      search::WorkQueue::Chunk chunk = queue.take(chunk_size(queue, rank));
      if (chunk.items.empty()) continue;  // the window is full, or nothing is left
      rank.outstanding += chunk.items.size();
      rank.wants_work = false;
      outbox.send(static_cast<int>(r), kGrant,
                  encode(Grant{batch_, queue.skip_singular(), queue.bounded(), queue.lockstep(), chunk.bound,
                               queue.incumbent(), std::move(chunk.items)}));
      active = true;
    }
    for (Incoming m; poll(m);) {
      active = true;
      Rank& rank = ranks_[static_cast<std::size_t>(m.source)];
      if (m.tag == kRequest) {
        rank.wants_work = true;
      } else if (m.tag == kRows) {
        Rows rows = decode_rows(m.bytes);
        if (rows.batch != batch_) continue;  // left over from a batch that failed
        rank.outstanding -= std::min(rank.outstanding, rows.items.size());
        for (auto& item : rows.items) queue.deliver(item.position, std::move(item.row), std::move(item.eval));
      } else if (m.tag == kError) {
        const ItemError e = decode_error(m.bytes);
        if (e.batch == batch_)
          queue.fail(e.position, std::make_exception_ptr(
                                     std::runtime_error("rank " + std::to_string(m.source) + ": " + e.message)));
      }
    }
    outbox.flush();
    const bool outstanding =
        std::any_of(ranks_.begin(), ranks_.end(), [](const Rank& rank) { return rank.outstanding > 0; });
    if (queue.remaining() == 0 && !outstanding && outbox.empty()) return;
    if (active) backoff.reset();
    else std::this_thread::sleep_for(backoff.next());
  }
}

void Coordinator::shutdown() noexcept {
  if (shut_down_) return;
  shut_down_ = true;
  try {
    Outbox& outbox = *outbox_;
    for (int r = 1; r < session_.size(); ++r) outbox.send(r, kStop, {});
    Backoff backoff;
    for (int byes = 1; byes < session_.size() || !outbox.empty();) {  // drain whatever else they still send
      outbox.flush();
      Incoming m;
      if (poll(m)) {
        byes += m.tag == kBye;
        backoff.reset();
      } else {
        std::this_thread::sleep_for(backoff.next());
      }
    }
  } catch (...) {  // MPI failed while the job ends: the launcher reports the ranks' fate
  }
}

}  // namespace modopt::distributed
