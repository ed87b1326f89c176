// Graded indexing of the monomials x^k = x^kx y^ky z^kz with |k| = kx + ky + kz <= D, in r = 2
// (kz = 0) or r = 3 dimensions. Order: by degree, then kx descending, then ky descending —
// the row order of the moments CSV (docs/formats.md, "Moments CSV"). Index lookup is O(1) through a dense table.
#pragma once

#include <array>
#include <vector>

namespace wsd {

using Exponent = std::array<int, 3>;

// The largest moment order the library supports: raw moments of order D need 2D-th powers for
// their standard errors, and the exact recursion stays well conditioned in double precision.
inline constexpr int kMaxMomentOrder = 12;

class MonomialBasis {
 public:
  MonomialBasis(int dim, int order);  // dim in {1, 2, 3}; 0 <= order <= 2 * kMaxMomentOrder

  int dim() const { return dim_; }
  int order() const { return order_; }
  int size() const { return static_cast<int>(exponents_.size()); }
  const Exponent& exponent(int index) const { return exponents_[index]; }
  const std::vector<Exponent>& exponents() const { return exponents_; }
  // Index of x^k; -1 when |k| > order or k has a component beyond dim.
  int Index(const Exponent& k) const {
    if (k[0] < 0 || k[1] < 0 || k[2] < 0 || k[0] + k[1] + k[2] > order_) return -1;
    const int side = order_ + 1;
    return table_[(k[0] * side + k[1]) * side + k[2]];
  }
  int Index(int kx, int ky, int kz = 0) const { return Index(Exponent{kx, ky, kz}); }
  // The indices [begin, end) of the monomials of degree d.
  int DegreeBegin(int d) const { return degree_begin_[d]; }
  int DegreeEnd(int d) const { return degree_begin_[d + 1]; }

  // Number of monomials of degree <= order in dim variables: C(order + dim, dim).
  static int Count(int dim, int order);

 private:
  int dim_, order_;
  std::vector<Exponent> exponents_;
  std::vector<int> degree_begin_;
  std::vector<int> table_;  // (order+1)^3 entries
};

inline int Degree(const Exponent& k) { return k[0] + k[1] + k[2]; }

// Binomial coefficient C(n, k) as a double (exact for the sizes used here).
double Binomial(int n, int k);

}  // namespace wsd
