// The validation gate of a quad mesh read off a foliation (issue 12): nothing leaves the quad mesher unless it is
// a closed oriented manifold of the surface's Euler characteristic, satisfies Gauss–Bonnet, is singular only where
// ω has zeros, and has no corner folded against the surface it lies on.
#pragma once

#include "ConeMetric.h"
#include "HolomorphicForms.h"
#include "QuadExtraction.h"
#include "SurfaceMesh.h"

#include <string>
#include <vector>

namespace cm
{

struct QuadMeshGate
{
  bool Passed = false;
  /// The first condition that fails, "" when Passed.
  std::string Reason;
  /// Corners whose normal (next − p) × (previous − p) opposes the normal of the input triangle the corner lies
  /// on, and the quads with at least one (FoldedQuad[q] = 1).
  int FoldedCorners = 0, FoldedQuads = 0;
  std::vector<char> FoldedQuad;
  /// Vertices of valence ≠ 4 that no zero explains: valence not 4(1 + m) with m ≥ 1, or more of them than zeros.
  int UnexpectedSingularities = 0;
};

/// Checks `quads` (with `check` = CheckQuadMesh(quads)) on `surface`, the triangle mesh its points lie on
/// (quads.PointFace indexes its faces), for a form with `zeros` on a closed surface of that Euler characteristic
/// (2 − 2g for one component of genus g):
/// 1. a closed oriented manifold (every edge in two quads, once in each direction; vertex links are cycles);
/// 2. the surface's Euler characteristic; 3. Gauss–Bonnet residual Σ(4 − valence) − 4χ = 0;
/// 4. singular only at the zeros: every vertex of valence k ≠ 4 has k = 4(1 + m), m ≥ 1 (a zero of order m, or
///    zeros whose orders add to m, merged), Σ m = Σ orders of the zeros, at most as many such vertices as zeros;
/// 5. no folded corner.
QuadMeshGate GateQuadMesh(const SurfaceMesh& surface, const QuadMesh& quads, const QuadMeshCheck& check,
  const std::vector<Zero>& zeros, int eulerCharacteristic);

/// The same for a quad mesh of a cone divisor (ConeQuads.h): condition 4 becomes "every vertex of valence ≠ 4 is
/// the point of a cone (QuadMesh::PointZero), with the cone's valence, and every cone is one such point".
QuadMeshGate GateConeQuadMesh(const SurfaceMesh& surface, const QuadMesh& quads, const QuadMeshCheck& check,
  const std::vector<Cone>& cones, int eulerCharacteristic);

} // namespace cm
