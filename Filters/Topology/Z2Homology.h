// Z2 homology of a tetrahedralization of the solid Ω (DESIGN.md §4.6, method 2): TetGen tetrahedralizes the
// domain bounded by the surface (quads split into two triangles, boundary preserved), and a surface cycle bounds
// in Ω iff it is the boundary of a Z2 2-chain of the tetrahedral complex. The complex is first shrunk by
// elementary collapses (tetrahedron through a free triangle, then triangle through a free edge; each a homotopy
// equivalence whose effect on cycles is recorded), then the few remaining triangles are reduced by sparse Z2
// elimination against the non-tree edges of a spanning forest. Pure C++; the tetrahedralization is Filters/Volume's.
#pragma once

#include "IntegerLattice.h"
#include "Tetrahedralization.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace cm
{

/// H1(K; Z2) of the complex K of a tetrahedral mesh (its tetrahedra with all their faces, edges and vertices).
class Z2DomainHomology
{
public:
  explicit Z2DomainHomology(const TetrahedralMesh& mesh);

  int FirstBettiNumber() const { return this->Betti1; }
  /// Sizes before and after the collapses, for reports.
  int NumberOfTriangles() const { return this->NumTriangles; }
  int NumberOfEdges() const { return static_cast<int>(this->Edges.size()); }
  int RemainingTriangles() const { return this->NumRemainingTriangles; }

  /// Whether the Z2 1-cycle (closed walks of the mesh's point ids along edges of K) bounds a 2-chain of K.
  /// Throws std::invalid_argument when two consecutive walk vertices are not joined by an edge of K.
  bool Bounds(const std::vector<std::vector<int>>& walks) const;

  /// A Z2 basis (rows of 0/1 over the given cycles) of the combinations of `cycles` that bound in K.
  IntegerMatrix BoundingCombinations(const std::vector<std::vector<std::vector<int>>>& cycles) const;

private:
  using SparseZ2 = std::vector<int>; // sorted indices of the nonzero entries
  int EdgeId(int a, int b) const;
  SparseZ2 Reduced(const std::vector<std::vector<int>>& walks) const;
  static void AddInto(SparseZ2& target, const SparseZ2& source);
  // Steps of the constructor: the edges of the triangles and their index by vertex; the collapses of triangles
  // through free edges (recorded in Collapses; returns the surviving edges, updates the surviving triangles);
  // the surviving non-tree edges of a spanning forest (returns their number); the reduced relations.
  void IndexEdges(int numPoints, const std::vector<std::array<int, 3>>& triangles);
  std::vector<char> CollapseTriangles(
    const std::vector<std::array<int, 3>>& triangleEdges, std::vector<char>& triangleAlive);
  int IndexNonTreeEdges(int numPoints, const std::vector<char>& edgeAlive);
  void ReduceTriangleBoundaries(const std::vector<std::array<int, 3>>& triangleEdges,
    const std::vector<char>& triangleAlive, int numNonTree);

  std::vector<std::array<int, 2>> Edges;       // sorted, low < high
  std::vector<int> VertexEdgeOffsets, VertexEdges; // edges incident to each vertex (for lookups)
  std::vector<std::array<int, 3>> Collapses;   // edge e removed with a triangle whose other edges are e1, e2
  std::vector<int> NonTreeIndex;               // per edge: index among surviving non-tree edges, or −1
  std::vector<SparseZ2> Relations;             // reduced boundaries of the surviving triangles (distinct pivots)
  std::vector<int> PivotRelation;              // per non-tree index: relation whose largest entry it is, or −1
  int Betti1 = 0;
  int NumTriangles = 0;
  int NumRemainingTriangles = 0;
};

} // namespace cm
