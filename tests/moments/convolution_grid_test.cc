// The grid density of the convolution back end against independent facts: it is a probability
// mass, its support is the workspace (a planar chain of total length L reaches the circle of
// radius L, up to the cloud-in-cell spread), its mean is exact, and on `ur10e` at 64³ its second moments are within 1 %
// of `exact`. With unequal links and the minimal angular node count (order + 1), and with joint ranges of more than one
// turn (±360°, ±270°), every moment of order <= 4 matches `exact` to a bound derived from the grid resolution alone
// (the angular rules are exact to the order); the angular rules themselves match the characteristic values of a uniform
// angle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/core/monomials.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/convolution_backend.h"

namespace wsd {
namespace {

TEST(ConvolutionGrid, IsAProbabilityMassCoveringThePlanarWorkspace) {
  const Chain chain = ResolveRobot("planar-3");  // links of 1/3 m, ±180°: the disc of radius 1 m
  const MassLattice grid = ConvolveWorkspace(chain, 64, 128, 2);
  EXPECT_EQ(grid.dim, 2);
  EXPECT_EQ(grid.counts[0], 64);
  EXPECT_EQ(grid.counts[2], 1);
  double total = 0.0;
  for (double mass : grid.mass) {
    EXPECT_GE(mass, 0.0);
    total += mass;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  // Cloud-in-cell spreads each intermediate density by up to one cell, so the grid covers the
  // disc and overshoots it by at most one cell per joint.
  for (int axis = 0; axis < 2; ++axis) {
    const double slack = chain.dof() * grid.cell_size[axis];
    EXPECT_LE(grid.origin[axis], -1.0 + 1e-3);
    EXPECT_GE(grid.origin[axis], -1.0 - slack);
    EXPECT_GE(grid.Centre(axis, grid.counts[axis] - 1), 1.0 - 1e-3);
    EXPECT_LE(grid.Centre(axis, grid.counts[axis] - 1), 1.0 + slack);
  }
  EXPECT_NEAR(grid.CellVolume(), grid.cell_size[0] * grid.cell_size[1], 1e-15);
}

TEST(ConvolutionGrid, Ur10eSecondMomentsAtSixtyFourCellsAreWithinOnePercent) {
  const Chain chain = ResolveRobot("ur10e");
  const MomentSet reference = MomentBackend::Create("exact")->Compute(chain, 2).moments;
  const MomentSet estimate = MomentBackend::Create("convolution", {{"cells", 64LL}})->Compute(chain, 2).moments;
  const std::vector<double> errors = MaxRelativeErrorPerOrder(estimate, reference);
  EXPECT_LT(errors[0], 1e-12);
  EXPECT_LT(errors[1], 0.01);
}

TEST(ConvolutionGrid, DensityMatchesTheMomentsItReports) {
  const Chain chain = ResolveRobot("planar-2");
  const auto backend = MomentBackend::Create("convolution", {{"cells", 32LL}});
  const MassLattice grid = dynamic_cast<const ConvolutionBackend&>(*backend).Lattice(chain, 2);
  double second = 0.0;  // E[x²] summed by hand over the cells
  for (int ix = 0; ix < grid.counts[0]; ++ix)
    for (int iy = 0; iy < grid.counts[1]; ++iy)
      second += grid.mass[grid.Index(ix, iy, 0)] * std::pow(grid.Centre(0, ix), 2);
  EXPECT_NEAR(backend->Compute(chain, 2).moments(2, 0), second, 1e-14);
}

// A planar chain built in code: links 1.0 m (base) and 0.5 m, the given limits (radians), no tool.
Chain UnequalPlanar(double lower0, double upper0, double lower1, double upper1) {
  Joint base = PlanarJoint(1.0), distal = PlanarJoint(0.5);
  base.lower = lower0;
  base.upper = upper0;
  distal.lower = lower1;
  distal.upper = upper1;
  return Chain::Planar("unequal-planar", {base, distal});
}

// The bound on |grid moment − exact moment| of degree n for a planar chain of total reach L and
// `dof` joints on `cells` cells per axis, when every angular rule is exact to degree n.
//
// Each joint's deposit moves a point q to a cell centre q + δ with E[δ | q] = 0 (cloud-in-cell
// interpolation is exact for linear functions) and |δ_x|, |δ_y| <= h, so |δ| <= √2 h =: e. The
// rest of the recursion maps q rigidly (rotations by exact angular rules, translations), so,
// telescoping over the deposits, the error is Σ_i E[f(Tq + Rδ) − f(Tq)] with T, R the rigid
// continuation and f a monomial of degree n. The first-order term has zero mean; writing each of the
// n factors of f as r + ε with |r| <= R (|Tq| <= L plus the spread of earlier deposits, each <= e)
// and |ε| <= e, the terms with two or more ε are at most (R + e)^n − R^n − n R^{n−1} e. Every
// grid's box spans at most 2(L + dof·e) per axis over cells − 1 cells, which bounds h.
double GridMomentBound(int n, double reach, int dof, int cells) {
  const double h = 2.0 * reach / (cells - 1 - 2.0 * std::sqrt(2.0) * dof);
  const double e = std::sqrt(2.0) * h, r = reach + dof * e;
  return dof * (std::pow(r + e, n) - std::pow(r, n) - n * std::pow(r, n - 1) * e);
}

// max |estimate − reference| over the moments of each degree 0 … order (element d is degree d).
std::vector<double> MaxAbsoluteErrorPerDegree(const MomentSet& estimate, const MomentSet& reference) {
  std::vector<double> errors(reference.order() + 1, 0.0);
  for (int i = 0; i < reference.size(); ++i) {
    const int degree = Degree(reference.basis().exponent(i));
    errors[degree] = std::max(errors[degree], std::fabs(estimate.values()[i] - reference.values()[i]));
  }
  return errors;
}

// Compares the convolution moments (256 cells, `angular_nodes`) with `exact` degree by degree.
void ExpectWithinGridBound(const Chain& chain, int order, int angular_nodes) {
  const MomentSet reference = MomentBackend::Create("exact")->Compute(chain, order).moments;
  const long long cells = 256;
  const MomentSet estimate =
      MomentBackend::Create("convolution", {{"cells", cells}, {"angular_nodes", static_cast<long long>(angular_nodes)}})
          ->Compute(chain, order)
          .moments;
  const std::vector<double> errors = MaxAbsoluteErrorPerDegree(estimate, reference);
  EXPECT_LT(errors[0], 1e-12);  // mass and mean are conserved by every deposit
  EXPECT_LT(errors[1], 1e-12);
  for (int n = 2; n <= order; ++n)
    EXPECT_LE(errors[n], GridMomentBound(n, 1.5, chain.dof(), cells))
        << "degree " << n << " of order " << order << ", " << angular_nodes << " angular nodes";
}

// Links 1.0 and 0.5 (unlike equal links, the relative angle's top frequency does not cancel):
// with M = order nodes E[x⁴] was 0.6563 against 0.7734. The bound at 256 cells is 5.8e-4 for
// degree 2 and 8.2e-3 for degree 4, well below that defect (measured: 2e-5 and 7e-5).
TEST(ConvolutionGrid, UnequalLinksAtOrderPlusOneNodesMatchExact) {
  const Chain chain = UnequalPlanar(-M_PI, M_PI, -M_PI, M_PI);
  for (int order = 1; order <= 4; ++order) ExpectWithinGridBound(chain, order, order + 1);
  ExpectWithinGridBound(chain, 4, 0);  // the automatic node count
}

TEST(ConvolutionGrid, AngularNodesEqualToTheOrderAreRejected) {
  const Chain chain = UnequalPlanar(-M_PI, M_PI, -M_PI, M_PI);
  for (int order = 1; order <= 4; ++order) {
    const auto backend =
        MomentBackend::Create("convolution", {{"cells", 32LL}, {"angular_nodes", static_cast<long long>(order)}});
    try {
      backend->Compute(chain, order);
      ADD_FAILURE() << order << " angular nodes accepted at order " << order;
    } catch (const InputError& error) {
      EXPECT_EQ(error.key(), "angular_nodes");
      EXPECT_EQ(error.value(), std::to_string(order));
      EXPECT_NE(error.problem().find("order + 1"), std::string::npos) << error.problem();
    }
  }
}

// Ranges of more than one turn: ±360° (two whole turns) and ±270° (1.5 turns). Equally spaced
// nodes over ±270° were 3.4 % off at order 2 with 5 nodes (E[x²] 0.5014 against 0.5189).
TEST(ConvolutionGrid, RangesBeyondOneTurnMatchExact) {
  const Chain chain = UnequalPlanar(-2.0 * M_PI, 2.0 * M_PI, -1.5 * M_PI, 1.5 * M_PI);
  for (int order = 1; order <= 4; ++order) ExpectWithinGridBound(chain, order, order + 1);
  ExpectWithinGridBound(chain, 4, 0);
  const Chain swapped = UnequalPlanar(-1.5 * M_PI, 1.5 * M_PI, -2.0 * M_PI, 2.0 * M_PI);
  for (int order = 1; order <= 4; ++order) ExpectWithinGridBound(swapped, order, order + 1);
}

// The rules against E[e^{ikθ}] = e^{ikc} sin(kw/2) / (kw/2) for θ ~ U[c − w/2, c + w/2], |k| <= order.
TEST(ConvolutionGrid, AngularRulesMatchTheUniformCharacteristicToTheOrder) {
  const int order = 4, nodes = order + 1;
  for (const auto& [lower, upper] : std::vector<std::pair<double, double>>{{-M_PI, M_PI},
                                                                           {-2.0 * M_PI, 2.0 * M_PI},
                                                                           {-1.5 * M_PI, 1.5 * M_PI},
                                                                           {-0.5 * M_PI, 0.5 * M_PI},
                                                                           {0.3, 0.3 + 4.0 * M_PI},
                                                                           {-2.0 * M_PI, 1.9 * M_PI},
                                                                           {-1.0, 2.0 * M_PI - 1.0 + 1e-6}}) {
    Joint joint;
    joint.lower = lower;
    joint.upper = upper;
    std::vector<double> angles, weights;
    AngularRule(joint, 0.25, nodes, order, &angles, &weights);
    ASSERT_EQ(angles.size(), weights.size());
    EXPECT_GE(static_cast<int>(angles.size()), nodes);
    const double width = upper - lower, centre = 0.5 * (lower + upper) + 0.25;
    for (int k = 0; k <= order; ++k) {
      double re = 0.0, im = 0.0;
      for (size_t j = 0; j < angles.size(); ++j) {
        re += weights[j] * std::cos(k * angles[j]);
        im += weights[j] * std::sin(k * angles[j]);
      }
      const double magnitude = k == 0 ? 1.0 : std::sin(0.5 * k * width) / (0.5 * k * width);
      EXPECT_NEAR(re, magnitude * std::cos(k * centre), 1e-13) << lower << " " << upper << " k " << k;
      EXPECT_NEAR(im, magnitude * std::sin(k * centre), 1e-13) << lower << " " << upper << " k " << k;
    }
    const double turns = width / (2.0 * M_PI);
    if (std::fabs(turns - std::round(turns)) < 1e-9) {  // periodic: M nodes on one turn
      EXPECT_EQ(static_cast<int>(angles.size()), nodes);
      for (double angle : angles) {
        EXPECT_GE(angle, lower + 0.25);
        EXPECT_LT(angle, lower + 0.25 + 2.0 * M_PI);
      }
    }
  }
}

}  // namespace
}  // namespace wsd
