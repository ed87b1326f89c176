// Nearest-neighbour search on both planning spaces: the task-plane distance is a true metric
// (symmetry, triangle inequality on random triples, against the closed form it is built from), and
// OMPL's GNAT with it, and wsd's grid of the plane (plane_grid.h, before and after removals, coarse
// and refined where the states crowd), return the same k nearest and radius neighbours as brute
// force, on random states of the task plane (ψ unwrapped over several sheets, ρ) and of a 6-joint
// box.
#include <gtest/gtest.h>
#include <ompl/datastructures/NearestNeighborsGNAT.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "pass_plane.h"
#include "wsd/core/rng.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/planning/plane_grid.h"
#include "wsd/planning/task_plane.h"

namespace wsd {
namespace {

using Distance = std::function<double(const Eigen::VectorXd* const&, const Eigen::VectorXd* const&)>;

using PlaneGrid = PlaneGridNeighbors<const Eigen::VectorXd*>;

// The planners' grid on task-plane states (ψ, ρ), radius queries up to ρ_max: cells of `cell`
// metres, halved where dense down to `min_cell` (0: never).
PlaneGrid MakePlaneGrid(const TaskPlaneModel& plane, double cell, double min_cell) {
  return PlaneGrid(
      [](const Eigen::VectorXd* const& s) {
        return PlaneGrid::Place{{(*s)[1] * std::cos((*s)[0]), (*s)[1] * std::sin((*s)[0])}, {(*s)[0], (*s)[1]}};
      },
      [&plane](const std::array<double, 2>& a, const std::array<double, 2>& b) {
        return plane.Distance({a[0], a[1]}, {b[0], b[1]});
      },
      M_PI, plane.rho_max(), cell, min_cell);
}

std::vector<Eigen::VectorXd> RandomStates(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, int count,
                                          std::uint64_t seed) {
  Xoshiro256 rng(seed);
  std::vector<Eigen::VectorXd> states(count, Eigen::VectorXd(lo.size()));
  for (Eigen::VectorXd& state : states) {
    for (int i = 0; i < lo.size(); ++i) state[i] = lo[i] + (hi[i] - lo[i]) * rng.Uniform();
  }
  return states;
}

// A structure's k nearest, nearest and radius answers against sorting the states it holds by distance.
void ExpectMatchesBruteForce(const ompl::NearestNeighbors<const Eigen::VectorXd*>& structure,
                             const std::vector<const Eigen::VectorXd*>& states,
                             const std::vector<Eigen::VectorXd>& queries, const Distance& distance, double radius) {
  ASSERT_EQ(structure.size(), states.size());
  for (const Eigen::VectorXd& query : queries) {
    std::vector<std::pair<double, const Eigen::VectorXd*>> sorted;
    for (const Eigen::VectorXd* state : states) sorted.emplace_back(distance(&query, state), state);
    std::sort(sorted.begin(), sorted.end());
    std::vector<const Eigen::VectorXd*> found;
    structure.nearestK(&query, 10, found);
    ASSERT_EQ(found.size(), 10u);
    for (size_t k = 0; k < found.size(); ++k) EXPECT_DOUBLE_EQ(distance(&query, found[k]), sorted[k].first) << k;
    EXPECT_DOUBLE_EQ(distance(&query, structure.nearest(&query)), sorted.front().first);
    structure.nearestR(&query, radius, found);
    const size_t inside = std::count_if(sorted.begin(), sorted.end(), [&](const auto& s) { return s.first <= radius; });
    EXPECT_EQ(found.size(), inside);
    for (size_t k = 0; k < found.size(); ++k) {
      EXPECT_LE(distance(&query, found[k]), radius);
      if (k > 0) {
        EXPECT_LE(distance(&query, found[k - 1]), distance(&query, found[k]));  // sorted, as GNAT's
      }
    }
  }
}

std::vector<const Eigen::VectorXd*> Pointers(const std::vector<Eigen::VectorXd>& states) {
  std::vector<const Eigen::VectorXd*> pointers;
  for (const Eigen::VectorXd& state : states) pointers.push_back(&state);
  return pointers;
}

void ExpectGnatMatchesBruteForce(const std::vector<Eigen::VectorXd>& states,
                                 const std::vector<Eigen::VectorXd>& queries, const Distance& distance, double radius) {
  ompl::NearestNeighborsGNAT<const Eigen::VectorXd*> gnat;
  gnat.setDistanceFunction(distance);
  for (const Eigen::VectorXd& state : states) gnat.add(&state);
  ExpectMatchesBruteForce(gnat, Pointers(states), queries, distance, radius);
}

TEST(NearestNeighborsTest, TaskPlaneDistanceIsAMetric) {
  const TaskPlaneModel plane = PassPlane();
  Xoshiro256 rng(3);
  auto random_state = [&] {
    return PolarState{plane.psi_min() + (plane.psi_max() - plane.psi_min()) * rng.Uniform(),
                      plane.rho_min() + (plane.rho_max() - plane.rho_min()) * rng.Uniform()};
  };
  for (int trial = 0; trial < 20000; ++trial) {
    const PolarState a = random_state(), b = random_state(), c = random_state();
    const double ab = plane.Distance(a, b);
    EXPECT_DOUBLE_EQ(ab, plane.Distance(b, a));
    EXPECT_LE(plane.Distance(a, c), ab + plane.Distance(b, c) + 1e-12);
    // Within half a turn: the plane's chord between the two points; beyond: through the axis.
    const double chord = (plane.Point(a) - plane.Point(b)).norm();
    EXPECT_NEAR(ab, std::abs(a.psi - b.psi) < M_PI ? chord : a.rho + b.rho, 1e-12);
  }
  EXPECT_EQ(plane.Distance({0.3, 1.0}, {0.3, 1.0}), 0.0);
  // The same point one sheet further is far away.
  EXPECT_DOUBLE_EQ(plane.Distance({0.3, 1.0}, {0.3 + 2.0 * M_PI, 1.0}), 2.0);
}

TEST(NearestNeighborsTest, GnatAgreesWithBruteForceOnTheTaskPlane) {
  const TaskPlaneModel plane = PassPlane();
  const Eigen::Vector2d lo(plane.psi_min(), plane.rho_min()), hi(plane.psi_max(), plane.rho_max());
  const Distance distance = [&plane](const Eigen::VectorXd* const& a, const Eigen::VectorXd* const& b) {
    return plane.Distance({(*a)[0], (*a)[1]}, {(*b)[0], (*b)[1]});
  };
  ExpectGnatMatchesBruteForce(RandomStates(lo, hi, 3000, 1), RandomStates(lo, hi, 50, 2), distance, 0.15);
}

// States on several sheets (the same point ψ and ψ + 2π far apart) and near the base axis, where
// the distance is ρ_a + ρ_b beyond half a turn; cells of 0.05 m against radii of 0.15 m.
TEST(NearestNeighborsTest, PlaneGridAgreesWithBruteForceOnTheTaskPlane) {
  const TaskPlaneModel plane = PassPlane();
  const Eigen::Vector2d lo(plane.psi_min(), 0.0), hi(plane.psi_max(), plane.rho_max());
  const Distance distance = [&plane](const Eigen::VectorXd* const& a, const Eigen::VectorXd* const& b) {
    return plane.Distance({(*a)[0], (*a)[1]}, {(*b)[0], (*b)[1]});
  };
  PlaneGrid grid = MakePlaneGrid(plane, 0.05, 0.0);
  const std::vector<Eigen::VectorXd> states = RandomStates(lo, hi, 3000, 7);
  for (const Eigen::VectorXd& state : states) grid.add(&state);
  const std::vector<Eigen::VectorXd> queries = RandomStates(lo, hi, 50, 8);
  ExpectMatchesBruteForce(grid, Pointers(states), queries, distance, 0.15);
  std::vector<const Eigen::VectorXd*> kept;
  for (size_t k = 0; k < states.size(); ++k) {
    if (k % 3 == 0) {
      EXPECT_TRUE(grid.remove(&states[k]));
    } else {
      kept.push_back(&states[k]);
    }
  }
  EXPECT_FALSE(grid.remove(&states[0]));
  ExpectMatchesBruteForce(grid, kept, queries, distance, 0.15);
  std::vector<const Eigen::VectorXd*> listed;
  grid.list(listed);
  std::sort(listed.begin(), listed.end());
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(listed, kept);
}

// A dense cluster (as informed sampling packs the tree) makes the grid halve its cells; answers
// still agree with brute force, inside the cluster and beyond it, before and after removals.
TEST(NearestNeighborsTest, PlaneGridRefinedWhereDenseAgreesWithBruteForce) {
  const TaskPlaneModel plane = PassPlane();
  const Distance distance = [&plane](const Eigen::VectorXd* const& a, const Eigen::VectorXd* const& b) {
    return plane.Distance({(*a)[0], (*a)[1]}, {(*b)[0], (*b)[1]});
  };
  PlaneGrid grid = MakePlaneGrid(plane, 0.05, 0.01);
  const double psi = plane.start().psi;
  const Eigen::Vector2d lo(psi - 0.3, 1.0), hi(psi + 0.3, 1.2);
  std::vector<Eigen::VectorXd> states = RandomStates(lo, hi, 4000, 9);
  const std::vector<Eigen::VectorXd> sparse =
      RandomStates(Eigen::Vector2d(plane.psi_min(), 0.0), Eigen::Vector2d(plane.psi_max(), plane.rho_max()), 500, 10);
  states.insert(states.end(), sparse.begin(), sparse.end());
  for (const Eigen::VectorXd& state : states) grid.add(&state);
  EXPECT_LT(grid.cell(), 0.05);
  EXPECT_GE(grid.cell(), 0.01);
  std::vector<Eigen::VectorXd> queries = RandomStates(lo, hi, 40, 11);
  const std::vector<Eigen::VectorXd> far =
      RandomStates(Eigen::Vector2d(plane.psi_min(), 0.0), Eigen::Vector2d(plane.psi_max(), plane.rho_max()), 20, 12);
  queries.insert(queries.end(), far.begin(), far.end());
  ExpectMatchesBruteForce(grid, Pointers(states), queries, distance, 0.04);
  std::vector<const Eigen::VectorXd*> kept;
  for (size_t k = 0; k < states.size(); ++k) {
    if (k % 4 == 0) {
      EXPECT_TRUE(grid.remove(&states[k]));
    } else {
      kept.push_back(&states[k]);
    }
  }
  ExpectMatchesBruteForce(grid, kept, queries, distance, 0.04);
}

TEST(NearestNeighborsTest, GnatAgreesWithBruteForceInJointSpace) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(6, -M_PI), hi = Eigen::VectorXd::Constant(6, M_PI);
  const Distance distance = [](const Eigen::VectorXd* const& a, const Eigen::VectorXd* const& b) {
    return (*a - *b).norm();
  };
  ExpectGnatMatchesBruteForce(RandomStates(lo, hi, 3000, 4), RandomStates(lo, hi, 50, 5), distance, 2.5);
}

}  // namespace
}  // namespace wsd
