// Conjugate Unscented Transformation (CUT) rules for the uniform distribution on [−1, 1]^n
// (Adurthi, Singla, Singh; docs/mathematics.md, "CUT rules"), built by solving their moment-constraint equations.
//
// A CUT rule is a union of symmetric point families; each family shares one radius and one weight:
//  - centre:              the origin (1 point);
//  - conjugate, m:        every point with exactly m nonzero entries, each ±r
//                         (2^m·C(n, m) points; m = 1 the principal axes ±r e_i, m = n the diagonals);
//  - scaled conjugate, m: as conjugate, but one of the m nonzero entries is ±t instead of ±r
//                         (m·2^m·C(n, m) points; t = h·r in the paper's notation).
// Every family is invariant under coordinate permutations and sign flips, so the rule integrates
// odd monomials to 0 and a monomial's sum depends only on the multiset of its (even) exponents.
// A rule of order K (K even) is exact to degree K + 1: for every partition 2(p_1 ≥ … ≥ p_s) of an
// even degree 2j <= K into s <= n parts,
//     Σ_f w_f Σ_{ξ ∈ family f} Π_i ξ_i^{2 p_i}  =  Π_i 1/(2 p_i + 1),
// one equation per partition (K = 4: 4 equations for n >= 2; K = 6: 7 for n >= 3; K = 8: 12 for
// n >= 4). The unknown radii and weights are solved with Ceres (bounded least squares from
// several deterministic starts); a rule is accepted only when all weights are positive, all
// points lie in the box (radii in (0, 1]) and the equations hold to 1e-13.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "wsd/moments/quadrature_rules.h"

namespace wsd {

enum class CutFamilyKind { kCentre, kConjugate, kScaledConjugate };

// One family of a layout. A radius, scaled radius or weight > 0 is held fixed; 0 means solved for.
struct CutFamilySpec {
  CutFamilyKind kind = CutFamilyKind::kConjugate;
  int nonzeros = 1;  // m; ignored for the centre
  double radius = 0.0;
  double scaled_radius = 0.0;  // t, scaled conjugate only
  double weight = 0.0;
};

// A solved family: the weight is per point.
struct CutFamily {
  CutFamilyKind kind;
  int nonzeros;
  double radius, scaled_radius, weight;
  int points;
};

struct CutRule {
  int order = 0, dim = 0;
  std::vector<CutFamily> families;  // in layout order
  QuadratureRule rule;              // all points, family by family
};

// Number of points of one family in n dimensions.
int CutFamilySize(const CutFamilySpec& family, int dim);

// Solves the moment equations of order `order` for one layout in `dim` dimensions; nullopt when
// no start reaches a solution with positive weights inside the box.
std::optional<CutRule> SolveCutLayout(int order, int dim, const std::vector<CutFamilySpec>& layout);

// The framework's CUT rule of order K ∈ {4, 6, 8} in `dim` (1 … 6) dimensions, solved on first
// use from the layout table in cut_rules.cc and cached; nullptr where no layout of the table has a
// positive-weight rule — (8, 6), see cut_rules.cc — or (order, dim) is outside the table.
// Thread-safe.
const CutRule* FindCutRule(int order, int dim);

// The orders with a table entry: 4, 6, 8.
std::vector<int> CutOrders();
// The largest dimension the table covers.
inline constexpr int kMaxCutDim = 6;

// A one-line description of a rule's families, e.g. "axes r=0.7303 w=0.1224; diagonals …".
std::string DescribeCutRule(const CutRule& rule);

}  // namespace wsd
