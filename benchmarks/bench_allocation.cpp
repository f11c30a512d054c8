// bench_allocation: time per QP solve of eq. (6) for every allocation backend against n, on a
// slowly varying wrench sequence that keeps bounds active in a good share of the steps, with
// the unconstrained minimum-norm solve x = Aᵀ(AAᵀ)⁻¹w as the floor.
// One row per (instance, backend, repeat); max_diff_vs_ipopt is max |F − F_ipopt|∞ / fz_max
// over the steps both solved (for ipopt-cone it measures how far the cone's answer is from the box's).
#include "study/app.hpp"
#include "study/csv.hpp"
#include "study/instances.hpp"

#include "modopt/allocation/allocator.hpp"

#include <chrono>
#include <cmath>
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

bool bound_active(const Eigen::VectorXd& f, const allocation::ForceLimits& lim) {
  const double eps = 1e-9 * lim.fz_max;
  for (int i = 0; i < f.size(); i += 2)
    if (std::abs(f[i]) > lim.fy_max - eps || f[i + 1] < lim.fz_min + eps || f[i + 1] > lim.fz_max - eps) return true;
  return false;
}

struct Pass {
  std::vector<double> times_us;
  std::vector<Eigen::VectorXd> forces;  // empty vector where not solved
  long infeasible = 0, failed = 0, iterations = 0;
};

Pass run_backend(const std::string& backend, const Structure& s, const Matrix6X& a, const std::vector<Vector6>& ws) {
  Pass p;
  p.times_us.reserve(ws.size());
  if (backend == "min-norm") {
    Eigen::VectorXd x(a.cols());
    for (const auto& w : ws) {
      const auto t0 = Clock::now();
      allocation::min_norm_solve(a, w, x);
      p.times_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      p.forces.push_back(x);
    }
    return p;
  }
  auto alloc = allocation::make_allocator(allocation::parse_backend(backend), allocation::ForceLimits::from(s.params()));
  alloc->set_matrix(a);
  allocation::Result r;
  for (const auto& w : ws) {
    const auto t0 = Clock::now();
    alloc->solve(w, r);
    p.times_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    p.iterations += r.iterations;
    p.infeasible += r.status == Outcome::infeasible;
    p.failed += r.status != Outcome::infeasible && r.status != Outcome::completed;
    p.forces.push_back(r.status == Outcome::completed ? r.forces : Eigen::VectorXd());
  }
  return p;
}

double max_diff(const Pass& p, const Pass& ref, double scale) {
  double d = 0;
  for (std::size_t j = 0; j < p.forces.size(); ++j)
    if (p.forces[j].size() && ref.forces[j].size())
      d = std::max(d, (p.forces[j] - ref.forces[j]).lpNorm<Eigen::Infinity>() / scale);
  return d;
}

void run(const study::StudyContext& ctx) {
  const auto& suite = ctx.suite;
  const auto instances = suite.strings("instances");
  auto backends = suite.strings("backends");
  backends.push_back("min-norm");
  const int steps = suite.count("steps"), repeats = suite.count("repeats");
  const double rate_hz = suite.number("rate_hz");
  if (!(rate_hz > 0)) throw std::invalid_argument(suite.path + ": rate_hz must be positive");
  std::mt19937 rng(static_cast<unsigned>(suite.count("seed")));
  study::CsvWriter csv(ctx.out, suite,
                       {"instance", "n", "config", "backend", "repeat", "solves", "active_share", "infeasible", "failed",
                        "median_us", "p99_us", "mean_us", "mean_iterations", "max_diff_vs_ipopt"});
  long done = 0;
  const long total = static_cast<long>(instances.size() * backends.size()) * repeats;
  for (const auto& name : instances) {
    const Structure s = study::structure_from(suite, name);
    const Config k = study::reference_config(s);
    const Matrix6X a = allocation_matrix(s, k);
    const auto ws = wrench_sequence(s, a, steps, rate_hz, rng);
    const auto lim = allocation::ForceLimits::from(s.params());
    const Pass ipopt = run_backend("ipopt", s, a, ws);
    long active = 0;
    for (const auto& f : ipopt.forces) active += f.size() && bound_active(f, lim);
    for (const auto& backend : backends)
      for (int rep = 0; rep < repeats; ++rep) {
        const Pass p = backend == "ipopt" && rep == 0 ? ipopt : run_backend(backend, s, a, ws);
        const double mean = std::accumulate(p.times_us.begin(), p.times_us.end(), 0.0) / p.times_us.size();
        csv.row({name, study::cell(s.size()), to_string(k), backend, study::cell(rep), study::cell(steps),
                 study::cell(double(active) / steps), study::cell(p.infeasible), study::cell(p.failed),
                 study::cell(study::quantile(p.times_us, 0.5)), study::cell(study::quantile(p.times_us, 0.99)),
                 study::cell(mean), backend == "min-norm" ? "" : study::cell(double(p.iterations) / steps),
                 study::cell(max_diff(p, ipopt, lim.fz_max))});
        ctx.progress(++done, total, name + " n=" + std::to_string(s.size()) + " " + backend + " median " +
                                        study::cell(study::quantile(p.times_us, 0.5)) + " us");
      }
  }
}

}  // namespace

int main(int argc, char** argv) {
  return study::run_study(argc, argv, "bench_allocation",
                          "Time per allocation solve (eq. 6) by backend and n; writes long-format CSV.", run);
}
