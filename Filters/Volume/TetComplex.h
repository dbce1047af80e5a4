// The edges and triangles of a tetrahedral mesh and its cotan weights: the discrete Laplacian of piecewise-linear
// functions on tetrahedra (DESIGN.md §4.7). Pure C++ (Eigen), no VTK.
#pragma once

#include "Tetrahedralization.h"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace cm
{

/// The 1- and 2-skeleton of a tetrahedral mesh. Edge and triangle ids follow the order of first appearance over
/// the tetrahedra (deterministic).
struct TetComplex
{
  std::vector<std::array<int, 2>> Edges;         // low < high
  std::vector<std::array<int, 3>> Triangles;     // sorted a < b < c
  std::vector<std::array<int, 3>> TriangleEdges; // edges ab, bc, ac of the sorted triangle
  std::vector<int> TriangleTetrahedra;           // tetrahedra containing the triangle: 1 on the boundary
  std::vector<std::vector<int>> PointEdges;      // edges at each point
  std::unordered_map<std::uint64_t, int> EdgeIndex;

  int NumberOfEdges() const { return static_cast<int>(this->Edges.size()); }
  /// The id of edge {a, b}; −1 when the mesh has no such edge.
  int Edge(int a, int b) const;
};

TetComplex BuildTetComplex(const TetrahedralMesh& tets);

/// Cotan weights of the tetrahedra per edge (edge ab: |cd| cot of the dihedral angle at cd, / 6), floored at
/// `floorFraction` × the mean |weight| so that the maximum principle holds on badly shaped tetrahedra.
std::vector<double> TetCotanWeights(
  const TetrahedralMesh& tets, const TetComplex& complex, double floorFraction = 1e-3);

} // namespace cm
