#include "wsd/reach/orientation_grid.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "wsd/core/errors.h"
#include "wsd/core/rng.h"
#include "wsd/kinematics/dexterity.h"

namespace wsd {
namespace {

// Cell counts of `draws` Haar rotations: every cell within 5 sigma of draws / K (equal volumes),
// by a binomial z-score.
void ExpectEqualVolumes(const OrientationGrid& grid, long long draws) {
  Xoshiro256 random(21);
  std::vector<long long> counts(grid.size(), 0);
  for (long long i = 0; i < draws; ++i) {
    const Eigen::Matrix3d r = HaarRotation(&random);
    double entries[9];
    for (int e = 0; e < 9; ++e) entries[e] = r(e / 3, e % 3);
    const int cell = grid.CellOf(entries);
    ASSERT_GE(cell, 0);
    ASSERT_LT(cell, grid.size());
    ++counts[cell];
  }
  const double p = 1.0 / grid.size(), mean = draws * p, sd = std::sqrt(draws * p * (1 - p));
  double worst = 0.0;
  for (long long count : counts) worst = std::max(worst, std::abs(count - mean) / sd);
  EXPECT_LT(worst, 5.0) << grid.size() << " cells";
}

TEST(OrientationGridTest, HopfCellsHoldEqualHaarVolumes) {
  ExpectEqualVolumes(OrientationGrid::Make(false, 72, "", ""), 720000);
  ExpectEqualVolumes(OrientationGrid::Make(false, 576, "", ""), 2000000);
  EXPECT_NEAR(OrientationGrid::Make(false, 576, "", "").CellVolume() * 576, 8 * M_PI * M_PI, 1e-12);
}

TEST(OrientationGridTest, HealpixPixelsHoldEqualAreas) {
  // Uniform directions (z uniform in [−1, 1], φ uniform) fall evenly on the 12 n² pixels.
  for (int nside : {1, 2, 4, 8}) {
    const int pixels = 12 * nside * nside;
    Xoshiro256 random(nside);
    std::vector<long long> counts(pixels, 0);
    const long long draws = 4000LL * pixels;
    for (long long i = 0; i < draws; ++i) {
      const int pixel = HealpixPixel(nside, 2 * random.Uniform() - 1, M_PI * (2 * random.Uniform() - 1));
      ASSERT_GE(pixel, 0);
      ASSERT_LT(pixel, pixels);
      ++counts[pixel];
    }
    const double p = 1.0 / pixels, mean = draws * p, sd = std::sqrt(draws * p * (1 - p));
    for (int pixel = 0; pixel < pixels; ++pixel)
      EXPECT_LT(std::abs(counts[pixel] - mean) / sd, 5.0) << "nside " << nside << " pixel " << pixel;
  }
  // The poles and the belt's edges land in the right rings.
  EXPECT_EQ(HealpixPixel(1, 1.0, 0.1), 0);
  EXPECT_EQ(HealpixPixel(1, -1.0, 0.1), 8);
  EXPECT_EQ(HealpixPixel(2, 0.99, 0.3), 0);
}

TEST(OrientationGridTest, PlanarCellsAreEqualAngleBins) {
  const OrientationGrid grid = OrientationGrid::Make(true, 8, "", "");
  for (int k = 0; k < 8; ++k) {
    const double angle = -M_PI + (k + 0.5) * 2 * M_PI / 8;
    const double r[9] = {std::cos(angle), -std::sin(angle), 0, std::sin(angle), std::cos(angle), 0, 0, 0, 1};
    EXPECT_EQ(grid.CellOf(r), k);
  }
}

TEST(OrientationGridTest, SizesOutsideTheGridAreRefused) {
  EXPECT_THROW(OrientationGrid::Make(false, 50, "command line", "--orientation-cells"), InputError);
  EXPECT_THROW(OrientationGrid::Make(false, 0, "command line", "--orientation-cells"), InputError);
  EXPECT_THROW(OrientationGrid::Make(true, 3601, "command line", "--orientation-cells"), InputError);
  EXPECT_NO_THROW(OrientationGrid::Make(false, 4608, "", ""));
}

}  // namespace
}  // namespace wsd
