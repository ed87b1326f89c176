// Every moment back end on general chains (URDF: axes off z, a rotated base, prismatic joints)
// against independent references: the DH preset under the base-frame change, closed forms for a
// prismatic joint, and Monte Carlo within a z-score bound for the redundant Panda.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "wsd/core/errors.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/kinematics/urdf_robot.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/moment_recursion.h"

namespace wsd {
namespace {

const std::string kRobots = std::string(WSD_SOURCE_DIR) + "/configs/robots/";

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/wsd_general_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string Urdf(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n" + body + "</robot>\n";
}

// Revolute about z (θ ~ U[−π, π]) carrying a slider along x: p = Rz(θ)[0.2 + s, 0, 0.1], s ~ U[0, 0.5].
Chain Slider() {
  return LoadUrdfFile(WriteTemp("slider.urdf", Urdf(R"(
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="turn" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="b"/><child link="c"/><origin xyz="0.2 0 0.1"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.5" effort="1" velocity="1"/></joint>
  <joint name="tip" type="fixed"><parent link="c"/><child link="d"/></joint>
)")));
}

double MaxRelativeError(const MomentSet& estimate, const MomentSet& reference) {
  const std::vector<double> errors = MaxRelativeErrorPerOrder(estimate, reference);
  return *std::max_element(errors.begin(), errors.end());
}

TEST(GeneralChainMoments, Ur10eUrdfMomentsEqualTheDhPresetsWithinRounding) {
  // (x, y, z)_urdf = (−x, −y, z)_dh, so E[x^a y^b z^c] picks up (−1)^{a+b}. The URDF's ±360° ranges
  // are ±180° modulo 2π (the same joint distribution on the circle).
  const Chain urdf = LoadRobotFile(kRobots + "ur10e.urdf");
  const Chain dh = ResolveRobot("ur10e");
  const int order = 8;
  const MomentSet a = ChainMoments(urdf, order, UniformCharacteristics(urdf, order));
  const MomentSet b = ChainMoments(dh, order, UniformCharacteristics(dh, order));
  for (int index = 0; index < a.basis().size(); ++index) {
    const Exponent& k = a.basis().exponent(index);
    const double sign = (k[0] + k[1]) % 2 == 0 ? 1.0 : -1.0;
    EXPECT_NEAR(a.values()[index], sign * b.values()[index], 1e-13) << k[0] << k[1] << k[2];
  }
}

TEST(GeneralChainMoments, PrismaticJointMatchesTheClosedForm) {
  // E[x² + y²] = E[(0.2 + s)²] = 0.04 + 0.2 E[s] · 2 / 2 + E[s²]  (E[s] = 0.25, E[s²] = 1/12), E[z] = 0.1,
  // E[(x² + y²)²] = E[(0.2 + s)^4] = (0.7^5 − 0.2^5) / (5 · 0.5).
  const Chain chain = Slider();
  ASSERT_TRUE(chain.HasPrismatic());
  const MomentSet m = ChainMoments(chain, 4, UniformCharacteristics(chain, 4));
  EXPECT_NEAR(m(2, 0, 0) + m(0, 2, 0), 0.04 + 0.4 * 0.25 + 1.0 / 12.0, 1e-14);
  EXPECT_NEAR(m(0, 0, 1), 0.1, 1e-15);
  EXPECT_NEAR(m(4, 0, 0) + 2 * m(2, 2, 0) + m(0, 4, 0), (std::pow(0.7, 5) - std::pow(0.2, 5)) / 2.5, 1e-14);
  EXPECT_NEAR(m(1, 0, 0), 0.0, 1e-15);
}

TEST(GeneralChainMoments, EveryBackEndServesAPrismaticChainOrSaysUnsupported) {
  const Chain chain = Slider();
  const int order = 4;
  const MomentSet exact = MomentBackend::Create("exact")->Compute(chain, order).moments;
  // Gauss–Legendre with m nodes is exact for polynomials of degree 2m − 1 in s; θ spans a full turn,
  // where the m-node error in E[e^{ikθ}] is about (kπ)^{2m} / (2m)! (tiny for m = 40, k <= 4).
  EXPECT_LT(MaxRelativeError(MomentBackend::Create("gauss-legendre:40")->Compute(chain, order).moments, exact), 1e-12);
  const MomentSet sampled =
      MomentBackend::Create("monte-carlo", {{"samples", 200000LL}, {"seed", 3LL}})->Compute(chain, order).moments;
  for (int i = 1; i < exact.size(); ++i)  // z = 0.1 is deterministic: its moments have stderr 0
    EXPECT_LE(std::fabs(sampled.values()[i] - exact.values()[i]), 5.0 * sampled.standard_errors()[i] + 1e-14) << i;
  const MomentSet cut_joint = MomentBackend::Create("cut-joint:8")->Compute(chain, 2).moments;
  EXPECT_NEAR(cut_joint(0, 0, 1), 0.1, 1e-14);
  EXPECT_THROW(MomentBackend::Create("convolution")->Compute(chain, order), UnsupportedError);
}

TEST(GeneralChainMoments, PandaExactMatchesMonteCarloWithinFiveSigma) {
  // 10⁷ samples, orders 1 … 6: every moment within 5 standard errors.
  const Chain chain = LoadRobotFile(kRobots + "panda.urdf");
  const int order = 6;
  const MomentSet exact = MomentBackend::Create("exact")->Compute(chain, order).moments;
  const MomentSet sampled =
      MomentBackend::Create("monte-carlo", {{"samples", 10000000LL}, {"seed", 17LL}})->Compute(chain, order).moments;
  for (int i = 1; i < exact.size(); ++i) {
    EXPECT_LE(std::fabs(sampled.values()[i] - exact.values()[i]), 5.0 * sampled.standard_errors()[i])
        << "moment " << i << ": exact " << exact.values()[i] << ", sampled " << sampled.values()[i];
  }
}

TEST(GeneralChainMoments, QuadratureAndConvolutionConvergeOnThePanda) {
  const Chain panda = LoadRobotFile(kRobots + "panda.urdf");
  const Chain chain = panda.WithLimits(std::vector<std::pair<double, double>>(7, {-M_PI / 4, M_PI / 4}));
  const int order = 4;
  const MomentSet exact = MomentBackend::Create("exact")->Compute(chain, order).moments;
  EXPECT_LT(MaxRelativeError(MomentBackend::Create("gauss-legendre:16")->Compute(chain, order).moments, exact), 1e-12);
  EXPECT_LT(MaxRelativeError(MomentBackend::Create("cut:8")->Compute(chain, order).moments, exact), 1e-4);
  const MomentSet second = MomentBackend::Create("exact")->Compute(chain, 2).moments;
  const double coarse =
      MaxRelativeError(MomentBackend::Create("convolution", {{"cells", 24LL}})->Compute(chain, 2).moments, second);
  const double fine =
      MaxRelativeError(MomentBackend::Create("convolution", {{"cells", 48LL}})->Compute(chain, 2).moments, second);
  EXPECT_LT(fine, coarse);
  EXPECT_LT(fine, 2e-2);
}

}  // namespace
}  // namespace wsd
