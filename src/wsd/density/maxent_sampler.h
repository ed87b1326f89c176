// Exact draws of a maximum-entropy density by rejection from a piecewise-constant envelope
// (docs/mathematics.md, "Maximum-entropy density", sampling).
//
// The density in standardised coordinates is q(z) ∝ exp(f(z)), f(z) = Σ_{|k| <= D} c_k z^k, on a box
// B in z. The box is cut into cells C; on each cell an upper bound
//     U_C = min( interval bound of f over C,  f(m_C) + Σ_a sup_C |∂f/∂z_a| · w_a / 2 )
// holds (m_C the cell's centre, w its widths; the second is the mean-value theorem, with sup |∂_a f|
// bounded by interval arithmetic on the derivative), so exp(U_C) ≥ q on C up to its constant. A
// proposal draws a cell with probability ∝ vol_C e^{U_C}, a point z uniform in it, and accepts it
// with probability e^{f(z) − U_C}: the accepted points are exact draws of q. (A support that is not
// a box in z — a transform that is not diagonal — is the box around its image, and points outside
// the support are refused by the caller's test.)
//
// The cells are refined where they waste proposals: starting from a uniform grid (8 per axis),
// every cell whose bound is within 30 nats of the best centre value max_C f(m_C) (a lower bound of
// max f; a cell further below carries no proposals worth having) and exceeds its own centre value by
// more than 0.5 is bisected on every axis, pass after pass, until the estimated acceptance
// Σ vol e^{f(m)} / Σ vol e^{U} reaches one half, after 60 passes, or at kMaxCells. The bounds'
// excess over max_C f shrinks linearly with the cell width. On ur10e the envelope takes about half
// a second to build at orders 6-10 (once per density) and then draws millions of points a second.
//
// Sampling checks core/interrupt.h between chunks of proposals and gives up (an InputError naming
// the density) once more than kMinAttempts proposals were made and fewer than one in
// kMaxAttemptsPerDraw was accepted: a density too concentrated for its envelope fails in bounded
// time, never hangs.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace wsd {

class MaxEntEnvelope {
 public:
  static constexpr long long kMaxCells = 1 << 19;
  static constexpr long long kMinAttempts = 1000000;
  static constexpr long long kMaxAttemptsPerDraw = 1000;

  // f by its coefficients in Horner order (kernels/polynomial_log_density.h) and its dim partial
  // derivatives (Horner order, order − 1; empty for order 0), on the box z_min … z_max, with at
  // most max_cells cells.
  MaxEntEnvelope(int dim, int order, std::vector<double> horner, std::vector<std::vector<double>> derivatives,
                 const Eigen::VectorXd& z_min, const Eigen::VectorXd& z_max, long long max_cells = kMaxCells);

  // `count` exact draws of q restricted to the points of the box where `inside` holds (count × dim,
  // in z), the same for the same seed; `name` names the density in the message when sampling gives
  // up (the cap above).
  Eigen::MatrixXd Sample(long long count, std::uint64_t seed, const std::string& name,
                         const std::function<bool(const double* z)>& inside) const;

 private:
  struct Cell {
    double lo[3], hi[3];
    double bound, centre_value;
  };
  Cell MakeCell(const double* lo, const double* hi) const;

  int dim_, order_;
  std::vector<double> horner_;
  std::vector<std::vector<double>> derivatives_, negated_derivatives_;
  std::vector<double> lo_, width_;  // dim per cell
  std::vector<double> bound_, cumulative_;
};

}  // namespace wsd
