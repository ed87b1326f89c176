// Raw workspace moments m_k = E[x^k] for every multi-index |k| <= D of an r-dimensional point
// (r = 2 planar, r = 3 spatial), with a standard error per moment (0 for deterministic back ends).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "wsd/core/monomials.h"

namespace wsd {

class MomentSet {
 public:
  MomentSet(int dim, int order);  // all moments zero except m_0 = 1

  int dim() const { return basis_.dim(); }
  int order() const { return basis_.order(); }
  int size() const { return basis_.size(); }
  const MonomialBasis& basis() const { return basis_; }

  Eigen::VectorXd& values() { return values_; }
  const Eigen::VectorXd& values() const { return values_; }
  Eigen::VectorXd& standard_errors() { return standard_errors_; }
  const Eigen::VectorXd& standard_errors() const { return standard_errors_; }

  double operator()(int kx, int ky, int kz = 0) const { return values_[basis_.Index(kx, ky, kz)]; }
  double Value(const Exponent& k) const { return values_[basis_.Index(k)]; }
  // Mean E[x] and covariance E[(x − μ)(x − μ)ᵀ] from the moments of order 1 and 2 (order >= 2).
  Eigen::VectorXd Mean() const;
  Eigen::MatrixXd Covariance() const;
  // The same moments cut to a lower order.
  MomentSet Truncated(int order) const;

  // Moments CSV of docs/formats.md, "Moments CSV": header kx,ky,kz,value,stderr (planar: kx,ky,value,stderr).
  std::string ToCsv() const;

 private:
  MonomialBasis basis_;
  Eigen::VectorXd values_;
  Eigen::VectorXd standard_errors_;
};

// Moment error per order d = 1 … D of `estimate` against `reference` (same dim; orders up to the
// smaller of the two):
//     err_d = max_{|k| = d} |m̂_k − m_k| / max(|m_k|, s^k),   s^k = Π_i s_i^{k_i},  s_i = √E[x_i²]
// i.e. relative error, except that a moment smaller than the natural size s^k of a degree-k
// monomial at a typical point (for instance an exactly zero odd moment) is measured against s^k
// instead of itself, so zero moments never divide by zero. s comes from the reference.
// Element d−1 of the result is err_d.
std::vector<double> MaxRelativeErrorPerOrder(const MomentSet& estimate, const MomentSet& reference);

}  // namespace wsd
