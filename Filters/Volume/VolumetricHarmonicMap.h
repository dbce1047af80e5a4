// Volumetric harmonic maps on tetrahedral meshes with Dirichlet boundary values (DESIGN.md §4.7, §4.12): a
// scalar or circle-valued function (values in R/Z, given by integer jumps n(e) across a cut), and a complex
// section of a flat bundle whose holonomy is a power of ρ. Both minimise the cotan Dirichlet energy
// Σ_e w_e |difference across e|² with the fixed points' values kept. Pure C++ (Eigen), no VTK.
#pragma once

#include "TetComplex.h"

#include <complex>
#include <limits>
#include <string>
#include <vector>

namespace cm
{

/// A jump not yet known (ExtendIntegerJumps fills them in).
constexpr int UnknownJump = std::numeric_limits<int>::min();

/// Extends the integer jumps n(e) (from Edges[e][0] to Edges[e][1]) given on some edges (the others UnknownJump,
/// typically the boundary's) into the whole complex so that they are closed, n_ab + n_bc − n_ac = 0 on every
/// triangle: 0 on a breadth-first tree from the `seed` points out to every other point, the rest by closure
/// around triangles. False with `error` when some edge stays unknown or a triangle is not closed (the given jumps
/// are not the restriction of a closed cochain: a boundary angle that does not extend into the solid).
bool ExtendIntegerJumps(
  const TetComplex& complex, const std::vector<char>& seed, std::vector<int>& jump, std::string& error);

/// The free points (fixed[q] == 0) numbered 0..n−1 in point order; −1 for fixed points. Returns n.
int NumberFreePoints(const std::vector<char>& fixed, std::vector<int>& freeIndex);

/// The harmonic circle-valued function θ: at every free point Σ_j w_ij (θ_i − θ_j − n_ij) = 0, the fixed points'
/// values kept (n_ij = jump of the edge from i to j; an empty `jump` means a real-valued function). Solved by
/// conjugate gradients to relative residual 1e-10. False with `error` when it does not converge.
bool SolveCircleValuedHarmonic(const TetComplex& complex, const std::vector<double>& weight,
  const std::vector<char>& fixed, const std::vector<int>& jump, std::vector<double>& theta, std::string& error);

/// The harmonic section z of the flat bundle with holonomy ρ: at every free point Σ_j w_ij (z_i − ρ^{n_ij} z_j) = 0
/// (z_j seen from i is ρ^{n_ij} z_j), the fixed points' values kept. |ρ| = 1. Conjugate gradients as above.
bool SolveFlatBundleHarmonic(const TetComplex& complex, const std::vector<double>& weight,
  const std::vector<char>& fixed, const std::vector<int>& jump, std::complex<double> rho,
  std::vector<std::complex<double>>& z, std::string& error);

/// ρⁿ for |ρ| = 1 (ρ^−1 = conj ρ) by repeated multiplication, exact for the quarter turns ±1, ±i.
std::complex<double> HolonomyPower(std::complex<double> rho, int n);

} // namespace cm
