// Method vocabulary and run_search: the strategies of paper Sec. IV on the shared Engine.
#include "modopt/search/search.hpp"

#include "engine.hpp"
#include "guided.hpp"
#include "strategies.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace modopt::search {
namespace {

constexpr long kBudgetPerModule = 6;  // guided's default budget: 6n configurations

}  // namespace

const char* to_string(Method m) {
  switch (m) {
    case Method::exhaustive: return "exhaustive";
    case Method::exhaustive_rank: return "exhaustive-rank";
    case Method::exhaustive_bound: return "exhaustive-bound";
    case Method::subgroup: return "subgroup";
    case Method::subgroup_rank: return "subgroup-rank";
    case Method::guided: return "guided";
    case Method::guided_rank: return "guided-rank";
  }
  return "?";
}

std::vector<Method> all_methods() {
  return {Method::exhaustive,    Method::exhaustive_rank, Method::exhaustive_bound, Method::subgroup,
          Method::subgroup_rank, Method::guided,          Method::guided_rank};
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (Method m : all_methods()) names.push_back(to_string(m));
  return names;
}

Method parse_method(const std::string& name) {
  for (Method m : all_methods())
    if (name == to_string(m)) return m;
  throw std::invalid_argument("unknown search method '" + name + "' (known: " + join_names(method_names()) + ")");
}

const char* configurations_total_meaning(Method m) {
  switch (m) {
    case Method::subgroup:
    case Method::subgroup_rank: return "sum of 2^|G| over the subgroups (Alg. 3)";
    case Method::guided:
    case Method::guided_rank: return "the budget, or 2^n where that is smaller: configurations considered at most";
    case Method::exhaustive:
    case Method::exhaustive_rank:
    case Method::exhaustive_bound: return "2^n: every configuration (Alg. 1)";
  }
  return "";
}

bool is_exact(Method m) { return m == Method::exhaustive || m == Method::exhaustive_bound; }

bool is_exhaustive(Method m) {
  return m == Method::exhaustive || m == Method::exhaustive_rank || m == Method::exhaustive_bound;
}

bool is_guided(Method m) { return m == Method::guided || m == Method::guided_rank; }

bool prunes_singular(Method m) {
  return m == Method::exhaustive_rank || m == Method::subgroup_rank || m == Method::guided_rank;
}

void Options::validate() const {
  check_ranges(*this);
  if (budget != 0 && !is_guided(method))
    throw std::invalid_argument(std::string("budget applies to guided and guided-rank, not ") + to_string(method));
}

long guided_budget(const Options& o, int n) { return o.budget != 0 ? o.budget : kBudgetPerModule * n; }

double guided_flights_per_configuration() {
  return 1 + (kCoarseFlightsPerThreeBudget + kPreviewsPerThreeBudget * kPreviewCost) / 3;
}

std::string Options::describe() const {
  std::string text = std::string(to_string(method)) + " rank_tol=" + full_precision(rank_tol);
  if (is_guided(method)) text += " rules=" + std::to_string(kGuidedRules);
  // A given budget changes which rows exist; the default is left out, so older stamps still match.
  return budget != 0 ? text + " budget=" + std::to_string(budget) : text;
}

constexpr int kMaxExhaustiveModules = 40;  // 2^40 ≈ 1.1e12 configurations
constexpr int kMaxBoundModules = 28;       // its order holds 16 bytes per configuration: 4 GiB at 28

void check_search_size(Method method, int n) {
  if (!is_exhaustive(method)) return;
  const bool bounded = method == Method::exhaustive_bound;
  const int limit = bounded ? kMaxBoundModules : kMaxExhaustiveModules;
  if (n <= limit) return;
  throw std::invalid_argument(
      "exhaustive search over " + std::to_string(n) + " modules (2^" + std::to_string(n) +
      " configurations) is refused (limit " + std::to_string(limit) + " modules" +
      (bounded ? ": exhaustive-bound sorts all 2^n surrogate keys, 16 bytes each" : "") + "); use " +
      (bounded && n <= kMaxExhaustiveModules ? "exhaustive, subgroup or guided" : "subgroup or guided"));
}

Result run_search(const Structure& s, const Evaluator& prototype, const Options& o) {
  o.validate();
  check_search_size(o.method, s.size());
  const auto start = std::chrono::steady_clock::now();
  Engine engine(s, prototype, o);
  const bool skip_singular = prunes_singular(o.method);
  switch (o.method) {
    case Method::subgroup:
    case Method::subgroup_rank: subgroup_search(s, engine, skip_singular); break;
    case Method::guided:
    case Method::guided_rank: guided_search(s, engine, skip_singular); break;
    case Method::exhaustive:
    case Method::exhaustive_rank:
    case Method::exhaustive_bound:
      exhaustive_search(s, engine, skip_singular, o.method == Method::exhaustive_bound);
      break;
  }
  engine.finish();
  Result r = engine.result();
  r.method = o.method;
  if (r.best_config.empty()) r.static_reasons = prototype.static_shortfalls();
  if (r.best_config.empty() && skip_singular && r.pruned_singular == r.configurations_considered)
    r.message = singular_message(s, o.method);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace modopt::search
