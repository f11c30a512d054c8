// bench_allocation: time per QP solve of eq. (6) for every allocation backend against n, on a
// slowly varying wrench sequence that keeps bounds active in a good share of the steps, with
// the unconstrained minimum-norm solve x = Aᵀ(AAᵀ)⁻¹w as the floor (AAᵀ factored once per
// configuration, as the allocators factor in set_matrix). Each form's sequence comes from its
// own generator, seeded from the suite's seed and the form's name, so a form's rows do not depend
// on the other forms of the suite.
// One row per (instance, backend, dock limit, repeat); max_diff_vs_ipopt is max |F − F_ipopt|∞ /
// fz_max over the steps both solved (empty when none was), against Ipopt with the same limits
// (for ipopt-cone it measures how far the cone's answer is from the box's); `failed` counts the
// solves that ended neither completed nor infeasible. Dock-aware allocation (the
// "dock_instances"): the limit is "dock_limit_fraction" of the largest dock utilisation that the
// box allocation reaches along the sequence, with the structure spinning slowly (the centripetal
// part); dock_bound_share is the share of steps whose box allocation exceeds it, where the dual
// active set runs. Ipopt with dock limits solves the first "dock_ipopt_steps" only (it is slow).
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/allocation/allocator.hpp"
#include "modopt/allocation/dock_constraints.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>

namespace {

using namespace modopt;
using Clock = std::chrono::steady_clock;

// Module forces x(t) that sweep inside the box (2 % margin, so every W = A x is reachable):
// modules on one side of a slowly turning line through S push towards their limits, the others
// work lightly, so the minimum-norm distribution of the resulting moments often hits the bounds.
std::vector<Vector6> wrench_sequence(const Structure& s, const Matrix6X& a, int steps, double rate_hz,
                                     std::mt19937& rng) {
  const allocation::ForceLimits lim = allocation::ForceLimits::from(s.params());
  std::uniform_real_distribution<double> w(0.3, 1.2), phase(0, 2 * M_PI);
  const double w1 = w(rng), w2 = w(rng), w3 = w(rng), p1 = phase(rng), p2 = phase(rng);
  double reach = 0;
  for (const auto& r : s.positions()) reach = std::max(reach, r.head<2>().norm());
  reach = std::max(reach, s.spacing_m());
  std::vector<Vector6> out;
  Eigen::VectorXd x(a.cols());
  for (int j = 0; j < steps; ++j) {
    const double t = j / rate_hz, push = 0.6 + 0.38 * std::sin(w3 * t);
    const double tz = w1 * t + p1, ty = w2 * t + p2;
    for (int i = 0; i < s.size(); ++i) {
      const Eigen::Vector3d& r = s.positions()[i];
      const double side_z = std::tanh(4 * (std::cos(tz) * r.x() + std::sin(tz) * r.y()) / reach);
      const double side_y = std::tanh(4 * (std::cos(ty) * r.x() + std::sin(ty) * r.y()) / reach);
      x[2 * i] = 0.98 * lim.fy_max * push * side_y;
      x[2 * i + 1] = 0.98 * lim.fz_max * (0.1 + (push - 0.1) * 0.5 * (1 + side_z));
    }
    out.push_back(a * x);
  }
  return out;
}

// The generator of one form's wrench sequence: the suite's seed and an FNV-1a digest of the form's
// name as the suite writes it.
std::mt19937 stream_of(unsigned seed, const std::string& form) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : form) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  std::seed_seq seq{seed, static_cast<unsigned>(h), static_cast<unsigned>(h >> 32)};
  return std::mt19937(seq);
}

// The floor of a solve: x = Aᵀ(AAᵀ)⁻¹w, AAᵀ factored once for the configuration.
class MinNorm {
 public:
  explicit MinNorm(const Matrix6X& a) : a_(a), gram_(a * a.transpose()) {}
  void solve(const Vector6& w, Eigen::VectorXd& x) const { x.noalias() = a_.transpose() * gram_.solve(w); }

 private:
  const Matrix6X& a_;
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> gram_;
};

bool bound_active(const Eigen::VectorXd& f, const allocation::ForceLimits& lim) {
  const double eps = 1e-9 * lim.fz_max;
  for (int i = 0; i < f.size(); i += 2)
    if (std::abs(f[i]) > lim.fy_max - eps || f[i + 1] < lim.fz_min + eps || f[i + 1] > lim.fz_max - eps) return true;
  return false;
}

struct Pass {
  std::vector<double> times_us;
  std::vector<Eigen::VectorXd> forces;   // empty vector where not solved
  std::vector<double> peak_utilisation;  // with dock limits, per step (0 where not solved)
  long infeasible = 0, failed = 0, iterations = 0;
};

// A slow spin: ω(t) in S, rad/s.
Eigen::Vector3d spin_at(int step, double rate_hz) {
  const double t = step / rate_hz;
  return {0.2 * std::sin(0.7 * t), 0.2 * std::cos(0.5 * t), 0.6 * std::sin(0.3 * t + 1)};
}

Pass run_backend(const std::string& backend, const Structure& s, const Matrix6X& a, const std::vector<Vector6>& ws,
                 double rate_hz, const allocation::Options& options = {}) {
  Pass p;
  p.times_us.reserve(ws.size());
  if (backend == "min-norm") {
    Eigen::VectorXd x(a.cols());
    const MinNorm floor(a);
    for (const auto& w : ws) {
      const auto t0 = Clock::now();
      floor.solve(w, x);
      p.times_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      p.forces.push_back(x);
    }
    return p;
  }
  auto alloc = allocation::make_allocator(allocation::parse_backend(backend), allocation::ForceLimits::from(s.params()),
                                          options, {&s, s.params().dock});
  alloc->set_matrix(a);
  allocation::Result r;
  for (std::size_t j = 0; j < ws.size(); ++j) {
    const Vector6& w = ws[j];
    alloc->set_angular_velocity(spin_at(static_cast<int>(j), rate_hz));
    const auto t0 = Clock::now();
    alloc->solve(w, r);
    p.times_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    p.iterations += r.iterations;
    p.infeasible += r.status == Outcome::infeasible;
    p.failed += r.status != Outcome::infeasible && r.status != Outcome::completed;
    p.forces.push_back(r.status == Outcome::completed ? r.forces : Eigen::VectorXd());
    p.peak_utilisation.push_back(r.status == Outcome::completed ? r.dock_utilisation : 0.0);
  }
  return p;
}

// NaN when no step was solved by both.
double max_diff(const Pass& p, const Pass& ref, double scale) {
  double d = NAN;
  for (std::size_t j = 0; j < std::min(p.forces.size(), ref.forces.size()); ++j)
    if (p.forces[j].size() && ref.forces[j].size())
      d = std::fmax(d, (p.forces[j] - ref.forces[j]).lpNorm<Eigen::Infinity>() / scale);
  return d;
}

// The largest dock utilisation of the box allocation at each step, through the same exact model.
std::vector<double> box_utilisation(const Structure& s, const Matrix6X& a, const Pass& box, double rate_hz) {
  allocation::Options huge;
  huge.dock_utilisation_max = 1e300;  // never active: only measures
  allocation::DockConstraints docks(s, s.params().dock, *huge.dock_utilisation_max);
  docks.set_matrix(a);
  std::vector<double> out;
  for (std::size_t j = 0; j < box.forces.size(); ++j)
    out.push_back(box.forces[j].size() ? docks.peak_utilisation(box.forces[j], spin_at(static_cast<int>(j), rate_hz))
                                       : 0.0);
  return out;
}

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const auto instances = suite.strings("instances");
  const auto dock_instances = suite.strings("dock_instances");
  auto backends = suite.strings("backends");
  const auto dock_backends = suite.strings("dock_backends");
  backends.push_back("min-norm");
  const int steps = suite.count("steps"), repeats = suite.count("repeats"),
            ipopt_steps = suite.count("dock_ipopt_steps");
  const double rate_hz = suite.number("rate_hz"), fraction = suite.number("dock_limit_fraction");
  if (!(rate_hz > 0)) throw std::invalid_argument(suite.path + ": rate_hz must be positive");
  if (!(fraction > 0)) throw std::invalid_argument(suite.path + ": dock_limit_fraction must be positive");
  const unsigned seed = static_cast<unsigned>(suite.count("seed"));
  study::CsvWriter csv(ctx.out, suite,
                       {"instance", "n", "config", "backend", "dock_limit", "repeat", "solves", "active_share",
                        "dock_bound_share", "infeasible", "failed", "median_us", "p99_us", "mean_us", "mean_iterations",
                        "max_diff_vs_ipopt", "max_dock_utilisation"});
  long done = 0;
  const long total =
      static_cast<long>(instances.size() * backends.size() + dock_instances.size() * dock_backends.size()) * repeats;
  const auto report = [&](const std::string& name, const Structure& s, const Config& k, const std::string& backend,
                          const std::string& limit, int rep, const Pass& p, double active, double dock_bound,
                          const Pass& ipopt, double scale) {
    const double mean = std::accumulate(p.times_us.begin(), p.times_us.end(), 0.0) / p.times_us.size();
    const double peak =
        p.peak_utilisation.empty() ? 0.0 : *std::max_element(p.peak_utilisation.begin(), p.peak_utilisation.end());
    csv.row({name, study::cell(s.size()), to_string(k), backend, limit, study::cell(rep),
             study::cell(static_cast<int>(p.times_us.size())), study::cell(active),
             limit.empty() ? "" : study::cell(dock_bound), study::cell(p.infeasible), study::cell(p.failed),
             study::cell(study::quantile(p.times_us, 0.5)), study::cell(study::quantile(p.times_us, 0.99)),
             study::cell(mean), backend == "min-norm" ? "" : study::cell(double(p.iterations) / p.times_us.size()),
             study::measured(max_diff(p, ipopt, scale)), limit.empty() ? "" : study::cell(peak)});
    ctx.progress(++done, total,
                 name + " n=" + std::to_string(s.size()) + " " + backend + (limit.empty() ? "" : " docks") +
                     " median " + study::cell(study::quantile(p.times_us, 0.5)) + " us");
  };
  // One instance: its structure at the reference configuration and its wrench sequence.
  struct Instance {
    Structure s;
    Config k;
    Matrix6X a;
    std::vector<Vector6> ws;
    allocation::ForceLimits lim;
  };
  const auto instance = [&](const std::string& name) {
    Structure s = study::structure_from(suite, name);
    Config k = study::reference_config(s);
    Matrix6X a = allocation_matrix(s, k);
    std::mt19937 rng = stream_of(seed, name);
    std::vector<Vector6> ws = wrench_sequence(s, a, steps, rate_hz, rng);
    const auto lim = allocation::ForceLimits::from(s.params());
    return Instance{std::move(s), std::move(k), std::move(a), std::move(ws), lim};
  };
  for (const auto& name : instances) {
    const Instance in = instance(name);
    const auto& [s, k, a, ws, lim] = in;
    const Pass ipopt = run_backend("ipopt", s, a, ws, rate_hz);
    long active = 0;
    for (const auto& f : ipopt.forces) active += f.size() && bound_active(f, lim);
    for (const auto& backend : backends)
      for (int rep = 0; rep < repeats; ++rep)
        report(name, s, k, backend, "", rep,
               backend == "ipopt" && rep == 0 ? ipopt : run_backend(backend, s, a, ws, rate_hz), double(active) / steps,
               0, ipopt, lim.fz_max);
  }
  for (const auto& name : dock_instances) {
    const Instance in = instance(name);
    const auto& [s, k, a, ws, lim] = in;
    const Pass box = run_backend("active-set", s, a, ws, rate_hz);
    const std::vector<double> free_peaks = box_utilisation(s, a, box, rate_hz);
    allocation::Options options;
    options.dock_utilisation_max = fraction * *std::max_element(free_peaks.begin(), free_peaks.end());
    long bound = 0, active = 0;
    for (std::size_t j = 0; j < ws.size(); ++j)
      bound += free_peaks[j] > *options.dock_utilisation_max,
          active += box.forces[j].size() && bound_active(box.forces[j], lim);
    const std::vector<Vector6> first(ws.begin(), ws.begin() + std::min<std::size_t>(ws.size(), ipopt_steps));
    const Pass ipopt = run_backend("ipopt", s, a, first, rate_hz, options);
    for (const auto& backend : dock_backends)
      for (int rep = 0; rep < repeats; ++rep)
        report(name, s, k, backend, study::cell(*options.dock_utilisation_max), rep,
               backend == "ipopt" && rep == 0
                   ? ipopt
                   : run_backend(backend, s, a, backend == "ipopt" ? first : ws, rate_hz, options),
               double(active) / steps, double(bound) / steps, ipopt, lim.fz_max);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const study::StudySpec spec{"bench_allocation",
                              "Time per allocation solve (eq. 6) by backend and n; writes long-format CSV.",
                              {"backends", "dock_backends", "dock_instances", "dock_ipopt_steps", "dock_limit_fraction",
                               "instances", "rate_hz", "repeats", "seed", "steps"},
                              {}};
  return study::run_study(argc, argv, spec, run);
}
