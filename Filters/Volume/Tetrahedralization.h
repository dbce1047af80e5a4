// TetGen tetrahedralization of the solid bounded by a closed oriented surface, keeping the surface's vertices as
// the first points (DESIGN.md §4.6, §4.7), and TetGen's self-intersection detection. Pure C++; tetgen.h is only
// included in the .cxx (TetGen 1.5 is AGPL-3.0-or-later: see the README's licence section).
#pragma once

#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace cm
{

/// The faces of `mesh` whose triangles (AppendFaceTriangles) intersect other faces, from TetGen's
/// self-intersection detection (-d); empty when the surface is embedded. Faces sharing a vertex or an edge only
/// do not count.
std::vector<int> SelfIntersectingFaces(const SurfaceMesh& mesh);

/// A tetrahedralization of Ω: its points start with the surface's used vertices (SurfaceVertex maps surface
/// vertex ids to point ids, −1 for unused vertices), followed by TetGen's interior Steiner points.
struct TetrahedralMesh
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 4>> Tetrahedra;
  std::vector<int> SurfaceVertex;
  int Regions = 0;            // regions of R³ \ S that TetGen meshed
  int DiscardedTetrahedra = 0; // tetrahedra of the regions outside Ω (voids)
};

/// Tetrahedralizes the region of winding number 1 bounded by the closed oriented surface `mesh` with TetGen
/// `switches` (which must keep the boundary, e.g. "pYQ"). Throws HexInputError when TetGen rejects the input and
/// std::runtime_error when its output does not contain every surface triangle.
TetrahedralMesh TetrahedralizeDomain(const SurfaceMesh& mesh, const std::string& switches = "pYQ");

} // namespace cm
