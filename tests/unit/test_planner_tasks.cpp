#define BOOST_TEST_MODULE planner_tasks
#include <boost/test/unit_test.hpp>

#include "modopt/piecewise_polynomial.hpp"
#include "modopt/sampled_trajectory.hpp"
#include "modopt/trajectory.hpp"
#include "modopt/trajectory_file.hpp"
#include "modopt/waypoint_trajectory.hpp"
#include "test_support.hpp"

#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <set>

using namespace modopt;
using boost::test_tools::tolerance;

namespace {

std::string task_error(const std::string& json) {
  return test::error_of([&] { trajectory_from_json(json, "task.json"); });
}

}  // namespace

BOOST_AUTO_TEST_CASE(passes_every_point_at_its_time_and_starts_and_ends_at_rest) {
  const auto t = load_trajectory(test::data_path("trajectories/waypoints-box.json"));
  BOOST_TEST(t->name() == "waypoints-box");
  BOOST_TEST(t->duration_s() == 8.0);
  const double times[] = {0, 1.5, 3, 4.5, 6, 8};
  const double points[][3] = {{0, 0, 0}, {0, 0, 0.5}, {1.5, 0, 0.5}, {1.5, 1, 0.5}, {0, 1, 0.5}, {0, 0, 0}};
  for (int i = 0; i < 6; ++i)
    for (int a = 0; a < 3; ++a) BOOST_TEST(t->sample(times[i]).position[a] + 1 == points[i][a] + 1, tolerance(1e-12));
  for (const double end : {0.0, 8.0}) {
    BOOST_TEST(t->sample(end).velocity.norm() < 1e-12);
    BOOST_TEST(t->sample(end).acceleration.norm() < 1e-12);
    BOOST_TEST(t->sample(end).angular_velocity.norm() < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(derivatives_and_yaw_agree_with_finite_differences) {
  const auto t = load_trajectory(test::data_path("trajectories/waypoints-box.json"));
  const double h = 1e-5;
  for (double at = 0.2; at < 7.9; at += 0.37) {
    const TrajectoryPoint p = t->sample(at), before = t->sample(at - h), after = t->sample(at + h);
    BOOST_TEST(((after.position - before.position) / (2 * h) - p.velocity).norm() < 1e-7);
    BOOST_TEST(((after.velocity - before.velocity) / (2 * h) - p.acceleration).norm() < 1e-6);
    BOOST_TEST((t->position(at) - p.position).norm() == 0);
    // Ṙ = R [Ω]x: for R* = Rz(ψ), Ω = (0, 0, ψ̇) and R*ᵀ Ṙ* = [Ω]x.
    const Eigen::Matrix3d omega_hat = p.attitude.transpose() * (after.attitude - before.attitude) / (2 * h);
    BOOST_TEST(omega_hat(1, 0) == p.angular_velocity.z(), tolerance(1e-6));
    BOOST_TEST(std::abs(p.attitude.determinant() - 1) < 1e-12);
    BOOST_TEST((after.angular_velocity - before.angular_velocity).z() / (2 * h) == p.angular_acceleration.z(),
               tolerance(1e-5));
  }
}

BOOST_AUTO_TEST_CASE(each_axis_is_the_minimum_snap_of_its_coordinates) {
  const auto t = trajectory_from_json(
      R"({"type":"waypoints","points":[[0,1,2],[1,3,2],[4,0,1]],"times_s":[0,2,5],"end_velocity_m_s":[0.5,0,0]})", "w");
  const PiecewisePolynomial x = min_snap({0, 2, 5}, {0, 1, 4}, {}, {0.5, 0, 0});
  const PiecewisePolynomial y = min_snap({0, 2, 5}, {1, 3, 0});
  for (double at = 0; at <= 5; at += 0.25) {
    BOOST_TEST(t->sample(at).position.x() == x.eval(at));
    BOOST_TEST(t->sample(at).velocity.y() == y.eval(at, 1));
    BOOST_TEST(t->sample(at).position.z() == min_snap({0, 2, 5}, {2, 2, 1}).eval(at));
  }
  BOOST_TEST(t->sample(5).velocity.x() == 0.5, tolerance(1e-9));
  BOOST_TEST(t->sample(0).attitude.isIdentity());  // no yaw given: R* = I
}

BOOST_AUTO_TEST_CASE(speed_gives_times_by_length_and_a_longer_duration_hovers_at_the_end) {
  const auto t = trajectory_from_json(
      R"({"type":"waypoints","points":[[0,0,0],[3,0,0],[3,4,0]],"speed_m_s":0.5,"duration_s":20})", "w");
  BOOST_TEST(t->duration_s() == 20.0);
  BOOST_TEST(t->sample(6.0).position.x() == 3.0, tolerance(1e-12));   // 3 m at 0.5 m/s
  BOOST_TEST(t->sample(14.0).position.y() == 4.0, tolerance(1e-12));  // then 4 m more
  BOOST_TEST((t->sample(17.0).position - Eigen::Vector3d(3, 4, 0)).norm() < 1e-12);
  BOOST_TEST(t->sample(17.0).velocity.norm() < 1e-12);
  // Two points at a mean 0.5 m/s: rest to rest, the speed peaks at 35/16 of the mean, midway.
  const auto two = trajectory_from_json(R"({"type":"waypoints","points":[[0,0,0],[0,3,0]],"speed_m_s":0.5})", "w");
  BOOST_TEST(two->duration_s() == 6.0, tolerance(1e-15));
  BOOST_TEST(two->sample(3.0).velocity.y() == 0.5 * 35 / 16, tolerance(1e-9));
  BOOST_TEST(t->signature() !=
             trajectory_from_json(
                 R"({"type":"waypoints","points":[[0,0,0],[3,0,0],[3,4,0]],"speed_m_s":0.5,"duration_s":21})", "w")
                 ->signature());
}

BOOST_AUTO_TEST_CASE(bad_waypoint_tasks_are_named) {
  BOOST_TEST(test::contains(task_error(R"({"type":"waypoint","points":[[0,0,0]]})"),
                            "unknown trajectory type \"waypoint\" (lissajous, hover, helix, yaw, waypoints)"));
  BOOST_TEST(test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1,0,0]],"time_s":[0,1]})"),
                            "unknown field \"time_s\" for a waypoints trajectory (known: points, times_s"));
  BOOST_TEST(
      test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0]],"times_s":[0]})"), "at least 2 points"));
  BOOST_TEST(test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1,0,0],[2,0,0]],"times_s":[0,2,2]})"),
                            "point 3 at 2 s is not after point 2"));
  BOOST_TEST(
      test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1,0,0]],"times_s":[1,2]})"), "start at 0"));
  BOOST_TEST(test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1,0,0]],"times_s":[0,1,2]})"),
                            "3 times for 2 points"));
  BOOST_TEST(test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[0,0,0]],"speed_m_s":1})"),
                            "points 1 and 2 coincide"));
  BOOST_TEST(test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1,0,0]]})"), "give times_s"));
  BOOST_TEST(
      test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1,0,0]],"speed_m_s":-1})"), "speed_m_s"));
  BOOST_TEST(
      test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1,0,0]],"times_s":[0,1],"yaw_rad":[0]})"),
                     "1 angles for 2 points"));
  BOOST_TEST(
      test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1,0,0]],"times_s":[0,2],"duration_s":1})"),
                     "ends before the last point"));
  BOOST_TEST(test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1,0,0]],"times_s":[0,2],)"
                                       R"("end_velocity_m_s":[1,0,0],"duration_s":3})"),
                            "end at rest"));
  BOOST_TEST(test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1e9,0,0]],"times_s":[0,1e-300]})"),
                            "too close for the distances"));
  BOOST_TEST(test::contains(task_error(R"({"type":"waypoints","points":[[0,0,0],[1,0,0]],"times_s":[0,2e5]})"),
                            "beyond the limit of 100000 s"));
  BOOST_TEST(test::contains(task_error(R"({"type":"waypoints","points":[0,1]})"), "must be a list of 3 numbers"));
}

BOOST_AUTO_TEST_CASE(a_structure_flies_a_waypoint_task) {
  const auto r = test::run_cli("simulate --form rect:2x5 --config 0110000110 --trajectory " +
                               test::data_path("trajectories/waypoints-box.json") + " --json");
  BOOST_TEST(r.exit_code == 0, r.out);
  BOOST_TEST(test::contains(r.out, "\"outcome\": \"completed\""), r.out);
}

namespace {

std::string csv_error(const std::string& text) {
  return test::error_of([&] { sampled_trajectory_from_csv(text, "plan.csv"); });
}

}  // namespace

BOOST_AUTO_TEST_CASE(samples_with_velocities_are_followed_with_the_planners_derivatives) {
  const auto t = load_trajectory(test::data_path("trajectories/sampled-arc.csv"));
  BOOST_TEST(t->duration_s() == 4.0, tolerance(1e-12));
  BOOST_TEST(test::contains(t->signature(), "interpolation=hermite3"));
  // Between the samples the quarter circle of radius 1 about (0, 1) is kept to well under a mm.
  for (double at = 0; at <= 4; at += 0.013) {
    const TrajectoryPoint p = t->sample(at);
    BOOST_TEST(std::abs((p.position.head<2>() - Eigen::Vector2d(0, 1)).norm() - 1) < 1e-4);
    BOOST_TEST(p.position.z() == 0.3, tolerance(1e-12));
  }
  const double th = M_PI / 2 * (3 * 0.25 - 2 * 0.125), dth = M_PI / 2 * (6 * 0.5 - 6 * 0.25) / 4;  // at t = 2
  BOOST_TEST(t->sample(2.0).velocity.x() == std::cos(th) * dth, tolerance(1e-8));
  BOOST_TEST(t->sample(2.0).angular_velocity.z() == dth, tolerance(1e-3));  // yaw by the spline of its samples
}

BOOST_AUTO_TEST_CASE(positions_alone_use_the_not_a_knot_spline_and_times_start_at_the_first_sample) {
  const auto t =
      sampled_trajectory_from_csv("# a plan\nt, x, y, z\n10, 0, 0, 1\n10.5, 1, 0, 1\n11, 2, 1, 1\n12, 3, 3, 1\n", "p");
  BOOST_TEST(t->duration_s() == 2.0);
  const PiecewisePolynomial x = cubic_spline({0, 0.5, 1, 2}, {0, 1, 2, 3});
  for (double at = 0; at <= 2; at += 0.1) {
    BOOST_TEST(t->sample(at).position.x() == x.eval(at));
    BOOST_TEST(t->sample(at).acceleration.x() == x.eval(at, 2));
  }
  BOOST_TEST(test::contains(t->signature(), "interpolation=cubic-spline"));
  const auto q =
      sampled_trajectory_from_csv("t,x,y,z,vx,vy,vz,ax,ay,az\n0,0,0,0,0,0,0,0,0,0\n1,1,0,0,1,0,0,2,0,0\n", "q");
  BOOST_TEST(q->sample(1.0).acceleration.x() == 2.0, tolerance(1e-10));
  BOOST_TEST(test::contains(q->signature(), "interpolation=hermite5"));
  BOOST_TEST(q->signature() != sampled_trajectory_from_csv("t,x,y,z,vx,vy,vz,ax,ay,az\n0,0,0,0,0,0,0,0,0,0\n"
                                                           "1,1,0,0,1,0,0,2.0000001,0,0\n",
                                                           "q")
                                   ->signature());
}

BOOST_AUTO_TEST_CASE(column_names_are_read_in_any_case_as_a_wrench_file_s_are) {
  const std::string rows = "0,0,0,1,0,0,0,0\n1,1,0,1,1,0,0,0.5\n2,2,1,1,1,1,0,1\n";
  const auto lower = sampled_trajectory_from_csv("t,x,y,z,vx,vy,vz,yaw\n" + rows, "p");
  const auto mixed = sampled_trajectory_from_csv("T, X ,y,Z,VX,vY,Vz,YAW\n" + rows, "p");
  BOOST_TEST(mixed->signature() == lower->signature());
  for (double at = 0; at <= 2; at += 0.25) BOOST_TEST(mixed->sample(at).position == lower->sample(at).position);
  BOOST_TEST(test::contains(csv_error("t,x,y,z,X\n"), "column 'x' appears twice"));
}

BOOST_AUTO_TEST_CASE(bad_samples_are_named_with_their_line) {
  BOOST_TEST(test::contains(csv_error("t,x,y\n0,0,0\n"), "plan.csv:1: the header has no column 'z'"));
  BOOST_TEST(test::contains(csv_error("t,x,y,z,w\n"), "unknown column 'w' (known: t, x, y, z, vx"));
  BOOST_TEST(test::contains(csv_error("t,x,y,z,x\n"), "column 'x' appears twice"));
  BOOST_TEST(test::contains(csv_error("t,x,y,z,vx\n"), "give all of vx, vy, vz or none"));
  BOOST_TEST(test::contains(csv_error("t,x,y,z,ax,ay,az\n"), "accelerations need the velocities"));
  BOOST_TEST(test::contains(csv_error("t,x,y,z\n0,0,0,0\n1,1,1\n"), "plan.csv:3: 3 fields, but the header names 4"));
  BOOST_TEST(test::contains(csv_error("t,x,y,z\n0,0,0,0\n1,1,,1\n"), "plan.csv:3: column 'y' is empty"));
  BOOST_TEST(test::contains(csv_error("t,x,y,z\n0,0,0,0\n1,1,nan,1\n"),
                            "plan.csv:3: y: 'nan' is not a finite decimal number"));
  BOOST_TEST(test::contains(csv_error("t,x,y,z\n0,0,0,0\n# skip\n0.5,1,1,1\n0.5,1,1,1\n"),
                            "plan.csv:5: t = 0.5 is not after t = 0.5 on line 4"));
  BOOST_TEST(test::contains(csv_error("t,x,y,z\n0,0,0,0\n"), "1 samples; a task needs at least 2"));
  BOOST_TEST(test::contains(csv_error("# nothing\n"), "no header line"));
  BOOST_TEST(test::contains(csv_error("t,x,y,z\n0,0,0,0\n2e5,0,0,0\n"), "beyond the limit of 100000 s"));
  BOOST_TEST(test::contains(test::error_of([] { load_trajectory("/nonexistent/plan.csv"); }), "cannot read"));
}

BOOST_AUTO_TEST_CASE(a_structure_flies_a_sampled_task) {
  const auto r = test::run_cli("simulate --form rect:2x5 --config 0110000110 --trajectory " +
                               test::data_path("trajectories/sampled-arc.csv") + " --json");
  BOOST_TEST(r.exit_code == 0, r.out);
  BOOST_TEST(test::contains(r.out, "\"outcome\": \"completed\""), r.out);
}

BOOST_AUTO_TEST_CASE(every_trajectory_file_keeps_its_name) {
  for (const char* type : {"lissajous", "hover", "helix", "yaw"})
    BOOST_TEST(
        trajectory_from_json("{\"type\":\"" + std::string(type) + "\",\"name\":\"mine\"}", "f.json")->name() == "mine",
        type);
  BOOST_TEST(trajectory_from_json(R"({"type":"hover"})", "f.json")->name() == "f.json");
}

BOOST_AUTO_TEST_CASE(every_shipped_trajectory_loads_and_each_file_type_has_an_example) {
  std::set<std::string> types;
  for (const auto& entry : std::filesystem::directory_iterator(test::data_path("trajectories"))) {
    const auto t = load_trajectory(entry.path().string());
    BOOST_TEST(t->duration_s() > 0, entry.path());
    types.insert(t->signature().substr(0, t->signature().find(' ')));
  }
  for (const char* type : {"lissajous", "hover", "helix", "yaw", "waypoints", "sampled"})
    BOOST_TEST(types.count(type) == 1, type);
}
