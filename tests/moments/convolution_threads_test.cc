// The convolution grid itself (not only its moments) is the same bits on any thread count: every
// cell mass of ConvolveWorkspace with WSD_THREADS = 1, 2, 3 and 8 (more lanes than points at the
// first joints), on a spatial and a planar chain; and the fixed-point deposits keep the mass 1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/convolution_backend.h"

namespace wsd {
namespace {

// The grid under WSD_THREADS = threads; the previous setting is restored.
std::vector<double> GridWithThreads(const Chain& chain, int threads) {
  const char* previous = std::getenv("WSD_THREADS");
  const std::string saved = previous != nullptr ? previous : "";
  setenv("WSD_THREADS", std::to_string(threads).c_str(), 1);
  const MassLattice grid = ConvolveWorkspace(chain, 24, 40, 4);
  if (previous != nullptr) {
    setenv("WSD_THREADS", saved.c_str(), 1);
  } else {
    unsetenv("WSD_THREADS");
  }
  return grid.mass;
}

TEST(ConvolutionThreadsTest, TheGridIsTheSameBitsOnAnyThreadCount) {
  for (const char* robot : {"ur10e", "planar-3"}) {
    const Chain chain = ResolveRobot(robot);
    const std::vector<double> reference = GridWithThreads(chain, 1);
    EXPECT_NEAR(std::accumulate(reference.begin(), reference.end(), 0.0), 1.0, 1e-12) << robot;
    for (int threads : {2, 3, 8}) {
      const std::vector<double> grid = GridWithThreads(chain, threads);
      ASSERT_EQ(grid.size(), reference.size());
      EXPECT_EQ(std::memcmp(grid.data(), reference.data(), grid.size() * sizeof(double)), 0)
          << robot << ", " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace wsd
