#include "wsd/reach/reach_methods.h"

#include <memory>

#include "wsd/core/parallel.h"
#include "wsd/density/maxent_density.h"
#include "wsd/kinematics/dexterity.h"
#include "wsd/reach/ik_count.h"
#include "wsd/reach/reach_map.h"

namespace wsd {
namespace {

OptionSpec CellOption() { return {"cell", OptionType::kNumber, "0.1", 1e-3, 10, {}, "position cell edge [m]"}; }
OptionSpec SamplesOption() { return {"samples", OptionType::kInteger, "10000000", 1, 1e11, {}, "joint samples"}; }
OptionSpec OrientationCellsOption() {
  return {"orientation_cells", OptionType::kInteger, "72", 1, 36864, {}, "orientation cells (72 n^3; planar: any)"};
}

class IkMap : public ReachMethod {
 public:
  explicit IkMap(const Selection& s)
      : cell_(s.options.Number("cell")), orientations_(static_cast<int>(s.options.Int("orientations"))) {}
  void Build(const Chain& chain) override {
    std::string why;
    if (!IkReference::Supports(chain, &why)) throw UnsupportedError("", "name", "ik-map", why);
    grid_ = PositionGrid::ForChain(chain, cell_);
    rotations_ = chain.planar() ? PlanarRotations() : SuperFibonacciRotations(orientations_);
    const IkReference ik(chain);
    counts_solutions_ = ik.counts();
    const int k = static_cast<int>(rotations_.size());
    counts_.assign(grid_.size() * k, 0.0f);
    ParallelFor(grid_.size(), [&](long long c, int) {
      const Eigen::Vector3d centre = grid_.Centre(c);
      for (int j = 0; j < k; ++j) {
        const long long at = c * k + j;
        counts_[at] = ik.counts()
                          ? static_cast<float>(ik.Count(centre, rotations_[j]))
                          : static_cast<float>(ik.Reaches(centre, rotations_[j], static_cast<std::uint64_t>(at)));
      }
    });
  }
  double bytes() const override { return 4.0 * counts_.size(); }
  std::optional<double> SolutionCount(const Eigen::Vector3d& x) const override {
    if (!counts_solutions_) return std::nullopt;  // a numerical IK says reached or not, not N
    const long long c = Cell(x);
    if (c < 0) return 0.0;
    double sum = 0.0;
    for (size_t j = 0; j < rotations_.size(); ++j) sum += counts_[c * rotations_.size() + j];
    return sum / rotations_.size();
  }
  std::optional<double> Coverage(const Eigen::Vector3d& x) const override {
    const long long c = Cell(x);
    if (c < 0) return 0.0;
    double reached = 0.0;
    for (size_t j = 0; j < rotations_.size(); ++j) reached += counts_[c * rotations_.size() + j] > 0;
    return reached / rotations_.size();
  }
  std::optional<bool> Reachable(const Eigen::Vector3d& x, const Eigen::Matrix3d& rotation) const override {
    const long long c = Cell(x);
    if (c < 0) return false;
    size_t nearest = 0;
    double best = -2.0;
    for (size_t j = 0; j < rotations_.size(); ++j) {  // largest trace of Rᵀ R_j: the smallest angle
      const double trace = (rotation.transpose() * rotations_[j]).trace();
      if (trace > best) {
        best = trace;
        nearest = j;
      }
    }
    return counts_[c * rotations_.size() + nearest] > 0;
  }

 private:
  std::vector<Eigen::Matrix3d> PlanarRotations() const {
    std::vector<Eigen::Matrix3d> rotations;
    for (int j = 0; j < orientations_; ++j)
      rotations.push_back(
          Eigen::AngleAxisd(-M_PI + (j + 0.5) * 2 * M_PI / orientations_, Eigen::Vector3d::UnitZ()).toRotationMatrix());
    return rotations;
  }
  long long Cell(const Eigen::Vector3d& x) const { return grid_.IndexOf(x.x(), x.y(), x.z()); }
  double cell_;
  int orientations_;
  bool counts_solutions_ = true;
  PositionGrid grid_;
  std::vector<Eigen::Matrix3d> rotations_;
  std::vector<float> counts_;
};

class FkMap : public ReachMethod {
 public:
  FkMap(const Selection& s, SampleWeight weight) {
    if (s.options.Has("threshold")) threshold_ = s.options.Number("threshold");
    options_.cell = s.options.Number("cell");
    options_.samples = s.options.Int("samples");
    options_.orientation_cells = s.options.Int("orientation_cells");
    options_.weight = weight;
  }
  void Build(const Chain& chain) override {
    ValidateReachMapOptions(chain, options_);
    map_ = BuildReachMap(chain, options_);
    orientations_ = OrientationGrid::Make(chain.planar(), options_.orientation_cells, "", "orientation_cells");
  }
  double bytes() const override {
    return 8.0 * (3.0 * map_->hits.size() + static_cast<double>(map_->pose_weight_sum.size()));
  }
  std::optional<double> SolutionCount(const Eigen::Vector3d& x) const override {
    if (options_.weight == SampleWeight::kNone) return std::nullopt;
    const long long c = Cell(x);
    return c < 0 ? 0.0 : map_->SolutionCount(c);
  }
  std::optional<double> Coverage(const Eigen::Vector3d& x) const override {
    const long long c = Cell(x);
    return c < 0 ? 0.0 : map_->OrientationCoverage(c);
  }
  std::optional<bool> Reachable(const Eigen::Vector3d& x, const Eigen::Matrix3d& rotation) const override {
    const long long c = Cell(x);
    if (c < 0) return false;
    double r[9];
    for (int e = 0; e < 9; ++e) r[e] = rotation(e / 3, e % 3);
    const int k = orientations_->CellOf(r);
    if (threshold_ > 0.0) return map_->PoseSolutionCount(c, k) >= threshold_;
    return map_->pose_weight_sum[c * map_->orientation_cells + k] > 0;
  }

 private:
  long long Cell(const Eigen::Vector3d& x) const { return map_->grid.IndexOf(x.x(), x.y(), x.z()); }
  ReachMapOptions options_;
  double threshold_ = 0.0;
  std::optional<ReachMap> map_;
  std::optional<OrientationGrid> orientations_;
};

class MaxEntMap : public ReachMethod {
 public:
  explicit MaxEntMap(const Selection& s) {
    options_.order = static_cast<int>(s.options.Int("order"));
    options_.moments = "monte-carlo";
    options_.samples = s.options.Int("samples");
    options_.weight = "manipulability";
  }
  void Build(const Chain& chain) override {
    const MaxEntFit fit = FitMaxEntDensity(chain, options_);
    if (!fit.density) throw std::runtime_error("maxent: " + fit.solution.message);
    density_.emplace(*fit.density);
    scale_ = fit.SolutionCountScale();
    planar_ = chain.planar();
  }
  double bytes() const override { return 8.0 * 200; }  // the coefficients of a degree-8 polynomial, about
  std::optional<double> SolutionCount(const Eigen::Vector3d& x) const override {
    const Eigen::VectorXd point = planar_ ? Eigen::VectorXd(x.head<2>()) : Eigen::VectorXd(x);
    return scale_ * std::exp(density_->LogDensity(point));
  }

 private:
  MaxEntOptions options_;
  std::optional<MaxEntDensity> density_;
  double scale_ = 0.0;
  bool planar_ = false;
};

Registry<ReachMethod> Build() {
  using Entry = Registry<ReachMethod>::Entry;
  const OptionSpec none;
  std::vector<Entry> entries;
  entries.push_back(
      {{"ik-map",
        none,
        "IK at every cell centre for a near-uniform rotation set (analytic, else damped least squares)",
        {CellOption(), {"orientations", OptionType::kInteger, "72", 1, 100000, {}, "rotations per cell"}}},
       [](const Selection& s) { return std::make_unique<IkMap>(s); }});
  entries.push_back({{"fk-hits",
                      none,
                      "forward-kinematics hit counts (unweighted)",
                      {CellOption(), SamplesOption(), OrientationCellsOption()}},
                     [](const Selection& s) { return std::make_unique<FkMap>(s, SampleWeight::kNone); }});
  entries.push_back({{"weighted-fk",
                      none,
                      "manipulability-weighted FK counts (the IK-free solution-count map)",
                      {CellOption(),
                       SamplesOption(),
                       OrientationCellsOption(),
                       {"threshold",
                        OptionType::kNumber,
                        "0",
                        0,
                        1e6,
                        {},
                        "a pose is reachable when its cell's N >= threshold (0: any weight)"}}},
                     [](const Selection& s) { return std::make_unique<FkMap>(s, SampleWeight::kManipulability); }});
  entries.push_back({{"maxent",
                      none,
                      "maximum-entropy density of the weighted moments",
                      {{"order", OptionType::kInteger, "6", 2, 12, {}, "moment order"},
                       {"samples", OptionType::kInteger, "4000000", 1, 1e9, {}, "weighted Monte Carlo samples"}}},
                     [](const Selection& s) { return std::make_unique<MaxEntMap>(s); }});
  return Registry<ReachMethod>("reach method", std::move(entries));
}

}  // namespace

const Registry<ReachMethod>& ReachMethods() {
  static const Registry<ReachMethod> registry = Build();
  return registry;
}

}  // namespace wsd
