#include "wsd/moments/monte_carlo_backend.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/exact_backend.h"

namespace wsd {
namespace {

TEST(MonteCarloBackendTest, StandardErrorsAreCalibrated) {
  // Over independent seeds, z = (m̂ − m) / stderr must have mean ≈ 0 and variance ≈ 1.
  const Chain chain = ResolveRobot("planar-3");
  const MomentSet exact = ExactBackend().Compute(chain, 3).moments;
  double sum = 0.0, square = 0.0;
  int count = 0;
  for (int seed = 1; seed <= 40; ++seed) {
    const MomentSet m = MonteCarloBackend(20000, seed, Sampler::kPseudo).Compute(chain, 3).moments;
    for (int i = 1; i < m.size(); ++i) {
      const double z = (m.values()[i] - exact.values()[i]) / m.standard_errors()[i];
      sum += z;
      square += z * z;
      ++count;
    }
  }
  // Moments of one seed are correlated, so the effective count is below `count`; bounds are loose.
  EXPECT_NEAR(sum / count, 0.0, 0.15);
  EXPECT_NEAR(square / count, 1.0, 0.25);
}

TEST(MonteCarloBackendTest, ResultDependsOnSeedNotOnThreadCount) {
  const Chain chain = ResolveRobot("ur10e");
  setenv("WSD_THREADS", "1", 1);
  const MomentSet one = MonteCarloBackend(300000, 9, Sampler::kPseudo).Compute(chain, 2).moments;
  setenv("WSD_THREADS", "3", 1);
  const MomentSet three = MonteCarloBackend(300000, 9, Sampler::kPseudo).Compute(chain, 2).moments;
  unsetenv("WSD_THREADS");
  EXPECT_EQ(one.values(), three.values());
  const MomentSet other = MonteCarloBackend(300000, 10, Sampler::kPseudo).Compute(chain, 2).moments;
  EXPECT_NE(one.values(), other.values());
}

TEST(MonteCarloBackendTest, SobolIsUnbiasedAndMoreAccurateThanPseudo) {
  // Randomised QMC: averaged over shifts it is unbiased, and its spread over shifts is well below
  // the pseudo-random stderr at the same N.
  const Chain chain = ResolveRobot("planar-2");
  const MomentSet exact = ExactBackend().Compute(chain, 2).moments;
  const int index = exact.basis().Index(0, 2);
  double mean = 0.0, square = 0.0;
  const int shifts = 20;
  for (int seed = 1; seed <= shifts; ++seed) {
    const double error = MonteCarloBackend(1 << 14, seed, Sampler::kSobol).Compute(chain, 2).moments.values()[index] -
                         exact.values()[index];
    mean += error / shifts;
    square += error * error / shifts;
  }
  const double pseudo_se =
      MonteCarloBackend(1 << 14, 1, Sampler::kPseudo).Compute(chain, 2).moments.standard_errors()[index];
  EXPECT_LT(std::sqrt(square), 0.3 * pseudo_se);
  EXPECT_LT(std::fabs(mean), 3.0 * std::sqrt(square / shifts) + 1e-12);
}

TEST(MonteCarloBackendTest, SampleWorkspaceMatchesExactMean) {
  const Chain chain = ResolveRobot("ur10e");
  const Eigen::MatrixXd points = SampleWorkspace(chain, 400000, 3);
  const MomentSet exact = ExactBackend().Compute(chain, 2).moments;
  const Eigen::VectorXd mean = points.colwise().mean();
  const Eigen::VectorXd sd = ((points.rowwise() - mean.transpose()).array().square().colwise().mean()).sqrt();
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_LT(std::fabs(mean[axis] - exact.Mean()[axis]) / (sd[axis] / std::sqrt(400000.0)), 5.0);
}

}  // namespace
}  // namespace wsd
