#define BOOST_TEST_MODULE failure_summary
#include <boost/test/unit_test.hpp>

#include "modopt/search/failure_summary.hpp"
#include "modopt/search/search.hpp"

#include <regex>
#include <string>

using namespace modopt;
using namespace modopt::search;

namespace {

Row row(const std::string& bits, Outcome o, const std::string& reason, double t) {
  Row r;
  r.bits = bits, r.run.reason = reason, r.run.time_reached_s = t;
  r.run.finish(o, 0.0);
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(reason_class_drops_the_time_and_the_wrench_number) {
  BOOST_TEST(reason_class("allocation infeasible at t = 1.230000 s: wrench outside the reachable set in its lateral "
                          "(Fx, Fy, Mz) part") ==
             "allocation infeasible: wrench outside the reachable set in its lateral (Fx, Fy, Mz) part");
  BOOST_TEST(reason_class("tracking error beyond the divergence thresholds at t = 2.5e-01 s") ==
             "tracking error beyond the divergence thresholds");
  BOOST_TEST(reason_class("tracking error beyond the divergence thresholds at the end") ==
             "tracking error beyond the divergence thresholds");
  BOOST_TEST(reason_class("rk4: non-finite state or derivative in the step from t = 0.005000 s") ==
             "rk4: non-finite state or derivative in the step");
  BOOST_TEST(reason_class("wrench 12 infeasible: wrench outside") == "wrench infeasible: wrench outside");
  BOOST_TEST(reason_class("rank 4 < 6") == "rank 4 < 6");
  // The dual active set's certificate names its constraint by index (adversarial finding 10).
  BOOST_TEST(reason_class("allocation infeasible at t = 0.005000 s: no distribution in the box keeps every dock "
                          "within utilisation 0.1 (Farkas certificate: inequality 17 cannot hold with the active "
                          "ones)") ==
             "allocation infeasible: no distribution in the box keeps every dock within "
             "utilisation 0.1 (Farkas certificate: an inequality cannot hold with the active "
             "ones)");
  BOOST_TEST(reason_class("equality 3 contradicts the earlier ones") == "an equality contradicts the earlier ones");
  // A dock overload's utilisation differs from run to run (adversarial finding: 14 classes of 56).
  BOOST_TEST(reason_class("dock 0-1 at utilisation 0.020000000000000125 (limit 0.02) at t = 1.230000 s") ==
             "dock 0-1 beyond its utilisation limit");
  // The limit's digits follow the utilisation's (numbers_apart): one class for both.
  BOOST_TEST(reason_class("dock 0-1 at utilisation 0.09 (limit 0.0866667) at t = 1 s") ==
             reason_class("dock 0-1 at utilisation 0.0866666666668 (limit 0.0866666666667) at t = 2 s"));
  // SUNDIALS writes its own time: 15 classes of one reason before.
  BOOST_TEST(reason_class("cvode: CVode returned CV_TOO_MUCH_WORK (At t = 0.00503746, mxstep steps taken before "
                          "reaching tout.)") ==
             "cvode: CVode returned CV_TOO_MUCH_WORK (At t, mxstep steps taken before reaching tout.)");
}

// The classes as the regular expressions that say what reason_class drops, applied by
// std::regex_replace (the oracle), on reasons near every edge of the scan.
BOOST_AUTO_TEST_CASE(reason_class_is_the_regular_expressions_replacement) {
  const std::regex time(R"( (at|from) t = [-+0-9.eE]+ s| at the end)"), wrench(R"(^wrench [0-9]+ )"),
      index(R"((in)?equality [0-9]+)"), sundials(R"(At t = [-+0-9.eE]+)");
  for (const std::string reason : {"",
                                   " at t = 1 s",
                                   "at t = 1 s",
                                   " at t =  1 s",
                                   " at t = s",
                                   " at t = 1.5",
                                   " at t = 1.5 x s",
                                   " from t = -1.5e+05 s",
                                   " from t = 1.5E-3 s: tail",
                                   "x at t = 1.0 sx",
                                   " at t = 1 s at t = 2 s",
                                   " at t = 1 s at the end",
                                   " at the end at the end",
                                   " at the en",
                                   "a at the endless",
                                   " at t = . s",
                                   "wrench 12 infeasible",
                                   "wrench 12",
                                   "wrench  12 x",
                                   "wrench 1 2 x",
                                   "wrench x",
                                   "wrench 3 at t = 1 s x",
                                   "a wrench 12 x",
                                   "wrench 7 at the end",
                                   " at t = 1 swrench 3 x",
                                   "inequality 12 cannot hold",
                                   "inequality 12",
                                   "inequality x",
                                   "inequality  12",
                                   "an equality 3 contradicts",
                                   "inequality 1 equality 2 inequality",
                                   "(At t = 0.00503746, mxstep",
                                   "At t = ",
                                   "At t = 1e-3 s",
                                   "xAt t = -2.5E+01,",
                                   "allocation iteration_limit at t = 0.005000 s: "
                                   "iteration limit in the vertical (Fz, Mx, My) part"}) {
    const std::string expected = std::regex_replace(
        std::regex_replace(std::regex_replace(std::regex_replace(reason, time, ""), sundials, "At t"), index,
                           "an $1equality"),
        wrench, "wrench ");
    BOOST_TEST(reason_class(reason) == expected, "reason '" << reason << "'");
  }
}

BOOST_AUTO_TEST_CASE(summary_counts_by_outcome_and_reason_and_finds_the_earliest_and_longest) {
  FailureSummary f;
  f.add(row("0011", Outcome::completed, "", 10));
  f.add(row("0000", Outcome::infeasible, "allocation infeasible at t = 0.500000 s: x", 0.5));
  f.add(row("0001", Outcome::infeasible, "allocation infeasible at t = 0.000000 s: x", 0.0));
  f.add(row("0010", Outcome::diverged, "tracking error beyond the divergence thresholds at t = 3.000000 s", 3.0));
  f.add(row("0100", Outcome::pruned_singular, "rank 5 < 6", 0.0));
  f.add(row("1000", Outcome::stopped_at_bound, "effort exceeded the bound", 9.0));
  BOOST_TEST(f.failed == 5);
  BOOST_TEST(f.by_outcome.at("infeasible") == 2);
  BOOST_TEST(f.by_outcome.at("diverged") == 1);
  BOOST_TEST(f.by_outcome.at("pruned-singular") == 1);
  BOOST_TEST(f.by_outcome.count("completed") == 0u);
  BOOST_TEST(f.by_reason.at("allocation infeasible: x") == 2);
  // Pruned and bound-stopped rows are not runs that failed: 1000 ran furthest but is not the longest.
  BOOST_REQUIRE(f.earliest_failure && f.longest_run);
  BOOST_TEST(f.earliest_failure->config == "0001");
  BOOST_TEST(f.earliest_failure->time_reached_s == 0.0);
  BOOST_TEST(f.longest_run->config == "0010");
  BOOST_TEST(f.longest_run->time_reached_s == 3.0);
}

// Without a failed run there is no earliest failure and no longest run (not an empty config
// beside a NaN time).
BOOST_AUTO_TEST_CASE(no_failed_run_leaves_the_earliest_and_longest_empty) {
  FailureSummary f;
  f.add(row("0100", Outcome::pruned_singular, "rank 5 < 6", 0.0));
  f.add(row("1000", Outcome::stopped_at_bound, "effort exceeded the bound", 9.0));
  BOOST_TEST(f.failed == 2);
  BOOST_TEST(!f.earliest_failure.has_value());
  BOOST_TEST(!f.longest_run.has_value());
}

BOOST_AUTO_TEST_CASE(reason_classes_past_the_limit_count_as_other) {
  FailureSummary f;
  const long rows = 40;
  for (long j = 0; j < rows; ++j) f.add(row("0", Outcome::solver_failure, "Ipopt: code " + std::to_string(j), 1));
  BOOST_TEST(f.by_reason.size() == FailureSummary::kMaxReasonClasses);
  long total = 0;
  for (const auto& [reason, count] : f.by_reason) total += count;
  BOOST_TEST(total == rows);
  BOOST_TEST(f.by_reason.at(FailureSummary::kOtherReasons) == rows - long(FailureSummary::kMaxReasonClasses - 1));
}
