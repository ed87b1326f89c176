// A Gaussian mixture  p(x) = Σ_i w_i N(x | μ_i, Σ_i)  in r = 1, 2 or 3 dimensions (docs/mathematics.md, "Gaussian
// mixtures from moments"), the density type every method of the gmm family returns.
//
// Validated on construction: at least one component, every weight w_i >= 0 with Σ w_i = 1
// (to 1e-9), every mean of length r and every covariance r × r, symmetric (to 1e-9 relative) and
// positive definite. A violation is an InputError naming `source` and the key path
// ("components[2].covariance"), so a bad mixture JSON is reported like any bad input.
//
// Evaluation uses precomputed factors: Σ_i = L_i L_iᵀ (Cholesky), and for each component
//     log(w_i N(x | μ_i, Σ_i)) = c_i − ½ ‖L_i⁻¹ (x − μ_i)‖²,   c_i = log w_i − ½ r log 2π − Σ_j log L_i,jj,
// combined by log-sum-exp  log p = m + log Σ_i e^{ℓ_i − m},  m = max_i ℓ_i, so far points do not
// underflow. The batched kernel works on blocks of points in structure-of-arrays layout (the
// columns of an N × r matrix), is vectorised over points and spread over all cores.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace wsd {

struct MixtureRows;  // kernels/mixture_log_density.h

struct GaussianComponent {
  double weight = 1.0;
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
};

class GaussianMixture {
 public:
  explicit GaussianMixture(std::vector<GaussianComponent> components, const std::string& source = "mixture");

  int dim() const { return dim_; }
  int size() const { return static_cast<int>(components_.size()); }
  const std::vector<GaussianComponent>& components() const { return components_; }
  const GaussianComponent& component(int i) const { return components_[i]; }

  // One point (length r), vectorised over the components and allocation-free up to 512 of them
  // (the planner's access pattern); the same ℓ_i as the batches, summed in another order.
  double LogDensity(Eigen::Ref<const Eigen::VectorXd> point) const;
  double Density(const Eigen::VectorXd& point) const;
  // Batches: `points` is N × r, one point per row; the result has length N.
  Eigen::VectorXd LogDensities(const Eigen::MatrixXd& points) const;
  Eigen::VectorXd Densities(const Eigen::MatrixXd& points) const;
  // EM's E-step in the same batched kernel: responsibilities γ_ni = w_i N(x_n | μ_i, Σ_i) / p(x_n)
  // as an N × K matrix (column i for component i; rows sum to 1) and log p(x_n) (length N).
  void Responsibilities(const Eigen::MatrixXd& points, Eigen::MatrixXd* gamma, Eigen::VectorXd* log_densities) const;

  // `count` independent draws (count × r), deterministic in `seed`.
  Eigen::MatrixXd Sample(long long count, std::uint64_t seed) const;

  // Mixture mean Σ w_i μ_i and covariance Σ w_i (Σ_i + μ_i μ_iᵀ) − μ μᵀ.
  Eigen::VectorXd Mean() const;
  Eigen::MatrixXd Covariance() const;

  // The marginal density of the coordinates `axes` (distinct, ascending, in [0, r)): a mixture
  // with the same weights and the sub-vectors / sub-matrices of the means and covariances.
  GaussianMixture Marginal(const std::vector<int>& axes) const;

  // The density restricted to the plane x_axis = value:  p(x_rest, value) = scale · q(x_rest), with
  // scale = p_axis(value) the marginal density there and q the conditional mixture: weights
  // ∝ w_i N(value | μ_i,a, Σ_i,aa), means μ_i,rest + Σ_i,ra (value − μ_i,a) / Σ_i,aa, covariances
  // Σ_i,rr − Σ_i,ra Σ_i,arᵀ / Σ_i,aa. Requires r >= 2.
  struct Slice;
  Slice SliceAt(int axis, double value) const;

  // Mixture JSON (docs/formats.md, "Mixture JSON"): {"dim": r, "components": [{"weight", "mean", "covariance"}],
  // "meta": …}; `meta_json` is a JSON object text. FromJson validates as the constructor does and names `source` (a
  // file path) in every error, also for malformed JSON and wrong dimensions.
  std::string ToJson(const std::string& meta_json = "{}") const;
  static GaussianMixture FromJson(const std::string& text, const std::string& source);
  static GaussianMixture ReadJsonFile(const std::string& path);

 private:
  void EvaluateBatch(const Eigen::MatrixXd& points, double* log_densities, double* gamma) const;
  // The kernel's view of coefficients_ (kernels/mixture_log_density.h).
  MixtureRows Rows() const;

  int dim_ = 0;
  std::vector<GaussianComponent> components_;
  // The kernel's coefficient rows (MixtureRows, kernels/mixture_log_density.h), row j from j·K.
  std::vector<double> coefficients_;
};

struct GaussianMixture::Slice {
  GaussianMixture conditional;
  double scale;
};

}  // namespace wsd
