// `convolution`: the grid density recursion (the convolution method, docs/mathematics.md, "Moment back ends"), distal
// to base.
//
// The density of p_{i−1} = Rz(θ_i + o_i)(A_i p_i + t_i) (the joint's fixed link, chain.h; DH:
// A_i = Rx(α_i), t_i = [a_i, 0, d_i]; planar: A_i = I, t_i = [0, ℓ_i]) is the density of p_i pushed
// through the fixed affine map and
// then averaged over the joint angle:
//     ρ_{i−1}(x) = E_θ[ ρ_{A p + t}(Rz(θ + o)ᵀ x) ],
// a convolution over the rotation group. On a grid: every occupied cell of p_i (its mass at its
// centre) is mapped by the affine step and rotated to each of M angular nodes θ_j with weight
// w_j, and each image deposits its mass on the 2^r surrounding cell centres of the grid of
// p_{i−1} by multilinear (cloud-in-cell) weights — which conserves mass and the mean exactly (up to
// the fixed-point rounding below). The grid of p_{i−1} is fitted to the bounding box of those images, `cells` cells per
// axis (an axis of zero extent gets one cell). Angular nodes, for moments of order <= D: when the range is a whole
// number q >= 1 of turns (width/2π within 1e-9 of q), θ mod 2π is uniform on one turn and the rule is M equally spaced
// nodes on [lower, lower + 2π) with weights 1/M, exact for e^{ikθ}, |k| < M — so M >= D + 1 is required (M = D leaves
// the top-order characteristic value at ±1, not 0; nodes spread over q > 1 turns would repeat modulo 2π). Any other
// range takes the Gauss–Legendre rule on [lower, upper] with max(M, n_D) nodes, n_D the fewest whose error bound for
// e^{ikθ}, |k| <= D, is below 1e-15. The angular rule is then exact for every moment of order <= D, and the raw moments
// are those of the final grid, Σ_c mass_c x_c^k. Error source: grid resolution only (cloud-in-cell adds up to h²/4 of
// variance per axis per joint, h the cell size). Deposits are accumulated in 62-bit fixed point (round(m · 2^62) per
// deposit, integer sums), so the grid is bit-identical whatever the thread count or scheduling; the rounding adds at
// most 2^-63 per deposit to a cell's mass (below 1e-9 in total even for 10^10 deposits, far under the grid error) and
// the mass sums to 1 within that. Work: O(Σ_i occupied cells · M); memory: the double grid plus one 64-bit grid per
// worker thread, at most 8, and the occupied cells (4 doubles each). The grid recursion ends at the first joint's
// frame; the base transform B is applied to the moments exactly (affine_moments.h), and to the grid only when B is a
// translation. Revolute joints only: a chain with a prismatic joint is `unsupported` here (the exact and quadrature
// back ends serve it).
#pragma once

#include <array>
#include <vector>

#include "wsd/moments/moment_backend.h"

namespace wsd {

// A discrete probability measure: point masses on the nodes of a regular lattice in the chain's
// task space (base frame, metres) — the convolution's native result, whose moments Σ mass·x^k
// are exact for the measure. Node (ix, iy, iz) sits at origin + (ix, iy, iz) ∘ cell_size and
// holds mass[(ix·ny + iy)·nz + iz]; the masses sum to 1. Planar lattices have dim = 2 and
// counts[2] = 1. As a density (mass / CellVolume() on the cell around each node) it is the
// piecewise-constant GridDensity of density/grid_density.h, wsd's one grid density type.
struct MassLattice {
  int dim = 3;
  std::array<double, 3> origin{{0.0, 0.0, 0.0}};
  std::array<double, 3> cell_size{{1.0, 1.0, 1.0}};
  std::array<int, 3> counts{{1, 1, 1}};
  std::vector<double> mass;

  long long size() const { return static_cast<long long>(counts[0]) * counts[1] * counts[2]; }
  long long Index(int ix, int iy, int iz) const {
    return (static_cast<long long>(ix) * counts[1] + iy) * counts[2] + iz;
  }
  double Centre(int axis, int i) const { return origin[axis] + i * cell_size[axis]; }
  // Product of the cell sizes over the task axes (an axis with a single cell counts 1).
  double CellVolume() const;
};

// The angular nodes and weights of one joint for the grid recursion (angles include the offset),
// for moments of order <= `order`: `nodes` periodic nodes on a whole-turn range, else at least
// `nodes` Gauss–Legendre nodes (more when the order and width need them), as described above.
void AngularRule(const Joint& joint, double offset, int nodes, int order, std::vector<double>* angles,
                 std::vector<double>* weights);

// The most partial (fixed-point) grids ConvolveWorkspace holds at once: one per worker thread, up
// to this many.
inline constexpr int kMaxConvolutionPartialGrids = 8;

// The grid density of B⁻¹ x (x the chain's end-effector point, B its base transform), with the
// angular rules exact to moment order `order`: `cells` >= 2 cells per axis, `angular_nodes` >=
// order + 1 nodes per joint angle; revolute joints only.
MassLattice ConvolveWorkspace(const Chain& chain, int cells, int angular_nodes, int order);

// Raw moments Σ_c mass_c x_c^k of a grid density, |k| <= order.
MomentSet GridMoments(const MassLattice& grid, int order);

class ConvolutionBackend : public MomentBackend {
 public:
  // cells >= 2 and angular_nodes >= 0 are checked by the registry.
  ConvolutionBackend(int cells, int angular_nodes) : cells_(cells), angular_nodes_(angular_nodes) {}
  std::string name() const override { return "convolution"; }
  // An explicit angular node count below order + 1, or a spatial grid of more than 256 cells per
  // axis, is an InputError about the option ("angular_nodes", "cells"; see RethrowLocated);
  // angular_nodes = 0 picks max(order + 1, 2·cells); a prismatic joint is an UnsupportedError.
  MomentResult Compute(const Chain& chain, int order) const override;
  // The lattice of the end-effector point in the base frame (Compute's lattice moved by the base
  // translation); a base with a rotation is an UnsupportedError.
  MassLattice Lattice(const Chain& chain, int order) const;

 private:
  int AngularNodes(const Chain& chain, int order) const;
  int cells_, angular_nodes_;
};

}  // namespace wsd
