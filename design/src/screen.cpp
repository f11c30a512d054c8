#include "screen.hpp"

#include "modopt/experiment/run.hpp"
#include "modopt/rank.hpp"
#include "modopt/search/evaluate_row.hpp"
#include "modopt/threads.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

namespace modopt::design {

double Screening::score() const {
  if (!probe) return surrogate;
  return probe->run.completed() ? probe->run.effort_n_s : std::numeric_limits<double>::infinity();
}

Structure candidate_structure(const experiment::Experiment& task, const Payload& payload, const Form& form) {
  return Structure(form, task.module, payload);
}

int probe_count(int n) { return (n + 1) / 2; }

int preview_count(int n) { return 2 * n; }

Screening screen_form(const experiment::Experiment& task, const Payload& payload, const Form& form, bool full_rank) {
  const experiment::PreparedSearch p = experiment::prepare_search(task, candidate_structure(task, payload, form));
  const int n = form.size();
  std::vector<std::pair<double, std::uint64_t>> ranked;  // (surrogate, index) of the feasible configurations
  for (std::uint64_t index = 0; index < (std::uint64_t{1} << n); ++index) {
    const Config k = config_from_index(index, n);
    if (full_rank && structure_rank(allocation_matrix(*p.structure, k), task.search.rank_tol) < 6) continue;
    const double cost = p.evaluator->surrogate(k);
    if (std::isfinite(cost)) ranked.emplace_back(cost, index);
  }
  Screening s;
  s.surrogate = std::numeric_limits<double>::infinity();
  if (ranked.empty()) return s;
  const std::size_t previewed = std::min(ranked.size(), static_cast<std::size_t>(preview_count(n)));
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<long>(previewed), ranked.end());  // ties: index
  s.surrogate = ranked.front().first;
  if (!task.wrenches.empty()) return s;
  // (preview, surrogate rank) of the surrogate's best: the flights go to the least previews.
  std::vector<Config> candidates;
  for (std::size_t i = 0; i < previewed; ++i) candidates.push_back(config_from_index(ranked[i].second, n));
  const std::vector<double> previews = p.evaluator->preview_batch(candidates);  // in lockstep
  std::vector<std::pair<double, std::size_t>> by_preview;
  for (std::size_t i = 0; i < previewed; ++i) by_preview.emplace_back(previews[i], i);
  const std::size_t m = std::min(previewed, static_cast<std::size_t>(probe_count(n)));
  std::partial_sort(by_preview.begin(), by_preview.begin() + static_cast<long>(m), by_preview.end());
  std::vector<Config> ks;
  for (std::size_t i = 0; i < m; ++i) ks.push_back(config_from_index(ranked[by_preview[i].second].second, n));
  std::vector<search::Evaluation> evals;
  const std::vector<search::Row> rows =
      search::evaluate_rows(*p.structure, *p.evaluator, ks, /*skip_singular=*/false,
                            std::numeric_limits<double>::infinity(), task.search.rank_tol, evals);
  s.probes = static_cast<long>(rows.size());
  for (const search::Row& r : rows) s.probed.push_back(r.bits);
  s.probe = rows.front();  // the best that completed, in preview order on ties; else the first
  for (const search::Row& r : rows)
    if (r.run.completed() && (!s.probe->run.completed() || r.run.effort_n_s < s.probe->run.effort_n_s)) s.probe = r;
  return s;
}

std::vector<Screening> screen_forms(const experiment::Experiment& task, const Payload& payload,
                                    const std::vector<Form>& forms, bool full_rank, int threads,
                                    const std::function<void()>& poll) {
  std::vector<Screening> screenings(forms.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&](bool caller) {
    try {
      for (std::size_t i; !stop && (i = next++) < forms.size();) {
        screenings[i] = screen_form(task, payload, forms[i], full_rank);
        if (caller && poll) poll();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> helpers;
  try {
    for (int t = 1; t < threads; ++t) helpers.push_back(start_thread([&work] { work(false); }));
  } catch (...) {  // ThreadStartError (a memory limit): the helpers already started stop at their next form
    stop = true;
    for (auto& h : helpers) h.join();
    throw;
  }
  work(true);
  for (auto& h : helpers) h.join();
  if (failure) std::rethrow_exception(failure);
  return screenings;
}

}  // namespace modopt::design
