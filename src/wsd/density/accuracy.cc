#include "wsd/density/accuracy.h"

#include <cmath>

namespace wsd {

double HeldOutLogLikelihood(const LogDensityFunction& model, const Eigen::MatrixXd& reference_samples) {
  return model(reference_samples).mean();
}

DensityAccuracy GridMetrics(const LogDensityFunction& model, const GridDensity& reference) {
  const Eigen::VectorXd reference_mass = reference.density() * reference.cell_volume();
  const Eigen::VectorXd model_mass = model(reference.CellCentres()).array().exp() * reference.cell_volume();
  DensityAccuracy accuracy;
  double overlap = 0.0, absolute = 0.0;
  for (long long j = 0; j < reference.cell_count(); ++j) {
    const double p = reference_mass[j], q = model_mass[j];
    overlap += std::sqrt(p * q);
    absolute += std::abs(p - q);
    if (p > 0.0) accuracy.kl += p * std::log(p / std::max(q, kKlFloor));
    accuracy.ise += (p - q) * (p - q) / reference.cell_volume();
  }
  accuracy.hellinger = std::sqrt(std::max(0.0, 1.0 - overlap));
  accuracy.total_variation = 0.5 * (absolute + std::max(0.0, 1.0 - model_mass.sum()));
  return accuracy;
}

DensityAccuracy MeasureAccuracy(const LogDensityFunction& model, const Eigen::MatrixXd& reference_samples, int cells) {
  DensityAccuracy accuracy = GridMetrics(model, GridDensity::FromSamples(reference_samples, cells, 0.0));
  accuracy.log_likelihood = HeldOutLogLikelihood(model, reference_samples);
  return accuracy;
}

}  // namespace wsd
