#include "wsd/density/grid_density.h"

#include <cmath>

#include "wsd/core/errors.h"

namespace wsd {

GridDensity::GridDensity(Eigen::VectorXd lower, Eigen::VectorXd upper, std::vector<int> cells, Eigen::VectorXd density)
    : lower_(std::move(lower)), upper_(std::move(upper)), cells_(std::move(cells)), density_(std::move(density)) {
  WSD_CHECK(lower_.size() >= 1 && lower_.size() <= 3 && upper_.size() == lower_.size() &&
                static_cast<int>(cells_.size()) == lower_.size(),
            "grid shape");
  long long count = 1;
  cell_volume_ = 1.0;
  for (int axis = 0; axis < dim(); ++axis) {
    WSD_CHECK(upper_[axis] > lower_[axis] && cells_[axis] >= 1, "grid box and cells");
    count *= cells_[axis];
    cell_volume_ *= (upper_[axis] - lower_[axis]) / cells_[axis];
  }
  WSD_CHECK(density_.size() == count, "one density value per cell");
}

long long GridDensity::CellOf(const double* point, long long stride) const {
  long long index = 0, step = 1;
  for (int axis = 0; axis < dim(); ++axis) {
    const double u = (point[axis * stride] - lower_[axis]) / (upper_[axis] - lower_[axis]);
    if (!(u >= 0.0 && u < 1.0)) return -1;
    index += step * std::min(cells_[axis] - 1, static_cast<int>(u * cells_[axis]));
    step *= cells_[axis];
  }
  return index;
}

GridDensity GridDensity::FromSamples(const Eigen::MatrixXd& samples, int cells, double pseudocount, double margin) {
  WSD_CHECK(samples.rows() >= 1 && cells >= 1, "samples and cells");
  const Eigen::VectorXd low = samples.colwise().minCoeff().transpose(), high = samples.colwise().maxCoeff().transpose();
  const Eigen::VectorXd pad = margin * (high - low).cwiseMax(1e-12);
  const GridDensity empty(low - pad, high + pad, std::vector<int>(samples.cols(), cells),
                          Eigen::VectorXd::Zero(static_cast<long long>(std::pow(cells, samples.cols()))));
  return FromSamplesOnGrid(samples, empty, pseudocount);
}

GridDensity GridDensity::FromSamplesOnGrid(const Eigen::MatrixXd& samples, const GridDensity& like, double pseudocount,
                                           const Eigen::VectorXd* weights) {
  WSD_CHECK(samples.cols() == like.dim() && pseudocount >= 0.0, "samples match the grid");
  WSD_CHECK(weights == nullptr || weights->size() == samples.rows(), "one weight per sample");
  const double mass = weights == nullptr ? static_cast<double>(samples.rows()) : weights->sum();
  const double unit = samples.rows() > 0 ? mass / static_cast<double>(samples.rows()) : 1.0;  // one sample's mean mass
  Eigen::VectorXd counts = Eigen::VectorXd::Constant(like.cell_count(), pseudocount * unit);
  for (long long s = 0; s < samples.rows(); ++s) {
    const long long cell = like.CellOf(samples.data() + s, samples.rows());
    if (cell >= 0) counts[cell] += weights == nullptr ? 1.0 : (*weights)[s];
  }
  const double total = mass + pseudocount * unit * like.cell_count();
  return GridDensity(like.lower_, like.upper_, like.cells_, counts / (total * like.cell_volume_));
}

Eigen::MatrixXd GridDensity::CellCentres() const {
  Eigen::MatrixXd centres(cell_count(), dim());
  for (long long index = 0; index < cell_count(); ++index) {
    long long rest = index;
    for (int axis = 0; axis < dim(); ++axis) {
      const double width = (upper_[axis] - lower_[axis]) / cells_[axis];
      centres(index, axis) = lower_[axis] + (static_cast<double>(rest % cells_[axis]) + 0.5) * width;
      rest /= cells_[axis];
    }
  }
  return centres;
}

Eigen::VectorXd GridDensity::LogDensities(const Eigen::MatrixXd& points) const {
  WSD_CHECK(points.cols() == dim(), "points must be N x dim");
  Eigen::VectorXd result(points.rows());
  for (long long s = 0; s < points.rows(); ++s) {
    const long long cell = CellOf(points.data() + s, points.rows());
    result[s] = cell < 0 ? -INFINITY : std::log(density_[cell]);
  }
  return result;
}

double GridDensity::LogDensity(Eigen::Ref<const Eigen::VectorXd> point) const {
  WSD_CHECK(point.size() == dim(), "a point of dim entries");
  const long long cell = CellOf(point.data(), 1);
  return cell < 0 ? -INFINITY : std::log(density_[cell]);
}

}  // namespace wsd
