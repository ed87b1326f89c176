// Separable sums on a tensor grid of r = 2 or 3 axes: the quadrature of the maximum-entropy density
// (docs/mathematics.md, "Maximum-entropy density"). A native kernel (docs/architecture.md, "Build"): no Eigen.
//
// Every axis has the same n nodes. A table of degree P holds a 1-D polynomial family at the nodes,
// table[d·n + i] = t_d(node_i) for d = 0 … P. Grid values are stored with the last axis fastest,
// q[(i_0·n + i_1)·n + i_2]; coefficients and moments in a dense cube of side (P + 1), last axis
// fastest, c[(k_0·(P+1) + k_1)·(P+1) + k_2], used for total degree |k| <= P only.
//
//   TensorExpand    f(i) = Σ_{|k| <= D} c_k Π_a t_{k_a}(node_{i_a})      cost O(n^r (D + 1))
//   TensorContract  G_k  = Σ_i q(i) Π_a t_{k_a}(node_{i_a}),  |k| <= P   cost O(n^r (P + 1))
//   ExpWeights      q(i) = Π_a w_{i_a} · e^{f(i) − s},  returns Σ_i q(i)
// Each contracts one axis at a time, so no product of the grid with the K basis functions is formed.
#pragma once

namespace wsd {

// f (n^dim values) from coefficients c (cube of side order + 1) and a table of degree >= order.
void TensorExpand(int dim, int order, int nodes, const double* table, const double* coefficients, double* f);

// G (cube of side degree + 1, entries with total degree > degree set to 0) from grid values q and a
// table of degree >= degree.
void TensorContract(int dim, int degree, int nodes, const double* table, const double* q, double* moments);

// q(i) = Π_a weights[i_a] · exp(f(i) − shift) over the n^dim grid (f may equal q); returns Σ q.
double ExpWeights(int dim, int nodes, const double* weights, const double* f, double shift, double* q);

}  // namespace wsd
