// The progress ETA's arithmetic (harness/progress.h, EtaModel) against sums worked out by hand.
#include "wsd/harness/progress.h"

#include <gtest/gtest.h>

#include <vector>

namespace wsd {
namespace {

TEST(EtaModelTest, RunsOfOneFamilyAndOneEstimateGiveTheMeanTimeTimesTheRunsLeft) {
  const std::vector<RunWork> work(5, RunWork{1.0, ""});
  EtaModel eta(work);
  eta.Finished(work[0], 2.0);
  eta.Finished(work[1], 4.0);
  const EtaModel::Estimate estimate = eta.Left(work[2], 1.0);
  EXPECT_DOUBLE_EQ(estimate.next_run, 3.0);                        // the mean of 2 s and 4 s
  EXPECT_DOUBLE_EQ(estimate.seconds_left, 3 * 3.0 - 1.0);          // 3 runs left, 1 s of the next one done
  EXPECT_DOUBLE_EQ(eta.Left(work[2], 5.0).seconds_left, 2 * 3.0);  // the next run counts at most its estimate
}

TEST(EtaModelTest, EachFamilyKeepsItsRateAndAnUnseenFamilyTakesTheRateOfAllFinishedRuns) {
  // a: 1 operation a run, 1 s each; b: 10 operations, the one finished took 5 s; c: not seen yet.
  const std::vector<RunWork> work = {{1, "a"}, {1, "a"}, {10, "b"}, {20, "b"}, {1, "a"}, {4, "c"}};
  EtaModel eta(work);
  eta.Finished(work[0], 1.0);
  eta.Finished(work[1], 1.0);
  eta.Finished(work[2], 5.0);
  const EtaModel::Estimate estimate = eta.Left(work[3], 0.0);
  const double all = 7.0 / 12.0;  // seconds per operation over every finished run
  EXPECT_DOUBLE_EQ(estimate.next_run, 20 * 0.5);
  EXPECT_DOUBLE_EQ(estimate.seconds_left, 20 * 0.5 + 1 * 1.0 + 4 * all);
}

TEST(EtaModelTest, NothingFinishedGivesNoEstimate) {
  const std::vector<RunWork> work(3, RunWork{1.0, ""});
  const EtaModel eta(work);
  EXPECT_DOUBLE_EQ(eta.Left(work[0], 0.0).seconds_left, 0.0);
}

}  // namespace
}  // namespace wsd
