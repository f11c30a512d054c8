#define BOOST_TEST_MODULE failure_summary
#include <boost/test/unit_test.hpp>

#include "modopt/search/failure_summary.hpp"
#include "modopt/search/search.hpp"

#include <string>

using namespace modopt;
using namespace modopt::search;

namespace {

Row row(const std::string& bits, Outcome o, const std::string& reason, double t) {
  Row r;
  r.bits = bits, r.reason = reason, r.time_reached_s = t;
  r.finish(o, 0.0);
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
  BOOST_TEST(f.earliest_config == "0001");
  BOOST_TEST(f.earliest_failure_s == 0.0);
  BOOST_TEST(f.longest_config == "0010");
  BOOST_TEST(f.longest_run_s == 3.0);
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
