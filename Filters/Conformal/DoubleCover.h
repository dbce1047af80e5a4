// The Schottky double of a surface with boundary (DESIGN.md §4.13): the surface glued to its mirror image along
// the boundary. A compact oriented surface of genus g with b boundary loops doubles to a closed surface of genus
// 2g + b − 1 with an anti-holomorphic involution (each point to its mirror image) that fixes the boundary. The
// mirror sheet has the same vertex positions and reversed faces, so every intrinsic quantity (cotan weights,
// angles, areas) is the surface's own; only the embedding is degenerate (the sheets coincide). Holomorphic forms of
// the double restricted to the first sheet are the surface's forms with boundary behaviour (seed 000), and its
// period matrix is the surface's conformal invariant: an annulus r₁ < |z| < r₂ doubles to a torus with
// τ = i π / log(r₂ / r₁) in the fundamental domain. Pure C++.
#pragma once

#include "MeshTopology.h"
#include "SurfaceMesh.h"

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
};

/// The double of `mesh` (its topology `topology`, with at least one boundary loop).
DoubleCover BuildDoubleCover(const SurfaceMesh& mesh, const MeshTopology& topology);

} // namespace cm
