#define BOOST_TEST_MODULE dock_loads
#include <boost/test/unit_test.hpp>

#include "modopt/dock_loads.hpp"
#include "modopt/form.hpp"
#include "modopt/payload.hpp"
#include "test_support.hpp"

#include <Eigen/Dense>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "count_allocations.hpp"  // g_allocations

using namespace modopt;

namespace {

Structure make(const std::string& spec) { return Structure(load_form(spec), ModuleParams{}); }

Structure picture(const std::string& text) { return Structure(form_from_picture(text, "form"), ModuleParams{}); }

std::vector<Eigen::Vector3d> random_forces(int n, std::mt19937& rng) {
  std::normal_distribution<double> f(0, 0.3);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) out.emplace_back(f(rng), f(rng), 0.4 + f(rng));
  return out;
}

// A dock wrench (second on first, dock frame, about the dock point) in S, about `point`.
Vector6 in_s(const Dock& d, const Vector6& local, const Eigen::Vector3d& point) {
  Vector6 w;
  w.head<3>() = d.frame * local.head<3>();
  w.tail<3>() = d.frame * local.tail<3>() + (d.point - point).cross(Eigen::Vector3d(w.head<3>()));
  return w;
}

double scale(const std::vector<Vector6>& loads) {
  double s = 0;
  for (const auto& l : loads) s = std::max(s, l.norm());
  return s;
}

const std::vector<std::string> kForms{"rect:2x5",
                                      "line:5",
                                      "corner:5",
                                      "square:3",
                                      "ring:4",
                                      "data/forms/l-10.txt",
                                      "data/forms/cross-20-asym.txt",
                                      "data/forms/t-10.txt",
                                      "data/forms/fig9-2.json"};

std::string form_source(const std::string& f) { return f.rfind("data/", 0) == 0 ? test::data_path(f.substr(5)) : f; }

}  // namespace

BOOST_AUTO_TEST_CASE(uniform_hover_loads_no_dock) {
  for (const auto& f : kForms) {
    const Structure s = make(form_source(f));
    const double mg = s.params().mass_kg * s.params().gravity_m_s2;
    const std::vector<Eigen::Vector3d> forces(s.size(), Eigen::Vector3d(0, 0, mg));
    const auto loads = module_loads(s, forces, Eigen::Vector3d::Zero());
    BOOST_TEST(scale(loads) < 1e-15, f);
    const DockLoadMap map(s, DockParams{});
    for (const auto& w : map.dock_wrenches(loads)) BOOST_TEST(w.norm() < 1e-14, f);
  }
}

BOOST_AUTO_TEST_CASE(module_loads_balance_the_motion_on_every_form) {
  std::mt19937 rng(11);
  for (const auto& f : kForms) {
    const Structure s = make(form_source(f));
    const auto loads = module_loads(s, random_forces(s.size(), rng), Eigen::Vector3d(0.3, -0.7, 1.9));
    const Vector6 total = cut_wrench(
        s, loads,
        [&] {
          std::vector<int> all(s.size());
          for (int i = 0; i < s.size(); ++i) all[i] = i;
          return all;
        }(),
        Eigen::Vector3d(0.2, -0.1, 0.05));
    BOOST_TEST(total.norm() < 1e-13 * scale(loads), f << ": " << total.transpose());
  }
}

BOOST_AUTO_TEST_CASE(buffered_loads_and_wrenches_are_the_one_shot_ones_and_allocate_nothing) {
  std::mt19937 rng(3);
  const Payload payload = payload_from_json(
      R"([{"mass_kg": 0.03, "cell": [1, 1]}, {"mass_kg": 0.01, "position_m": [0.2, 0.06, 0], "inertia_kg_m2": [1e-5, 2e-5, 3e-5]}])",
      "test");
  std::vector<Structure> forms;
  for (const auto& f : kForms) forms.push_back(make(form_source(f)));
  forms.emplace_back(load_form(test::data_path("forms/fig9-1.json")), ModuleParams{}, payload);  // Σxy ≠ 0, carriers
  for (const Structure& s : forms) {
    const ModuleLoads loads_of(s);
    const DockLoadMap map(s, DockParams{});
    std::vector<Vector6> loads, wrenches;
    DockLoadMap::Workspace work;
    for (int step = 0; step < 3; ++step) {
      const auto forces = random_forces(s.size(), rng);
      const Eigen::Vector3d w(0.3 * step, -0.7, 1.9);
      const long before = g_allocations;
      loads_of.compute(forces, w, loads);
      map.dock_wrenches(loads, wrenches, work);
      const long allocations = g_allocations - before;
      if (step > 0) BOOST_TEST(allocations == 0, s.form().name << " step " << step);
      const auto one_shot = module_loads(s, forces, w);
      BOOST_TEST((loads == one_shot), s.form().name);  // bit for bit
      BOOST_TEST((wrenches == map.dock_wrenches(one_shot)), s.form().name);
    }
  }
}

BOOST_AUTO_TEST_CASE(docks_across_every_straight_cut_carry_the_exact_cut_wrench) {
  std::mt19937 rng(5);
  for (const auto& f : kForms) {
    const Structure s = make(form_source(f));
    const DockLoadMap map(s, DockParams{});
    const auto loads = module_loads(s, random_forces(s.size(), rng), Eigen::Vector3d(-0.4, 0.2, 1.1));
    const auto wrenches = map.dock_wrenches(loads);
    const auto cuts = straight_cuts(s, map.docks());
    BOOST_TEST(!cuts.empty());
    for (const Cut& cut : cuts) {
      const std::set<int> side(cut.side.begin(), cut.side.end());
      const Eigen::Vector3d point(0.05, 0.02, 0);
      Vector6 through_docks = Vector6::Zero();
      for (const int e : cut.docks) {
        const Dock& d = map.docks()[e];
        through_docks += side.count(d.first) ? in_s(d, wrenches[e], point) : Vector6(-in_s(d, wrenches[e], point));
      }
      const Vector6 exact = cut_wrench(s, loads, cut.side, point);
      BOOST_TEST((through_docks - exact).norm() < 1e-10 * scale(loads), f << " cut " << cut.index);
    }
  }
}

BOOST_AUTO_TEST_CASE(on_forms_without_cycles_each_dock_carries_the_wrench_of_the_part_it_holds) {
  std::mt19937 rng(8);
  const std::vector<Structure> trees{make("line:6"), make("corner:5"), picture("###\n.#.\n.#.\n"),
                                     picture("#...\n####\n..#.\n")};
  for (const Structure& s : trees) {
    const auto loads = module_loads(s, random_forces(s.size(), rng), Eigen::Vector3d(0.5, 0.1, -0.8));
    DockParams flat, tall;
    flat.cage_height_m = 0.005, tall.cage_height_m = 0.4;
    const DockLoadMap a(s, flat), b(s, tall);
    BOOST_REQUIRE(static_cast<int>(a.docks().size()) == s.size() - 1);  // a tree
    const auto wa = a.dock_wrenches(loads), wb = b.dock_wrenches(loads);
    for (std::size_t e = 0; e < wa.size(); ++e) {
      BOOST_TEST((wa[e] - wb[e]).norm() < 1e-10 * scale(loads));  // statically determinate
      // The part on the first module's side once this dock is removed.
      const Dock& d = a.docks()[e];
      std::set<int> part{d.first};
      for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t g = 0; g < a.docks().size(); ++g) {
          if (g == e) continue;
          const int x = a.docks()[g].first, y = a.docks()[g].second;
          if (part.count(x) != part.count(y)) part.insert(part.count(x) ? y : x), grew = true;
        }
      }
      const Vector6 exact = cut_wrench(s, loads, {part.begin(), part.end()}, d.point);
      BOOST_TEST((in_s(d, wa[e], d.point) - exact).norm() < 1e-10 * scale(loads));
    }
  }
  // With a cycle the split depends on the docks' compliance (the 2x2 square, by its symmetry, not).
  const Structure square = make("rect:2x3");
  const auto loads = module_loads(square, random_forces(6, rng), Eigen::Vector3d(0.5, 0.1, -0.8));
  DockParams flat, tall;
  flat.cage_height_m = 0.005, tall.cage_height_m = 0.4;
  const auto wa = DockLoadMap(square, flat).dock_wrenches(loads), wb = DockLoadMap(square, tall).dock_wrenches(loads);
  double differ = 0;
  for (std::size_t e = 0; e < wa.size(); ++e) differ = std::max(differ, (wa[e] - wb[e]).norm());
  BOOST_TEST(differ > 1e-6 * scale(loads));
}

BOOST_AUTO_TEST_CASE(yaw_acceleration_gives_the_hand_written_tangential_and_centripetal_loads) {
  const Structure s = make("line:3");  // modules at x = -s, 0, +s
  const double sp = s.spacing_m(), m = s.params().mass_kg, mg = m * s.params().gravity_m_s2, push = 0.05;
  const std::vector<Eigen::Vector3d> forces{{0, -push, mg}, {0, 0, mg}, {0, push, mg}};
  const double w = 2.0;
  const auto loads = module_loads(s, forces, Eigen::Vector3d(0, 0, w));
  const double izz = s.inertia()(2, 2), alpha = 2 * sp * push / izz, own = s.params().inertia_kg_m2.z();
  // The module at +s: it needs m α s along y and m ω² s towards the centre, and I α about z.
  BOOST_TEST(loads[2][0] == -m * w * w * sp, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(loads[2][1] == m * alpha * sp - push, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(loads[2][5] == own * alpha, boost::test_tools::tolerance(1e-12));
  const DockLoadMap map(s, DockParams{});
  const auto wrenches = map.dock_wrenches(loads);
  const Dock& d = map.docks()[1];  // modules 1 -> 2, n = +x, t = +y
  BOOST_REQUIRE((d.first == 1 && d.second == 2));
  BOOST_TEST(wrenches[1][0] == m * w * w * sp, boost::test_tools::tolerance(1e-10));         // tension
  BOOST_TEST(wrenches[1][1] == push - m * alpha * sp, boost::test_tools::tolerance(1e-10));  // shear
  BOOST_TEST(wrenches[1][5] == -(own * alpha + sp / 2 * (m * alpha * sp - push)), boost::test_tools::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(outer_modules_hanging_from_the_middle_one_shear_and_peel_its_docks) {
  const Structure s = make("line:3");  // modules at x = -s, 0, +s; the middle one lifts all three
  const double sp = s.spacing_m(), mg = s.params().mass_kg * s.params().gravity_m_s2;
  const auto loads = module_loads(s, {{0, 0, 0}, {0, 0, 3 * mg}, {0, 0, 0}}, Eigen::Vector3d::Zero());
  BOOST_TEST(loads[2][2] == mg, boost::test_tools::tolerance(1e-12));  // at hover each must be held up
  const auto w = DockLoadMap(s, DockParams{}).dock_wrenches(loads);
  // Dock 1 -> 2 (n = +x, t = +y): the middle module holds the outer one with mg upwards at half a
  // cage from its centre: vertical shear mg and, about t, the moment that peels the upper magnets.
  BOOST_TEST(w[1][2] == -mg, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(w[1][4] == sp / 2 * mg, boost::test_tools::tolerance(1e-10));
  BOOST_TEST(std::abs(w[1][0]) + std::abs(w[1][1]) + std::abs(w[1][3]) + std::abs(w[1][5]) < 1e-15);
  // By the model: the upper magnets take M/(2h) of tension and all four a quarter of the shear.
  const DockParams p;
  const double upper = sp / 2 * mg / (2 * p.cage_height_m), shear = mg / 4;
  BOOST_TEST(dock_utilisation(w[1], sp, p) == upper / p.magnet_pull_n + shear / (p.magnet_friction * p.magnet_pull_n),
             boost::test_tools::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(utilisation_of_pull_peel_and_shear) {
  DockParams p;
  p.magnet_pull_n = 2.0, p.magnet_friction = 0.5, p.cage_height_m = 0.04;
  const double s = 0.1;
  Vector6 pull = Vector6::Zero(), peel = Vector6::Zero(), shear = Vector6::Zero(), press = Vector6::Zero();
  pull[0] = 1.0;    // each magnet pulled by 0.25 N
  peel[4] = 0.01;   // about t: the upper magnets pulled by M / (2h)
  shear[1] = 0.4;   // 0.1 N per magnet against μ P = 1 N
  press[0] = -3.0;  // compression opens nothing
  BOOST_TEST(dock_utilisation(pull, s, p) == 0.25 / 2.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(dock_utilisation(peel, s, p) == 0.01 / (2 * 0.04) / 2.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(dock_utilisation(shear, s, p) == 0.1 / 1.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(dock_utilisation(press, s, p) == 0.0);
  p.magnet_pull_n = -1;
  BOOST_TEST(test::contains(test::error_of([&] { p.validate(); }), "magnet_pull_n"));
}

BOOST_AUTO_TEST_CASE(loads_command_reports_every_dock_and_cut) {
  const auto hover = test::run_cli("loads --form rect:2x5 --config 0110000110 --trajectory hover:0.5 --json");
  BOOST_TEST(hover.exit_code == 0, hover.out);
  const auto h = nlohmann::json::parse(hover.out);
  BOOST_TEST(h["docks"].size() == 13u);                    // 2 x 4 along the rows and 5 between them
  BOOST_TEST(h["cuts"].size() == 5u);                      // 4 between columns, 1 between the rows
  BOOST_TEST(h["peak_utilisation"].get<double>() < 1e-9);  // uniform hover loads no dock

  const auto flight = test::run_cli("loads --form rect:2x5 --config 0110000110 --trajectory lissajous --json");
  BOOST_TEST(flight.exit_code == 0, flight.out);
  const auto f = nlohmann::json::parse(flight.out);
  double peak = 0;
  int worst = -1;
  for (std::size_t e = 0; e < f["docks"].size(); ++e)
    if (f["docks"][e]["peak_utilisation"].get<double>() > peak)
      peak = f["docks"][e]["peak_utilisation"], worst = static_cast<int>(e);
  BOOST_TEST(peak > 0.01);
  BOOST_TEST(f["worst_dock"].get<int>() == worst);
  BOOST_TEST(f["peak_utilisation"].get<double>() == peak);
  // Weaker magnets, the same loads: utilisation scales with 1/pull.
  const auto weak = nlohmann::json::parse(
      test::run_cli("loads --form rect:2x5 --config 0110000110 --trajectory lissajous --json --magnet-pull-n 0.25")
          .out);
  BOOST_TEST(weak["peak_utilisation"].get<double>() == 4 * peak, boost::test_tools::tolerance(1e-9));

  const std::string csv = test::scratch_path("loads-series.csv");
  std::filesystem::remove(csv);
  const auto series = test::run_cli("loads --form line:3 --config 000 --trajectory hover:0.1 --out " + csv);
  BOOST_TEST(series.exit_code == 0, series.out);
  // The stamp is simulate --out's of the same flight (its first line aside) and the magnets.
  const std::string flight_csv = test::scratch_path("loads-flight.csv");
  std::filesystem::remove(flight_csv);
  const auto flown_run =
      test::run_cli("simulate --form line:3 --config 000 --trajectory hover:0.1 --out " + flight_csv);
  BOOST_TEST(flown_run.exit_code == 0, flown_run.out);
  std::ifstream in(csv), flown(flight_csv);
  std::string got, header, flown_line;
  std::getline(in, got);
  BOOST_TEST(got == "# modopt loads time series v1");
  std::getline(flown, flown_line);
  int stamp_lines = 0;
  while (std::getline(flown, flown_line) && flown_line.rfind("# ", 0) == 0) {
    std::getline(in, got);
    BOOST_TEST(got == flown_line);
    ++stamp_lines;
  }
  BOOST_TEST(stamp_lines >= 7);  // form, modules, spacing, module, config, trajectory, simulation
  std::getline(in, got);
  BOOST_TEST(got == "# dock: " + DockParams{}.describe());
  std::getline(in, header);
  BOOST_TEST(header == "t_s,dock_0_1,dock_1_2");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  BOOST_TEST(rows == 20);  // 0.1 s at 200 Hz
  BOOST_TEST(test::run_cli("loads --form line:3 --config 000 --trajectory hover:0.1 --out " + csv).exit_code == 2);
  BOOST_TEST(test::run_cli("loads --form line:3 --config 000 --magnet-pull-n -1").exit_code == 2);
  // --out as simulate's: a FIFO is refused rather than blocking on it.
  const std::string fifo = test::scratch_path("loads-fifo");
  std::filesystem::remove(fifo);
  test::run_shell("mkfifo " + fifo);
  const auto refused =
      test::run_cli("loads --form line:3 --config 000 --trajectory hover:0.1 --overwrite --out " + fifo);
  BOOST_TEST(refused.exit_code == 2, refused.out);
  BOOST_TEST(test::contains(refused.out, "is a FIFO"), refused.out);
  std::filesystem::remove(fifo);
}
