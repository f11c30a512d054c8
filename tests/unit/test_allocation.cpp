#define BOOST_TEST_MODULE allocation
#include <boost/test/unit_test.hpp>

#include "modopt/allocation/allocator.hpp"
#include "modopt/allocation/cone_certificate.hpp"
#include "modopt/module_control.hpp"
#include "modopt/rank.hpp"
#include "test_support.hpp"

#include <Eigen/QR>
#include <cmath>
#include <cstring>
#include <random>
#include <thread>

using namespace modopt;
using namespace modopt::allocation;

namespace {

const ModuleParams kParams{};
const ForceLimits kLimits = ForceLimits::from(kParams);

// Box of eq. (6) for variable i of x = (Fy_0, Fz_0, ...).
double lower_bound(int i) { return i % 2 ? kLimits.fz_min : -kLimits.fy_max; }
double upper_bound(int i) { return i % 2 ? kLimits.fz_max : kLimits.fy_max; }

// Independent KKT check of eq. (6) at x: multipliers λ from least squares on the free variables,
// then stationarity, sign of the bound multipliers (complementarity) and primal feasibility.
// λ is unique only when the free columns span R^6; otherwise only primal feasibility is checked
// and *multipliers_checked is false.
double kkt_violation(const Matrix6X& a, const Vector6& w, const Eigen::VectorXd& x, bool* multipliers_checked) {
  const double tol = 1e-9;
  std::vector<int> free;
  for (int i = 0; i < x.size(); ++i)
    if (x[i] > lower_bound(i) + tol && x[i] < upper_bound(i) - tol) free.push_back(i);
  Eigen::MatrixXd af(6, free.size());
  Eigen::VectorXd xf(free.size());
  for (std::size_t j = 0; j < free.size(); ++j) af.col(j) = a.col(free[j]), xf[j] = x[free[j]];
  const auto cod = af.transpose().completeOrthogonalDecomposition();
  const Eigen::VectorXd lambda = cod.solve(xf);
  *multipliers_checked = cod.rank() == 6;
  double worst = (a * x - w).cwiseAbs().maxCoeff();
  for (int i = 0; i < x.size(); ++i) {
    const double lo = lower_bound(i), hi = upper_bound(i);
    const double mu = x[i] - a.col(i).dot(lambda);  // = μ_lower − μ_upper
    worst = std::max({worst, lo - x[i], x[i] - hi});
    if (!*multipliers_checked) continue;
    if (x[i] > lo + tol && x[i] < hi - tol) worst = std::max(worst, std::abs(mu));
    else if (x[i] <= lo + tol) worst = std::max(worst, -mu);  // μ_lower ≥ 0
    else worst = std::max(worst, mu);                         // μ_upper ≥ 0
  }
  return worst;
}

Config full_rank_config(const Structure& s, std::mt19937& rng) {
  for (;;) {
    Config k(s.size());
    for (auto& b : k) b = rng() & 1U;
    if (!analyze_rank(s, k).singular) return k;
  }
}

// A reachable wrench: W = A x for a random x inside the box (2 % margin, so W is interior to the
// reachable set); large pushes make the minimum-norm distribution hit the bounds.
Vector6 reachable_wrench(const Matrix6X& a, std::mt19937& rng, double push) {
  // push in (0, 1]: modules on one side of a random line through S work at push × their limits
  // and the others lightly, so large pushes ask for moments that put the minimum-norm
  // distribution on its bounds. x stays 2 % inside the box: W is interior to the reachable set.
  std::uniform_real_distribution<double> u(0.0, 1.0), dir(-1.0, 1.0);
  const double cx = dir(rng), cy = dir(rng), lx = dir(rng), ly = dir(rng);
  Eigen::VectorXd x(a.cols());
  for (int i = 0; i < x.size(); i += 2) {
    const double y = a(3, i + 1), xpos = -a(4, i + 1);
    const double high = push * (1 - 0.2 * u(rng)), low = 0.05 + 0.2 * u(rng);
    x[i] = 0.98 * kLimits.fy_max * (lx * xpos + ly * y > 0 ? high : -low);
    x[i + 1] = 0.98 * kLimits.fz_max * (cx * xpos + cy * y > 0 ? high : low);
  }
  return a * x;
}

}  // namespace

BOOST_AUTO_TEST_CASE(backends_agree_and_satisfy_kkt) {
  std::mt19937 rng(3);
  auto exact = make_allocator(Backend::active_set, kLimits);
  auto ipopt = make_allocator(Backend::ipopt, kLimits);
  Result re, ri;
  int active_cases = 0, kkt_cases = 0;
  for (const char* spec : {"corner:3", "rect:2x5", "square:6", "square:8"}) {
    const Structure s(load_form(spec), kParams);
    for (int trial = 0; trial < 4; ++trial) {
      const Matrix6X a = allocation_matrix(s, full_rank_config(s, rng));
      exact->set_matrix(a);
      ipopt->set_matrix(a);
      for (int step = 0; step < 6; ++step) {
        const Vector6 w = reachable_wrench(a, rng, step < 3 ? 0.5 : 1.0);
        exact->solve(w, re);
        ipopt->solve(w, ri);
        BOOST_REQUIRE_MESSAGE(re.status == Outcome::completed, spec << ": " << re.message);
        BOOST_REQUIRE_MESSAGE(ri.status == Outcome::completed, spec << ": " << ri.message);
        BOOST_TEST((re.forces - ri.forces).cwiseAbs().maxCoeff() <= 1e-6 * kLimits.fz_max);
        bool multipliers_checked = false;
        BOOST_TEST(kkt_violation(a, w, re.forces, &multipliers_checked) < 1e-9);
        kkt_cases += multipliers_checked;
        BOOST_TEST(re.residual < 1e-10);
        const double margin = 1e-9;
        for (int i = 0; i < re.forces.size(); ++i)
          active_cases += re.forces[i] < lower_bound(i) + margin || re.forces[i] > upper_bound(i) - margin;
      }
    }
  }
  BOOST_TEST(active_cases > 20);  // the data exercised active bounds
  BOOST_TEST(kkt_cases > 40);     // and unique multipliers in most cases
}

BOOST_AUTO_TEST_CASE(cone_backend_respects_physical_limits) {
  std::mt19937 rng(5);
  auto cone = make_allocator(Backend::ipopt_cone, kLimits);
  auto exact = make_allocator(Backend::active_set, kLimits);
  Result rc, re;
  int compared = 0;
  const Structure s(load_form("rect:2x5"), kParams);
  const Matrix6X a = allocation_matrix(s, full_rank_config(s, rng));
  cone->set_matrix(a);
  exact->set_matrix(a);
  for (int step = 0; step < 20; ++step) {
    const Vector6 w = reachable_wrench(a, rng, step < 14 ? 0.3 : 0.9);
    cone->solve(w, rc);
    if (rc.status != Outcome::completed) continue;  // the cone is smaller than the box
    BOOST_TEST(rc.residual < 1e-8);
    for (int i = 0; i < s.size(); ++i) {
      const double fy = rc.forces[2 * i], fz = rc.forces[2 * i + 1];
      BOOST_TEST(std::hypot(fy, fz) <= kLimits.thrust_max * (1 + 1e-8));
      BOOST_TEST(std::abs(fy) <= kLimits.tan_roll_max * fz + 1e-8);
    }
    exact->solve(w, re);
    // Where neither the box nor the cone binds, both are the unconstrained minimum-norm solution.
    if (re.status != Outcome::completed) continue;
    bool inactive = true;
    for (int i = 0; i < s.size(); ++i) {
      const double fy = re.forces[2 * i], fz = re.forces[2 * i + 1], m = 1e-6;
      inactive = inactive && std::abs(fy) < kLimits.fy_max - m && fz > kLimits.fz_min + m && fz < kLimits.fz_max - m &&
                 std::hypot(fy, fz) < kLimits.thrust_max - m && std::abs(fy) < kLimits.tan_roll_max * fz - m;
    }
    if (inactive) {
      BOOST_TEST((re.forces - rc.forces).cwiseAbs().maxCoeff() < 1e-6 * kLimits.fz_max);
      ++compared;
    }
  }
  BOOST_TEST(compared >= 3);
}

BOOST_AUTO_TEST_CASE(hover_gives_mg_per_module_for_every_configuration) {
  for (const char* spec : {"corner:3", "rect:2x5", "line:4"}) {
    const Structure s(load_form(spec), kParams);
    const double mg = kParams.mass_kg * kParams.gravity_m_s2;
    Vector6 w = Vector6::Zero();
    w[2] = s.size() * mg;
    for (const auto& name : backend_names()) {
      auto alloc = make_allocator(parse_backend(name), kLimits);
      Result r;
      const std::uint64_t total = std::uint64_t{1} << s.size();
      for (std::uint64_t idx = 0; idx < total; idx += (total > 64 ? 37 : 1)) {
        alloc->set_matrix(allocation_matrix(s, config_from_index(idx, s.size())));
        alloc->solve(w, r);
        BOOST_REQUIRE_MESSAGE(r.status == Outcome::completed, name << " " << spec << ": " << r.message);
        const double tol = name == "active-set" ? 1e-12 : 1e-7;
        for (int i = 0; i < s.size(); ++i) {
          BOOST_TEST(std::abs(r.forces[2 * i]) < tol);
          BOOST_TEST(std::abs(r.forces[2 * i + 1] - mg) < tol);
        }
      }
    }
  }
}

// The residual test is relative to the wrench asked for, not to the force limits: with a rotor
// limit of 1e12 N the limit-relative test accepted x = 0 (the whole wrench unmet) as completed.
// No bound is active, so the answer is the unconstrained minimum-norm one.
BOOST_AUTO_TEST_CASE(huge_force_limits_still_produce_the_wrench) {
  const Structure s(load_form("rect:2x5"), kParams);
  const Matrix6X a = allocation_matrix(s, parse_config("0100000110", s.size()));
  ForceLimits huge;
  huge.fz_max = huge.thrust_max = 4e12;
  huge.fy_max = 4e12 * std::sin(kParams.roll_limit_rad);
  huge.tan_roll_max = kLimits.tan_roll_max;
  Vector6 w = Vector6::Zero();
  w[2] = s.size() * kParams.mass_kg * kParams.gravity_m_s2;  // 3.924 N, hover
  w[3] = 0.01;
  Eigen::VectorXd exact;
  min_norm_solve(a, w, exact);
  for (const char* name : {"active-set", "ipopt"}) {
    auto alloc = make_allocator(parse_backend(name), huge);
    alloc->set_matrix(a);
    Result r;
    alloc->solve(w, r);
    // Ipopt may fail to converge from its start in the middle of such a box; it must not claim success.
    if (std::string(name) == "active-set") BOOST_TEST((r.status == Outcome::completed), r.message);
    if (r.status == Outcome::completed) {
      BOOST_TEST(r.residual <= 1e-9 * w.norm(), name << ": residual " << r.residual);
      BOOST_TEST((r.forces - exact).cwiseAbs().maxCoeff() <= 1e-6, name);
    }
  }
}

// One or two modules have fewer forces than the six rows of A x = W*, which Ipopt refused as
// "not enough degrees of freedom" for every wrench. Every backend gives the exact solver's
// distribution of a reachable wrench, and a wrench outside the range of A is infeasible.
BOOST_AUTO_TEST_CASE(every_backend_allocates_for_one_and_two_modules) {
  const double mg = kParams.mass_kg * kParams.gravity_m_s2;
  Vector6 lateral = Vector6::Zero();  // Fx and Fy with the hover thrust: reachable by "01" and "1"
  lateral << 0.02, 0.01, 0, 0, 0, 0;
  int compared = 0;
  for (const auto& [spec, bits] : std::vector<std::pair<std::string, std::string>>{
           {"line:1", "0"}, {"line:1", "1"}, {"line:2", "00"}, {"line:2", "01"}, {"rect:1x2", "11"}}) {
    const Structure s(load_form(spec), kParams);
    const Matrix6X a = allocation_matrix(s, parse_config(bits, s.size()));
    Vector6 hover = Vector6::Zero();
    hover[2] = s.size() * mg;
    Vector6 pitch = hover;  // My: one module on the x axis of two can give it, a single module cannot
    pitch[4] = 0.002;
    Vector6 roll = hover;  // Mx: no module off the x axis, so no backend can give it
    roll[3] = 0.002;
    auto exact = make_allocator(Backend::active_set, kLimits);
    exact->set_matrix(a);
    for (const auto& name : backend_names()) {
      auto alloc = make_allocator(parse_backend(name), kLimits);
      alloc->set_matrix(a);
      for (const Vector6& w : {hover, pitch, Vector6(hover + lateral), roll}) {
        Result want, got;
        exact->solve(w, want);
        alloc->solve(w, got);
        BOOST_TEST((got.status == want.status), name << " " << spec << " " << bits << " " << w.transpose() << ": "
                                                     << to_string(got.status) << " (" << got.message << ")");
        if (want.status == Outcome::completed && got.status == Outcome::completed) {
          BOOST_TEST((got.forces - want.forces).cwiseAbs().maxCoeff() <= 1e-7, name << " " << spec << " " << bits);
          ++compared;
        }
      }
      Result r;
      alloc->solve(roll, r);
      BOOST_TEST((r.status == Outcome::infeasible), name << " " << spec << ": Mx from modules on the x axis");
    }
  }
  BOOST_TEST(compared >= 20);  // hover everywhere, pitch and lateral where reachable
}

BOOST_AUTO_TEST_CASE(infeasible_wrenches_are_infeasible_for_every_backend) {
  const Structure s(load_form("rect:2x5"), kParams);
  Vector6 too_heavy = Vector6::Zero();
  too_heavy[2] = 1.05 * s.size() * kLimits.fz_max;
  Vector6 sideways = Vector6::Zero();
  sideways[0] = 0.05;  // Fx, which the all-parallel configuration cannot produce
  sideways[2] = s.size() * kParams.mass_kg * kParams.gravity_m_s2;
  Config full(s.size(), 0);
  full[0] = full[4] = 1;
  for (const auto& name : backend_names()) {
    auto alloc = make_allocator(parse_backend(name), kLimits);
    Result r;
    alloc->set_matrix(allocation_matrix(s, full));
    alloc->solve(too_heavy, r);
    BOOST_TEST((r.status == Outcome::infeasible), name << " too heavy: " << to_string(r.status));
    alloc->set_matrix(allocation_matrix(s, Config(s.size(), 0)));
    alloc->solve(sideways, r);
    BOOST_TEST((r.status == Outcome::infeasible), name << " sideways: " << to_string(r.status));
  }
}

BOOST_AUTO_TEST_CASE(warm_start_matches_cold_start_on_a_slowly_varying_sequence) {
  const Structure s(load_form("square:6"), kParams);
  std::mt19937 rng(9);
  const Matrix6X a = allocation_matrix(s, full_rank_config(s, rng));
  Options cold;
  cold.warm_start = false;
  auto warm_alloc = make_allocator(Backend::active_set, kLimits),
       cold_alloc = make_allocator(Backend::active_set, kLimits, cold);
  warm_alloc->set_matrix(a);
  cold_alloc->set_matrix(a);
  const Vector6 w0 = reachable_wrench(a, rng, 1.0), w1 = reachable_wrench(a, rng, 0.9);
  Result rw, rc;
  for (int k = 0; k <= 100; ++k) {
    const Vector6 w = w0 + (w1 - w0) * (k / 100.0);
    warm_alloc->solve(w, rw);
    cold_alloc->solve(w, rc);
    BOOST_REQUIRE(rw.status == Outcome::completed);
    BOOST_TEST((rw.forces - rc.forces).cwiseAbs().maxCoeff() < 1e-10);
  }
}

BOOST_AUTO_TEST_CASE(min_norm_floor_matches_unconstrained_solution) {
  const Structure s(load_form("rect:2x5"), kParams);
  Config k(10, 0);
  k[0] = k[4] = 1;
  const Matrix6X a = allocation_matrix(s, k);
  Vector6 w;
  w << 0.01, -0.02, 3.9, 0.001, -0.002, 0.0005;
  Eigen::VectorXd x;
  min_norm_solve(a, w, x);
  auto alloc = make_allocator(Backend::active_set, kLimits);
  alloc->set_matrix(a);
  Result r;
  alloc->solve(w, r);
  BOOST_TEST((a * x - w).norm() < 1e-12);
  BOOST_TEST((x - r.forces).norm() < 1e-10);  // no bound active for this small wrench
}

// The fast path: when the minimum-norm distribution lies in the box it is the answer, taken
// without iterating; otherwise the exact solver runs (iterations > 0) and its certificates stay.
BOOST_AUTO_TEST_CASE(interior_solutions_take_the_fast_path_and_the_rest_the_exact_solver) {
  std::mt19937 rng(25);
  auto alloc = make_allocator(Backend::active_set, kLimits);
  auto ipopt = make_allocator(Backend::ipopt, kLimits);
  Result r, ri;
  Eigen::VectorXd x;
  int interior = 0, exact = 0;
  for (const char* spec : {"rect:2x5", "square:6", "corner:3"}) {
    const Structure s(load_form(spec), kParams);
    for (int trial = 0; trial < 4; ++trial) {
      const Matrix6X a = allocation_matrix(s, full_rank_config(s, rng));
      alloc->set_matrix(a);
      ipopt->set_matrix(a);
      for (int step = 0; step < 8; ++step) {
        const Vector6 w = reachable_wrench(a, rng, step < 4 ? 0.3 : 1.0);
        min_norm_solve(a, w, x);
        bool inside = true;
        for (int i = 0; i < x.size(); ++i) inside &= x[i] >= lower_bound(i) && x[i] <= upper_bound(i);
        alloc->solve(w, r);
        BOOST_REQUIRE_MESSAGE(r.status == Outcome::completed, spec << ": " << r.message);
        if (inside) {
          ++interior;
          BOOST_TEST(r.iterations == 0);
          BOOST_TEST((r.forces - x).cwiseAbs().maxCoeff() <= 1e-12 * kLimits.fz_max);
        } else {
          ++exact;
          BOOST_TEST(r.iterations > 0);
          ipopt->solve(w, ri);
          BOOST_TEST((r.forces - ri.forces).cwiseAbs().maxCoeff() <= 1e-6 * kLimits.fz_max);
        }
      }
    }
  }
  BOOST_TEST(interior > 20);
  BOOST_TEST(exact > 20);
  // Beyond the reachable set the certificate still comes from the exact solver.
  const Structure s(load_form("rect:2x5"), kParams);
  alloc->set_matrix(allocation_matrix(s, full_rank_config(s, rng)));
  Vector6 heavy = Vector6::Zero();
  heavy[2] = 2 * s.size() * kLimits.fz_max;
  alloc->solve(heavy, r);
  BOOST_TEST((r.status == Outcome::infeasible));
}

// solve_forces (the step loop's) gives solve's distribution bit for bit, with the same warm
// starts, interior and exact solves and infeasible wrenches alike, and leaves out only the
// objective and residual, which solve computes from the forces.
BOOST_AUTO_TEST_CASE(solve_forces_gives_solves_forces_without_the_diagnostics) {
  std::mt19937 rng(26);
  auto full = make_allocator(Backend::active_set, kLimits), lean = make_allocator(Backend::active_set, kLimits);
  Result rf, rl;
  int compared = 0, refused = 0;
  for (const char* spec : {"rect:2x5", "square:6"}) {
    const Structure s(load_form(spec), kParams);
    const Matrix6X a = allocation_matrix(s, full_rank_config(s, rng));
    full->set_matrix(a);
    lean->set_matrix(a);
    for (int step = 0; step < 24; ++step) {
      Vector6 w = reachable_wrench(a, rng, step % 3 == 0 ? 0.3 : 1.0);
      if (step % 8 == 7) w[2] = 2 * s.size() * kLimits.fz_max;  // beyond the reachable set
      full->solve(w, rf);
      lean->solve_forces(w, rl);
      BOOST_TEST((rl.status == rf.status));
      BOOST_TEST(rl.iterations == rf.iterations);
      BOOST_REQUIRE(rl.forces.size() == rf.forces.size());
      BOOST_TEST(std::memcmp(rl.forces.data(), rf.forces.data(), sizeof(double) * rf.forces.size()) == 0);
      if (rf.status != Outcome::completed) {
        ++refused;
        BOOST_TEST(rl.message == rf.message);
        continue;
      }
      ++compared;
      BOOST_TEST(std::isnan(rl.objective));
      BOOST_TEST(std::isnan(rl.residual));
      BOOST_TEST(rf.objective == 0.5 * rf.forces.squaredNorm());
      BOOST_TEST(rf.residual == (a * rf.forces - w).norm());
    }
  }
  BOOST_TEST(compared > 20);
  BOOST_TEST(refused >= 2);
}

BOOST_AUTO_TEST_CASE(rotor_mixing_reproduces_thrust_and_moment) {
  const double thrust = 0.3, moment = 0.001;
  const MixResult m = mix_rotors(thrust, moment, kParams);
  BOOST_TEST(m.saturated == 0);
  BOOST_TEST(std::abs(m.thrust() - thrust) < 1e-15);
  BOOST_TEST(std::abs(m.roll_moment(kParams.rotor_offset_m) - moment) < 1e-15);
  const MixResult sat = mix_rotors(0.58, 0.004, kParams);
  BOOST_TEST(sat.saturated == 2);
  BOOST_TEST(sat.applied.maxCoeff() <= kParams.rotor_force_max_n);
  BOOST_TEST(sat.applied.minCoeff() >= 0.0);
  BOOST_TEST(std::abs(desired_roll(-1.0, 1.0, kParams.roll_limit_rad) - M_PI / 4) < 1e-15);
  BOOST_TEST(std::abs(desired_roll(1.0, 0.1, kParams.roll_limit_rad) + kParams.roll_limit_rad) < 1e-15);
  BOOST_TEST(std::abs(thrust_along_roll(-0.1, 0.1, M_PI / 4) - std::sqrt(0.02)) < 1e-15);
}

BOOST_AUTO_TEST_CASE(bad_input_is_rejected) {
  BOOST_CHECK_THROW(parse_backend("quadprog"), std::invalid_argument);
  auto alloc = make_allocator(Backend::active_set, kLimits);
  alloc->set_matrix(allocation_matrix(Structure(load_form("corner:3"), kParams), Config(3, 0)));
  Result r;
  Vector6 w = Vector6::Zero();
  w[1] = std::nan("");
  BOOST_CHECK_THROW(alloc->solve(w, r), std::invalid_argument);
  ForceLimits bad = kLimits;
  bad.fz_max = -1;
  BOOST_CHECK_THROW(make_allocator(Backend::ipopt, bad), std::invalid_argument);
  BOOST_CHECK_THROW(alloc->set_matrix(Matrix6X::Ones(6, 4)), std::invalid_argument);
}

// Sequential MUMPS keeps global state: Ipopt in two threads at once crashed (SIGSEGV, double free)
// before every Ipopt call took one process-wide lock. Two threads with their own allocators must
// give the answers of one thread.
BOOST_AUTO_TEST_CASE(ipopt_is_safe_under_threads) {
  const Structure s(load_form("rect:2x5"), kParams);
  std::mt19937 rng(11);
  const Matrix6X a = allocation_matrix(s, full_rank_config(s, rng));
  std::vector<Vector6> ws;
  for (int j = 0; j < 40; ++j) ws.push_back(reachable_wrench(a, rng, 0.8));
  auto solve_all = [&](Backend b) {
    auto alloc = make_allocator(b, kLimits);
    alloc->set_matrix(a);
    std::vector<Eigen::VectorXd> out;
    Result r;
    for (const auto& w : ws) {
      alloc->solve(w, r);
      out.push_back(r.status == Outcome::completed ? r.forces : Eigen::VectorXd());
    }
    return out;
  };
  const auto reference = solve_all(Backend::ipopt);
  std::vector<std::vector<Eigen::VectorXd>> results(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] { results[t] = solve_all(t % 2 ? Backend::ipopt_cone : Backend::ipopt); });
  for (auto& t : threads) t.join();
  for (int t = 0; t < 4; t += 2)
    for (std::size_t j = 0; j < ws.size(); ++j) {
      BOOST_REQUIRE(results[t][j].size() == reference[j].size());
      BOOST_TEST((results[t][j] - reference[j]).cwiseAbs().maxCoeff() == 0.0);
    }
}

BOOST_AUTO_TEST_CASE(ipopt_keeps_the_users_iteration_limit_and_certifies_infeasibility) {
  const Structure s(load_form("rect:2x5"), kParams);
  std::mt19937 rng(13);
  const Matrix6X a = allocation_matrix(s, full_rank_config(s, rng));
  Options one;
  one.max_iterations = 1;  // was silently raised to 100
  auto ipopt = make_allocator(Backend::ipopt, kLimits, one);
  ipopt->set_matrix(a);
  Result r;
  ipopt->solve(reachable_wrench(a, rng, 0.9), r);
  BOOST_TEST(to_string(r.status) == "iteration-limit");
  Vector6 too_heavy = Vector6::Zero();
  too_heavy[2] = 1.05 * s.size() * kLimits.fz_max;
  for (Backend b : {Backend::ipopt, Backend::ipopt_cone}) {
    auto alloc = make_allocator(b, kLimits);
    alloc->set_matrix(a);
    alloc->solve(too_heavy, r);
    BOOST_TEST((r.status == Outcome::infeasible), to_string(b));
    BOOST_TEST(test::contains(r.message, "certified by the box's Farkas direction"), r.message);
  }
}

BOOST_AUTO_TEST_CASE(options_describe_every_setting_exactly) {
  Options a, b;
  b.tolerance = a.tolerance * (1 + 1e-15);
  BOOST_TEST(a.describe() != b.describe());
  b = a;
  b.ipopt_mu_target = 2e-14;
  BOOST_TEST(a.describe() != b.describe());
  b = a;
  b.verbose = true;  // output only: the same answers
  BOOST_TEST(a.describe() == b.describe());
  Options bad;
  bad.tolerance = 1.0;
  BOOST_CHECK_THROW(bad.validate(), std::invalid_argument);
}

// A wrench the box of eq. (6) allows and the cone does not: every parallel module of rect:2x3
// asked for Fy = 0.41667 N, Fz = 0.4 N (46.2 deg, past the 45 deg limit), so Σ Fy > tan φ_max Σ Fz
// (adversarial finding 2). ipopt-cone proves it infeasible by the polyhedron around the cone; the
// certificate is checked here independently of the solver: μ ≥ 0, Eλ + Cμ = 0, eᵀλ + cᵀμ > 0.
// A Farkas certificate over the polyhedron around the cone and tangent cuts, checked against the
// constraints written out again: per module tan Fz ∓ Fy ≥ 0, −Fz ≥ −T, ∓Fy ≥ −T sin φ (five
// columns), then per cut −sin θ Fy_i − cos θ Fz_i ≥ −T. Returns ‖Aᵀλ + Cμ‖∞ and wᵀλ + cᵀμ; a
// certificate has μ ≥ 0, the first 0 and the second positive.
std::pair<double, double> certificate_check(const Matrix6X& a, const Vector6& w, const DualActiveSetResult& proof,
                                            const std::vector<TangentCut>& cuts = {}) {
  const Eigen::VectorXd& lambda = proof.certificate_equalities;
  const Eigen::VectorXd& mu = proof.certificate_inequalities;
  const double t = kLimits.tan_roll_max, cap = kLimits.thrust_max * std::sin(kParams.roll_limit_rad);
  Eigen::VectorXd combination = a.transpose() * lambda;
  double bound = w.dot(lambda);
  const Eigen::Index modules = a.cols() / 2;
  for (Eigen::Index i = 0; i < modules; ++i) {
    const double* m = mu.data() + 5 * i;
    combination[2 * i] += -m[0] + m[1] - m[3] + m[4];
    combination[2 * i + 1] += t * (m[0] + m[1]) - m[2];
    bound += -kLimits.thrust_max * m[2] - cap * (m[3] + m[4]);
  }
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const double m = mu[5 * modules + static_cast<Eigen::Index>(k)];
    combination[2 * cuts[k].module] -= std::sin(cuts[k].angle_rad) * m;
    combination[2 * cuts[k].module + 1] -= std::cos(cuts[k].angle_rad) * m;
    bound -= kLimits.thrust_max * m;
  }
  return {combination.cwiseAbs().maxCoeff(), bound};
}

BOOST_AUTO_TEST_CASE(cone_infeasibility_past_the_roll_limit_is_certified) {
  const Structure s(load_form("rect:2x3"), kParams);
  const Matrix6X a = allocation_matrix(s, Config(6, 0));
  Vector6 leaning, upright;
  leaning << 0, 2.5, 2.4, 0, 0, 0;
  upright << 0, 2.3, 2.4, 0, 0, 0;  // Σ Fy < Σ Fz: within the cone
  auto box = make_allocator(Backend::active_set, kLimits);
  box->set_matrix(a);
  Result r;
  box->solve(leaning, r);
  BOOST_TEST(to_string(r.status) == "completed");  // the box alone allows it

  const DualActiveSetResult proof = solve_cone_polyhedron(a, leaning, kLimits, 1000);
  BOOST_TEST_REQUIRE(to_string(proof.status) == "infeasible");
  BOOST_TEST(proof.certificate_inequalities.minCoeff() >= 0.0);
  const auto [residual, bound] = certificate_check(a, leaning, proof);
  BOOST_TEST(residual < 1e-9);
  BOOST_TEST(bound > 1e-9);
  BOOST_TEST(to_string(solve_cone_polyhedron(a, upright, kLimits, 1000).status) == "completed");

  auto cone = make_allocator(Backend::ipopt_cone, kLimits);
  cone->set_matrix(a);
  cone->solve(leaning, r);
  BOOST_TEST(to_string(r.status) == "infeasible");
  BOOST_TEST(test::contains(r.message, "certified by the Farkas direction of the polyhedron around the cone"),
             r.message);
  cone->solve(upright, r);
  BOOST_TEST(to_string(r.status) == "completed");
}

// A wrench that the polyhedron around the cone holds but the thrust circles do not: rect:2x5 with
// alternate modules turned, found by bench_allocation, where ipopt-cone said "solver-failure, no
// certificate" (an LP over polygons around each module's sector found it infeasible too). Tangent
// cuts of the thrust circle certify it; the certificate is checked here against the constraints
// written out again, cuts included. And wherever the cutting planes say "in the cone", their
// distribution is in the cone, produces the wrench and costs what Ipopt's does.
BOOST_AUTO_TEST_CASE(tangent_cuts_certify_a_wrench_past_the_thrust_circles) {
  const Structure s(load_form("rect:2x5"), kParams);
  const Matrix6X a = allocation_matrix(s, parse_config("1010101010", 10));
  Vector6 w;
  w << 0.10526611806957625, 0.10526611806957625, 2.7434575628735187, 0.0025441649578298864, -0.29367613008856486,
      0.22127589231896314;
  BOOST_TEST(to_string(solve_cone_polyhedron(a, w, kLimits, 1000).status) == "completed");  // the polyhedron alone
  const ConeProof proof = prove_outside_cone(a, w, kLimits, 1000);
  BOOST_TEST_REQUIRE(to_string(proof.result.status) == "infeasible");
  BOOST_TEST(!proof.cuts.empty());
  BOOST_TEST(proof.result.certificate_inequalities.minCoeff() >= 0.0);
  const auto [residual, bound] = certificate_check(a, w, proof.result, proof.cuts);
  BOOST_TEST(residual < 1e-9);
  BOOST_TEST(bound > 1e-9);
  auto cone = make_allocator(Backend::ipopt_cone, kLimits);
  cone->set_matrix(a);
  Result r;
  cone->solve(w, r);
  BOOST_TEST(to_string(r.status) == "infeasible", r.message);
  BOOST_TEST(test::contains(r.message, "tangent cut"), r.message);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  int reachable = 0, certified = 0, by_cuts = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd x = Eigen::VectorXd::NullaryExpr(20, [&] { return unit(rng); });
    Eigen::VectorXd f(20);
    for (int i = 0; i < 10; ++i) {  // forces about the cone's rim: tilted up to φ, thrust 0.95-1.15 T
      const double angle = kParams.roll_limit_rad * x[2 * i], size = kLimits.thrust_max * (1.05 + 0.1 * x[2 * i + 1]);
      f[2 * i] = size * std::sin(angle), f[2 * i + 1] = size * std::cos(angle);
    }
    const Vector6 v = a * f;
    const ConeProof p = prove_outside_cone(a, v, kLimits, 1000);
    cone->solve(v, r);
    if (p.result.status == Outcome::infeasible) {
      ++certified, by_cuts += !p.cuts.empty();
      BOOST_TEST(to_string(r.status) != "completed", "trial " << trial);
    } else if (p.in_cone) {
      ++reachable;
      BOOST_TEST((a * p.result.x - v).cwiseAbs().maxCoeff() < 1e-9, "trial " << trial);
      for (int i = 0; i < 10; ++i) {
        const double fy = p.result.x[2 * i], fz = p.result.x[2 * i + 1];
        BOOST_TEST(std::hypot(fy, fz) <= kLimits.thrust_max * (1 + 1e-9), "trial " << trial);
        BOOST_TEST(std::abs(fy) <= kLimits.tan_roll_max * fz * (1 + 1e-9) + 1e-12, "trial " << trial);
      }
      if (r.status == Outcome::completed)
        BOOST_TEST(std::abs(p.result.x.squaredNorm() - r.forces.squaredNorm()) <= 1e-5 * r.forces.squaredNorm(),
                   "trial " << trial);
    }
  }
  BOOST_TEST(reachable > 20);
  BOOST_TEST(certified > 20);
  BOOST_TEST(by_cuts > 10);
  BOOST_TEST(reachable + certified == 200);  // every wrench decided
  BOOST_TEST_MESSAGE("reachable " << reachable << " certified " << certified << " by cuts " << by_cuts);
}

// The certificate's verdict does not depend on the wrench's scale: a wrench 1e-6 outside the cone
// (Σ Fy = (1 + 1e-6) tan φ_max Σ Fz) was certified at Fz = 1 N and a solver failure at 1e-6 N,
// where the dual active set's absolute floor of 1e-10 hid the excess. One 1e-6 inside completes.
// At 1e3 N the limits are scaled with the wrench (else the thrust alone refuses it).
BOOST_AUTO_TEST_CASE(the_cone_certificate_is_the_same_at_every_scale) {
  const Structure s(load_form("rect:2x3"), kParams);
  const Matrix6X a = allocation_matrix(s, Config(6, 0));
  for (double size : {1e-6, 1e-3, 1.0, 1e3}) {
    ForceLimits limits = kLimits;
    const double grow = std::max(size, 1.0);
    limits.fy_max *= grow, limits.fz_max *= grow, limits.thrust_max *= grow;
    auto cone = make_allocator(Backend::ipopt_cone, limits);
    cone->set_matrix(a);
    for (const double lean : {1 + 1e-6, 1 - 1e-6}) {
      Vector6 w = Vector6::Zero();
      w[2] = size, w[1] = lean * limits.tan_roll_max * size;
      const bool outside = lean > 1;
      const DualActiveSetResult proof = solve_cone_polyhedron(a, w, limits, 1000);
      BOOST_TEST(to_string(proof.status) == (outside ? "infeasible" : "completed"), "Fz " << size << " lean " << lean);
      if (!outside) BOOST_TEST((a * proof.x - w).cwiseAbs().maxCoeff() <= 1e-9 * size, "Fz " << size);
      Result r;
      cone->solve(w, r);
      BOOST_TEST(to_string(r.status) == (outside ? "infeasible" : "completed"),
                 "Fz " << size << " lean " << lean << ": " << r.message);
      if (outside)
        BOOST_TEST(test::contains(r.message, "certified by the Farkas direction of the polyhedron around the cone"),
                   r.message);
    }
  }
}
