// Holomorphic 1-forms of a closed triangle surface (Gu–Yau; DESIGN.md §4.2–4.3): harmonic forms by projecting
// the tree-cotree cohomology basis, their conjugates by the wedge/inner-product pairing, the holomorphic basis
// normalised on the canonical a-cycles, the Riemann matrix and the zeros. Pure C++ (Eigen), no VTK.
#pragma once

#include "HomologyBasis.h"
#include "IntrinsicTriangulation.h"
#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <complex>
#include <string>
#include <vector>

namespace cm
{

/// How the conjugate *h of a harmonic form is expressed in the harmonic basis, *h_i = Σ_j Λ_ij h_j.
enum class HodgeStarEstimate
{
  /// Λᵀ = W⁻¹ G from G_ij = ⟨h_i, h_j⟩ (cotan inner product) = ∫ h_i ∧ *h_j and W_ij = ∫ h_i ∧ h_j.
  Galerkin = 0,
  /// Λᵀ = ½ (W⁻¹ G − G⁻¹ W): the mean of the Galerkin estimate and of the L² projection of the rotated
  /// gradients (−G⁻¹ W). Cancels the first-order defect of *² = −1; much more accurate (see Documentation).
  Symmetrized = 1,
};

struct HolomorphicFormsOptions
{
  HodgeStarEstimate HodgeStar = HodgeStarEstimate::Symmetrized;
  /// Edge weights (the discrete Hodge star on 1-forms) to use instead of the cotan weights of the embedding,
  /// one per edge of MeshTopology; e.g. 1 on every edge of a quad mesh for its quad-mesh metric (each quad a
  /// unit square, triangulated: the diagonals get weight 0). Needed for polygon (non-triangle) faces.
  Eigen::VectorXd EdgeWeights;
  /// Canonical cycles to use (a_1..a_g then b_1..b_g, closed vertex walks with a_i·b_j = δ_ij); empty: compute
  /// them (tree-cotree generators reduced to a symplectic basis).
  std::vector<std::vector<int>> CanonicalCycles;
  /// Compute the Laplacian, the co-differential and the inner product on the intrinsic Delaunay triangulation of
  /// the input (edge flips in its own metric, DESIGN.md §4.10): every cotan weight ≥ 0 however badly shaped the
  /// triangles, the same polyhedral surface. The forms stay cochains on the input edges. Ignored with EdgeWeights.
  /// Off by default for now: the Strebel foliation still measures |Φ| area per input face, and its exact
  /// identity Σ height × ∮*h = area needs the forms' inner product on the same triangulation
  /// (Documentation/IntrinsicDelaunay.md).
  bool IntrinsicDelaunay = false;
};

struct Zero
{
  int Vertex;
  int Order;
};

struct HolomorphicForms
{
  int Genus = 0;
  HomologyGenerators Generators;
  /// Canonical basis as closed vertex walks: a_1..a_g, b_1..b_g.
  std::vector<std::vector<int>> ACycles, BCycles;
  /// 2g × 2g algebraic intersection numbers γ_i·γ_j of the generator loops (Generators.Loops).
  Eigen::MatrixXi Intersection;
  /// 2g × 2g integer coordinates of the canonical cycles in the generator loops: row i is a_1..a_g, b_1..b_g
  /// expressed as Σ_j CycleCoordinates(i, j) γ_j (so CycleCoordinates · Intersection · CycleCoordinatesᵀ = J).
  Eigen::MatrixXi CycleCoordinates;
  /// E × 2g harmonic 1-forms h_k (h_k = θ_k + d f_k, θ_k the cochains dual to the generator loops).
  Eigen::MatrixXd Harmonic;
  /// 2g × 2g G_ij = ⟨h_i, h_j⟩, the cotan inner product (Dirichlet energies) of the harmonic forms, on the
  /// triangulation the Laplacian was built on.
  Eigen::MatrixXd Gram;
  /// 2g × 2g Λᵀ of the conjugates: *h_k = Σ_j Λ_kj h_j, i.e. the matrix of conjugates is Harmonic · LambdaT.
  Eigen::MatrixXd LambdaT;
  /// The conjugate *α of the harmonic form α = Harmonic · coefficients (an edge cochain).
  Eigen::VectorXd Conjugate(const Eigen::VectorXd& coefficients) const { return Harmonic * (LambdaT * coefficients); }
  /// E × g real and imaginary parts of the normalised holomorphic basis ζ_i (∮_{a_j} ζ_i = δ_ij).
  Eigen::MatrixXd HolomorphicReal, HolomorphicImag;
  /// The same as one complex E × g matrix, HolomorphicReal + i HolomorphicImag.
  Eigen::MatrixXcd Holomorphic() const
  {
    return this->HolomorphicReal.cast<std::complex<double>>() +
      std::complex<double>(0.0, 1.0) * this->HolomorphicImag.cast<std::complex<double>>();
  }
  /// (i, j) = ∮_{a_j} ζ_i and ∮_{b_j} ζ_i; the Riemann matrix Ω is PeriodsB.
  Eigen::MatrixXcd PeriodsA, PeriodsB;
  /// Genus 1: τ = Ω_11 reduced to the fundamental domain |Re τ| ≤ ½, |τ| ≥ 1.
  std::complex<double> Tau{ 0.0, 0.0 };
  /// max |Ω − Ωᵀ| / max |Ω|, and the smallest eigenvalue of Im Ω (positive by Riemann's relations).
  double SymmetryError = 0.0;
  double ImagMinEigenvalue = 0.0;
  /// Worst face circulation / worst |h(e)| (closedness, on the input faces) and worst |δh| / worst Σ|w h| at a
  /// vertex (co-closedness, on the triangulation the Laplacian was built on), over all harmonic forms.
  double ClosednessError = 0.0;
  double CoclosednessError = 0.0;
  /// Zeros of each ζ_i: vertices with non-zero index, order = (sign changes of Re ζ_i around the vertex)/2 − 1,
  /// counted on the triangulation the Laplacian was built on (where the forms are harmonic: with intrinsic
  /// Delaunay, the sign pattern on the input's slivers says nothing).
  std::vector<std::vector<Zero>> Zeros;
  /// Intrinsic Delaunay: whether it was used, the number of edge flips, whether flipping converged, and the
  /// smallest cotan weight of an interior edge of the triangulation the Laplacian was built on (≥ 0 up to rounding
  /// when IntrinsicDelaunay is on; negative weights of the input show up here when it is off).
  bool UsedIntrinsicDelaunay = false;
  int IntrinsicFlips = 0;
  bool IntrinsicDelaunayConverged = true;
  double MinCotanWeight = 0.0;
  /// Milliseconds. TopologyMs (tree-cotree, cohomology, canonical cycles) and FactorizationMs (intrinsic Delaunay
  /// flips, cotan weights, the Laplacian and its factorization) run at the same time on two threads; SolveMs
  /// follows (harmonic projection, conjugates, normalisation, zeros).
  double TopologyMs = 0.0, FactorizationMs = 0.0, SolveMs = 0.0;
  /// Of FactorizationMs: building the intrinsic triangulation and flipping it to Delaunay.
  double IntrinsicMs = 0.0;
};

/// Computes the holomorphic forms of a closed, connected, oriented manifold triangle mesh of genus ≥ 1 that passed
/// ValidateSurface. Returns false with `error` set when the given cycles are not a canonical basis, or on a
/// numerical failure.
bool ComputeHolomorphicForms(const SurfaceMesh& mesh, const HolomorphicFormsOptions& options,
  HolomorphicForms& result, std::string& error);
/// The same with the mesh's connectivity already built (e.g. ValidationReport::Topology).
bool ComputeHolomorphicForms(const SurfaceMesh& mesh, const MeshTopology& topology,
  const HolomorphicFormsOptions& options, HolomorphicForms& result, std::string& error);

/// τ reduced to the fundamental domain of SL(2, Z): |Re τ| ≤ ½ and |τ| ≥ 1 (Im τ > 0 assumed).
std::complex<double> ReduceToFundamentalDomain(std::complex<double> tau);

/// The Abel–Jacobi map at the vertices: μ(v) = ∫_{root}^{v} ζ along a breadth-first tree from the first used
/// vertex (rows: vertices, columns: the forms; ζ an E × g complex edge cochain, oriented low → high). Any other
/// paths change μ by periods, i.e. by lattice vectors once the forms are normalised. Unused vertices get 0.
Eigen::MatrixXcd AbelJacobiMap(const MeshTopology& topology, const Eigen::MatrixXcd& zeta);

/// Zeros of a real harmonic 1-form (edge cochain): vertices where the signs of α(v→w) change more than twice
/// around v. Exact ties are broken by vertex id, so the orders always sum to −χ.
std::vector<Zero> ZerosOfForm(const MeshTopology& topology, const Eigen::VectorXd& form);
/// The same on an intrinsic triangulation (form: one value per intrinsic edge, along its halfedge 2e; ties
/// count as increasing along it). Its vertices are the input's, so the zeros are input vertices.
std::vector<Zero> ZerosOfForm(const IntrinsicTriangulation& triangulation, const Eigen::VectorXd& form);

/// A discrete form can have vertices of order −1, extrema of its local primitive (where cotan weights are
/// negative), which no holomorphic form has. The orders still sum to −χ, so each sits beside a spurious simple
/// zero: a pair of total index 0 at the scale of one triangle. Each order −1 is cancelled against the nearest
/// positive-order zeros within `maxRings` edge rings (breadth first, ties in the mesh's edge order). `kept` gets
/// the zeros left (by vertex id), all of positive order and with the same total; `pairs` counts the cancelled
/// units of order. False, with the vertex named, when a negative order finds no partner that close.
bool CancelSpuriousZeros(const MeshTopology& topology, const std::vector<Zero>& zeros, int maxRings,
  std::vector<Zero>& kept, int& pairs, std::string& error);

} // namespace cm
