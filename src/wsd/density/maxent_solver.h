// The maximum-entropy dual and its solvers (docs/mathematics.md, "Maximum-entropy density").
//
// Given basis moments m_k = E[φ_k] (|k| <= D, LegendreBasis) of a density on z ∈ B = [−1, 1]^r, the
// density of largest entropy with those moments is p_λ(z) = exp(Σ_{k≠0} λ_k φ_k(z) − log Z(λ)),
// λ the minimiser of the convex dual
//     F(λ) = log Z(λ) − Σ_{k≠0} λ_k m_k,   Z(λ) = ∫_B exp(Σ_{k≠0} λ_k φ_k(z)) dz,
//     ∇F = E_p[φ] − m,   ∇²F = Cov_p[φ],
// and F(λ*) is p*'s differential entropy. Z and the moments of p up to degree 2D (which give the
// Hessian through the products γ of LegendreBasis) come from an n-node Gauss–Legendre tensor rule
// on B, contracted one axis at a time (kernels/tensor_grid.h).
//
// Solvers: `newton` — Newton steps H Δ = −∇F (Cholesky), backtracking until the Armijo condition
// holds; `nlopt:ALGORITHM` — a gradient-based NLopt algorithm on F and ∇F. Both are converged by
// one rule: max_k |∇F_k| <= gradient_tolerance, or, once the solver stalls (Newton: the mismatch
// has not halved in 5 steps; NLopt: any stop but its evaluation cap), within 1000 ×
// gradient_tolerance — the rounding floors of the quadrature sums and of F. MMA and CCSAQ are not
// offered (too slow here). Grid: with nodes = 0 the fit starts at 2D + 4 nodes per axis and is
// re-solved (warm) on 1.5× + 1 more nodes, up to MaxEntMaxNodes, until a fit's log Z and moments
// agree on the next finer rule within grid_tolerance; a Hessian that is not positive definite on a
// rule also moves to the finer one (a coarse rule aliases the exponent). With nodes > 0 only that
// rule is used. Either way the accepted fit was validated on the rule ⌈1.5 n⌉ + 1 finer than the
// one it was fitted on: a fit whose exponent grows between the nodes changes its mass or moments
// there. On the last rule allowed (nodes > 0, or MaxEntMaxNodes) a fit that changes by more than
// grid_tolerance but at most likelihood_tolerance is accepted; more is under-resolved. With λ
// fixed, log p(x) = λ·φ(x) − log Z, so a rule change moves every log p, and so the held-out
// log-likelihood, by exactly Δ log Z: likelihood_tolerance is that accuracy, in nats
// (docs/mathematics.md, "Maximum-entropy density").
// Failures (a status, never an exception, never a NaN density): moments no density realises — the
// moment matrix E[φ_a φ_b] (|a|, |b| <= D/2) not positive definite — a Hessian that is not positive
// definite, no decrease along the Newton direction, the iteration cap, a fit that does not validate
// on the finest allowed rule, a non-finite value.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "wsd/density/legendre_basis.h"

namespace wsd {

enum class MaxEntTermination {
  kConverged,
  kNotRealisable,       // the moment matrix is not positive definite
  kHessianNotPositive,  // Cov_p[φ] on the grid is not positive definite
  kNoDecrease,          // backtracking found no decrease of F
  kIterationLimit,
  kUnderResolved,  // the fit changes on a finer rule than the finest allowed
  kNotFinite,
};
const char* TerminationName(MaxEntTermination termination);

struct MaxEntSolverOptions {
  std::string solver = "newton";       // newton | nlopt:ALGORITHM (MaxEntSolverNames)
  int nodes = 0;                       // Gauss–Legendre nodes per axis; 0: automatic refinement
  double gradient_tolerance = 1e-10;   // max_k |E_p[φ_k] − m_k| (orthonormal basis: O(1) moments)
  double grid_tolerance = 1e-9;        // refine until |Δ log Z| and max_k |Δ E_p[φ_k]| on the finer rule are within
  double likelihood_tolerance = 1e-6;  // ... or, on the last rule allowed, within this (nats of log-likelihood)
  int max_iterations = 200;            // per rule
};

// newton, and nlopt:ALGORITHM for the gradient-based NLopt algorithms but LD_MMA and LD_CCSAQ.
std::vector<std::string> MaxEntSolverNames();
// The most nodes per axis a fitting rule may have in `dim` dimensions (3: 106, 2: 532), so that its
// check rule ⌈1.5 n⌉ + 1 stays within MaxEntMaxCheckNodes (3: 160, 2: 800), the largest rule
// evaluated.
int MaxEntMaxNodes(int dim);
int MaxEntMaxCheckNodes(int dim);

struct MaxEntSolution {
  Eigen::VectorXd lambda;      // λ_k per basis function, λ_0 = 0
  double log_partition = 0;    // log Z(λ) on the fitting rule
  double entropy = 0;          // F(λ): the differential entropy of p in z
  int nodes = 0;               // the fitting rule's nodes per axis
  int validation_nodes = 0;    // the finer rule it was checked on
  int iterations = 0;          // solver iterations over all rules
  double moment_mismatch = 0;  // max_k |E_p[φ_k] − m_k| on the validation rule
  double mass_change = 0;      // |Z_validation / Z − 1|
  std::vector<double> dual;    // F after each iteration on the fitting rule (newton)
  MaxEntTermination termination = MaxEntTermination::kConverged;
  std::string message;  // one line: what stopped the solver
  bool ok() const { return termination == MaxEntTermination::kConverged; }
};

MaxEntSolution SolveMaxEnt(const LegendreBasis& basis, const Eigen::VectorXd& basis_moments,
                           const MaxEntSolverOptions& options);

// log Z(λ) and E_p[φ_k] (|k| <= basis order) on an n-node rule: for tests and validation.
struct MaxEntQuadrature {
  double log_partition = 0;
  Eigen::VectorXd moments;
};
MaxEntQuadrature EvaluateMaxEnt(const LegendreBasis& basis, const Eigen::VectorXd& lambda, int nodes);

}  // namespace wsd
