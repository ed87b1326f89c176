// The maximum-entropy workspace density (docs/mathematics.md, "Maximum-entropy density"; its file:
// docs/formats.md, "Max-entropy density").
//
// On the support box S = [lower, upper] (a box in x, base frame, metres) with standardised
// coordinates z = T (x − center) ∈ [−1, 1]^r (T = diag(2 / (upper − lower)), center the box's centre):
//     log p(x) = Σ_{|k| <= D} c_k z^k − log_normalizer  for x ∈ S,   p(x) = 0 outside,
// so that ∫_S p dx = 1. FitMaxEntDensity gets it from a chain: raw moments of x to order D from a
// moment back end, mapped exactly to z (AffineMoments) and to the Legendre basis (LegendreBasis),
// the dual solved (maxent_solver.h), and λ written back as monomial coefficients of z.
//
// Sampling is exact: the box is cut into cells, the polynomial bounded above on each cell by
// interval arithmetic (U_c), a cell drawn with probability ∝ vol_c e^{U_c}, a point uniform in it,
// and the point accepted with probability e^{f(z) − U_c}.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "wsd/core/registry.h"
#include "wsd/density/density.h"
#include "wsd/density/maxent_solver.h"
#include "wsd/kernels/polynomial_log_density.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

class MaxEntDensity : public Density {
 public:
  // Validates the fields (dimensions, finiteness, lower < upper, order 0 … 2·kMaxMomentOrder,
  // monomial count); an InputError naming `source` and the key otherwise.
  MaxEntDensity(int dim, int order, Eigen::VectorXd center, Eigen::MatrixXd transform, Eigen::VectorXd lower,
                Eigen::VectorXd upper, Eigen::VectorXd coefficients, double log_normalizer,
                const std::string& source = "");

  int dim() const override { return dim_; }
  long long components() const override { return coefficients_.size(); }  // monomial terms
  int order() const { return order_; }
  const Eigen::VectorXd& center() const { return center_; }
  const Eigen::MatrixXd& transform() const { return transform_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  // c_k, indexed as MonomialBasis(dim, order) indexes z^k.
  const Eigen::VectorXd& coefficients() const { return coefficients_; }
  double log_normalizer() const { return log_normalizer_; }

  // log p at each row of `points` (N × dim); −∞ outside the support (and at a coordinate that is
  // not finite).
  Eigen::VectorXd LogDensities(const Eigen::MatrixXd& points) const override;
  // The same, and ∂ log p / ∂x into *gradient (N × dim; 0 outside the support).
  Eigen::VectorXd LogDensitiesAndGradients(const Eigen::MatrixXd& points, Eigen::MatrixXd* gradient) const;
  // log p at one point (dim entries), to the bit as LogDensities.
  double LogDensity(Eigen::Ref<const Eigen::VectorXd> point) const override;
  // `count` exact samples (count × dim), the same for the same seed.
  Eigen::MatrixXd Sample(long long count, std::uint64_t seed) const;

  // How the density was fitted (MaxEntFit::SolverJson, a JSON object text): its file's "solver".
  void set_solver_json(std::string json) { solver_json_ = std::move(json); }
  const std::string& solver_json() const { return solver_json_; }

  // The file of docs/formats.md, "Max-entropy density", with `meta_json` (an object text) as its
  // "meta" member; shortest round-trip numbers.
  std::string ToJson(const std::string& meta_json = "{}") const override;
  static MaxEntDensity FromJson(const std::string& text, const std::string& source);

 private:
  // The kernel's view of this density; `rows` (3 entries) receives the derivative row pointers.
  PolynomialDensityView View(const double** rows) const;

  int dim_, order_;
  Eigen::VectorXd center_;
  Eigen::MatrixXd transform_;
  Eigen::VectorXd lower_, upper_, coefficients_;
  double log_normalizer_;
  std::vector<double> horner_;                   // the coefficients in the kernel's Horner order
  std::vector<std::vector<double>> derivative_;  // ∂/∂z_a, Horner order
  std::vector<double> transform_rows_;           // T row-major
  std::string solver_json_ = "{}";
};

struct MaxEntOptions {
  int order = 8;                  // moment order D, 2 … kMaxMomentOrder
  std::string moments = "exact";  // a moment back end name (MomentBackends())
  long long samples = 1000000;    // monte-carlo back end: samples
  std::uint64_t seed = 1;         // monte-carlo back end: seed
  // "manipulability": fit the moments of the weighted measure μ_w (kinematics/pose_weight.h), whose
  // density times MaxEntFit::SolutionCountScale() is the mean IK solution count S(x).
  std::string weight = "none";
  MaxEntSolverOptions solver;

  bool weighted() const { return weight != "none"; }
  // The moment back end of the fit: `moments`, except that a weighted fit takes monte-carlo in place
  // of exact (the recursion cannot carry the weight).
  std::string MomentBackendName() const;
  // Its options: samples and seed for monte-carlo, the weight for a weighted fit.
  OptionValues MomentBackendOptions() const;
};

struct MaxEntFit {
  MaxEntSolution solution;               // diagnostics
  std::optional<MaxEntDensity> density;  // absent when the fit failed
  double moment_seconds = 0.0, solve_seconds = 0.0;
  // A weighted fit: E[w] and its standard error, and |Q| / Vol SO(d) of the chain, so that
  // S(x) = SolutionCountScale() · p(x) (docs/mathematics.md, "Reachability without inverse kinematics").
  double total_weight = 1.0, total_weight_stderr = 0.0, joint_box_volume = 1.0, rotation_group_volume = 1.0;
  double SolutionCountScale() const { return joint_box_volume * total_weight / rotation_group_volume; }
  // The "solver" member of the density's file: options, termination, iterations, rules, mismatch, times.
  std::string SolverJson(const MaxEntOptions& options) const;
};

// Options are valid (checked by the density registry); a fit that fails is a status in `solution`.
MaxEntFit FitMaxEntDensity(const Chain& chain, const MaxEntOptions& options);

}  // namespace wsd
