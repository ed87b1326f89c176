// Reach maps against independent computations (docs/mathematics.md, "Reachability without inverse
// kinematics"): the planar 3R arm in closed form, the UR10e against its analytic inverse kinematics.
#include "wsd/reach/reach_map.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "wsd/core/errors.h"
#include "wsd/core/rng.h"
#include "wsd/density/density_method.h"
#include "wsd/density/grid_density.h"
#include "wsd/kinematics/dexterity.h"
#include "wsd/kinematics/dls_ik.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/kinematics/ur_ik.h"
#include "wsd/moments/quadrature_rules.h"
#include "wsd/reach/ik_count.h"

namespace wsd {
namespace {

constexpr double kL1 = 0.5, kL2 = 0.3, kL3 = 0.2;

Chain Planar3R() { return Chain::Planar("p3", {PlanarJoint(kL1), PlanarJoint(kL2), PlanarJoint(kL3)}); }

// The angles φ' ∈ [0, π] (between x and the last link) at which the wrist point's distance
// √(r² + ℓ3² − 2 r ℓ3 cos φ') crosses the annulus radii |ℓ1 − ℓ2| and ℓ1 + ℓ2.
std::vector<double> Breaks(double r) {
  std::vector<double> breaks = {0.0, M_PI};
  for (double radius : {std::abs(kL1 - kL2), kL1 + kL2}) {
    const double c = (r * r + kL3 * kL3 - radius * radius) / (2 * r * kL3);
    if (c > -1 && c < 1) breaks.push_back(std::acos(c));
  }
  std::sort(breaks.begin(), breaks.end());
  return breaks;
}

// (1/π) ∫_0^π f(φ') dφ' for f(φ') = Σ_solutions g over the two 2R solutions of the wrist point,
// between the breaks with φ = a + (b − a)(1 − cos πs)/2 (which tames the 1/√ singularities of
// 1/w at the annulus edges) and a 40-node Gauss–Legendre rule in s.
template <typename PerSolution>
double OrientationMean(double r, PerSolution g) {
  const QuadratureRule rule = GaussLegendreRule(40);
  const std::vector<double> breaks = Breaks(r);
  double sum = 0.0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    for (int j = 0; j < rule.size(); ++j) {
      const double s = 0.5 * (rule.points(0, j) + 1.0), weight = rule.weights[j];  // on [0, 1], Σ w = 1
      const double phi = a + (b - a) * 0.5 * (1 - std::cos(M_PI * s));
      const double jacobian = (b - a) * 0.5 * M_PI * std::sin(M_PI * s);
      const double rho2 = r * r + kL3 * kL3 - 2 * r * kL3 * std::cos(phi);
      const double c = (rho2 - kL1 * kL1 - kL2 * kL2) / (2 * kL1 * kL2);  // cos θ2 of the wrist point
      if (c <= -1 || c >= 1) continue;
      sum += weight * jacobian * 2 * g(std::sqrt(1 - c * c));
    }
  }
  return sum / M_PI;
}

// S(r) = E_φ[N]: N = 2 inside the annulus; S_plain(r) = E_φ[Σ 1/w], w = ℓ1 ℓ2 |sin θ2|.
double SolutionCount(double r) {
  return OrientationMean(r, [](double) { return 1.0; });
}
double InverseWeightSum(double r) {
  return OrientationMean(r, [](double sine) { return 1.0 / (kL1 * kL2 * sine); });
}

// The average of f over the square cell around `centre` (8 × 8 midpoints).
template <typename F>
double CellAverage(const Eigen::Vector3d& centre, double h, F f) {
  double sum = 0.0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      sum += f(std::hypot(centre.x() + ((i + 0.5) / 8 - 0.5) * h, centre.y() + ((j + 0.5) / 8 - 0.5) * h));
  return sum / 64;
}

ReachMapOptions Options(double cell, long long samples, SampleWeight weight = SampleWeight::kManipulability) {
  ReachMapOptions options;
  options.cell = cell;
  options.samples = samples;
  options.weight = weight;
  return options;
}

TEST(ReachMapTest, TheWeightedHistogramIsTheClosedFormSolutionCount) {
  // `histogram` with weight manipulability: S = |Q| E[w] / Vol SO(2) · p on its own grid (5 cm cells).
  const Chain chain = Planar3R();
  const auto method = CreateDensityMethod(
      chain, "histogram", {{"cells", 40LL}, {"samples", 4000000LL}, {"weight", std::string("manipulability")}});
  method->Validate(chain);
  const DensityEstimate estimate = method->Estimate(chain, nullptr);
  ASSERT_TRUE(estimate.solution_count_scale.has_value());
  const double scale = *estimate.solution_count_scale;
  const auto& grid = dynamic_cast<const GridDensity&>(*estimate.density);
  const Eigen::MatrixXd centres = grid.CellCentres();
  const double h = centres(1, 0) - centres(0, 0);
  std::vector<double> errors;
  double mass = 0.0;
  for (long long c = 0; c < centres.rows(); ++c) {
    const Eigen::Vector3d centre(centres(c, 0), centres(c, 1), 0.0);
    const double s = scale * std::exp(grid.LogDensity(centres.row(c).transpose()));
    mass += s * h * h;
    const double r = centre.head<2>().norm();
    if (r > 0.15 && r < 0.85) errors.push_back(std::abs(s / CellAverage(centre, h, SolutionCount) - 1.0));
  }
  ASSERT_GT(errors.size(), 600u);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.03);
  // ∫ S dx · Vol SO(2) = ∫∫ N dφ dx = 4π² (0.8² − 0.2²), up to the pseudocount's share.
  EXPECT_NEAR(mass * 2 * M_PI, 4 * M_PI * M_PI * 0.6, 0.01 * 4 * M_PI * M_PI * 0.6);
}

TEST(ReachMapTest, PlanarSolutionCountsFollowTheClosedForm) {
  const Chain chain = Planar3R();
  const ReachMap map = BuildReachMap(chain, Options(0.05, 8000000));
  int compared = 0;
  double worst = 0.0, mass = 0.0;
  for (long long c = 0; c < map.grid.size(); ++c) {
    mass += map.SolutionCount(c) * map.grid.CellVolume();
    const Eigen::Vector3d centre = map.grid.Centre(c);
    const double r = centre.head<2>().norm();
    if (r < 0.1 || r > 0.9) continue;  // whole cells, away from the origin and the reach circle
    const double expected = CellAverage(centre, map.grid.cell, SolutionCount);
    const double z = (map.SolutionCount(c) - expected) / map.SolutionCountStderr(c);
    worst = std::max(worst, std::abs(z));
    ++compared;
  }
  EXPECT_GT(compared, 900);
  EXPECT_LT(worst, 5.0);
  // ∫ S dx · Vol SO(2) = ∫∫ N dφ dx = 2π · 2 · π (0.8² − 0.2²).
  EXPECT_NEAR(mass * 2 * M_PI, 4 * M_PI * M_PI * 0.6, 0.01 * 4 * M_PI * M_PI * 0.6);
}

TEST(ReachMapTest, PlanarPlainCountsAreTheOrientationMeanOfInverseManipulability) {
  // Unweighted, the map's S is |Q| p(x) / Vol SO(2) = E_φ[Σ_solutions 1/w]: the paper's density.
  const Chain chain = Planar3R();
  const ReachMap map = BuildReachMap(chain, Options(0.05, 8000000, SampleWeight::kNone));
  int compared = 0;
  double worst = 0.0;
  for (long long c = 0; c < map.grid.size(); ++c) {
    const Eigen::Vector3d centre = map.grid.Centre(c);
    const double r = centre.head<2>().norm();
    if (r < 0.1 || r > 0.9) continue;
    const double expected = CellAverage(centre, map.grid.cell, InverseWeightSum);
    worst = std::max(worst, std::abs(map.SolutionCount(c) - expected) / map.SolutionCountStderr(c));
    ++compared;
  }
  EXPECT_GT(compared, 900);
  EXPECT_LT(worst, 5.0);
}

// The solutions of UrIk at (x, R) within the limits: a branch's solution counts once per choice of
// representatives θ_i + 2πk inside [lower_i, upper_i].
double IkSolutionCount(const Chain& chain, const UrIk& ik, const Eigen::Isometry3d& pose) {
  double count = 0.0;
  for (int branch = 0; branch < UrIk::kBranches; ++branch) {
    Vector6d joints;
    if (!ik.Solve(pose, branch, Vector6d::Zero(), &joints)) continue;
    double representatives = 1.0;
    for (int i = 0; i < 6; ++i) {
      const Joint& joint = chain.joint(i);
      representatives *=
          std::floor((joint.upper - joints[i]) / (2 * M_PI)) - std::ceil((joint.lower - joints[i]) / (2 * M_PI)) + 1;
    }
    count += representatives;
  }
  return count;
}

// Interior cells (S >= 10 % of the largest, every cell within 2 cells holding samples), up to
// `count` of them spread over the grid.
std::vector<long long> InteriorCells(const ReachMap& map, size_t count) {
  double largest = 0.0;
  for (long long c = 0; c < map.grid.size(); ++c) largest = std::max(largest, map.SolutionCount(c));
  std::vector<long long> cells;
  const auto& shape = map.grid.shape;
  for (long long c = 0; c < map.grid.size(); ++c) {
    if (map.SolutionCount(c) < 0.1 * largest) continue;
    const long long ix = c / (shape[1] * shape[2]), iy = c / shape[2] % shape[1], iz = c % shape[2];
    bool interior = true;
    for (int dx = -2; dx <= 2 && interior; ++dx)
      for (int dy = -2; dy <= 2 && interior; ++dy)
        for (int dz = -2; dz <= 2 && interior; ++dz) {
          const long long x = ix + dx, y = iy + dy, z = iz + dz;
          interior = x >= 0 && y >= 0 && z >= 0 && x < shape[0] && y < shape[1] && z < shape[2] &&
                     map.hits[(x * shape[1] + y) * shape[2] + z] > 0;
        }
    if (interior) cells.push_back(c);
  }
  std::vector<long long> chosen;
  for (size_t i = 0; i < count && !cells.empty(); ++i) chosen.push_back(cells[i * cells.size() / count]);
  return chosen;
}

// The map's S of each cell against the mean over 1000 uniform (x in the cell, R Haar) draws of
// per_pose(pose) — the IK count N for the weighted map, Σ 1/w for the plain one — which is the cell
// average of S(x) = E_R[per_pose], unbiased; z-scores of both standard errors.
template <typename PerPose>
void ExpectMatchesIk(const ReachMap& map, size_t cells, PerPose per_pose, double* median_ratio_error) {
  Xoshiro256 random(77);
  std::vector<double> errors;
  double worst = 0.0;
  const std::vector<long long> chosen = InteriorCells(map, cells);
  ASSERT_GE(chosen.size(), cells);
  for (long long c : chosen) {
    const Eigen::Vector3d centre = map.grid.Centre(c);
    const int draws = 1000;
    double sum = 0.0, square = 0.0;
    for (int d = 0; d < draws; ++d) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = HaarRotation(&random);
      for (int a = 0; a < 3; ++a) pose.translation()[a] = centre[a] + (random.Uniform() - 0.5) * map.grid.cell;
      const double n = per_pose(pose);
      sum += n;
      square += n * n;
    }
    const double mean = sum / draws, se = std::sqrt(std::max(0.0, square / draws - mean * mean) / (draws - 1));
    const double z = (map.SolutionCount(c) - mean) / std::hypot(se, map.SolutionCountStderr(c));
    worst = std::max(worst, std::abs(z));
    errors.push_back(std::abs(map.SolutionCount(c) / mean - 1));
  }
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  *median_ratio_error = errors[errors.size() / 2];
  EXPECT_LT(worst, 5.0);
}

TEST(ReachMapTest, Ur10eSolutionCountsMatchTheAnalyticInverseKinematics) {
  const Chain chain = ResolveRobot("ur10e");
  const ReachMap map = BuildReachMap(chain, Options(0.1, 20000000));
  const UrIk ik(chain);
  double median = 0.0;
  ExpectMatchesIk(
      map, 100, [&](const Eigen::Isometry3d& pose) { return IkSolutionCount(chain, ik, pose); }, &median);
  EXPECT_LT(median, 0.06);
  std::printf("ur10e, 0.1 m cells, 2e7 samples: median |S / S_IK - 1| = %.4f over 100 interior cells\n", median);
}

TEST(ReachMapTest, Ur10eWithNarrowedLimitsMatchesTheInverseKinematics) {
  // Joints 2-4 within ±90°: N varies with the pose (no longer 8 almost everywhere).
  const Chain chain = ResolveRobot("ur10e").WithLimits({{-M_PI, M_PI},
                                                        {-M_PI / 2, M_PI / 2},
                                                        {-M_PI / 2, M_PI / 2},
                                                        {-M_PI / 2, M_PI / 2},
                                                        {-M_PI, M_PI},
                                                        {-M_PI, M_PI}});
  const ReachMap map = BuildReachMap(chain, Options(0.1, 20000000));
  const UrIk ik(chain);
  double median = 0.0;
  ExpectMatchesIk(
      map, 100, [&](const Eigen::Isometry3d& pose) { return IkSolutionCount(chain, ik, pose); }, &median);
  EXPECT_LT(median, 0.1);
}

TEST(ReachMapTest, Ur10ePlainCountsAreTheOrientationMeanOfInverseManipulability) {
  // The plain identity at interior UR10e cells: unweighted, S = E_R[Σ_solutions 1/w] (heavy-tailed:
  // 1/w is unbounded near singularities, so the IK side has a wide standard error).
  const Chain chain = ResolveRobot("ur10e");
  const ReachMap map = BuildReachMap(chain, Options(0.1, 20000000, SampleWeight::kNone));
  const IkCounter ik(chain);
  double median = 0.0;
  ExpectMatchesIk(
      map, 50, [&](const Eigen::Isometry3d& pose) { return ik.InverseWeightSum(pose.translation(), pose.linear()); },
      &median);
  EXPECT_LT(median, 0.15);
}

TEST(ReachMapTest, TheIkReferenceCountsAsTheBranchesDo) {
  // reach/ik_count.h against this file's own count over the 8 branches, at random poses.
  const Chain chain = ResolveRobot("ur10e");
  const UrIk ur(chain);
  const IkCounter ik(chain);
  Xoshiro256 random(5);
  for (int i = 0; i < 2000; ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = HaarRotation(&random);
    for (int a = 0; a < 3; ++a) pose.translation()[a] = 2.6 * random.Uniform() - 1.3;
    EXPECT_EQ(ik.Count(pose.translation(), pose.linear()), IkSolutionCount(chain, ur, pose));
  }
}

TEST(ReachMapTest, MapsDoNotDependOnTheThreadCount) {
  const Chain chain = ResolveRobot("ur10e");
  setenv("WSD_THREADS", "1", 1);
  const ReachMap one = BuildReachMap(chain, Options(0.2, 300000));
  setenv("WSD_THREADS", "3", 1);
  const ReachMap three = BuildReachMap(chain, Options(0.2, 300000));
  unsetenv("WSD_THREADS");
  EXPECT_EQ(one.hits, three.hits);
  EXPECT_EQ(one.weight_sum, three.weight_sum);
  EXPECT_EQ(one.weight_square_sum, three.weight_square_sum);
  EXPECT_EQ(one.pose_weight_sum, three.pose_weight_sum);
}

TEST(ReachMapTest, BadOptionsAreRefusedByName) {
  const Chain chain = ResolveRobot("ur10e");
  const auto key_of = [&](ReachMapOptions options, const Chain& on) {
    try {
      ValidateReachMapOptions(on, options);
    } catch (const InputError& error) {
      return error.key();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(key_of(Options(0.0, 1000), chain), "cell");
  EXPECT_EQ(key_of(Options(-0.1, 1000), chain), "cell");
  EXPECT_EQ(key_of(Options(1e-4, 1000), chain), "cell");  // 2.9e4³ cells
  EXPECT_EQ(key_of(Options(0.1, 0), chain), "samples");
  ReachMapOptions bad_grid = Options(0.1, 1000);
  bad_grid.orientation_cells = 100;
  EXPECT_EQ(key_of(bad_grid, chain), "orientation_cells");
  EXPECT_EQ(key_of(Options(0.1, 1000), ResolveRobot("planar-2")), "weight");
  EXPECT_EQ(key_of(Options(0.1, 1000, SampleWeight::kNone), ResolveRobot("planar-2")), "accepted");
}

}  // namespace
}  // namespace wsd

namespace wsd {
namespace {

// Whether damped least squares reaches `pose` with every joint inside its limits (a revolute joint
// through some representative θ + 2πk), from up to `starts` random starts.
bool DlsReaches(const Chain& chain, const Eigen::Isometry3d& pose, int starts, Xoshiro256* random) {
  DlsOptions options;
  options.tolerance = 1e-8;
  options.max_iterations = 200;
  options.damping = 1e-2;
  for (int start = 0; start < starts; ++start) {
    Eigen::VectorXd guess(chain.dof());
    for (int i = 0; i < chain.dof(); ++i)
      guess[i] = chain.joint(i).lower + (chain.joint(i).upper - chain.joint(i).lower) * random->Uniform();
    const DlsResult result = SolveDls(chain, pose, guess, options);
    if (!result.converged) continue;
    bool inside = true;
    for (int i = 0; i < chain.dof() && inside; ++i) {
      const Joint& joint = chain.joint(i);
      const double q = result.joints[i];
      inside = std::floor((joint.upper - q) / (2 * M_PI)) - std::ceil((joint.lower - q) / (2 * M_PI)) + 1 > 0;
    }
    if (inside) return true;
  }
  return false;
}

TEST(ReachMapTest, PandaOrientationCoverageHoldsWhatDampedLeastSquaresReaches) {
  // A redundant arm (7 joints, its real limits): N is the self-motion volume, with no closed form.
  // At 50 interior cells, one random pose in each of 24 of the 72 orientation cells is tried by DLS;
  // a pose DLS reaches must lie in a pose cell the map holds weight in (a false negative of the map),
  // and R_bins must not fall short of the fraction DLS reaches.
  const Chain chain = ResolveRobot(std::string(WSD_SOURCE_DIR) + "/configs/robots/panda.urdf");
  ReachMapOptions options = Options(0.15, 20000000);
  const ReachMap map = BuildReachMap(chain, options);
  const OrientationGrid grid = OrientationGrid::Make(false, 72, "", "");
  Xoshiro256 random(31);
  long long reached = 0, missed = 0;
  double coverage = 0.0, dls_coverage = 0.0;
  const std::vector<long long> cells = InteriorCells(map, 50);
  ASSERT_EQ(cells.size(), 50u);
  for (long long c : cells) {
    const Eigen::Vector3d centre = map.grid.Centre(c);
    int tried = 0, hits = 0;
    for (int k = 0; k < 72; k += 3) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      double r[9];
      do {  // a Haar rotation of orientation cell k, by rejection
        pose.linear() = HaarRotation(&random);
        for (int e = 0; e < 9; ++e) r[e] = pose.linear()(e / 3, e % 3);
      } while (grid.CellOf(r) != k);
      for (int a = 0; a < 3; ++a) pose.translation()[a] = centre[a] + (random.Uniform() - 0.5) * map.grid.cell;
      ++tried;
      if (!DlsReaches(chain, pose, 4, &random)) continue;
      ++hits;
      ++reached;
      if (map.pose_weight_sum[c * 72 + k] == 0) ++missed;
    }
    coverage += map.OrientationCoverage(c) / cells.size();
    dls_coverage += static_cast<double>(hits) / tried / cells.size();
  }
  EXPECT_GT(reached, 200);
  EXPECT_LE(missed, reached / 50) << missed << " of " << reached << " DLS-reached poses in empty pose cells";
  EXPECT_GE(coverage, dls_coverage - 0.02) << "R_bins " << coverage << ", DLS " << dls_coverage;
  std::printf(
      "panda, 50 interior cells: mean R_bins %.3f, DLS-reached fraction %.3f, %lld of %lld reached poses "
      "in empty pose cells\n",
      coverage, dls_coverage, missed, reached);
}

}  // namespace
}  // namespace wsd
