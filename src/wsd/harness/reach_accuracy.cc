#include "wsd/harness/reach_accuracy.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/format.h"
#include "wsd/core/parallel.h"
#include "wsd/core/rng.h"
#include "wsd/core/timing.h"
#include "wsd/harness/robot_entry.h"
#include "wsd/kinematics/dexterity.h"
#include "wsd/kinematics/reach_box.h"
#include "wsd/reach/ik_count.h"
#include "wsd/reach/reach_methods.h"

namespace wsd {
namespace {

// A Haar-uniform rotation (a normalised Gaussian quaternion); planar: a uniform angle about z.
Eigen::Matrix3d RandomRotation(bool planar, Xoshiro256* random) {
  if (planar) return Eigen::AngleAxisd(2 * M_PI * random->Uniform(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return HaarRotation(random);
}

Eigen::Vector3d RandomPoint(const ReachBox& box, Xoshiro256* random) {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (int a = 0; a < box.lower.size(); ++a)
    point[a] = box.lower[a] + (box.upper[a] - box.lower[a]) * random->Uniform();
  return point;
}

struct ReferenceOptions {
  int points = 100, rotations = 1000;
  long long poses = 100000;
  std::uint64_t seed = 7;
};

struct Reference {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> solution_count, coverage;  // S_IK (an analytic IK only; else empty), R_IK per point
  std::vector<Eigen::Vector3d> pose_points;
  std::vector<Eigen::Matrix3d> pose_rotations;
  std::vector<char> reachable;
};

// The held-out points: 4 × points candidates uniform in the reach box, kept in draw order while S_IK
// (analytic) or R_IK (numerical: S is not an IK count there) is at least 10 % of the largest. A
// numerical reference screens the candidates with kScreenRotations rotations each, then spends the
// full rotation count on the kept points only. The DLS starts of a pose come from a stream of its
// own: the reference does not depend on the thread count.
constexpr int kScreenRotations = 100;
constexpr std::uint64_t kFullStreams = 1ULL << 40, kPoseStreams = 1ULL << 50;

Reference MakeReference(const Chain& chain, const ReferenceOptions& options) {
  const IkReference ik(chain);
  const ReachBox box = ChainReachBox(chain);
  const int candidates = 4 * options.points;
  std::vector<Eigen::Vector3d> points(candidates);
  Xoshiro256 draw(options.seed, 0);
  for (Eigen::Vector3d& point : points) point = RandomPoint(box, &draw);
  // S and R at point i over `rotations` Haar rotations (S: analytic only).
  const auto measure = [&](long long i, int rotations, std::uint64_t streams, double* s, double* r) {
    Xoshiro256 random(options.seed, 1 + static_cast<std::uint64_t>(i));
    double sum = 0.0, reached = 0.0;
    for (int j = 0; j < rotations; ++j) {
      const Eigen::Matrix3d rotation = RandomRotation(chain.planar(), &random);
      if (ik.counts()) {
        const double n = ik.Count(points[i], rotation);
        sum += n;
        reached += n > 0.5;
      } else {
        reached += ik.Reaches(points[i], rotation, streams + (static_cast<std::uint64_t>(i) << 20) + j);
      }
    }
    *s = sum / rotations;
    *r = reached / rotations;
  };
  std::vector<double> s(candidates), r(candidates);
  const int screen = ik.counts() ? options.rotations : std::min(options.rotations, kScreenRotations);
  ParallelFor(candidates, [&](long long i, int) { measure(i, screen, 0, &s[i], &r[i]); });
  const std::vector<double>& rank = ik.counts() ? s : r;
  const double largest = *std::max_element(rank.begin(), rank.end());
  std::vector<long long> kept;
  for (int i = 0; i < candidates && static_cast<int>(kept.size()) < options.points; ++i)
    if (rank[i] >= 0.1 * largest && rank[i] > 0.0) kept.push_back(i);
  if (!ik.counts() && screen < options.rotations)
    ParallelFor(static_cast<long long>(kept.size()),
                [&](long long k, int) { measure(kept[k], options.rotations, kFullStreams, &s[kept[k]], &r[kept[k]]); });
  Reference reference;
  for (long long i : kept) {
    reference.points.push_back(points[i]);
    if (ik.counts()) reference.solution_count.push_back(s[i]);
    reference.coverage.push_back(r[i]);
  }
  reference.pose_points.resize(options.poses);
  reference.pose_rotations.resize(options.poses);
  reference.reachable.resize(options.poses);
  const long long blocks = (options.poses + 4095) / 4096;
  ParallelFor(blocks, [&](long long block, int) {
    Xoshiro256 random(options.seed, 1000000007ULL + static_cast<std::uint64_t>(block));
    for (long long i = block * 4096; i < std::min(options.poses, (block + 1) * 4096); ++i) {
      reference.pose_points[i] = RandomPoint(box, &random);
      reference.pose_rotations[i] = RandomRotation(chain.planar(), &random);
      reference.reachable[i] = ik.Reaches(reference.pose_points[i], reference.pose_rotations[i],
                                          kPoseStreams + static_cast<std::uint64_t>(i));
    }
  });
  return reference;
}

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  const size_t at = std::min(values.size() - 1, static_cast<size_t>(q * values.size()));
  std::nth_element(values.begin(), values.begin() + at, values.end());
  return values[at];
}

class ReachAccuracyPlan : public RunPlan {
 public:
  ReachAccuracyPlan(const ConfigNode& config, const ExperimentContext& context) : experiment_(context.name) {
    config.RequireOnlyKeys({"kind", "name", "description", "robots", "reference", "methods"});
    const ConfigNode robots = config["robots"];
    if (!robots.IsSequence() || robots.size() == 0) robots.Fail("expected a non-empty list of robots");
    for (size_t i = 0; i < robots.size(); ++i) {
      robots_.push_back(RobotEntryFromConfig(robots[i]));
      std::string why;
      if (!IkReference::Supports(robots_.back().chain, &why)) robots[i].Fail("no IK reference: " + why);
    }
    const ConfigNode reference = config["reference"];
    if (!reference.IsNull()) reference.RequireOnlyKeys({"points", "rotations", "poses", "seed"});
    reference_.points = static_cast<int>(reference.Get("points", 100LL));
    reference_.rotations = static_cast<int>(reference.Get("rotations", 1000LL));
    reference_.poses = reference.Get("poses", 100000LL);
    const long long seed = reference.Get("seed", 7LL);
    if (reference_.points < 1 || reference_.points > 100000) reference["points"].Fail("must be from 1 to 100000");
    if (reference_.rotations < 1 || reference_.rotations > 1000000)
      reference["rotations"].Fail("must be from 1 to 1000000");
    if (reference_.poses < 1 || reference_.poses > 100000000) reference["poses"].Fail("must be from 1 to 1e8");
    if (seed < 0) reference["seed"].Fail("must be non-negative");
    reference_.seed = static_cast<std::uint64_t>(seed);
    const ConfigNode methods = config["methods"];
    if (!methods.IsSequence() || methods.size() == 0) methods.Fail("expected a non-empty list of methods");
    std::vector<Selection> selections;
    for (size_t i = 0; i < methods.size(); ++i)
      for (Selection& selection : ReachMethods().Expand(methods[i])) selections.push_back(selection);
    for (size_t r = 0; r < robots_.size(); ++r)
      for (const Selection& selection : selections) runs_.push_back({r, selection});
  }

  long long size() const override { return static_cast<long long>(runs_.size()); }
  std::vector<std::string> ParameterColumns() const override {
    return {"experiment",        "robot",        "method", "cell",     "samples",
            "orientation_cells", "orientations", "order",  "threshold"};
  }
  std::vector<std::string> ResultColumns() const override {
    return {"time_s",
            "bytes",
            "points",
            "S_median_error",
            "S_p90_error",
            "S_median_error_core",
            "R_mean_error",
            "balanced_accuracy",
            "true_positive_rate",
            "false_positive_rate"};
  }
  std::vector<std::string> Describe(long long index) const override {
    const MapRun& run = runs_[static_cast<size_t>(index)];
    std::vector<std::string> row = {experiment_, robots_[run.robot].label, run.selection.entry->name};
    for (const char* option : {"cell", "samples", "orientation_cells", "orientations", "order", "threshold"})
      row.push_back(run.selection.options.Format(option));
    return row;
  }

  RunResult Run(long long index, const ExperimentContext&) override {
    const MapRun& run = runs_[static_cast<size_t>(index)];
    const Chain& chain = robots_[run.robot].chain;
    if (reference_robot_ != run.robot) {  // runs come robot-major
      reference_data_.emplace(MakeReference(chain, reference_));
      reference_robot_ = run.robot;
    }
    const Reference& reference = *reference_data_;
    const std::unique_ptr<ReachMethod> method = ReachMethods().Create(run.selection);
    const Stopwatch clock;
    method->Build(chain);
    const double seconds = clock.Seconds();
    std::vector<double> s_errors, core_errors, r_errors;
    const double largest = reference.solution_count.empty()
                               ? 0.0
                               : *std::max_element(reference.solution_count.begin(), reference.solution_count.end());
    for (size_t i = 0; i < reference.points.size(); ++i) {
      const std::optional<double> s =
          reference.solution_count.empty() ? std::nullopt : method->SolutionCount(reference.points[i]);
      if (s) {
        s_errors.push_back(std::abs(*s / reference.solution_count[i] - 1.0));
        if (reference.solution_count[i] >= 0.5 * largest) core_errors.push_back(s_errors.back());
      }
      if (const std::optional<double> r = method->Coverage(reference.points[i]))
        r_errors.push_back(std::abs(*r - reference.coverage[i]));
    }
    long long tp = 0, fp = 0, tn = 0, fn = 0;
    bool classifies = true;
    for (size_t i = 0; i < reference.reachable.size() && classifies; ++i) {
      const std::optional<bool> said = method->Reachable(reference.pose_points[i], reference.pose_rotations[i]);
      if (!said) {
        classifies = false;
        break;
      }
      (reference.reachable[i] ? (*said ? tp : fn) : (*said ? fp : tn)) += 1;
    }
    const auto number = [](double value) { return std::isnan(value) ? std::string() : FormatNumber(value); };
    double r_mean = std::nan("");
    if (!r_errors.empty()) {
      r_mean = 0.0;
      for (double e : r_errors) r_mean += e / r_errors.size();
    }
    RunResult result;
    result.values = {FormatNumber(seconds),
                     FormatNumber(method->bytes()),
                     std::to_string(reference.points.size()),
                     number(Quantile(s_errors, 0.5)),
                     number(Quantile(s_errors, 0.9)),
                     number(Quantile(core_errors, 0.5)),
                     number(r_mean)};
    if (classifies) {
      const double tpr = tp + fn > 0 ? static_cast<double>(tp) / (tp + fn) : std::nan("");
      const double tnr = tn + fp > 0 ? static_cast<double>(tn) / (tn + fp) : std::nan("");
      result.values.insert(result.values.end(), {number(0.5 * (tpr + tnr)), number(tpr), number(1.0 - tnr)});
    }
    return result;
  }

 private:
  struct MapRun {
    size_t robot;
    Selection selection;
  };
  std::string experiment_;
  std::vector<RobotEntry> robots_;
  ReferenceOptions reference_;
  std::vector<MapRun> runs_;
  size_t reference_robot_ = static_cast<size_t>(-1);
  std::optional<Reference> reference_data_;
};

}  // namespace

std::unique_ptr<RunPlan> MakeReachAccuracyPlan(const ConfigNode& config, const ExperimentContext& context) {
  return std::make_unique<ReachAccuracyPlan>(config, context);
}

}  // namespace wsd
