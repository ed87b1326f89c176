// A piecewise-constant density on a regular grid over an axis-aligned box (docs/mathematics.md, "Gaussian mixtures from
// moments"'s `histogram` baseline and the reference of the grid metrics, §1.4).
//
// From N samples with c_j of them in cell j (volume V) and a pseudocount α per cell:
//     p_j = (c_j + α) / ((N + α·J) V),   J the number of cells,
// so every cell of the box has positive density and the grid integrates to 1. Outside the box
// the density is 0 (log-density −∞). α = 0 gives the plain histogram.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "wsd/density/density.h"

namespace wsd {

class GridDensity : public Density {
 public:
  // lower < upper per axis (r = 1 … 3 entries), cells >= 1 per axis; density in row order of
  // the cell index (axis 0 fastest). Used by FromSamples; values must integrate to ~1.
  GridDensity(Eigen::VectorXd lower, Eigen::VectorXd upper, std::vector<int> cells, Eigen::VectorXd density);

  // The box of `samples` (N × r) widened by `margin` of its size on each side, `cells` per axis.
  static GridDensity FromSamples(const Eigen::MatrixXd& samples, int cells, double pseudocount, double margin = 1e-6);
  // Same grid as `like`, filled from `samples` (points outside the box are dropped but counted in N).
  // With `weights` (one per sample, >= 0) a cell holds Σ w of its samples and the pseudocount is in
  // units of the mean weight: the histogram of the weighted measure.
  static GridDensity FromSamplesOnGrid(const Eigen::MatrixXd& samples, const GridDensity& like, double pseudocount,
                                       const Eigen::VectorXd* weights = nullptr);

  int dim() const override { return static_cast<int>(lower_.size()); }
  long long components() const override { return cell_count(); }
  long long cell_count() const { return density_.size(); }
  double cell_volume() const { return cell_volume_; }
  const Eigen::VectorXd& density() const { return density_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const std::vector<int>& cells() const { return cells_; }
  // Centres of all cells (cell_count × r), in cell-index order.
  Eigen::MatrixXd CellCentres() const;
  // Cell index of a point, −1 outside the box.
  long long CellOf(const double* point, long long stride) const;

  // log p at each row of `points` (N × r), or at one point; −∞ outside the box or in an empty cell.
  Eigen::VectorXd LogDensities(const Eigen::MatrixXd& points) const override;
  double LogDensity(Eigen::Ref<const Eigen::VectorXd> point) const override;

 private:
  Eigen::VectorXd lower_, upper_;
  std::vector<int> cells_;
  Eigen::VectorXd density_;
  double cell_volume_;
};

}  // namespace wsd
