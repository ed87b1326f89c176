// The grid density of the convolution back end against independent facts: it is a probability
// mass, its support is the workspace (a planar chain of total length L reaches the circle of
// radius L, up to the cloud-in-cell spread), its mean is exact, and on `ur10e` at 64³ its second moments are within 1 % of `exact`.
#include "wsd/moments/convolution_backend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

TEST(ConvolutionGrid, IsAProbabilityMassCoveringThePlanarWorkspace) {
  const Chain chain = ResolveRobot("planar-3");  // links of 1/3 m, ±180°: the disc of radius 1 m
  const GridDensity grid = ConvolveWorkspace(chain, 64, 128);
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
  MomentOptions options;
  options.cells = 64;
  const MomentSet estimate = MomentBackend::Create("convolution", options)->Compute(chain, 2).moments;
  const std::vector<double> errors = MaxRelativeErrorPerOrder(estimate, reference);
  EXPECT_LT(errors[0], 1e-12);
  EXPECT_LT(errors[1], 0.01);
}

TEST(ConvolutionGrid, DensityMatchesTheMomentsItReports) {
  const Chain chain = ResolveRobot("planar-2");
  MomentOptions options;
  options.cells = 32;
  const auto backend = MomentBackend::Create("convolution", options);
  const GridDensity grid = dynamic_cast<const ConvolutionBackend&>(*backend).Density(chain, 2);
  double second = 0.0;  // E[x²] summed by hand over the cells
  for (int ix = 0; ix < grid.counts[0]; ++ix)
    for (int iy = 0; iy < grid.counts[1]; ++iy) second += grid.mass[grid.Index(ix, iy, 0)] * std::pow(grid.Centre(0, ix), 2);
  EXPECT_NEAR(backend->Compute(chain, 2).moments(2, 0), second, 1e-14);
}

}  // namespace
}  // namespace wsd
