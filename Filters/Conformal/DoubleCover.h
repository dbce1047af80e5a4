// The Schottky double of a surface with boundary (DESIGN.md §4.13): the surface glued to its mirror image along
// the boundary. A compact oriented surface of genus g with b boundary loops doubles to a closed surface of genus
// 2g + b − 1 with an anti-holomorphic involution (each point to its mirror image) that fixes the boundary. The
// mirror sheet has the same vertex positions and reversed faces, so every intrinsic quantity (cotan weights,
// angles, areas) is the surface's own; only the embedding is degenerate (the sheets coincide). Holomorphic forms of
// the double restricted to the first sheet are the surface's forms with boundary behaviour (seed 000), and its
// period matrix is the surface's conformal invariant: an annulus r₁ < |z| < r₂ doubles to a torus with
// τ = i π / log(r₂ / r₁) in the fundamental domain. Pure C++.
#pragma once

#include "HolomorphicForms.h"
#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace cm
{

struct DoubleCover
{
  /// The first sheet: the input's vertices (the same ids) and faces, with every chord (an interior edge whose ends
  /// are both on the boundary, which the double would share among four faces) split at its midpoint (new vertices
  /// after the input's, the faces fanned in their planes); then the mirror copies of the first sheet's interior
  /// vertices and its faces reversed, whose boundary vertices are the input's.
  SurfaceMesh Mesh;
  /// Per vertex of the double: the input vertex it is or mirrors (−1 for a chord midpoint); per face: the input
  /// face it lies in.
  std::vector<int> InputVertex, InputFace;
  /// Vertices and faces of the first sheet: ids below these.
  int FirstSheetVertices = 0, FirstSheetFaces = 0;
  /// The anti-holomorphic involution σ on the vertices of the double: each vertex to its mirror image (boundary
  /// vertices, and unused ones, to themselves). It maps faces to faces with the orientation reversed.
  std::vector<int> Involution;
};

/// The double of `mesh` (its topology `topology`, with at least one boundary loop).
DoubleCover BuildDoubleCover(const SurfaceMesh& mesh, const MeshTopology& topology);

/// The holomorphic forms of the double that its involution σ makes symmetric, σ*ζ = conj(ζ) (seed 000's boundary
/// alignment): ζ = α + i *α with α a harmonic form that σ keeps, σ*α = α. Then σ* *α = −*α (σ reverses the
/// orientation, so it anticommutes with the Hodge star), and *α is 0 on every boundary edge, which σ fixes with its
/// orientation: Im ∫ζ is constant on each boundary loop, which is a leaf of the horizontal foliation (i ζ has the
/// boundary orthogonal to its leaves instead). They form a real space of dimension g, the double's genus; the zeros
/// of each lie on the boundary or in mirror pairs, with total order 2g − 2.
struct SymmetricForms
{
  /// 2g × g coefficients of the α_k in HolomorphicForms::Harmonic. On a planar domain (genus 0, g + 1 loops)
  /// V_k = Im ∫ζ_k is single-valued and constant on each loop, and the basis is the one of the harmonic measures:
  /// V_k = 1 on loop k + 1 and 0 on the others (HarmonicMeasureBasis); otherwise orthonormal in the cotan
  /// inner product.
  Eigen::MatrixXd Coefficients;
  bool HarmonicMeasureBasis = false;
  /// E × g edge cochains of the double (oriented low → high): α_k and *α_k.
  Eigen::MatrixXd Real, Imag;
  /// Zeros of each ζ_k on the double.
  std::vector<std::vector<Zero>> Zeros;
  /// Per form: the total order of its zeros on the surface's interior (each has a mirror image on the double) and
  /// on its boundary (fixed by σ): 2 × interior + boundary = 2g − 2.
  std::vector<int> InteriorZeroOrder, BoundaryZeroOrder;
  /// ‖H S − σ*H‖ / ‖σ*H‖ with S the least-squares matrix of σ* on the harmonic basis H: how closely σ* keeps the
  /// computed harmonic space (exactly in exact arithmetic: σ is a combinatorial isometry of the double).
  double InvarianceResidual = 0.0;
  /// max over k of |σ*α_k − α_k| and |σ* *α_k + *α_k| over the edges, relative to max |α_k| and max |*α_k|.
  double SymmetryResidual = 0.0;
  /// max |*α_k| over the boundary edges relative to max |*α_k|: 0 when the boundary is a leaf.
  double BoundaryLeafResidual = 0.0;
  /// Eigenvalues of the symmetric part's Gram matrix: g of size ~1 kept, g of size ~0 dropped; the largest dropped.
  double DroppedEigenvalue = 0.0;
};

/// The symmetric forms of `forms`, computed on the double `cover` (its topology `topology`); `boundaryLoops` are the
/// surface's (its vertex ids are the first sheet's). False with `error` when the symmetric part does not have the
/// double's genus as its dimension (numerical failure).
bool ComputeSymmetricForms(const DoubleCover& cover, const MeshTopology& topology, const HolomorphicForms& forms,
  const std::vector<std::vector<int>>& boundaryLoops, SymmetricForms& result, std::string& error);

} // namespace cm
