#include "screen.hpp"

#include "modopt/experiment/run.hpp"
#include "modopt/rank.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

namespace modopt::design {
namespace {

double form_score(const experiment::Experiment& task, const Form& form, bool full_rank) {
  const experiment::PreparedSearch p = experiment::prepare_search(task, Structure(form, task.module));
  const int n = form.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::uint64_t index = 0; index < (std::uint64_t{1} << n); ++index) {
    const Config k = config_from_index(index, n);
    if (full_rank && structure_rank(allocation_matrix(*p.structure, k), task.search.rank_tol) < 6) continue;
    best = std::min(best, p.evaluator->surrogate(k));
  }
  return best;
}

}  // namespace

std::vector<double> screen_forms(const experiment::Experiment& task, const std::vector<Form>& forms, bool full_rank,
                                 int threads, const std::function<void()>& poll) {
  std::vector<double> scores(forms.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&](bool caller) {
    try {
      for (std::size_t i; !stop && (i = next++) < forms.size();) {
        scores[i] = form_score(task, forms[i], full_rank);
        if (caller && poll) poll();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(work, false);
  work(true);
  for (auto& h : helpers) h.join();
  if (failure) std::rethrow_exception(failure);
  return scores;
}

}  // namespace modopt::design
