#include "pipeline.hpp"

#include "modopt/search/evaluate_row.hpp"
#include "modopt/threads.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace modopt::search {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A run that got past B_j (possible when it ran with a weaker bound) is recorded as stopped
// where its running effort first exceeded B_j. How far a stopped run flew past B_j depends on
// the bound it ran with, so its margins are not kept. Curve entry i ends at i steps, except the
// run's last, which ends at the time it reached (a flight's last period ends at the task's end,
// control_grid.hpp), so the time is never past the task's end.
void canonicalise(Row& row, const Evaluation& e, double bj) {
  if (!(bj < kInf) || row.run.outcome == Outcome::pruned_singular) return;
  const auto it = std::find_if(e.curve.begin(), e.curve.end(), [&](double v) { return v > bj; });
  if (it != e.curve.end()) {  // else it never exceeded B_j: the run's own outcome stands
    const long steps = static_cast<long>(it - e.curve.begin()) + 1;
    const double reached = row.run.time_reached_s;  // the row's, which remote workers send with its curve
    row.run.finish(Outcome::stopped_at_bound, *it);
    row.run.reason = "effort exceeded the bound";
    row.run.steps = steps;
    row.run.time_reached_s = std::min(steps * e.step, reached);
  }
  if (row.run.outcome == Outcome::stopped_at_bound) row.run.clear_margins();
}

class Pipeline final : public WorkQueue {
 public:
  // refill: spec.refill, unless remote workers take part (they and rank 0's threads run batches,
  // docs/distributed.md).
  Pipeline(const BatchSpec& spec, int local_threads, std::size_t window, bool refill)
      : spec_(spec), local_threads_(local_threads), window_(window), refill_(refill), slots_(window), next_(spec.first),
        emitted_(spec.first), failed_at_(spec.end), bj_(spec.bound) {}

  bool skip_singular() const override { return spec_.skip_singular; }
  bool bounded() const override { return spec_.bounded; }
  bool lockstep() const override { return spec_.lockstep; }
  int local_threads() const override { return local_threads_; }
  Chunk take(std::size_t max) override {
    std::lock_guard<std::mutex> lock(mu_);
    return take_locked(max);
  }
  std::uint64_t remaining() const override {
    std::lock_guard<std::mutex> lock(mu_);
    return stop_ || next_ >= limit() ? 0 : limit() - next_;
  }
  bool stopping() const override { return stop_; }
  double mean_item_seconds() const override {
    std::lock_guard<std::mutex> lock(mu_);
    return evaluated_ ? wall_sum_ / evaluated_ : 0;
  }
  double incumbent() const override {
    std::lock_guard<std::mutex> lock(mu_);
    return bj_;
  }
  void deliver(std::uint64_t position, Row row, Evaluation eval) override {
    std::lock_guard<std::mutex> lock(mu_);
    if (stop_) return;
    wall_sum_ += row.wall_time_s, ++evaluated_;
    Slot& slot = slot_of(position);
    slot.row = std::move(row);
    slot.eval = std::move(eval);
    slot.fresh = true;
    slot.ready = true;
    // Only the row the emitter waits for wakes it: a wake per row cost a context switch on the
    // workers' cores for every configuration.
    if (position == emitted_) ready_cv_.notify_all();
  }
  void fail(std::uint64_t position, std::exception_ptr error) override {
    std::lock_guard<std::mutex> lock(mu_);
    fail_locked(position, error);
  }

  // A local thread: the evaluator's batch of items at a time (lockstep batches; else one), with
  // the best bound known when they are taken.
  void work(const Structure& s, double rank_tol, Evaluator& ev) {
    if (spec_.lockstep && refill_ && ev.streams()) return stream(s, rank_tol, ev);
    std::size_t batch = spec_.lockstep ? static_cast<std::size_t>(std::max(1, ev.batch_size())) : 1;
    if (spec_.lockstep && spec_.lockstep_at_most > 0) batch = std::min(batch, spec_.lockstep_at_most);
    std::uint64_t position = 0;
    std::vector<Config> configs;
    std::vector<Evaluation> evals;
    try {
      for (;;) {
        Chunk chunk;
        {
          std::unique_lock<std::mutex> lock(mu_);
          room_cv_.wait(lock, [&] { return stop_ || next_ >= limit() || next_ < emitted_ + window_; });
          if (stop_ || next_ >= limit()) return;
          chunk = take_locked(batch);
        }
        if (chunk.items.empty()) continue;
        position = chunk.items.front().position;  // a failure is the batch's, at its first item
        configs.clear();
        for (const auto& item : chunk.items) configs.push_back(item.config);
        std::vector<Row> rows = evaluate_rows(s, ev, configs, spec_.skip_singular, chunk.bound, rank_tol, evals);
        for (std::size_t i = 0; i < rows.size(); ++i)
          deliver(chunk.items[i].position, std::move(rows[i]), std::move(evals[i]));
      }
    } catch (...) {
      fail(position, std::current_exception());
    }
  }

  // A local thread whose evaluator streams: an item at a time, whenever a lane is free and the
  // window has room, with the best bound known when it is taken. Nothing blocks while the
  // evaluator holds items (the emitter may be waiting for one of them); with none held the
  // thread waits for room.
  void stream(const Structure& s, double rank_tol, Evaluator& ev) {
    std::vector<std::uint64_t> held;   // taken and not yet delivered
    std::uint64_t last = spec_.first;  // the last position taken
    auto take_one = [&](Config& k, double& bound, std::uint64_t& position) {
      Chunk chunk = take(1);
      if (chunk.items.empty()) {
        // The window is full: the emitter, which may share this core, must run to move it.
        if (remaining() > 0) std::this_thread::yield();
        return false;
      }
      position = last = chunk.items.front().position;
      k = std::move(chunk.items.front().config), bound = chunk.bound;
      held.push_back(position);
      return true;
    };
    auto put = [&](std::uint64_t position, Row&& row, Evaluation&& eval) {
      held.erase(std::find(held.begin(), held.end(), position));
      deliver(position, std::move(row), std::move(eval));
    };
    try {
      for (;;) {
        {
          std::unique_lock<std::mutex> lock(mu_);
          room_cv_.wait(lock, [&] { return stop_ || next_ >= limit() || next_ < emitted_ + window_; });
          if (stop_ || next_ >= limit()) return;
        }
        evaluate_row_stream(s, ev, spec_.skip_singular, rank_tol, take_one, put);
      }
    } catch (...) {  // the earliest item held fails: every row before it is delivered or another thread's
      fail(held.empty() ? last : *std::min_element(held.begin(), held.end()), std::current_exception());
    }
  }

  void serve(RemoteWorkers& remote) {
    try {
      remote.serve(*this);
    } catch (...) {  // serve reports item failures itself; anything else stops the batch here
      std::lock_guard<std::mutex> lock(mu_);
      if (emitted_ < failed_at_) failed_at_ = emitted_, failure_ = std::current_exception();
      ready_cv_.notify_all();
    }
  }

  // The calling thread: every position in order.
  void emit_all(const EmitRow& emit) {
    for (std::uint64_t position = spec_.first; position < spec_.end; ++position) {
      Row row;
      Evaluation eval;
      bool fresh;
      {
        std::unique_lock<std::mutex> lock(mu_);
        Slot& slot = slot_of(position);
        // The failure first: rows at or after the failing position are not emitted, even if ready.
        ready_cv_.wait(lock, [&] { return position >= failed_at_ || slot.ready; });
        if (position >= failed_at_) std::rethrow_exception(failure_);
        row = std::move(slot.row), eval = std::move(slot.eval), fresh = slot.fresh;
        slot = Slot{};
      }
      if (fresh && spec_.bounded) canonicalise(row, eval, bj_);
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (row.run.completed()) bj_ = std::min(bj_, row.run.effort_n_s);
        emitted_ = position + 1;
      }
      room_cv_.notify_all();
      emit(position, row, fresh);
    }
  }

  void stop() {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
    ready_cv_.notify_all();
    room_cv_.notify_all();
  }

 private:
  struct Slot {
    Row row;
    Evaluation eval;
    bool ready = false, fresh = false;
  };
  Slot& slot_of(std::uint64_t position) { return slots_[position % window_]; }
  std::uint64_t limit() const { return std::min(spec_.end, failed_at_); }

  void fail_locked(std::uint64_t position, std::exception_ptr error) {
    if (position < failed_at_) failed_at_ = position, failure_ = error;
    ready_cv_.notify_all();
    room_cv_.notify_all();
  }

  Chunk take_locked(std::size_t max) {
    Chunk chunk;
    while (!stop_ && chunk.items.size() < max && next_ < limit() && next_ < emitted_ + window_) {
      const std::uint64_t position = next_++;
      try {
        if (const Row* row = spec_.known ? spec_.known(position) : nullptr) {
          Slot& slot = slot_of(position);
          slot.row = *row;
          slot.ready = true;
          ready_cv_.notify_all();
          continue;
        }
        chunk.items.push_back({position, spec_.config(position)});
      } catch (...) {  // the item at `position` could not be made: it is the failing one
        fail_locked(position, std::current_exception());
        break;
      }
    }
    chunk.bound = spec_.bounded && !chunk.items.empty() ? bound_before(chunk.items.front().position) : kInf;
    return chunk;
  }

  // Any complete effort before `position` is ≥ B_position, so the least one known is a valid bound.
  // At most kBoundScan slots are looked at, so the time under the lock does not grow with the
  // window (64 per thread of every rank).
  double bound_before(std::uint64_t position) {
    constexpr std::uint64_t kBoundScan = 256;
    double bound = bj_;
    for (std::uint64_t q = position > emitted_ + kBoundScan ? position - kBoundScan : emitted_; q < position; ++q) {
      const Slot& slot = slot_of(q);
      if (slot.ready && slot.row.run.completed()) bound = std::min(bound, slot.row.run.effort_n_s);
    }
    return bound;
  }

  const BatchSpec& spec_;
  const int local_threads_;
  const std::size_t window_;
  const bool refill_;
  mutable std::mutex mu_;
  std::condition_variable ready_cv_, room_cv_;  // a slot became ready; the window moved or ended
  std::vector<Slot> slots_;
  std::uint64_t next_, emitted_, failed_at_;
  std::exception_ptr failure_;
  std::atomic<bool> stop_{false};
  double bj_;  // B at the emitter; written by the emitter under mu_
  double wall_sum_ = 0;
  long evaluated_ = 0;
};

// Stops the pipeline and joins its threads on every exit path.
struct JoinGuard {
  Pipeline& pipeline;
  std::vector<std::thread>& threads;
  ~JoinGuard() {
    pipeline.stop();
    for (auto& t : threads)
      if (t.joinable()) t.join();
  }
};

}  // namespace

void run_batch(const Structure& s, double rank_tol, std::vector<std::unique_ptr<Evaluator>>& evaluators,
               RemoteWorkers* remote, const BatchSpec& spec, const EmitRow& emit) {
  if (spec.first >= spec.end) return;
  const int local = static_cast<int>(evaluators.size());
  const std::size_t window = kWindowPerThread * static_cast<std::size_t>(local + (remote ? remote->threads() : 0));
  Pipeline pipeline(spec, local, window, spec.refill && !remote);
  std::vector<std::thread> threads;
  JoinGuard guard{pipeline, threads};
  for (auto& ev : evaluators) threads.push_back(start_thread([&, e = ev.get()] { pipeline.work(s, rank_tol, *e); }));
  if (remote) threads.push_back(start_thread([&] { pipeline.serve(*remote); }));
  pipeline.emit_all(emit);
}

}  // namespace modopt::search
