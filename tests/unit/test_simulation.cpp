#define BOOST_TEST_MODULE simulation
#include <boost/test/unit_test.hpp>

#include "modopt/plant.hpp"
#include "modopt/simulation/integration.hpp"
#include "modopt/simulation/plant_ode.hpp"
#include "modopt/simulation/simulator.hpp"
#include "test_support.hpp"

#include <Eigen/Geometry>
#include <fstream>
#include <limits>
#include <random>
#include <type_traits>

using namespace modopt;

namespace {

const ModuleParams kParams{};

// Checkerboard: full rank on every square and rectangle of at least 2x2 used here.
Config checkerboard(const Form& f) {
  Config k(f.size());
  for (int i = 0; i < f.size(); ++i) k[i] = (f.cells[i].col + f.cells[i].row) % 2;
  return k;
}

simulation::Options with_integrator(const std::string& name) {
  simulation::Options o;
  o.integrator.scheme = simulation::parse_scheme(name);
  return o;
}

}  // namespace

BOOST_AUTO_TEST_CASE(hover_effort_is_the_closed_form_for_every_configuration) {
  const auto hover = load_trajectory("hover:1.5");
  for (const char* spec : {"corner:3", "rect:2x5"}) {
    const Structure s(load_form(spec), kParams);
    const double expected = 1.5 * kParams.mass_kg * kParams.gravity_m_s2 * std::sqrt(s.size()) / 2;
    for (const char* integrator : {"split", "rk4", "cvode"}) {
      simulation::Simulator sim(s, *hover, with_integrator(integrator));
      const std::uint64_t total = std::uint64_t{1} << s.size();
      for (std::uint64_t idx = 0; idx<total; idx += total> 8 ? 97 : 1) {
        const auto r = sim.run(config_from_index(idx, s.size()));
        BOOST_REQUIRE_MESSAGE(r.completed(), r.reason);
        BOOST_TEST(std::abs(r.effort_n_s - expected) <= 1e-6 * expected);
        BOOST_TEST(r.max_position_error_m < 1e-9);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(free_fall_and_constant_thrust_match_closed_forms) {
  const Structure s(load_form("rect:2x3"), kParams);
  Plant plant(s, checkerboard(s.form()), RollGains{});
  simulation::PlantOde ode(plant);
  const double g = kParams.gravity_m_s2, spin = 0.7, t_end = 1.3;
  for (double fz : {0.0, 0.5 * kParams.fz_max_n()}) {
    for (auto& c : plant.commands()) c = ModuleCommand::with_roll(0.0, fz, 0.0);
    for (const char* name : {"rk4", "cvode", "cvode-bdf", "cvode-klu"}) {
      std::vector<double> y(plant.state_size(), 0.0), q(2, 0.0);
      RigidBodyState x0{{1, 2, 3}, {0.5, -0.2, 1.0}, Eigen::Matrix3d::Identity(), {0, 0, spin}};
      set_rigid_state(x0, y.data());
      simulation::IntegratorOptions o;
      o.scheme = simulation::parse_scheme(name);
      auto integ = simulation::make_plant_integrator(ode, o);
      integ->reset(0.0, y.data(), q.data());
      BOOST_REQUIRE(integ->advance(t_end, y.data(), q.data()) == Outcome::completed);
      // Uniform vertical acceleration fz/m − g, rotated thrust stays vertical (spin about z).
      const double az = s.size() * fz / s.total_mass_kg() - g;
      const Eigen::Vector3d p = x0.position + x0.velocity * t_end + Eigen::Vector3d(0, 0, 0.5 * az * t_end * t_end);
      const Eigen::Map<const Eigen::Vector3d> p_sim(y.data());
      BOOST_TEST((p_sim - p).norm() < 1e-6, name);  // CVODE at rtol 1e-8 over 1.3 s
      const double* qa = y.data() + state::kAttitude;
      const Eigen::Quaterniond qs(qa[0], qa[1], qa[2], qa[3]);
      BOOST_TEST(std::abs(qs.norm() - 1.0) < 1e-6, name);
      const Eigen::Quaterniond expected(Eigen::AngleAxisd(spin * t_end, Eigen::Vector3d::UnitZ()));
      BOOST_TEST(qs.angularDistance(expected) < 1e-6, name);
      // Effort of a constant thrust: t · √(4n) · fz/4.
      BOOST_TEST(std::abs(q[0] - t_end * std::sqrt(4.0 * s.size()) * fz / 4) < 1e-7, name);
    }
  }
}

BOOST_AUTO_TEST_CASE(jacobian_matches_finite_differences) {
  const Structure s(load_form("corner:3"), kParams);
  Plant plant(s, Config{1, 0, 1}, RollGains{});
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (auto& c : plant.commands()) {
    const double fy = u(rng), fz = 0.4 + u(rng), roll = u(rng);  // in this order (argument order is unspecified)
    c = ModuleCommand::with_roll(fy, fz, roll);
  }
  std::vector<double> y(plant.state_size());
  for (auto& v : y) v = u(rng);
  y[state::kAttitude] = 1.0;  // near-unit quaternion
  std::vector<int> colptr, rowind;
  plant.jacobian_pattern(colptr, rowind);
  std::vector<double> values(rowind.size());
  plant.jacobian_values(0.0, y.data(), values.data());
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(y.size(), y.size()), fd(y.size(), y.size());
  for (std::size_t c = 0; c + 1 < colptr.size(); ++c)
    for (int k = colptr[c]; k < colptr[c + 1]; ++k) dense(rowind[k], c) = values[k];
  std::vector<double> fp(y.size()), fm(y.size());
  for (std::size_t c = 0; c < y.size(); ++c) {
    const double h = 1e-7, keep = y[c];
    y[c] = keep + h;
    plant.rhs(0.0, y.data(), fp.data());
    y[c] = keep - h;
    plant.rhs(0.0, y.data(), fm.data());
    y[c] = keep;
    for (std::size_t r = 0; r < y.size(); ++r) fd(r, c) = (fp[r] - fm[r]) / (2 * h);
  }
  BOOST_TEST((dense - fd).cwiseAbs().maxCoeff() < 1e-5 * std::max(1.0, fd.cwiseAbs().maxCoeff()));
}

BOOST_AUTO_TEST_CASE(cvode_and_rk4_agree_and_cvode_converges) {
  const Structure s(load_form("rect:2x5"), kParams);
  const auto traj = load_trajectory("lissajous:2");
  const Config k = parse_config("1000110001", 10);
  simulation::Simulator rk4(s, *traj, with_integrator("rk4"));
  const auto ref = rk4.run(k);
  BOOST_REQUIRE(ref.completed());
  double previous = 1e9;
  for (double tol : {1e-4, 1e-6, 1e-8}) {
    auto o = with_integrator("cvode");
    o.integrator.settings.rel_tol = tol;
    o.integrator.settings.abs_tol = tol * 1e-2;
    simulation::Simulator cv(s, *traj, o);
    const auto r = cv.run(k);
    BOOST_REQUIRE(r.completed());
    const double diff = std::abs(r.effort_n_s - ref.effort_n_s) / ref.effort_n_s;
    if (tol == 1e-8) BOOST_TEST(diff < 1e-6);
    BOOST_TEST(diff <= previous * 1.01 + 1e-9);  // shrinks (to RK4's own error) as the tolerance does
    previous = diff;
  }
  for (const char* variant : {"cvode-bdf", "cvode-dense", "cvode-klu"}) {
    simulation::Simulator cv(s, *traj, with_integrator(variant));
    const auto r = cv.run(k);
    BOOST_TEST(std::abs(r.effort_n_s - ref.effort_n_s) < 1e-5 * ref.effort_n_s, variant);
  }
}

// The split scheme is 4th order in its substep (exact roll loops, RK4 rigid body): against a
// tight CVODE reference the effort error falls ~16x per doubling of the substeps.
BOOST_AUTO_TEST_CASE(split_scheme_converges_to_tight_cvode) {
  const auto traj = load_trajectory("lissajous:2");
  for (const char* spec : {"rect:2x5", "square:6"}) {
    const Structure s(load_form(spec), kParams);
    const Config k = checkerboard(s.form());
    auto tight = with_integrator("cvode-klu");
    tight.integrator.settings.rel_tol = 1e-11;
    tight.integrator.settings.abs_tol = 1e-13;
    const auto ref = simulation::Simulator(s, *traj, tight).run(k);
    BOOST_REQUIRE_MESSAGE(ref.completed(), ref.reason);
    std::vector<double> errors;
    for (int substeps : {1, 2, 4}) {
      auto o = with_integrator("split");
      o.integrator.split_substeps = substeps;
      const auto r = simulation::Simulator(s, *traj, o).run(k);
      BOOST_REQUIRE_MESSAGE(r.completed(), r.reason);
      errors.push_back(std::abs(r.effort_n_s - ref.effort_n_s) / ref.effort_n_s);
      BOOST_TEST(std::abs(r.rms_position_error_m - ref.rms_position_error_m) < 1e-3 * ref.rms_position_error_m);
    }
    BOOST_TEST(errors[1] < 2e-6, spec);  // the default: as close as RK4 at h = 1.25 ms
    BOOST_TEST(errors[1] < errors[0] / 8, spec);
    BOOST_TEST(errors[2] < errors[1] / 8, spec);
  }
}

// On a flight of a few control periods the error stays below the quadrature's own error (its
// stages are |a| h²/8 off the path): the split scheme's RMS along lissajous:0.006 was 1.17e-6 m,
// four times the maximum 2.9e-7 m (tight CVODE: 1.3e-7 m). So was it along a parabola sampled
// three times, tracked exactly for 2 s (RMS 1.3e-7 m, maximum 1.4e-16 m). An RMS is never above
// the maximum.
BOOST_AUTO_TEST_CASE(the_rms_position_error_is_never_above_the_maximum) {
  const Structure s(load_form("rect:2x2"), kParams);
  const std::string parabola = test::scratch_path("parabola.csv");
  std::ofstream(parabola) << "t,x,y,z\n1,0,0,0\n2,0.1,0,0\n3,0,0,0\n";
  for (const std::string task :
       {"lissajous:0.006", "lissajous:0.011", "helix:0.006", "helix:0.011", "helix:0.5", parabola.c_str()})
    for (const char* scheme : {"split", "rk4", "cvode"}) {
      const auto traj = load_trajectory(task);
      const auto r = simulation::Simulator(s, *traj, with_integrator(scheme)).run(parse_config("0101", 4));
      BOOST_REQUIRE_MESSAGE(r.completed(), r.reason);
      BOOST_TEST(r.rms_position_error_m > 0, task << " " << scheme);
      BOOST_TEST(r.rms_position_error_m <= r.max_position_error_m, task << " " << scheme);
    }
}

// Where a rotor saturates the roll loop is nonlinear: those periods fall back to the full RHS,
// and the run still agrees with RK4 throughout.
BOOST_AUTO_TEST_CASE(split_scheme_falls_back_where_rotors_saturate) {
  ModuleParams weak = kParams;
  weak.rotor_force_max_n = 0.12;  // hover needs 0.098 N per rotor: roll moments saturate rotors
  const Structure s(load_form("rect:2x5"), weak);
  const auto traj = load_trajectory("lissajous");
  const Config k = parse_config("1000110001", 10);
  const auto split = simulation::Simulator(s, *traj, with_integrator("split")).run(k);
  const auto rk4 = simulation::Simulator(s, *traj, with_integrator("rk4")).run(k);
  BOOST_REQUIRE_MESSAGE(split.completed(), split.reason);
  BOOST_REQUIRE(rk4.completed());
  BOOST_TEST(split.saturated_rotor_updates > 0);
  // 5 module sweeps per split period; a fallback period costs 4 RK4 steps of 4 evaluations.
  BOOST_TEST(split.integrator_stats.rhs_evals > 5 * split.steps);
  BOOST_TEST(std::abs(split.effort_n_s - rk4.effort_n_s) < 2e-6 * rk4.effort_n_s);
}

BOOST_AUTO_TEST_CASE(rectangle_tracks_lissajous_and_all_parallel_fails) {
  const Structure s(load_form(test::data_path("forms/rect-2x5.txt")), kParams);
  const auto traj = load_trajectory("lissajous");
  simulation::Simulator sim(s, *traj, simulation::Options{});
  const auto good = sim.run(parse_config("1000110001", 10));
  BOOST_REQUIRE_MESSAGE(good.completed(), good.reason);
  BOOST_TEST(good.rms_position_error_m < 0.01);
  BOOST_TEST(good.time_reached_s == traj->duration_s());
  const auto bad = sim.run(Config(10, 0));
  BOOST_TEST((bad.outcome == Outcome::infeasible));
  BOOST_TEST(bad.time_reached_s < 0.1);  // Fx is asked for almost at once and cannot be produced
  BOOST_TEST(test::contains(bad.reason, "lateral (Fx, Fy, Mz)"));
}

BOOST_AUTO_TEST_CASE(paper_squares_track_lissajous_paper) {
  const auto traj = load_trajectory("lissajous-paper");
  for (const char* file : {"forms/square-36.json", "forms/square-64.json"}) {
    const Structure s(load_form(test::data_path(file)), kParams);
    simulation::Simulator sim(s, *traj, simulation::Options{});
    const auto r = sim.run(checkerboard(s.form()));
    BOOST_REQUIRE_MESSAGE(r.completed(), r.reason);
    BOOST_TEST(r.rms_position_error_m < 0.01, file);
    BOOST_TEST(r.max_attitude_error_rad < M_PI / 180, file);
  }
}

BOOST_AUTO_TEST_CASE(yaw_needs_mz_and_is_tracked) {
  const Structure s(load_form("rect:2x5"), kParams);
  const auto traj = load_trajectory("yaw");
  simulation::Simulator sim(s, *traj, simulation::Options{});
  const auto r = sim.run(parse_config("1000110001", 10));
  BOOST_REQUIRE_MESSAGE(r.completed(), r.reason);
  BOOST_TEST(r.max_attitude_error_rad < 2 * M_PI / 180);
}

BOOST_AUTO_TEST_CASE(bad_input_is_rejected) {
  BOOST_CHECK_THROW(load_trajectory("zigzag"), std::invalid_argument);
  BOOST_CHECK_THROW(load_trajectory("hover:-1"), std::invalid_argument);
  BOOST_CHECK_THROW(load_trajectory("hover:abc"), std::invalid_argument);
  BOOST_CHECK_THROW(load_trajectory("/nonexistent/trajectory.json"), std::invalid_argument);
  const Structure s(load_form("corner:3"), kParams);
  const auto traj = load_trajectory("hover");
  simulation::Options o;
  o.control_rate_hz = 0;
  BOOST_CHECK_THROW(simulation::Simulator(s, *traj, o), std::invalid_argument);
  o = {};
  o.control_rate_hz = 2e4;  // the longest trajectory, 1e5 s of hover, at 2e4 Hz would be 2e9 steps
  const auto endless = load_trajectory("hover:100000");
  BOOST_CHECK_EXCEPTION(
      simulation::Simulator(s, *endless, o), std::invalid_argument,
      [](const std::invalid_argument& e) { return test::contains(e.what(), "control steps (limit"); });
  BOOST_CHECK_THROW(allocation::parse_backend("nope"), std::invalid_argument);
  ModuleParams p;
  p.mass_kg = std::nan("");
  BOOST_CHECK_THROW(Structure(load_form("corner:3"), p), std::invalid_argument);
  try {
    simulation::parse_scheme("euler");
    BOOST_FAIL("parse_scheme accepted 'euler'");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(test::contains(e.what(), "split, rk4, cvode, cvode-bdf, cvode-dense, cvode-klu"));
  }
  o = {};
  o.integrator.split_substeps = 0;
  BOOST_CHECK_THROW(simulation::Simulator(s, *traj, o), std::invalid_argument);
}

namespace {

// y' = −y with the quadrature q' = y_0; from t = nan_from_s on, the derivative is NaN.
class Decay final : public integrators::OdeSystem {
 public:
  explicit Decay(int size, double nan_from_s = std::numeric_limits<double>::infinity())
      : n_(size), nan_from_s_(nan_from_s) {}
  int size() const override { return n_; }
  int quadrature_size() const override { return 1; }
  void rhs(double t, const double* y, double* ydot) override {
    for (int i = 0; i < n_; ++i) ydot[i] = t >= nan_from_s_ ? std::nan("") : -y[i];
  }
  void quadratures(double, const double* y, double* q) override { q[0] = n_ > 0 ? y[0] : 0.0; }
  void jacobian_pattern(std::vector<int>& colptr, std::vector<int>& rowind) const override {
    colptr.assign(1, 0);
    rowind.clear();
    for (int i = 0; i < n_; ++i) rowind.push_back(i), colptr.push_back(i + 1);
  }
  void jacobian_values(double, const double*, double* values) override { std::fill(values, values + n_, -1.0); }

 private:
  int n_;
  double nan_from_s_;
};

// The integrator of the full right-hand side that a scheme names.
integrators::Options full_rhs(const std::string& scheme) {
  simulation::IntegratorOptions o;
  o.scheme = simulation::parse_scheme(scheme);
  return o.full_rhs();
}

}  // namespace

BOOST_AUTO_TEST_CASE(default_integrator_options_build_an_integrator) {
  Decay ode(3);
  const auto integ = integrators::make_integrator(ode, integrators::Options{});
  std::vector<double> y{1, 2, 3}, q{0};
  integ->reset(0.0, y.data(), q.data());
  BOOST_REQUIRE((integ->advance(1.0, y.data(), q.data()) == Outcome::completed));
  BOOST_TEST(std::abs(y[2] - 3 * std::exp(-1.0)) < 1e-12);  // RK4 at h = 1.25 ms
  BOOST_TEST(std::abs(q[0] - (1 - std::exp(-1.0))) < 1e-12);
  BOOST_TEST(integrators::Options{}.describe() == "rk4 h=0.00125");
}

BOOST_AUTO_TEST_CASE(schemes_parse_their_names_and_describe_themselves_at_full_precision) {
  for (const std::string& name : simulation::scheme_names())
    BOOST_TEST(simulation::to_string(simulation::parse_scheme(name)) == name);
  simulation::IntegratorOptions o;
  BOOST_TEST(o.describe() == "split substeps=2 (rk4 h=0.00125 where rotors saturate)");
  o.scheme = simulation::Scheme::cvode_klu;
  o.settings.rel_tol = 1.0 / 3;
  BOOST_TEST(o.describe() ==
             "cvode-adams-klu rtol=0.33333333333333331 atol=1e-10 initial_step_s=unset max_steps=100000");
  o.scheme = simulation::Scheme::cvode;
  BOOST_TEST(o.describe() ==
             "cvode-adams-fixedpoint rtol=0.33333333333333331 atol=1e-10 initial_step_s=unset max_steps=100000");
}

BOOST_AUTO_TEST_CASE(a_non_finite_derivative_is_an_integrator_failure_with_a_reason) {
  for (const std::string& name : simulation::scheme_names()) {
    if (name == "split") continue;  // the plant's scheme: next test
    Decay ode(3, 0.5);
    integrators::Options o = full_rhs(name);
    o.max_steps = 1000;  // CVODE creeps up to t = 0.5 with ever smaller steps until it gives up
    const auto integ = integrators::make_integrator(ode, o);
    std::vector<double> y{1, 2, 3}, q{0};
    integ->reset(0.0, y.data(), q.data());
    BOOST_TEST((integ->advance(0.4, y.data(), q.data()) == Outcome::completed), name);
    BOOST_TEST((integ->advance(1.0, y.data(), q.data()) == Outcome::integrator_failure), name);
    BOOST_TEST(test::contains(integ->message(), "non-finite"), name << ": " << integ->message());
  }
}

BOOST_AUTO_TEST_CASE(the_split_scheme_reports_a_non_finite_state) {
  const Structure s(load_form("rect:2x3"), kParams);
  Plant plant(s, checkerboard(s.form()), RollGains{});
  simulation::PlantOde ode(plant);
  const auto split = simulation::make_plant_integrator(ode, simulation::IntegratorOptions{});
  for (auto& c : plant.commands()) c = ModuleCommand::with_roll(0.0, 0.3, 0.0);
  std::vector<double> y(plant.state_size(), 0.0), q(2, 0.0);
  y[state::kAttitude] = 1.0;
  // The module forces do not depend on the position: the split period runs, and its end is not finite.
  y[state::kPosition] = std::numeric_limits<double>::infinity();
  split->reset(0.0, y.data(), q.data());
  BOOST_TEST((split->advance(0.005, y.data(), q.data()) == Outcome::integrator_failure));
  BOOST_TEST(test::contains(split->message(), "split: non-finite"), split->message());
  // A non-finite command fails every node: the period falls back to RK4, which reports it.
  y[state::kPosition] = 0.0;
  plant.commands()[0] = ModuleCommand::with_roll(std::nan(""), 0.3, 0.0);
  split->reset(0.0, y.data(), q.data());
  BOOST_TEST((split->advance(0.005, y.data(), q.data()) == Outcome::integrator_failure));
  BOOST_TEST(test::contains(split->message(), "rk4: non-finite"), split->message());
}

// SUNDIALS refuses an empty matrix: the constructor throws midway, after the context, vectors and
// CVODE memory exist (the sanitizer build checks that they are freed).
BOOST_AUTO_TEST_CASE(cvode_reports_a_solver_it_cannot_build) {
  Decay empty(0);
  try {
    integrators::make_integrator(empty, full_rhs("cvode-dense"));
    BOOST_FAIL("CVODE built a dense solver for no states");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(test::contains(e.what(), "SUNDenseMatrix"), e.what());
  }
  try {
    integrators::make_integrator(empty, full_rhs("cvode-klu"));
    BOOST_FAIL("CVODE built a KLU solver for no states");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(test::contains(e.what(), "SUNSparseMatrix"), e.what());
  }
}

// The plant and its ODE view borrow: temporaries do not compile.
static_assert(!std::is_constructible_v<Plant, Structure&&, const Config&, const RollGains&>);
static_assert(!std::is_constructible_v<Plant, const Structure&, const Config&, const RollGains&, Trajectory&&>);
static_assert(std::is_constructible_v<Plant, const Structure&, const Config&, const RollGains&, const Trajectory&>);
static_assert(!std::is_constructible_v<simulation::PlantOde, Plant&&>);

BOOST_AUTO_TEST_CASE(trajectory_files_and_derivatives) {
  const auto t = load_trajectory(test::data_path("trajectories/lissajous-slow.json"));
  BOOST_TEST(t->duration_s() == 3.0);
  // Analytic derivatives against central differences, every built-in trajectory.
  for (const auto& name : trajectory_names()) {
    const auto tr = load_trajectory(name);
    const double h = 1e-5, tt = 0.37;
    const auto p = tr->sample(tt), pp = tr->sample(tt + h), pm = tr->sample(tt - h);
    BOOST_TEST((p.velocity - (pp.position - pm.position) / (2 * h)).norm() < 1e-6, name);
    BOOST_TEST((p.acceleration - (pp.velocity - pm.velocity) / (2 * h)).norm() < 1e-6, name);
    const Eigen::Matrix3d rdot = (pp.attitude - pm.attitude) / (2 * h), w = p.attitude.transpose() * rdot;
    BOOST_TEST((Eigen::Vector3d(w(2, 1), w(0, 2), w(1, 0)) - p.angular_velocity).norm() < 1e-6, name);
    BOOST_TEST((p.position - tr->position(tt)).norm() < 1e-15, name);
  }
  const std::string bad = test::scratch_path("bad_trajectory.json");
  std::ofstream(bad) << R"({"type":"lissajous","amplitude":[1,2,3]})";
  BOOST_CHECK_THROW(load_trajectory(bad), std::invalid_argument);
}
