// The manipulability-weighted moments (monte-carlo, gauss-legendre, cut-joint with weight:
// manipulability) against the co-area identity in closed form on the planar 3R arm of links
// 0.5, 0.3, 0.2 m with ±180° joints (docs/mathematics.md, "Reachability without inverse kinematics").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "wsd/core/errors.h"
#include "wsd/kinematics/pose_weight.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {
namespace {

constexpr double kL1 = 0.5, kL2 = 0.3, kL3 = 0.2;

Chain Planar3R() { return Chain::Planar("p3", {PlanarJoint(kL1), PlanarJoint(kL2), PlanarJoint(kL3)}); }

// S(r): N = 2 wherever the wrist point x − ℓ3 e(φ) lies in the annulus [|ℓ1 − ℓ2|, ℓ1 + ℓ2], so
// S(r) = 2 · |{φ : the wrist point is in the annulus}| / 2π, and with cos φ' the angle between x and
// e(φ), |x − ℓ3 e|² = r² + ℓ3² − 2 r ℓ3 cos φ'.
double SolutionCount(double r) {
  const double inner = std::abs(kL1 - kL2), outer = kL1 + kL2;
  auto clip = [](double c) { return std::min(1.0, std::max(-1.0, c)); };
  const double low = clip((r * r + kL3 * kL3 - outer * outer) / (2 * r * kL3));
  const double high = clip((r * r + kL3 * kL3 - inner * inner) / (2 * r * kL3));
  return 2.0 * (std::acos(low) - std::acos(high)) / M_PI;
}

// ∫_0^R r^p S(r) dr by the composite Simpson rule (S is continuous; its kinks fall between nodes).
double RadialIntegral(int power) {
  const int intervals = 200000;
  const double reach = kL1 + kL2 + kL3, h = reach / intervals;
  double sum = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double r = i * h, f = r == 0.0 ? 0.0 : std::pow(r, power) * SolutionCount(r);
    sum += f * (i == 0 || i == intervals ? 1 : (i % 2 ? 4 : 2));
  }
  return sum * h / 3.0;
}

MomentResult Weighted(const std::string& backend, OptionValues options, const Chain& chain, int order) {
  options.Set("weight", std::string("manipulability"));
  return MomentBackend::Create(backend, options)->Compute(chain, order);
}

TEST(WeightedMomentsTest, TotalWeightIsTheSolutionVolumeOfTheCoAreaIdentity) {
  // ∫_Q w dq = ∫∫ N dφ dx = 2π · 2 · π(0.8² − 0.2²): E[w] = that / |Q| (= ℓ1 ℓ2 · 2/π in closed form).
  const Chain chain = Planar3R();
  const double solution_volume = 2 * M_PI * 2 * M_PI * (0.8 * 0.8 - 0.2 * 0.2);
  const double expected = solution_volume / JointBoxVolume(chain);
  EXPECT_NEAR(expected, kL1 * kL2 * 2 / M_PI, 1e-14);
  const MomentResult mc = Weighted("monte-carlo", {{"samples", 2000000LL}, {"seed", 3LL}}, chain, 2);
  EXPECT_NEAR(mc.total_weight, expected, 5 * mc.total_weight_stderr);
  EXPECT_LT(mc.total_weight_stderr, 2e-4);
  const MomentResult sobol =
      Weighted("monte-carlo", {{"samples", 1000000LL}, {"sampler", std::string("sobol")}}, chain, 2);
  EXPECT_NEAR(sobol.total_weight, expected, 5 * sobol.total_weight_stderr);
  // |sin θ2| has a kink at 0, inside the interval: Gauss–Legendre converges like m⁻² only
  // (doubling m divides the error by about 4), to 5e-4 relative at 64 nodes.
  const double coarse = std::abs(Weighted("gauss-legendre:32", {}, chain, 2).total_weight - expected);
  const double fine = std::abs(Weighted("gauss-legendre:64", {}, chain, 2).total_weight - expected);
  EXPECT_LT(fine, 5e-4 * expected);
  EXPECT_LT(fine, coarse / 3);
}

TEST(WeightedMomentsTest, RadialMomentsFollowTheClosedFormSolutionCount) {
  // Under μ_w the point's density is Vol(SO(2)) S(x) / |Q| ∝ S(r): E_w[r^2j] = ∫ r^{2j+1} S / ∫ r S.
  const Chain chain = Planar3R();
  const MomentResult mc = Weighted("monte-carlo", {{"samples", 4000000LL}, {"seed", 9LL}}, chain, 4);
  const MomentSet& m = mc.moments;
  const double mass = RadialIntegral(1);
  const double r2 = RadialIntegral(3) / mass, r4 = RadialIntegral(5) / mass;
  const auto se = [&](int kx, int ky) { return m.standard_errors()[m.basis().Index(kx, ky, 0)]; };
  EXPECT_NEAR(m(2, 0) + m(0, 2), r2, 5 * (se(2, 0) + se(0, 2)));
  EXPECT_NEAR(m(4, 0) + 2 * m(2, 2) + m(0, 4), r4, 5 * (se(4, 0) + 2 * se(2, 2) + se(0, 4)));
  // Axisymmetric: the odd and mixed first moments vanish.
  EXPECT_NEAR(m(1, 0), 0.0, 5 * se(1, 0));
  EXPECT_NEAR(m(0, 1), 0.0, 5 * se(0, 1));
  // The total mass ∫ S dx · Vol(SO(2)) is |Q| E[w].
  EXPECT_NEAR(2 * M_PI * mass * 2 * M_PI, JointBoxVolume(chain) * mc.total_weight,
              5 * JointBoxVolume(chain) * mc.total_weight_stderr);
}

TEST(WeightedMomentsTest, QuadratureAndSamplingAgreeOnTheWeightedMeasure) {
  const Chain chain = Planar3R();
  const MomentResult mc = Weighted("monte-carlo", {{"samples", 2000000LL}, {"seed", 4LL}}, chain, 2);
  const MomentResult tensor = Weighted("gauss-legendre:40", {}, chain, 2);
  for (int index = 1; index < mc.moments.size(); ++index) {
    EXPECT_NEAR(tensor.moments.values()[index], mc.moments.values()[index],
                5 * mc.moments.standard_errors()[index] + 2e-3)
        << index;
  }
  const MomentResult cut = Weighted("cut-joint:8", {}, chain, 2);
  EXPECT_GT(cut.total_weight, 0.0);
  EXPECT_EQ(cut.total_weight_stderr, 0.0);
}

TEST(WeightedMomentsTest, WeightedMomentsDoNotDependOnTheThreadCount) {
  const Chain chain = ResolveRobot("ur10e");
  setenv("WSD_THREADS", "1", 1);
  const MomentResult one = Weighted("monte-carlo", {{"samples", 300000LL}}, chain, 4);
  setenv("WSD_THREADS", "3", 1);
  const MomentResult three = Weighted("monte-carlo", {{"samples", 300000LL}}, chain, 4);
  unsetenv("WSD_THREADS");
  EXPECT_EQ(one.total_weight, three.total_weight);
  for (int index = 0; index < one.moments.size(); ++index)
    EXPECT_EQ(one.moments.values()[index], three.moments.values()[index]) << index;
}

TEST(WeightedMomentsTest, AChainWithTooFewJointsOrAnUnknownWeightIsRefused) {
  const Chain two = ResolveRobot("planar-2");
  try {
    Weighted("monte-carlo", {{"samples", 1000LL}}, two, 2);
    FAIL() << "planar-2 has no manipulability weight";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "weight");
    EXPECT_NE(error.problem().find("planar-2 has 2"), std::string::npos) << error.problem();
  }
  EXPECT_THROW(MomentBackend::Create("monte-carlo", {{"weight", std::string("jacobian")}}), InputError);
  EXPECT_THROW(MomentBackend::Create("exact", {{"weight", std::string("manipulability")}}), InputError);
}

}  // namespace
}  // namespace wsd
