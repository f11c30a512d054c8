// Guided search (docs/guided.md): the static surrogate screens; a coarse stage samples a seeded
// spread of the screened configurations (the statically infeasible too) and descends on coarse
// previews; a best-first local search on previews (the flight at a coarse control rate, which
// sees a structure that leans), seeded from the coarse stage's best, the surrogate's best and
// configurations spread over its ranking, every second step from the preview the surrogate
// underrates most, picks the start;
// then best-first local search on flights: the best completing configuration not yet expanded
// has its single and mirror-pair flips simulated, so the search descends while it can and then
// goes on from the next best configuration it knows instead of stopping at the first local
// minimum, and from then on every second expansion is of the configuration the surrogate
// underrates most; all within a hard budget of configurations.
// Every batch is a function of the rows before it, of the surrogate and of the (coarse) previews
// (deterministic), so the rows do not depend on the thread count and a resumed search replays
// exactly.
#include "guided.hpp"

#include "strategies.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <tuple>

namespace modopt::search {
namespace {

constexpr int kSampleCount = 4096;   // the surrogate screens min(2^n, this many) configurations
constexpr int kSampleBits = 12;      // 2^12 = kSampleCount: beyond, a seeded sample and a descent
constexpr double kMirrorTol = 1e-9;  // relative, on module positions
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kPreviewStep = 4;  // moves previewed at once before the centre is chosen anew
// The coarse stage (docs/guided.md, fifth part): coarse previews worth kCoarseFlightsPerThreeBudget
// (guided.hpp) flights per 3 of the budget, a coarse preview counted at kCoarseCost flights (its
// measured cost) times the fraction of the task it flew, at least kCoarseFloor of that; half on
// the sample, the rest on descents.
constexpr double kCoarseCost = 0.45;
constexpr double kCoarseFloor = 1.0 / 16;

// splitmix64: a fixed, portable stream for the sample (std:: distributions are not portable).
std::uint64_t splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Pairs (i, j) whose positions are mirror images about S's x or y axis, or about S itself:
// symmetric forms favour configurations that flip both together.
std::vector<std::pair<int, int>> mirror_pairs(const Structure& s) {
  const auto& r = s.positions();
  double scale = 0;
  for (const auto& p : r) scale = std::max(scale, p.head<2>().norm());
  const double tol = kMirrorTol * std::max(scale, 1.0);
  std::set<std::pair<int, int>> pairs;
  for (int i = 0; i < s.size(); ++i)
    for (int j = i + 1; j < s.size(); ++j) {
      const double x = r[i].x(), y = r[i].y(), u = r[j].x(), v = r[j].y();
      const bool about_x = std::abs(u - x) < tol && std::abs(v + y) < tol;
      const bool about_y = std::abs(u + x) < tol && std::abs(v - y) < tol;
      const bool about_s = std::abs(u + x) < tol && std::abs(v + y) < tol;
      if (about_x || about_y || about_s) pairs.insert({i, j});
    }
  return {pairs.begin(), pairs.end()};
}

class Guided {
 public:
  Guided(const Structure& s, Engine& engine, bool skip_singular)
      : s_(s), engine_(engine), skip_singular_(skip_singular), n_(s.size()), pairs_(mirror_pairs(s)),
        budget_(guided_budget(engine.options(), n_)) {}

  void run() {
    // The cap, or the whole space where that is smaller (a budget of 10^9 on 6 modules).
    const ConfigCount space = exhaustive_count(n_);
    const auto cap = static_cast<std::uint64_t>(budget_);
    const std::uint64_t cap_in_space = space.fits ? std::min(cap, space.exact) : cap;
    engine_.set_total(static_cast<long>(cap_in_space));
    Result& result = engine_.result();
    result.configurations_total = ConfigCount{cap_in_space};
    // run_search says why (singular_message).
    if (skip_singular_ && modules_on_one_line(s_)) return;
    const std::vector<Config> ranked = screen();
    // The start: the half-n configurations of least preview that a local search on the previews
    // finds from the best of a coarse search and from the best-ranked ones the surrogate finds
    // feasible.
    simulate(preview_search(ranked, coarse_search(ranked)));
    climb();
    // Expand the best completing configuration not yet expanded; once that has failed to improve
    // on the best (a local minimum), every second expansion is of the one the surrogate
    // underrates most instead. When there is none (nothing completed, or every completing one is
    // expanded), simulate the next n of the surrogate ranking.
    bool stuck = false;
    for (std::size_t next = 0, escapes = 0; simulated_ < budget_;) {
      const bool underrated = stuck && escapes++ % 2 == 1;
      if (const auto centre = unexpanded(underrated)) {
        const std::string before = best_;
        expand(*centre, true);
        stuck = stuck || (!underrated && best_ == before);
        continue;
      }
      std::vector<Config> batch;
      for (; next < ranked.size() && static_cast<int>(batch.size()) < n_; ++next)
        if (!rows_.count(ranked[next]) && admissible(ranked[next])) batch.push_back(ranked[next]);
      if (batch.empty()) break;
      simulate(batch);
    }
    if (best_.empty()) result.message = nothing_completed();
  }

 private:
  // Why nothing completed: the budget ran out, or the ranking did; and whether any configuration
  // could have (a static reason bounds them all, so no budget helps then).
  std::string nothing_completed() {
    const auto configurations = [](long count) {
      return std::to_string(count) + (count == 1 ? " configuration" : " configurations");
    };
    const std::string why = simulated_ >= budget_
                                ? "no configuration completed within guided's budget of " + configurations(budget_)
                                : "no configuration completed: guided considered all " + configurations(simulated_) +
                                      " it ranks, within its budget of " + std::to_string(budget_);
    if (!engine_.evaluator().static_shortfalls().empty())
      return why +
             ", and none can: the task asks more than any configuration of this form gives (the static "
             "reasons), so a larger budget would not help";
    return simulated_ >= budget_ ? why + "; guided is not exhaustive: raise its budget or use exhaustive" : why;
  }

  double surrogate(const Config& k) {
    auto it = surrogate_.find(k);
    if (it == surrogate_.end()) it = surrogate_.emplace(k, engine_.evaluator().surrogate(k)).first;
    return it->second;
  }

  // guided-rank considers full-rank configurations only, so its budget is spent on simulations.
  bool admissible(const Config& k) {
    if (!skip_singular_) return true;
    auto it = full_rank_.find(k);
    if (it == full_rank_.end())
      it = full_rank_.emplace(k, structure_rank(allocation_matrix(s_, k), engine_.options().rank_tol) == 6).first;
    return it->second;
  }

  // Lower surrogate first, ties to the lowest bit string (a Config orders as its bits do).
  void order(std::vector<Config>& ks) {
    std::vector<std::pair<std::pair<double, Config>, Config>> keyed;
    for (auto& k : ks) keyed.push_back({{surrogate(k), k}, std::move(k)});
    std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    ks.clear();
    for (auto& e : keyed) ks.push_back(std::move(e.second));
  }

  // Candidates ranked by the surrogate: all 2^n up to 2^12, else a seeded sample of as many with
  // its single-flip surrogate descent. The surrogates are computed on the engine's threads.
  std::vector<Config> screen() {
    std::vector<Config> out;
    if (n_ <= kSampleBits) {
      for (std::uint64_t i = 0; i < (std::uint64_t{1} << n_); ++i) out.push_back(config_from_index(i, n_));
    } else {
      std::set<Config> sample{Config(n_, 0), Config(n_, 1)};
      std::uint64_t state = 0x6D6F646F7074ULL;  // fixed seed: "modopt"
      while (static_cast<int>(sample.size()) < kSampleCount) {
        Config k(n_);
        for (int i = 0; i < n_; i += 64) {
          const std::uint64_t word = splitmix(state);
          for (int b = 0; b < 64 && i + b < n_; ++b) k[i + b] = (word >> b) & 1U;
        }
        sample.insert(k);
      }
      out.assign(sample.begin(), sample.end());
    }
    std::vector<double> values(out.size());
    engine_.report_phase("screening", 0, static_cast<double>(out.size()));
    engine_.parallel_for(out.size(), [&](Evaluator& ev, std::uint64_t j) { values[j] = ev.surrogate(out[j]); });
    engine_.report_phase("screening", static_cast<double>(out.size()), static_cast<double>(out.size()));
    for (std::size_t j = 0; j < out.size(); ++j) surrogate_.emplace(out[j], values[j]);
    order(out);
    if (n_ > kSampleBits) {
      for (Config k = out.front();;) {  // single-flip descent on the surrogate
        engine_.poll();
        Config best = k;
        for (int i = 0; i < n_; ++i) {
          Config c = k;
          c[i] ^= 1U;
          if (std::make_pair(surrogate(c), c) < std::make_pair(surrogate(best), best)) best = c;
        }
        if (best == k) break;
        out.push_back(k = best);
      }
      order(out);
    }
    return out;
  }

  // fn(evaluator, part) on consecutive parts of ks, each thread its share in lockstep; the values
  // in the order of ks, whatever the thread count (each part's values are those of one at a time).
  template <class T, class Fn>
  std::vector<T> on_threads(const std::vector<Config>& ks, Fn fn) {
    const std::size_t threads = engine_.local_threads();
    const std::size_t per = std::max<std::size_t>(
        1, std::min<std::size_t>(engine_.evaluator().batch_size(), (ks.size() + threads - 1) / threads));
    std::vector<T> values(ks.size());
    engine_.parallel_for((ks.size() + per - 1) / per,
                         [&](Evaluator& ev, std::uint64_t c) {
                           const auto first = ks.begin() + static_cast<std::ptrdiff_t>(c * per);
                           const std::vector<Config> part(
                               first, first + static_cast<std::ptrdiff_t>(std::min(per, ks.size() - c * per)));
                           const std::vector<T> done = fn(ev, part);
                           std::copy(done.begin(), done.end(), values.begin() + static_cast<std::ptrdiff_t>(c * per));
                         },
                         1);
    return values;
  }

  // Previews of the configurations not yet previewed.
  void compute_previews(const std::vector<Config>& ks) {
    std::vector<Config> todo;
    for (const Config& k : ks)
      if (!preview_.count(k)) todo.push_back(k);
    const std::vector<double> values =
        on_threads<double>(todo, [](Evaluator& ev, const std::vector<Config>& part) { return ev.preview_batch(part); });
    for (std::size_t j = 0; j < todo.size(); ++j) preview_.emplace(todo[j], values[j]);
  }

  // Coarse previews of the configurations not yet coarse-previewed, and their cost (counted after
  // the whole batch ran, so that it does not depend on the threads).
  void compute_coarse(const std::vector<Config>& ks) {
    std::vector<Config> todo;
    for (const Config& k : ks)
      if (!coarse_.count(k) && std::find(todo.begin(), todo.end(), k) == todo.end()) todo.push_back(k);
    using Coarse = Evaluator::CoarsePreview;
    const std::vector<Coarse> values = on_threads<Coarse>(
        todo, [](Evaluator& ev, const std::vector<Config>& part) { return ev.coarse_preview_batch(part); });
    for (std::size_t j = 0; j < todo.size(); ++j) {
      coarse_.emplace(todo[j], values[j].effort);
      coarse_spent_ += kCoarseCost * std::max(values[j].flown, kCoarseFloor);
    }
  }

  // The coarse stage (multi-fidelity): the optimum may lean, lie anywhere in the surrogate's
  // ranking, or be statically infeasible, in a basin of a few percent of the configurations that
  // previews do not lead into from outside. So coarse previews (Evaluator::coarse_preview_batch)
  // of a seeded spread of the screened configurations, the statically infeasible
  // included, until half the coarse budget is spent; then single- and mirror-pair-flip
  // best-improvement descents on coarse previews, from the least coarse preview not yet
  // descended from, until the rest is spent. Returns the ceil(n/4) of least coarse preview (ties:
  // bits); none for an evaluator without coarse previews.
  std::vector<Config> coarse_search(const std::vector<Config>& ranked) {
    if (!engine_.evaluator().has_coarse_preview()) return {};
    const double budget = kCoarseFlightsPerThreeBudget * static_cast<double>(budget_) / 3;
    std::vector<Config> spread;
    std::set<Config> seen;  // beyond 2^12 the surrogate descent may revisit a sampled configuration
    for (const Config& k : ranked)
      if (seen.insert(k).second) spread.push_back(k);
    std::uint64_t state = 0x636F61727365ULL;  // fixed seed: "coarse"
    for (std::size_t i = spread.size(); i > 1; --i) std::swap(spread[i - 1], spread[splitmix(state) % i]);
    // Shuffled before the inadmissible are dropped, so that guided-rank's spread is guided's
    // without them rather than another draw.
    spread.erase(std::remove_if(spread.begin(), spread.end(), [this](const Config& k) { return !admissible(k); }),
                 spread.end());
    for (std::size_t next = 0; next < spread.size() && coarse_spent_ < budget / 2;) {
      engine_.poll();
      engine_.report_phase("coarse previews", coarse_spent_, budget);
      const std::size_t end = std::min(spread.size(), next + static_cast<std::size_t>(n_));
      compute_coarse(
          {spread.begin() + static_cast<std::ptrdiff_t>(next), spread.begin() + static_cast<std::ptrdiff_t>(end)});
      next = end;
    }
    for (std::set<Config> descended; coarse_spent_ < budget;) {
      std::optional<std::pair<double, Config>> start;
      for (const auto& [k, value] : coarse_)
        if (value < kInf && !descended.count(k) && (!start || std::make_pair(value, k) < *start))
          start.emplace(value, k);
      if (!start) break;
      for (Config k = start->second; coarse_spent_ < budget;) {
        engine_.poll();
        engine_.report_phase("coarse previews", coarse_spent_, budget);
        descended.insert(k);
        std::vector<Config> moves = flips(k);
        moves.erase(std::remove_if(moves.begin(), moves.end(), [this](const Config& c) { return !admissible(c); }),
                    moves.end());
        compute_coarse(moves);
        Config best = k;
        for (const Config& c : moves)
          if (std::make_pair(coarse_.at(c), c) < std::make_pair(coarse_.at(best), best)) best = c;
        if (best == k || descended.count(best)) break;
        k = best;
      }
    }
    std::vector<std::pair<double, Config>> keyed;
    for (const auto& [k, value] : coarse_)
      if (value < kInf) keyed.emplace_back(value, k);
    std::sort(keyed.begin(), keyed.end());
    std::vector<Config> best;
    for (const auto& [value, k] : keyed)
      if (static_cast<int>(best.size()) < (n_ + 3) / 4) best.push_back(k);
    return best;
  }

  // Best-first local search on the previews, within 8/3 of the budget of them (16n for 6n
  // flights; a preview costs about half a flight): from the seeds, the completing preview of
  // least effort whose moves are not all used has its next 4 moves previewed, so the search
  // follows an improvement as soon as one is seen; every second step, the most underrated
  // preview's instead (next_centre). A configuration's moves are the n of its
  // single, mirror-pair and swap flips of least surrogate that the surrogate finds feasible. The
  // static surrogate ranks configurations that hold their attitude first; the previews see the
  // ones that lean. Swaps keep how many modules are turned, which sets the balance of lateral
  // force in x and y, so they move along a level that single flips can only cross. Returns the
  // half-n of least preview (ties: surrogate, bits), failed previews last.
  std::vector<Config> preview_search(const std::vector<Config>& ranked, const std::vector<Config>& coarse_best) {
    const std::size_t limit = static_cast<std::size_t>((kPreviewsPerThreeBudget * budget_ + 2) / 3);
    std::vector<Config> seeds = coarse_best;
    for (const Config& k : preview_seeds(ranked))
      if (std::find(seeds.begin(), seeds.end(), k) == seeds.end()) seeds.push_back(k);
    seeds.resize(std::min(seeds.size(), limit));
    compute_previews(seeds);
    std::map<Config, Moves> moves;  // of every configuration chosen as a centre
    bool underrated = false;        // every second step's centre is the most underrated preview
    for (std::set<Config> spent; preview_.size() < limit; underrated = !underrated) {
      const auto centre = next_centre(spent, underrated);
      if (!centre) break;
      auto it = moves.find(*centre);
      if (it == moves.end()) it = moves.emplace(*centre, Moves{preview_moves(*centre)}).first;
      Moves& m = it->second;
      std::vector<Config> step;
      for (; m.next < m.ordered.size() && m.used < n_ && static_cast<int>(step.size()) < kPreviewStep &&
             preview_.size() + step.size() < limit;
           ++m.next) {
        const Config& c = m.ordered[m.next];
        if (!preview_.count(c) && surrogate(c) < kInf && admissible(c) &&
            std::find(step.begin(), step.end(), c) == step.end())
          step.push_back(c), ++m.used;
      }
      if (m.next >= m.ordered.size() || m.used >= n_) spent.insert(*centre);
      engine_.report_phase("previews", static_cast<double>(preview_.size()), static_cast<double>(limit));
      compute_previews(step);
    }
    std::vector<std::pair<std::tuple<double, double, Config>, Config>> keyed;
    for (const auto& [k, value] : preview_) keyed.push_back({{value, surrogate(k), k}, k});
    std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Config> start;
    for (const auto& [key, k] : keyed)
      if (static_cast<int>(start.size()) < (n_ + 1) / 2) start.push_back(k);
    return start;
  }

  // A centre's candidate moves, in surrogate order: single and mirror-pair flips, then swaps.
  struct Moves {
    std::vector<Config> ordered;
    std::size_t next = 0;  // the first not yet looked at
    int used = 0;          // how many were previewed from this centre
  };
  std::vector<Config> preview_moves(const Config& centre) {
    std::vector<Config> candidates = flips(centre);
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j)
        if (centre[i] == 1 && centre[j] == 0) {
          Config c = centre;
          c[i] = 0, c[j] = 1;
          candidates.push_back(c);
        }
    order(candidates);
    return candidates;
  }

  // The preview search's n seeds among the configurations the surrogate finds feasible (F of
  // them, in surrogate order): the best half-n, then the ranks F^(i/(n-1)) - 1 (i = 0 .. n-1),
  // dense at the top and reaching the worst, that are not among them. The surrogate's best hold
  // their attitude, and an optimum that leans may lie anywhere in its ranking.
  std::vector<Config> preview_seeds(const std::vector<Config>& ranked) {
    std::vector<Config> feasible;
    std::set<Config> seen;  // beyond 2^12 the surrogate descent may revisit a sampled configuration
    for (const Config& k : ranked)
      if (surrogate(k) < kInf && admissible(k) && seen.insert(k).second) feasible.push_back(k);
    const std::size_t best = std::min(feasible.size(), static_cast<std::size_t>((n_ + 1) / 2));
    std::vector<Config> seeds(feasible.begin(), feasible.begin() + static_cast<std::ptrdiff_t>(best));
    const double f = static_cast<double>(feasible.size());
    for (int i = 0; i < n_ && !feasible.empty() && static_cast<int>(seeds.size()) < n_; ++i) {
      const double rank = std::round(std::pow(f, n_ > 1 ? static_cast<double>(i) / (n_ - 1) : 0.0)) - 1;
      const auto r = static_cast<std::size_t>(rank);
      if (r >= best && std::find(seeds.begin(), seeds.end(), feasible[r]) == seeds.end()) seeds.push_back(feasible[r]);
    }
    return seeds;
  }

  // The completing preview not in `spent` of least preview (ties: bits), or with underrated, the
  // one that is the smallest fraction of its surrogate (ties: preview, bits, so on a wrench set,
  // where every ratio is 1, the same; one the surrogate finds infeasible comes first). The optima
  // that lean are previews far below their surrogate, and configurations that lean cluster around
  // them (docs/guided.md, sixth part).
  std::optional<Config> next_centre(const std::set<Config>& spent, bool underrated) {
    std::optional<std::tuple<double, double, Config>> pick;
    for (const auto& [k, value] : preview_)
      if (value < kInf && !spent.count(k)) {
        const auto key = std::make_tuple(underrated ? value / surrogate(k) : 0.0, value, k);
        if (!pick || key < *pick) pick.emplace(key);
      }
    if (!pick) return std::nullopt;
    return std::get<2>(*pick);
  }

  // k's single flips, then its mirror-pair flips.
  std::vector<Config> flips(const Config& k) const {
    std::vector<Config> moves;
    for (int i = 0; i < n_; ++i) {
      Config c = k;
      c[i] ^= 1U;
      moves.push_back(c);
    }
    for (const auto& [i, j] : pairs_) {
      Config c = k;
      c[i] ^= 1U, c[j] ^= 1U;
      moves.push_back(c);
    }
    return moves;
  }

  // Simulates the configurations not yet seen, in the given order, while the budget lasts (each
  // thread its share in lockstep: the rows of one at a time); returns how many.
  int simulate(const std::vector<Config>& ks) {
    std::vector<Config> batch;
    std::set<Config> queued;
    for (const Config& k : ks) {
      if (simulated_ + static_cast<long>(batch.size()) >= budget_) break;
      if (rows_.count(k) || !queued.insert(k).second || !admissible(k)) continue;
      batch.push_back(k);
    }
    if (batch.empty()) return 0;
    const std::vector<Row> rows = engine_.run(batch, skip_singular_, true);
    for (std::size_t j = 0; j < rows.size(); ++j) {
      const Row& row = rows[j];
      ++simulated_;
      rows_[batch[j]] = row;
      if (row.run.completed()) completed_.insert({row.run.effort_n_s, batch[j]});
      if (row.run.completed() && better(row.run.effort_n_s, row.bits, best_effort_.value_or(kInf), best_))
        best_effort_ = row.run.effort_n_s, best_ = row.bits;
      // Without a completing run, the one that flew longest leads (ties: surrogate, bits).
      if (best_.empty() && furthest(row, batch[j])) furthest_ = batch[j];
    }
    return static_cast<int>(batch.size());
  }

  bool furthest(const Row& row, const Config& k) {
    if (furthest_.empty()) return true;
    const Row& lead = rows_.at(furthest_);
    if (row.run.time_reached_s != lead.run.time_reached_s) return row.run.time_reached_s > lead.run.time_reached_s;
    return std::make_pair(surrogate(k), k) < std::make_pair(surrogate(furthest_), furthest_);
  }

  // Simulates the single and mirror-pair flips of k not yet seen, in surrogate order; with
  // feasible_only, only those the surrogate finds feasible (one completing run is known then,
  // and a statically infeasible neighbour all but never flies).
  void expand(const Config& k, bool feasible_only) {
    expanded_.insert(k);
    std::vector<Config> moves = flips(k);
    order(moves);
    if (feasible_only)
      moves.erase(std::find_if(moves.begin(), moves.end(), [this](const Config& c) { return !(surrogate(c) < kInf); }),
                  moves.end());
    simulate(moves);
  }

  // A completing configuration not yet expanded: the one of least effort (ties: bits), or with
  // underrated, the one whose effort is the smallest fraction of its surrogate (ties: effort,
  // bits). Where the closed loop beats the static surrogate most, the surrogate's ranking is
  // least to be trusted (on demanding tasks the optimum often leans into the acceleration, which
  // the surrogate, at zero attitude error, cannot see), so half the escapes look there.
  std::optional<Config> unexpanded(bool underrated) {
    std::optional<std::pair<double, Config>> pick;
    for (const auto& [effort, k] : completed_) {
      if (expanded_.count(k)) continue;
      if (!underrated) return k;
      const double ratio = effort / surrogate(k);
      if (!pick || ratio < pick->first) pick.emplace(ratio, k);
    }
    if (!pick) return std::nullopt;
    return pick->second;
  }

  // While nothing completes: expand the run that flew longest while that changes it, so the
  // search climbs out of an infeasible plateau.
  void climb() {
    while (best_.empty() && !furthest_.empty() && simulated_ < budget_ && !expanded_.count(furthest_)) {
      const Config lead = furthest_;
      expand(lead, false);
      if (furthest_ == lead) return;
    }
  }

  const Structure& s_;
  Engine& engine_;
  const bool skip_singular_;
  const int n_;
  const std::vector<std::pair<int, int>> pairs_;
  const long budget_;
  long simulated_ = 0;  // configurations considered, resumed ones included
  // Keyed by configuration; a Config orders as its bit string does, so every tie breaks as before.
  std::map<Config, double> surrogate_;
  std::map<Config, double> preview_;  // Evaluator::preview, +inf where it does not complete
  std::map<Config, double> coarse_;   // Evaluator::coarse_preview_batch's effort, +inf likewise
  double coarse_spent_ = 0;           // the coarse previews' cost, in flights
  std::map<Config, bool> full_rank_;
  std::map<Config, Row> rows_;
  std::set<std::pair<double, Config>> completed_;  // (effort, configuration) of every completing row
  std::set<Config> expanded_;
  std::string best_;
  std::optional<double> best_effort_;  // none until a configuration completed
  Config furthest_;
};

}  // namespace

void guided_search(const Structure& s, Engine& engine, bool skip_singular) { Guided(s, engine, skip_singular).run(); }

}  // namespace modopt::search
