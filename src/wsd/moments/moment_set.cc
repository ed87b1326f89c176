#include "wsd/moments/moment_set.h"

#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/core/format.h"

namespace wsd {

MomentSet::MomentSet(int dim, int order)
    : basis_(dim, order),
      values_(Eigen::VectorXd::Zero(basis_.size())),
      standard_errors_(Eigen::VectorXd::Zero(basis_.size())) {
  values_[0] = 1.0;
}

Eigen::VectorXd MomentSet::Mean() const {
  WSD_CHECK(order() >= 1, "the mean needs order >= 1");
  Eigen::VectorXd mean(dim());
  for (int i = 0; i < dim(); ++i) {
    Exponent k{0, 0, 0};
    k[i] = 1;
    mean[i] = Value(k);
  }
  return mean;
}

Eigen::MatrixXd MomentSet::Covariance() const {
  WSD_CHECK(order() >= 2, "the covariance needs order >= 2");
  const Eigen::VectorXd mean = Mean();
  Eigen::MatrixXd covariance(dim(), dim());
  for (int i = 0; i < dim(); ++i) {
    for (int j = 0; j < dim(); ++j) {
      Exponent k{0, 0, 0};
      ++k[i];
      ++k[j];
      covariance(i, j) = Value(k) - mean[i] * mean[j];
    }
  }
  return covariance;
}

MomentSet MomentSet::Truncated(int order) const {
  WSD_CHECK(order <= this->order(), "cannot raise the order by truncation");
  MomentSet result(dim(), order);
  result.values_ = values_.head(result.size());
  result.standard_errors_ = standard_errors_.head(result.size());
  return result;
}

std::string MomentSet::ToCsv() const {
  std::string out = dim() == 3 ? "kx,ky,kz,value,stderr\n" : "kx,ky,value,stderr\n";
  for (int i = 0; i < size(); ++i) {
    const Exponent& k = basis_.exponent(i);
    for (int axis = 0; axis < dim(); ++axis) out += std::to_string(k[axis]) + ',';
    out += FormatNumber(values_[i]) + ',' + FormatNumber(standard_errors_[i]) + '\n';
  }
  return out;
}

std::vector<double> MaxRelativeErrorPerOrder(const MomentSet& estimate, const MomentSet& reference) {
  WSD_CHECK(estimate.dim() == reference.dim(), "moment sets of different dimension");
  const int order = std::min(estimate.order(), reference.order());
  std::vector<double> scale(reference.dim(), 1.0);
  if (reference.order() >= 2) {
    double total = 0.0;
    for (int i = 0; i < reference.dim(); ++i) {
      Exponent k{0, 0, 0};
      k[i] = 2;
      scale[i] = std::sqrt(std::max(reference.Value(k), 0.0));
      total += scale[i] * scale[i];
    }
    for (double& s : scale)
      if (s == 0.0) s = std::sqrt(total);  // a degenerate axis takes the overall size
  }
  std::vector<double> errors(order, 0.0);
  for (int d = 1; d <= order; ++d) {
    for (int index = reference.basis().DegreeBegin(d); index < reference.basis().DegreeEnd(d); ++index) {
      const Exponent& k = reference.basis().exponent(index);
      double natural = 1.0;
      for (int i = 0; i < reference.dim(); ++i) natural *= std::pow(scale[i], k[i]);
      const double denominator = std::max(std::fabs(reference.values()[index]), natural);
      const double error = std::fabs(estimate.Value(k) - reference.values()[index]) / denominator;
      errors[d - 1] = std::max(errors[d - 1], error);
    }
  }
  return errors;
}

}  // namespace wsd
