#include "modopt/distributed/worker_rank.hpp"

#include "polling.hpp"
#include "wire.hpp"

#include "modopt/search/evaluate_row.hpp"
#include "modopt/threads.hpp"

#include <algorithm>
#include <condition_variable>
#include <limits>
#include <list>
#include <mutex>
#include <thread>

namespace modopt::distributed {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kChunksHeld = 2;  // one running, one queued: no wait between chunks

struct LiveChunk {
  explicit LiveChunk(Grant g) : grant(std::move(g)), rows(grant.items.size()), evals(grant.items.size()) {}
  Grant grant;
  std::vector<search::Row> rows;
  std::vector<search::Evaluation> evals;
  std::size_t next = 0, finished = 0;
  std::size_t failed = std::numeric_limits<std::size_t>::max();  // the first failing item
  std::string error;
  bool complete() const { return finished == grant.items.size(); }
};

class WorkerRank {
 public:
  explicit WorkerRank(const search::WorkerTask& task) : task_(task) {}

  void run() {
    std::vector<std::unique_ptr<search::Evaluator>> evaluators;
    for (int t = 0; t < std::max(1, task_.threads); ++t) evaluators.push_back(task_.evaluator->clone());
    std::vector<std::thread> threads;
    struct Join {  // the threads end on every exit path, MPI failures and a failed start included
      WorkerRank& self;
      std::vector<std::thread>& threads;
      ~Join() {
        self.stop();
        for (auto& t : threads) t.join();
      }
    } join{*this, threads};
    for (auto& ev : evaluators) threads.push_back(start_thread([this, e = ev.get()] { compute(*e); }));
    talk();
  }

 private:
  // The main thread: chunks in, rows out, one request outstanding while fewer than two are held.
  void talk() {
    Outbox outbox;
    bool asked = false, stopping = false;
    Backoff backoff;
    while (!stopping) {
      bool active = false;
      for (Incoming m; !stopping && poll(m, 0);) {
        active = true;
        if (m.tag == kStop) stopping = true;
        if (m.tag != kGrant) continue;
        Grant grant = decode_grant(m.bytes);
        std::lock_guard<std::mutex> lock(mu_);
        incumbent_ = grant.batch == batch_ ? std::min(incumbent_, grant.incumbent) : grant.incumbent;
        batch_ = grant.batch;
        chunks_.emplace_back(std::move(grant));
        asked = false;
        work_cv_.notify_all();
      }
      std::unique_lock<std::mutex> lock(mu_);
      for (auto it = chunks_.begin(); !stopping && it != chunks_.end();) {
        if (!it->complete()) {
          ++it;
          continue;
        }
        send_rows(outbox, *it);
        it = chunks_.erase(it);
        active = true;
      }
      if (!stopping && !asked && chunks_.size() < kChunksHeld) {
        outbox.send(0, kRequest, {});
        asked = active = true;
      }
      outbox.flush();
      if (active) backoff.reset();
      else done_cv_.wait_for(lock, backoff.next());
    }
    stop();
    outbox.send(0, kBye, {});
    for (Backoff wait; !outbox.empty(); std::this_thread::sleep_for(wait.next())) outbox.flush();
  }

  // Under mu_: the rows before the chunk's first failure, then the failure.
  void send_rows(Outbox& outbox, LiveChunk& c) {
    Rows rows;
    rows.batch = c.grant.batch;
    rows.with_curves = c.grant.bounded;
    for (std::size_t i = 0; i < std::min(c.failed, c.grant.items.size()); ++i)
      rows.items.push_back({c.grant.items[i].position, std::move(c.rows[i]), std::move(c.evals[i])});
    outbox.send(0, kRows, encode(rows));
    if (c.failed < c.grant.items.size())
      outbox.send(0, kError, encode(ItemError{c.grant.batch, c.grant.items[c.failed].position, c.error}));
  }

  // A worker thread: the first items not taken, of the oldest chunk that has some; in lockstep
  // batches the evaluator's batch_size() of them together, with the bound before the first (as
  // the engine's own threads do), else one.
  void compute(search::Evaluator& ev) {
    const std::size_t batch = static_cast<std::size_t>(std::max(1, ev.batch_size()));
    std::vector<Config> configs;
    std::vector<search::Evaluation> evals;
    std::unique_lock<std::mutex> lock(mu_);
    for (;;) {
      LiveChunk* chunk = nullptr;
      work_cv_.wait(lock, [&] {
        if (stop_) return true;
        for (auto& c : chunks_)
          if (c.next < c.grant.items.size()) return chunk = &c, true;
        return false;
      });
      if (stop_) return;
      const std::size_t first = chunk->next, size = chunk->grant.items.size();
      const std::size_t end = std::min(size, first + (chunk->grant.lockstep ? batch : 1));
      chunk->next = end;
      if (first > chunk->failed) {  // after the chunk's first failure: their rows would not be sent
        if ((chunk->finished += end - first) == size) done_cv_.notify_all();
        continue;
      }
      const double bound = chunk->grant.bounded ? bound_for(*chunk, chunk->grant.items[first].position) : kInf;
      configs.clear();
      for (std::size_t i = first; i < end; ++i) configs.push_back(chunk->grant.items[i].config);
      lock.unlock();
      std::vector<search::Row> rows;
      bool failed = false;
      std::string error;
      try {
        rows = search::evaluate_rows(*task_.structure, ev, configs, chunk->grant.skip_singular, bound, task_.rank_tol,
                                     evals);
      } catch (const std::exception& e) {
        failed = true;
        error = *e.what() ? e.what() : "an exception without a message";
      } catch (...) {
        failed = true;
        error = "an unknown failure";
      }
      lock.lock();
      if (failed) {  // a batch's failure is at its first item, as in the engine's own threads
        if (first < chunk->failed) chunk->failed = first, chunk->error = error;
      } else {
        for (std::size_t i = first; i < end; ++i) {
          chunk->rows[i] = std::move(rows[i - first]);
          if (chunk->grant.bounded) chunk->evals[i] = std::move(evals[i - first]);  // only bounded rows need curves
        }
      }
      if ((chunk->finished += end - first) == size) done_cv_.notify_all();
    }
  }

  // Under mu_: rank 0's bounds, lowered by this rank's own complete runs before `position`.
  double bound_for(const LiveChunk& chunk, std::uint64_t position) const {
    double bound = std::min(chunk.grant.bound, incumbent_);
    for (const auto& c : chunks_) {
      if (c.grant.batch != chunk.grant.batch) continue;
      for (std::size_t j = 0; j < c.grant.items.size(); ++j)
        if (c.grant.items[j].position < position && c.rows[j].run.completed())
          bound = std::min(bound, c.rows[j].run.effort_n_s);
    }
    return bound;
  }

  void stop() {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
    work_cv_.notify_all();
  }

  const search::WorkerTask& task_;
  std::mutex mu_;
  std::condition_variable work_cv_, done_cv_;  // an item to take; a chunk complete
  std::list<LiveChunk> chunks_;                // a list: the workers hold pointers into it
  double incumbent_ = kInf;
  std::uint64_t batch_ = 0;
  bool stop_ = false;
};

}  // namespace

void serve_rank(const std::function<search::WorkerTask()>& setup) {
  search::WorkerTask task;
  Hello hello;
  try {
    task = setup();
    hello = {true, std::max(1, task.threads), std::max(1, task.evaluator->batch_size()), task.stamp};
  } catch (const std::exception& e) {
    hello = {false, 0, 1, e.what()};
  }
  Outbox outbox;
  outbox.send(0, kHello, encode(hello));
  if (hello.ok) {
    WorkerRank(task).run();
  } else {
    Backoff backoff;  // nothing to evaluate: wait for the end of the job
    for (Incoming m; !(poll(m, 0) && m.tag == kStop);) std::this_thread::sleep_for(backoff.next());
    outbox.send(0, kBye, {});
  }
  for (Backoff wait; !outbox.empty(); std::this_thread::sleep_for(wait.next())) outbox.flush();
}

}  // namespace modopt::distributed
