#define BOOST_TEST_MODULE payload
#include <boost/test/unit_test.hpp>

#include "modopt/allocation/allocator.hpp"
#include "modopt/dock_loads.hpp"
#include "modopt/form.hpp"
#include "modopt/parameter_file.hpp"
#include "modopt/payload.hpp"
#include "modopt/search/evaluator.hpp"
#include "modopt/search/results_file.hpp"
#include "modopt/simulation/simulator.hpp"
#include "modopt/structure.hpp"
#include "modopt/trajectory.hpp"
#include "test_support.hpp"

#include <Eigen/Geometry>
#include <cmath>

using namespace modopt;

namespace {

PointMass at_cell(double kg, int col, int row) {
  PointMass m;
  m.mass_kg = kg, m.cell = Cell{col, row};
  return m;
}

PointMass at_position(double kg, double x, double y, Eigen::Vector3d inertia = Eigen::Vector3d::Zero()) {
  PointMass m;
  m.mass_kg = kg, m.position_m = Eigen::Vector3d(x, y, 0), m.inertia_kg_m2 = inertia;
  return m;
}

Structure loaded(const std::string& spec, std::vector<PointMass> masses) {
  return Structure(load_form(spec), ModuleParams{}, Payload{std::move(masses)});
}

std::string refusal(const std::string& json) {
  return test::error_of([&] { loaded("rect:2x3", payload_from_json(json, "p.json").masses); });
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_payload_at_the_centre_changes_only_the_mass) {
  // square:3's centre is the cell (1, 1); a point mass there is at the centroid.
  const Structure bare(load_form("square:3"), ModuleParams{});
  const Structure s = loaded("square:3", {at_cell(0.07, 1, 1)});
  BOOST_TEST(s.total_mass_kg() == bare.total_mass_kg() + 0.07);
  BOOST_TEST(s.centre_of_mass_offset().norm() == 0.0);
  for (int i = 0; i < s.size(); ++i) BOOST_CHECK(s.positions()[i] == bare.positions()[i]);
  BOOST_CHECK(s.inertia() == bare.inertia());
  const Config k = config_from_index(0b101100101, s.size());
  BOOST_CHECK(structure_matrix(s, k) == structure_matrix(bare, k));
}

BOOST_AUTO_TEST_CASE(an_off_centre_payload_moves_the_centre_of_mass_and_adds_parallel_axis_inertia) {
  const ModuleParams p;
  const double mp = 0.05, x = 0.2, y = -0.07;
  const Eigen::Vector3d own(1e-5, 2e-5, 3e-5);
  const Structure bare(load_form("rect:2x3"), p);
  const Structure s = loaded("rect:2x3", {at_position(mp, x, y, own)});
  const double big_m = 6 * p.mass_kg + mp;
  const Eigen::Vector3d c(mp * x / big_m, mp * y / big_m, 0);  // closed-form centre of mass
  BOOST_TEST((s.centre_of_mass_offset() - c).norm() < 1e-17);
  BOOST_TEST(s.total_mass_kg() == big_m);
  for (int i = 0; i < s.size(); ++i) BOOST_TEST((s.positions()[i] - (bare.positions()[i] - c)).norm() < 1e-16);
  // Parallel axis: the modules' I about their centroid plus 6 m |c|² terms, and the payload about
  // the new centre of mass at (x, y) − c, plus its own inertia.
  const double mm = 6 * p.mass_kg, px = x - c.x(), py = y - c.y();
  const Eigen::Vector3d expected = bare.inertia().diagonal() +
                                   mm * Eigen::Vector3d(c.y() * c.y(), c.x() * c.x(), c.squaredNorm()) + own +
                                   mp * Eigen::Vector3d(py * py, px * px, px * px + py * py);
  BOOST_TEST((s.inertia().diagonal() - expected).norm() < 1e-15);
  BOOST_TEST(s.inertia()(0, 1) == 0.0);
  BOOST_TEST((s.payload_positions()[0] - Eigen::Vector3d(px, py, 0)).norm() < 1e-16);
}

BOOST_AUTO_TEST_CASE(hover_forces_from_the_allocator_balance_the_payload_moment) {
  const ModuleParams p;
  const Structure s = loaded("rect:2x3", {at_cell(0.03, 0, 0)});  // a corner cell
  const double weight = s.total_mass_kg() * p.gravity_m_s2;
  auto allocator = allocation::make_allocator(allocation::Backend::active_set, allocation::ForceLimits::from(p));
  const Config k = config_from_index(0b011010, s.size());
  allocator->set_matrix(allocation_matrix(s, k));
  Vector6 hover = Vector6::Zero();
  hover[2] = weight;
  allocation::Result r;
  allocator->solve(hover, r);
  BOOST_REQUIRE(r.status == Outcome::completed);
  // Moments about the centroid of the cells: the thrusts' moment equals the weights' moment.
  Eigen::Vector3d thrust_moment = Eigen::Vector3d::Zero(), weight_moment = Eigen::Vector3d::Zero();
  double lift = 0;
  for (int i = 0; i < s.size(); ++i) {
    const Eigen::Vector3d at = s.positions()[i] + s.centre_of_mass_offset();
    thrust_moment += at.cross(Eigen::Vector3d(0, 0, r.forces[2 * i + 1]));
    weight_moment += at.cross(Eigen::Vector3d(0, 0, -p.mass_kg * p.gravity_m_s2));
    lift += r.forces[2 * i + 1];
  }
  const Eigen::Vector3d q = s.payload_positions()[0] + s.centre_of_mass_offset();
  weight_moment += q.cross(Eigen::Vector3d(0, 0, -0.03 * p.gravity_m_s2));
  BOOST_TEST(std::abs(lift - weight) < 1e-12);
  BOOST_TEST((thrust_moment + weight_moment).norm() < 1e-12);
  BOOST_TEST(weight_moment.norm() > 1e-3);  // the payload's moment is not zero: the test has teeth
  // Rotors near the payload work harder: module 0 sits at the loaded corner (0, 0).
  double rest = 0;
  for (int i = 1; i < s.size(); ++i) rest += r.forces[2 * i + 1];
  BOOST_TEST(r.forces[1] > rest / (s.size() - 1));
}

BOOST_AUTO_TEST_CASE(a_structure_with_a_payload_hovers) {
  const auto hover = load_trajectory("hover:2");
  const Structure s = loaded("rect:2x3", {at_cell(0.02, 2, 1), at_position(0.01, -0.1, 0.0)});
  simulation::Simulator sim(s, *hover, simulation::Options{});
  const auto r = sim.run(config_from_index(0b010110, s.size()));
  BOOST_REQUIRE_MESSAGE(r.completed(), r.reason);
  BOOST_TEST(r.max_position_error_m < 1e-9);
  BOOST_TEST(r.max_attitude_error_rad < 1e-9);
  // The rotors lift M g for 2 s; ‖u‖₂ ≥ Σu / √(4n) makes T M g / (2 √n) the least effort, taken
  // only when every rotor pulls alike, which the off-centre payload forbids.
  const double even = 2 * s.total_mass_kg() * 9.81 / (2 * std::sqrt(s.size()));
  BOOST_TEST(r.effort_n_s > even * (1 + 1e-4));
  BOOST_TEST(r.effort_n_s < even * 1.1);
}

BOOST_AUTO_TEST_CASE(dock_loads_carry_a_payload_on_its_module) {
  const ModuleParams p;
  const double mp = 0.03, g = p.gravity_m_s2;
  const Structure s = loaded("line:3", {at_cell(mp, 2, 0)});
  BOOST_TEST(payload_carriers(s) == std::vector<int>{2});
  // Each module lifts its own weight: no dock carries anything.
  std::vector<Eigen::Vector3d> own(3, Eigen::Vector3d(0, 0, p.mass_kg * g));
  own[2].z() += mp * g;
  for (const Vector6& l : module_loads(s, own, Eigen::Vector3d::Zero())) BOOST_TEST(l.norm() < 1e-15);
  // Thrusts that hold the structure level with module 1 lifting a third of the weight: f0 + f2 and
  // f0 x0 + f2 x2 from the force and moment balance about the centre of mass.
  const double x0 = s.positions()[0].x(), x1 = s.positions()[1].x(), x2 = s.positions()[2].x();
  const double f1 = s.total_mass_kg() * g / 3, lift = s.total_mass_kg() * g - f1, moment = -f1 * x1;
  const double f2 = (moment - lift * x0) / (x2 - x0), f0 = lift - f2;
  const std::vector<Eigen::Vector3d> level = {{0, 0, f0}, {0, 0, f1}, {0, 0, f2}};
  const auto loads = module_loads(s, level, Eigen::Vector3d::Zero());
  // The dock between modules 1 and 2 carries the part of the loaded module's weight its rotors do not.
  BOOST_TEST(std::abs(cut_wrench(s, loads, {2}, s.positions()[2])[2] - ((p.mass_kg + mp) * g - f2)) < 1e-15);
  BOOST_TEST(std::abs(cut_wrench(s, loads, {0}, s.positions()[0])[2] - (p.mass_kg * g - f0)) < 1e-15);
  BOOST_TEST(std::abs((p.mass_kg + mp) * g - f2) > 1e-3);  // the payload loads the dock
  // With a mass off every cell and any motion, the loads still balance exactly.
  const Structure off = loaded("corner:3", {at_position(0.02, 0.3, 0.01, {1e-5, 1e-5, 2e-5}), at_cell(0.01, 0, 0)});
  const std::vector<Eigen::Vector3d> forces = {{0.1, -0.2, 0.5}, {0.05, 0.1, 0.6}, {-0.1, 0.0, 0.4}};
  const auto any = module_loads(off, forces, Eigen::Vector3d(0.3, -0.7, 1.9));
  BOOST_TEST(cut_wrench(off, any, {0, 1, 2}, Eigen::Vector3d(0.2, -0.1, 0.05)).norm() < 1e-14);
}

BOOST_AUTO_TEST_CASE(bad_payloads_are_refused_with_the_field_named) {
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": -1, "cell": [0, 0]}])"),
                            "payload mass 0: mass_kg must lie in (0, 1000], got -1"));
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 0.1, "cell": [0, 0]}, {"mass_kg": 0.1, "cell": [9, 9]}])"),
                            "payload mass 1: cell [9, 9] is not a cell of the form"));
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 0.1, "position_m": [0, 0, 0.1]}])"), "position_m z must be 0"));
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 0.1}])"), "needs exactly one of \"cell\" and \"position_m\""));
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 0.1, "cell": [0, 0], "position_m": [0, 0, 0]}])"), "exactly one"));
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 0.1, "cell": [0, 0], "inertia_kg_m2": [0, -1, 0]}])"),
                            "inertia_kg_m2 must lie in [0, 1000], got -1"));
  // The value refused reads back as given, not rounded onto the bound (%g printed 1000.0001 as 1000).
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 1000.0001, "cell": [0, 0]}])"),
                            "mass_kg must lie in (0, 1000], got 1000.0001"));
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 0.1, "cell": [0, 0], "inertia_kg_m2": [0, 1000.0000001, 0]}])"),
                            "inertia_kg_m2 must lie in [0, 1000], got 1000.0000001"));
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 0.1, "position_m": [0, 0, 0.10000001]}])"), "(got 0.10000001)"));
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 0.1, "cel": [0, 0]}])"), "unknown field \"cel\""));
  BOOST_TEST(test::contains(refusal(R"({"mass_kg": 0.1})"), "a payload is a JSON list"));
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 0.1, "cell": [0.5, 0]}])"),
                            "payload mass 0: \"cell\": coordinate '0.5' is not an integer grid index within ±1000000"));
  BOOST_TEST(test::contains(refusal(R"([{"mass_kg": 0.1, "cell": ["1", 0]}])"), "two integers"));
  // A cell written as integral floats (1.0) is that cell, as in a form file (it was refused).
  BOOST_TEST((payload_from_json(R"([{"mass_kg": 0.1, "cell": [1.0, -0.0]}])", "p.json").masses.at(0).cell ==
              payload_from_json(R"([{"mass_kg": 0.1, "cell": [1, 0]}])", "p.json").masses.at(0).cell));
  // NaN cannot be written in JSON; through the library it is refused like a negative mass.
  BOOST_TEST(
      test::contains(test::error_of([] { loaded("rect:2x3", {at_position(NAN, 0, 0)}); }), "mass_kg must lie in"));
  BOOST_TEST(test::contains(test::error_of([] { loaded("rect:2x3", {at_position(0.1, NAN, 0)}); }),
                            "position_m must be finite"));
}

BOOST_AUTO_TEST_CASE(only_a_loaded_structure_has_a_payload_line_in_its_stamp) {
  const auto hover = load_trajectory("hover:1");
  const Structure bare(load_form("rect:2x3"), ModuleParams{});
  const Structure s = loaded("rect:2x3", {at_cell(0.02, 1, 0)});
  const auto names = [&](const Structure& st) {
    std::vector<std::string> out;
    auto ev = search::make_simulate_evaluator(st, *hover, simulation::Options{});
    for (const auto& f : search::make_stamp(st, *ev, search::Options{}).fields) out.push_back(f.first);
    return out;
  };
  BOOST_TEST(names(bare) == (std::vector<std::string>{"form", "modules", "spacing_m", "module", "task", "method"}),
             boost::test_tools::per_element());
  BOOST_TEST(
      names(s) == (std::vector<std::string>{"form", "modules", "spacing_m", "module", "payload", "task", "method"}),
      boost::test_tools::per_element());
  BOOST_TEST(s.payload().describe() == "mass_kg=0.02 cell=1,0 inertia_kg_m2=(0,0,0)");
}

BOOST_AUTO_TEST_CASE(each_parameter_preset_loads_and_equals_its_file) {
  BOOST_TEST(parameter_presets().size() == 2u);
  for (const ParameterPreset& p : parameter_presets()) {
    const std::string file = test::data_path(std::string("params/") + p.name + ".json");
    const ParameterSet by_name = load_parameter_file(p.name), from_file = load_parameter_file(file);
    BOOST_TEST(describe_fields(by_name) == describe_fields(from_file), p.name);
  }
  // crazyflie-modquad is the library's defaults, written out.
  BOOST_TEST(describe_fields(load_parameter_file("crazyflie-modquad")) == describe_fields(ParameterSet{}));
  // paper: the authors' simulator's 0.33 kg modules, with rotors at the Crazyflie's thrust/weight 2.25.
  const ParameterSet paper = load_parameter_file("paper");
  BOOST_TEST(paper.module.mass_kg == 0.33);
  BOOST_TEST(std::abs(4 * paper.module.rotor_force_max_n / (paper.module.mass_kg * 9.81) - 2.25) < 1e-15);
  const std::string unknown = test::error_of([] { load_parameter_file("crazyflie"); });
  BOOST_TEST(test::contains(unknown, "no parameter file or preset 'crazyflie' (presets: crazyflie-modquad, paper)"),
             unknown);
}
