#include "wsd/moments/affine_moments.h"

#include <map>
#include <memory>
#include <mutex>

#include "wsd/core/errors.h"

namespace wsd {

namespace {

// Row n of Pascal's triangle, C(n, 0 … n), for n <= 2·kMaxMomentOrder.
const double* BinomialRow(int n) {
  static const auto table = [] {
    std::vector<std::vector<double>> rows;
    for (int row = 0; row <= 2 * kMaxMomentOrder; ++row) {
      std::vector<double> values(row + 1);
      for (int j = 0; j <= row; ++j) values[j] = Binomial(row, j);
      rows.push_back(values);
    }
    return rows;
  }();
  return table[n].data();
}

}  // namespace

MomentSet AffineMoments(const MomentSet& p, const Eigen::MatrixXd& A, const Eigen::VectorXd& t) {
  const int dim = p.dim();
  WSD_CHECK(A.rows() == dim && A.cols() == dim && t.size() == dim, "affine map of the wrong size");
  const MonomialBasis& basis = p.basis();
  const int size = basis.size();
  // poly[index] holds the coefficients, over `basis`, of the polynomial q^k (k = exponent(index)) in p.
  std::vector<Eigen::VectorXd> poly(size, Eigen::VectorXd::Zero(size));
  poly[0][0] = 1.0;
  MomentSet q(dim, p.order());
  for (int index = 1; index < size; ++index) {
    Exponent k = basis.exponent(index);
    int axis = 0;
    while (k[axis] == 0) ++axis;
    --k[axis];
    const Eigen::VectorXd& lower = poly[basis.Index(k)];  // q^{k − e_axis}, of degree |k| − 1
    Eigen::VectorXd& product = poly[index];
    for (int term = 0; term < basis.DegreeEnd(Degree(k)); ++term) {
      const double coefficient = lower[term];
      if (coefficient == 0.0) continue;
      product[term] += coefficient * t[axis];
      for (int j = 0; j < dim; ++j) {
        Exponent raised = basis.exponent(term);
        ++raised[j];
        product[basis.Index(raised)] += coefficient * A(axis, j);
      }
    }
    q.values()[index] = product.dot(p.values());
  }
  return q;
}

namespace {

// E[(x_axis + s)^k ⋯] = Σ_j C(k_axis, j) E[s^{k_axis − j}] E[x_axis^j ⋯] for s independent of the
// point, given shift_moments[e] = E[s^e], in place.
void ShiftAlongAxis(const MonomialBasis& basis, int axis, const double* shift_moments, Eigen::VectorXd* moments) {
  Eigen::VectorXd& m = *moments;
  // Highest exponent along `axis` first, so each update reads only moments not yet overwritten.
  for (int index = basis.size() - 1; index >= 0; --index) {
    Exponent k = basis.exponent(index);
    const int top = k[axis];
    if (top == 0) continue;
    const double* binomial = BinomialRow(top);
    double sum = 0.0;
    for (int j = 0; j <= top; ++j) {
      k[axis] = j;
      sum += binomial[j] * shift_moments[top - j] * m[basis.Index(k)];
    }
    m[index] = sum;
  }
}

}  // namespace

void TranslateMoments(const MonomialBasis& basis, int axis, double t, Eigen::VectorXd* moments) {
  if (t == 0.0) return;
  const int order = basis.order();
  double powers[2 * kMaxMomentOrder + 1];
  powers[0] = 1.0;
  for (int i = 1; i <= order; ++i) powers[i] = powers[i - 1] * t;
  ShiftAlongAxis(basis, axis, powers, moments);
}

void ShiftMomentsRandomly(const MonomialBasis& basis, int axis, const std::vector<double>& shift_moments,
                          Eigen::VectorXd* moments) {
  WSD_CHECK(static_cast<int>(shift_moments.size()) > basis.order(), "shift moments needed up to the order");
  ShiftAlongAxis(basis, axis, shift_moments.data(), moments);
}

namespace {

using Complex = std::complex<double>;

// For each degree e: to_complex[e](a, j) is the coefficient of u^j v^{e−j} in w^a w̄^{e−a};
// to_real[e](j, a) the coefficient of w^a w̄^{e−a} in u^j v^{e−j}. Both fixed per order.
struct PlaneTables {
  std::vector<Eigen::MatrixXcd> to_complex, to_real;
};

// Multiplies a homogeneous polynomial in two variables (coefficient i ↔ first variable power i)
// by (c0·first + c1·second).
std::vector<Complex> TimesLinear(const std::vector<Complex>& poly, Complex c0, Complex c1) {
  std::vector<Complex> result(poly.size() + 1, 0.0);
  for (size_t i = 0; i < poly.size(); ++i) {
    result[i + 1] += poly[i] * c0;
    result[i] += poly[i] * c1;
  }
  return result;
}

const PlaneTables& TablesFor(int order) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<PlaneTables>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& entry = cache[order];
  if (entry) return *entry;
  entry = std::make_unique<PlaneTables>();
  const Complex i(0.0, 1.0);
  for (int e = 0; e <= order; ++e) {
    Eigen::MatrixXcd to_complex(e + 1, e + 1), to_real(e + 1, e + 1);
    for (int a = 0; a <= e; ++a) {
      std::vector<Complex> poly{1.0};  // in (u, v): w = u + i v, w̄ = u − i v
      for (int n = 0; n < a; ++n) poly = TimesLinear(poly, 1.0, i);
      for (int n = a; n < e; ++n) poly = TimesLinear(poly, 1.0, -i);
      for (int j = 0; j <= e; ++j) to_complex(a, j) = poly[j];
    }
    for (int j = 0; j <= e; ++j) {
      std::vector<Complex> poly{1.0};  // in (w, w̄): u = (w + w̄)/2, v = (w − w̄)/(2i)
      for (int n = 0; n < j; ++n) poly = TimesLinear(poly, 0.5, 0.5);
      for (int n = j; n < e; ++n) poly = TimesLinear(poly, 0.5 / i, -0.5 / i);
      for (int a = 0; a <= e; ++a) to_real(j, a) = poly[a];
    }
    entry->to_complex.push_back(to_complex);
    entry->to_real.push_back(to_real);
  }
  return *entry;
}

}  // namespace

void RotateMomentsInPlane(const MonomialBasis& basis, int u, int v, const std::vector<Complex>& phi,
                          Eigen::VectorXd* moments) {
  const int order = basis.order();
  WSD_CHECK(static_cast<int>(phi.size()) > order, "characteristic function needed up to the order");
  const PlaneTables& tables = TablesFor(order);
  const int other = 3 - u - v;
  const bool has_other = other < basis.dim();
  Eigen::VectorXcd complex_moments(order + 1), rotated(order + 1);
  Eigen::VectorXd real_moments(order + 1);
  int index[2 * kMaxMomentOrder + 1];
  for (int c = 0; c <= (has_other ? order : 0); ++c) {
    for (int e = 1; e <= order - c; ++e) {
      Exponent k{0, 0, 0};
      k[other % 3] = has_other ? c : 0;
      for (int j = 0; j <= e; ++j) {
        k[u] = j;
        k[v] = e - j;
        index[j] = basis.Index(k);
        real_moments[j] = (*moments)[index[j]];
      }
      complex_moments.head(e + 1).noalias() = tables.to_complex[e] * real_moments.head(e + 1);
      for (int a = 0; a <= e; ++a) {
        const int frequency = 2 * a - e;
        complex_moments[a] *= frequency >= 0 ? phi[frequency] : std::conj(phi[-frequency]);
      }
      rotated.head(e + 1).noalias() = tables.to_real[e] * complex_moments.head(e + 1);
      for (int j = 0; j <= e; ++j) (*moments)[index[j]] = rotated[j].real();
    }
  }
}

}  // namespace wsd
