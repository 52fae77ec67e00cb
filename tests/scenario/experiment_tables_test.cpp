// The experiment tables' statistics: paired differences with Student's t interval against a hand
// computation, common random numbers, and summary.json's `cases` and `paired`.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/random.h"
#include "scenario/experiment.h"

namespace teletwin {
namespace {
namespace fs = std::filesystem;

TrialRecord Rec(const std::string& c, int subject, int trial, bool ok, double t) {
  TrialRecord r;
  r.case_id = c;
  r.subject = subject;
  r.trial = trial;
  r.success = ok;
  r.time_s = t;
  r.metrics["m"] = t * 2;
  return r;
}

TEST(ExperimentTables, StudentQuantilesAreTheTablesAndTendToTheNormal) {
  EXPECT_DOUBLE_EQ(StudentT975(1), 12.706);
  EXPECT_DOUBLE_EQ(StudentT975(10), 2.228);
  EXPECT_DOUBLE_EQ(StudentT975(30), 2.042);
  EXPECT_NEAR(StudentT975(60), 2.000, 1e-12);
  EXPECT_NEAR(StudentT975(1000000), 1.960, 1e-3);
  for (int df = 1; df < 500; ++df) EXPECT_GE(StudentT975(df), StudentT975(df + 1)) << df;
}

TEST(ExperimentTables, PairedDifferenceMatchesAHandComputation) {
  // differences 1, 2, 3 (pairs by subject and trial); a failed trial and an unpaired one are left out
  std::vector<TrialRecord> r = {Rec("b", 0, 0, true, 10), Rec("b", 0, 1, true, 11), Rec("b", 1, 0, true, 12),
                                Rec("b", 1, 1, false, 0),  Rec("a", 0, 0, true, 11), Rec("a", 0, 1, true, 13),
                                Rec("a", 1, 0, true, 15),  Rec("a", 1, 1, true, 20), Rec("a", 2, 0, true, 30)};
  const PairedDifference p = ComparePaired(r, {"a", "b"});
  EXPECT_EQ(p.n, 3);
  EXPECT_DOUBLE_EQ(p.mean_diff_s, 2.0);
  // sd = 1, half width = t(2) x 1 / sqrt(3) = 4.303 / 1.7320508
  EXPECT_NEAR(p.ci95_hi_s - 2.0, 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(2.0 - p.ci95_lo_s, 4.303 / std::sqrt(3.0), 1e-12);
  // one pair: no interval
  const PairedDifference one = ComparePaired({Rec("b", 0, 0, true, 1), Rec("a", 0, 0, true, 2)}, {"a", "b"});
  EXPECT_EQ(one.n, 1);
  EXPECT_TRUE(std::isnan(one.ci95_lo_s));
}

TEST(ExperimentTables, PairedMetricCountsEveryTrialThatReportsIt) {
  // a metric's comparison pairs trials whether or not they succeeded, and leaves out those that
  // do not report it: differences 0.5, 1.5 (the failed pair counts, the one without the metric not)
  auto with = [](TrialRecord r, double v) {
    r.metrics["teleop.tracking_rms_m"] = v;
    return r;
  };
  std::vector<TrialRecord> r = {with(Rec("b", 0, 0, true, 10), 1.0), with(Rec("b", 0, 1, false, 0), 2.0), Rec("b", 1, 0, true, 9),
                                with(Rec("a", 0, 0, true, 12), 1.5), with(Rec("a", 0, 1, true, 13), 3.5),
                                with(Rec("a", 1, 0, true, 11), 7.0)};
  const PairedDifference p = ComparePaired(r, {"a", "b", "teleop.tracking_rms_m"});
  EXPECT_EQ(p.n, 2);
  EXPECT_DOUBLE_EQ(p.mean_diff_s, 1.0);
  // sd = sqrt(0.5), half width = t(1) x sd / sqrt(2) = 12.706 x 0.5
  EXPECT_NEAR(p.ci95_hi_s - 1.0, 12.706 * 0.5, 1e-12);
  // the time comparison of the same records: the pairs where both succeeded, (0, 0) and (1, 0): 2 and 2
  EXPECT_EQ(ComparePaired(r, {"a", "b"}).n, 2);
  EXPECT_DOUBLE_EQ(ComparePaired(r, {"a", "b"}).mean_diff_s, 2.0);
}

TEST(ExperimentTables, PairedSeedsAreTheSameInEveryCaseAndDifferBetweenTrials) {
  EXPECT_EQ(PairedTrialSeed(7, 2, 3), PairedTrialSeed(7, 2, 3));
  EXPECT_NE(PairedTrialSeed(7, 2, 3), PairedTrialSeed(7, 2, 4));
  EXPECT_NE(PairedTrialSeed(7, 2, 3), PairedTrialSeed(7, 3, 3));
  EXPECT_NE(PairedTrialSeed(7, 2, 3), PairedTrialSeed(8, 2, 3));
  EXPECT_NE(TrialSeed(7, "a", 2, 3), TrialSeed(7, "b", 2, 3));  // the unpaired form hashes the case
}

TEST(ExperimentTables, SummaryHasCasesAndPaired) {
  const fs::path dir = fs::path(TELETWIN_TEST_BINARY_DIR) / "experiment_tables";
  fs::remove_all(dir);
  std::vector<TrialRecord> r;
  Rng rng(3, "tables");
  for (int s = 0; s < 3; ++s)
    for (int t = 0; t < 4; ++t) {
      const double base = rng.Uniform(10, 20);
      r.push_back(Rec("b", s, t, true, base));
      r.push_back(Rec("a", s, t, true, base + 1.5));
    }
  ExperimentOptions o;
  o.out_dir = dir.string();
  WriteExperimentTables(dir.string(), "test", o, r, {{"a", "b"}});
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["paired"].size(), 1u);
  EXPECT_EQ(j["paired"][0]["case"], "a");
  EXPECT_EQ(j["paired"][0]["baseline"], "b");
  EXPECT_EQ(j["paired"][0]["n"], 12);
  EXPECT_NEAR(j["paired"][0]["mean_diff_s"].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(j["paired"][0]["ci95_s"][0].get<double>(), 1.5, 1e-9);  // a constant difference: zero width
  EXPECT_NEAR(j["paired"][0]["ci95_s"][1].get<double>(), 1.5, 1e-9);
  ASSERT_EQ(j["cases"].size(), 2u);
  EXPECT_EQ(j["cases"][0]["trials"], 12);
  std::vector<double> times;
  for (const auto& x : r)
    if (x.case_id == "b") times.push_back(x.time_s);
  EXPECT_EQ(j["cases"][0]["case"], "b");  // cases in first-seen order
  EXPECT_DOUBLE_EQ(j["cases"][0]["time_median_s"].get<double>(), Median(times));
  EXPECT_DOUBLE_EQ(j["cases"][0]["metrics_median"]["m"].get<double>(), 2 * Median(times));
  EXPECT_NEAR(j["cases"][1]["time_median_s"].get<double>(), Median(times) + 1.5, 1e-12);
}

}  // namespace
}  // namespace teletwin
