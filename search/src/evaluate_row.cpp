// A configuration's row as any worker computes it (evaluate_row.hpp): its rank, then its run.
#include "modopt/search/evaluate_row.hpp"

#include "modopt/rank.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <utility>

namespace modopt::search {
namespace {

using Clock = std::chrono::steady_clock;

// The row's configuration and rank; true when its run is skipped (then the row is complete).
bool rank_row(const Structure& s, const Config& k, bool skip_singular, double rank_tol, Row& row) {
  row.bits = modopt::to_string(k);
  row.rank = structure_rank(allocation_matrix(s, k), rank_tol);
  if (!skip_singular || row.rank >= 6) return false;
  row.run.outcome = Outcome::pruned_singular;
  row.run.reason = "rank " + std::to_string(row.rank) + " < 6";
  return true;
}

// A run stopped by its bound keeps no margins: how far it flew depends on the bound it ran with.
void take_run(const Evaluation& eval, Row& row) {
  row.run = eval;  // the summary part of the evaluation (its curve stays behind)
  if (!row.run.completed()) row.run.effort_n_s = std::numeric_limits<double>::quiet_NaN();
  if (row.run.outcome == Outcome::stopped_at_bound) row.run.clear_margins();
}

}  // namespace

Row evaluate_row(const Structure& s, Evaluator& ev, const Config& k, bool skip_singular, double bound, double rank_tol,
                 Evaluation& eval) {
  const auto t0 = Clock::now();
  Row row;
  if (!rank_row(s, k, skip_singular, rank_tol, row)) {
    eval = ev.evaluate(k, bound);
    take_run(eval, row);
  }
  row.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return row;
}

std::vector<Row> evaluate_rows(const Structure& s, Evaluator& ev, const std::vector<Config>& ks, bool skip_singular,
                               double bound, double rank_tol, std::vector<Evaluation>& evals) {
  const auto t0 = Clock::now();
  std::vector<Row> rows(ks.size());
  evals.assign(ks.size(), Evaluation());
  std::vector<Config> runs;
  std::vector<std::size_t> run_of;  // row index of each run
  for (std::size_t i = 0; i < ks.size(); ++i)
    if (!rank_row(s, ks[i], skip_singular, rank_tol, rows[i])) runs.push_back(ks[i]), run_of.push_back(i);
  if (!runs.empty()) {
    std::vector<Evaluation> done = ev.evaluate_batch(runs, bound);
    for (std::size_t r = 0; r < runs.size(); ++r) {
      take_run(done[r], rows[run_of[r]]);
      evals[run_of[r]] = std::move(done[r]);
    }
  }
  const double share = std::chrono::duration<double>(Clock::now() - t0).count() / static_cast<double>(ks.size());
  for (Row& row : rows) row.wall_time_s = share;
  return rows;
}

void evaluate_row_stream(const Structure& s, Evaluator& ev, bool skip_singular, double rank_tol,
                         const Evaluator::TakeItem& take, const RowDone& done) {
  auto last = Clock::now();
  auto since_last = [&] {
    const auto now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    return seconds;
  };
  std::vector<std::pair<std::uint64_t, Row>> running;  // ranked, in the evaluator
  ev.evaluate_stream(
      [&](Config& k, double& bound, std::uint64_t& id) {
        for (;;) {  // a skipped configuration's row is complete: the evaluator gets the next one
          if (!take(k, bound, id)) return false;
          Row row;
          if (!rank_row(s, k, skip_singular, rank_tol, row)) {
            running.emplace_back(id, std::move(row));
            return true;
          }
          row.wall_time_s = since_last();
          done(id, std::move(row), Evaluation());
        }
      },
      [&](std::uint64_t id, Evaluation&& eval) {
        const auto it = std::find_if(running.begin(), running.end(), [&](const auto& r) { return r.first == id; });
        Row row = std::move(it->second);
        running.erase(it);
        take_run(eval, row);
        row.wall_time_s = since_last();
        done(id, std::move(row), std::move(eval));
      });
}

}  // namespace modopt::search
