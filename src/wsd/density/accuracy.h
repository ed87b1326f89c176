// Density accuracy metrics (docs/mathematics.md, "Density accuracy metrics"), against an independent Monte Carlo
// reference set (drawn with a seed different from anything used in fitting).
//
//  - held-out mean log-likelihood  L = (1/N) Σ_n log p(x_n), nats per sample (primary: no grid);
//  - on a grid of J cells over the reference box (cell volume V), with the reference cell masses
//    P_j (a histogram of the reference samples, no pseudocount) and the model's Q_j = p(c_j) V at
//    the cell centres (midpoint rule), Q_out = max(0, 1 − Σ Q_j) the model mass off the grid:
//      Hellinger  H = √(1 − Σ √(P_j Q_j))
//      total variation  TV = ½ (Σ |P_j − Q_j| + Q_out)
//      KL(reference ‖ model) = Σ_{P_j > 0} P_j log(P_j / max(Q_j, floor)),  floor = 1e-12 per cell
//      ISE = Σ (P_j − Q_j)² / V  (∫ (p_ref − p)² with both piecewise constant)
// The reference histogram carries sampling noise of relative size 1/√(N P_j): compare models on
// the same grid and reference, not to zero.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "wsd/density/grid_density.h"

namespace wsd {

// log p at each row of an N × r matrix (GaussianMixture::LogDensities, GridDensity::LogDensities).
using LogDensityFunction = std::function<Eigen::VectorXd(const Eigen::MatrixXd&)>;

inline constexpr double kKlFloor = 1e-12;

struct DensityAccuracy {
  double log_likelihood = 0.0;  // held-out mean, nats per sample (−∞ if a point has p = 0)
  double hellinger = 0.0;
  double total_variation = 0.0;
  double kl = 0.0;  // KL(reference ‖ model) with kKlFloor
  double ise = 0.0;
};

double HeldOutLogLikelihood(const LogDensityFunction& model, const Eigen::MatrixXd& reference_samples);

// The grid metrics against a reference histogram (`reference`, no pseudocount).
DensityAccuracy GridMetrics(const LogDensityFunction& model, const GridDensity& reference);

// Everything: the held-out log-likelihood on `reference_samples` and the grid metrics on a
// `cells`-per-axis histogram of them.
DensityAccuracy MeasureAccuracy(const LogDensityFunction& model, const Eigen::MatrixXd& reference_samples, int cells);

}  // namespace wsd
