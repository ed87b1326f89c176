#include "wsd/planning/informed_region.h"

#include <algorithm>
#include <cmath>

namespace wsd {
namespace {

constexpr double kEpsilon = 1e-6;    // rad, against rounding in the rotation relation
constexpr double kScanStep = 1e-3;   // m
constexpr double kWrapMargin = 0.1;  // rad: G1, G6 this far from ±π

}  // namespace

std::optional<PlaneProposalRegion> PlaneProposalRegion::Build(const TaskPlaneModel& model, const Vector6d& start_joints,
                                                              const Vector6d& goal_low, const Vector6d& goal_high,
                                                              double weight) {
  if (model.refines() || model.options().limits.size() != 6 || !(weight > 0.0)) return std::nullopt;
  const Eigen::Vector3d axis = model.chain().Pose(start_joints).linear().col(2);
  if (std::hypot(axis.x(), axis.y()) > 1e-12) return std::nullopt;
  PlaneProposalRegion region;
  region.start_ = model.start();
  region.psi_min_ = model.psi_min();
  region.psi_max_ = model.psi_max();
  region.rho2_min_ = model.rho_min() * model.rho_min();
  region.rho2_span_ = model.rho_max() * model.rho_max() - region.rho2_min_;
  region.rho2_step_ = region.rho2_span_ / kBands;
  region.theta1_ = start_joints[0];
  region.theta6_ = start_joints[5];
  region.goal1_low_ = goal_low[0];
  region.goal1_high_ = goal_high[0];
  region.weight_ = weight;
  region.sign6_ = axis.z() >= 0.0 ? 1.0 : -1.0;
  region.limit1_ = model.options().limits[0];
  region.limit6_ = model.options().limits[5];
  for (int k = 0; k < kBands; ++k) {
    const double rho_a = std::sqrt(region.rho2_min_ + k * region.rho2_step_);
    const double rho_b = std::sqrt(region.rho2_min_ + (k + 1) * region.rho2_step_);
    const int steps = std::max(1, static_cast<int>(std::ceil((rho_b - rho_a) / kScanStep)));
    Band band{INFINITY, -INFINITY, INFINITY, -INFINITY, false};
    for (int i = 0; i <= steps && !band.whole; ++i) {
      const double rho = i == steps ? rho_b : rho_a + (rho_b - rho_a) * i / steps;
      Vector6d joints;
      if (!model.Joints({region.start_.psi, rho}, &joints)) {
        band.whole = true;
        break;
      }
      const double g1 = joints[0] - region.theta1_, g6 = joints[5] - region.theta6_;
      band.whole = std::abs(g1) > M_PI - kWrapMargin || std::abs(g6) > M_PI - kWrapMargin;
      band.g1_low = std::min(band.g1_low, g1 - kEpsilon);
      band.g1_high = std::max(band.g1_high, g1 + kEpsilon);
      band.g6_low = std::min(band.g6_low, g6 - kEpsilon);
      band.g6_high = std::max(band.g6_high, g6 + kEpsilon);
    }
    region.bands_.push_back(band);
  }
  return region;
}

void PlaneProposalRegion::SetCost(double cost) {
  const double bound = cost / weight_ * (1.0 + 1e-9) + 1e-9;
  const double a = theta1_, m = std::min(a, goal1_low_), big_m = std::max(a, goal1_high_);
  const double t_low = m - std::max(0.0, bound - std::abs(a - goal1_low_)) / 2.0;
  const double t_high = big_m + std::max(0.0, bound - std::abs(a - goal1_high_)) / 2.0;
  intervals_.clear();
  ends_.clear();
  for (int k = 0; k < kBands; ++k) {
    const Band& band = bands_[k];
    std::vector<std::pair<double, double>> parts;  // in Δψ
    if (band.whole) {
      parts.push_back({psi_min_ - start_.psi, psi_max_ - start_.psi});
    } else {
      parts.push_back({t_low - a - band.g1_high, t_high - a - band.g1_low});
      double left = limit1_.first - a - band.g1_low, right = limit1_.second - a - band.g1_high;
      if (sign6_ > 0.0) {
        left = std::max(left, theta6_ + band.g6_high - limit6_.second);
        right = std::min(right, theta6_ + band.g6_low - limit6_.first);
      } else {
        left = std::max(left, limit6_.first - theta6_ - band.g6_low);
        right = std::min(right, limit6_.second - theta6_ - band.g6_high);
      }
      parts.push_back({-INFINITY, left + kEpsilon});
      parts.push_back({right - kEpsilon, INFINITY});
    }
    for (auto& part : parts) {
      part.first = std::max(part.first + start_.psi, psi_min_);
      part.second = std::min(part.second + start_.psi, psi_max_);
    }
    std::sort(parts.begin(), parts.end());
    const size_t first = intervals_.size();
    for (const auto& [low, high] : parts) {
      if (!(low < high)) continue;
      if (intervals_.size() > first && low <= intervals_.back().high) {
        intervals_.back().high = std::max(intervals_.back().high, high);
      } else {
        intervals_.push_back({k, low, high});
      }
    }
  }
  double total = 0.0;
  for (const Interval& interval : intervals_) ends_.push_back(total += interval.high - interval.low);
}

double PlaneProposalRegion::Fraction() const {
  return ends_.empty() ? 0.0 : ends_.back() / (kBands * (psi_max_ - psi_min_));
}

int PlaneProposalRegion::BandOf(double rho) const {
  return std::clamp(static_cast<int>((rho * rho - rho2_min_) / rho2_step_), 0, kBands - 1);
}

bool PlaneProposalRegion::Contains(const PolarState& state) const {
  const int band = BandOf(state.rho);
  return std::any_of(intervals_.begin(), intervals_.end(), [&](const Interval& interval) {
    return interval.band == band && interval.low <= state.psi && state.psi <= interval.high;
  });
}

PolarState PlaneProposalRegion::Sample(double u, double v) const {
  // Bands of equal area per unit of ψ (equal steps of ρ²): an interval's area is its length times a
  // constant, so the position u along the concatenated intervals is uniform by area.
  const double at = std::clamp(u, 0.0, 1.0) * ends_.back();
  const size_t i = std::min<size_t>(std::upper_bound(ends_.begin(), ends_.end(), at) - ends_.begin(), ends_.size() - 1);
  const Interval& interval = intervals_[i];
  const double psi = std::clamp(interval.high - (ends_[i] - at), interval.low, interval.high);
  const double rho2 = rho2_min_ + (interval.band + std::clamp(v, 0.0, 1.0)) * rho2_step_;
  return {psi, std::sqrt(rho2)};
}

PolarState PlaneProposalRegion::FromBoxDraw(const PolarState& draw) const {
  return Sample((draw.psi - psi_min_) / (psi_max_ - psi_min_), (draw.rho * draw.rho - rho2_min_) / rho2_span_);
}

}  // namespace wsd
