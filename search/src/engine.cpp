#include "engine.hpp"

#include "modopt/threads.hpp"
#include "pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>

namespace modopt::search {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

bool better(double e, const std::string& bits, double best_e, const std::string& best_bits) {
  return e < best_e || (e == best_e && (best_bits.empty() || bits < best_bits));
}

Engine::Engine(const Structure& s, const Evaluator& proto, const Options& o) : s_(s), o_(o), start_(Clock::now()) {
  for (int t = 0; t < std::max(1, o.threads); ++t) evaluators_.push_back(proto.clone());
}

void Engine::for_each_resumed(const RowVisitor& visit) const {
  for (const auto& r : o_.resume_rows) visit(r);
  if (o_.resume_from) o_.resume_from(visit);
}

std::vector<Row> Engine::run(const std::vector<Config>& batch, bool skip_singular, bool lockstep) {
  if (!known_loaded_) {
    // A search writes each configuration once, so a repeated one means an edited file; keeping
    // either copy could change the result, so it is refused.
    std::unordered_map<std::string, long> row_of;
    long number = 0;
    for_each_resumed([&](const Row& r) {
      ++number;
      if (const auto [it, fresh] = row_of.emplace(r.bits, number); !fresh)
        throw std::invalid_argument("cannot resume: resumed row " + std::to_string(number) + " repeats configuration " +
                                    r.bits + " of resumed row " + std::to_string(it->second) +
                                    " (a search writes each configuration once)");
      Config k;
      try {
        k = parse_config(r.bits, s_.size());
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("cannot resume: resumed row " + std::to_string(number) + ": " + e.what());
      }
      known_.emplace(std::move(k), r);
    });
    known_loaded_ = true;
  }
  // Resolved before the batch starts: the emitter adds to known_ while the workers take items.
  std::vector<const Row*> known(batch.size(), nullptr);
  for (std::size_t j = 0; j < batch.size(); ++j)
    if (auto it = known_.find(batch[j]); it != known_.end()) known[j] = &it->second;
  BatchSpec spec;
  spec.end = batch.size();
  spec.config = [&](std::uint64_t j) { return batch[j]; };
  spec.known = [&](std::uint64_t j) { return known[j]; };
  spec.skip_singular = skip_singular;
  spec.lockstep = lockstep;
  const std::size_t threads = std::max<std::size_t>(1, evaluators_.size());
  spec.lockstep_at_most = (batch.size() + threads - 1) / threads;
  std::vector<Row> rows;
  rows.reserve(batch.size());
  run_batch(s_, o_.rank_tol, evaluators_, o_.remote, spec, [&](std::uint64_t j, const Row& row, bool fresh) {
    // A row known before it was fresh here came from the results file.
    const bool distinct = counted_.insert(batch[j]).second;
    account(row, distinct, distinct && !fresh);
    if (fresh) {
      known_.emplace(batch[j], row);
      if (o_.on_row) o_.on_row(row);
    }
    rows.push_back(row);
  });
  report_resumed();
  return rows;
}

void Engine::stream(std::uint64_t count, const std::function<Config(std::uint64_t)>& item, bool skip_singular,
                    bool bounded) {
  BatchSpec spec;
  for_each_resumed([&](const Row& r) {
    const std::string expected = spec.first < count ? modopt::to_string(item(spec.first)) : "nothing";
    if (r.bits != expected)
      throw std::invalid_argument("cannot resume: resumed row " + std::to_string(spec.first + 1) + " is " + r.bits +
                                  " where " + to_string(o_.method) + " has " + expected +
                                  " (only a file this search wrote, in its order, can be continued)");
    account(r, true, true);
    if (r.run.completed()) spec.bound = std::min(spec.bound, r.run.effort_n_s);
    ++spec.first;
  });
  report_resumed();
  spec.end = count;
  spec.config = item;
  spec.skip_singular = skip_singular;
  spec.bounded = bounded;
  spec.lockstep = true;
  spec.refill = true;
  run_batch(s_, o_.rank_tol, evaluators_, o_.remote, spec, [&](std::uint64_t, const Row& row, bool) {
    account(row, true, false);
    if (o_.on_row) o_.on_row(row);
  });
}

void Engine::parallel_for(std::uint64_t count, const std::function<void(Evaluator&, std::uint64_t)>& body,
                          std::uint64_t block) {
  constexpr auto kPollEvery = std::chrono::milliseconds(50);
  std::atomic<std::uint64_t> next{0};
  std::exception_ptr failure;
  std::mutex mu;
  std::condition_variable finished_cv;
  int running = static_cast<int>(evaluators_.size());
  auto stop_with = [&](std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mu);
    if (!failure) failure = e;
    next = count;
  };
  auto work = [&](Evaluator& ev) {
    try {
      for (std::uint64_t begin; (begin = next.fetch_add(block)) < count;)
        for (std::uint64_t j = begin; j < std::min(count, begin + block); ++j) body(ev, j);
    } catch (...) {
      stop_with(std::current_exception());
    }
    std::lock_guard<std::mutex> lock(mu);
    --running;
    finished_cv.notify_all();
  };
  std::vector<std::thread> pool;
  try {
    for (auto& ev : evaluators_) pool.push_back(start_thread([&work, e = ev.get()] { work(*e); }));
  } catch (...) {  // the threads already started stop at their next block
    next = count;
    for (auto& t : pool) t.join();
    throw;
  }
  // The first poll comes at once, so even a short loop sees a pending request.
  for (std::unique_lock<std::mutex> lock(mu); running > 0;) {
    if (!failure) {
      lock.unlock();
      try {
        poll();
      } catch (...) {
        stop_with(std::current_exception());
      }
      lock.lock();
    }
    finished_cv.wait_for(lock, kPollEvery, [&] { return running == 0; });
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

void Engine::account(const Row& row, bool distinct, bool resumed) {
  if (!distinct) return;  // progress counts configurations considered, as the result does
  ++done_;
  if (resumed) ++resumed_;
  ++result_.configurations_considered;
  if (row.run.outcome == Outcome::pruned_singular) ++result_.pruned_singular;
  else ++result_.configurations_simulated;
  if (row.run.outcome == Outcome::stopped_at_bound) ++result_.pruned_bound;
  result_.control_steps += row.run.steps;
  result_.failures.add(row);
  if (row.run.completed() &&
      better(row.run.effort_n_s, row.bits, result_.best_effort.value_or(kInf), result_.best_config)) {
    result_.best_config = row.bits;
    result_.best_effort = row.run.effort_n_s;
  }
  // Rows read back are reported together (report_resumed): one line that counts them all.
  if (resumed) unreported_ = true;
  else report();
}

void Engine::report_resumed() {
  if (unreported_) report();
}

void Engine::report() {
  unreported_ = false;
  if (!o_.on_progress) return;
  Progress p;
  p.done = done_, p.total = total_, p.resumed = resumed_;
  p.best_effort = result_.best_effort;
  p.best_config = result_.best_config;
  p.elapsed_s = elapsed_s();
  o_.on_progress(p);
}

void Engine::finish() {
  report_resumed();
  if (done_ == total_) return;
  total_ = done_;  // guided stops below its upper bound: the last report says what it considered
  report();
}

void Engine::report_phase(const char* phase, double done, double total) const {
  if (o_.on_phase) o_.on_phase({phase, done, total, elapsed_s()});
}

double Engine::elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

}  // namespace modopt::search
