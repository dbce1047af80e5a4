// A hexahedral mesh and its quality (DESIGN.md §4.7): corner frames and scaled Jacobians, exact volumes of
// trilinear cells, the volume a closed polygon surface encloses, and the check that a hex mesh's boundary is a
// given quad mesh. Pure C++ (Eigen), no VTK.
#pragma once

#include "SurfaceMesh.h"

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>

#include <array>
#include <map>
#include <vector>

namespace cm
{

struct HexMesh
{
  /// The quad-mesh points first (same ids, same coordinates), then the interior points.
  std::vector<Eigen::Vector3d> Points;
  /// VTK_HEXAHEDRON order: 0–3 one face counter-clockwise seen from the opposite face 4–7, i + 4 above i.
  std::vector<std::array<int, 8>> Hexes;
};

/// The three corners joined to corner c of a VTK hexahedron, ordered so that their edge vectors form a
/// right-handed frame for a positively oriented cell.
constexpr int HexCornerNeighbours[8][3] = { { 1, 3, 4 }, { 2, 0, 5 }, { 3, 1, 6 }, { 0, 2, 7 }, { 7, 5, 0 },
  { 4, 6, 1 }, { 5, 7, 2 }, { 6, 4, 3 } };

// The corner measures are inline: the untangling's inner loops call them millions of times.
/// The edge vectors from corner c of a hexahedron to its three neighbours (columns, HexCornerNeighbours order).
inline Eigen::Matrix3d HexCornerFrame(const HexMesh& mesh, int hex, int corner)
{
  const auto& h = mesh.Hexes[hex];
  const Eigen::Vector3d& p = mesh.Points[h[corner]];
  Eigen::Matrix3d frame;
  for (int i = 0; i < 3; ++i)
  {
    frame.col(i) = mesh.Points[h[HexCornerNeighbours[corner][i]]] - p;
  }
  return frame;
}
/// Scaled Jacobian of corner c (0..7) of a hexahedron: det of the three unit edge vectors leaving the corner.
inline double HexCornerScaledJacobian(const HexMesh& mesh, int hex, int corner)
{
  const Eigen::Matrix3d frame = HexCornerFrame(mesh, hex, corner);
  const double lengths = frame.col(0).norm() * frame.col(1).norm() * frame.col(2).norm();
  return lengths > 0.0 ? frame.determinant() / lengths : -1.0;
}
/// Smallest corner scaled Jacobian of a hexahedron.
inline double HexMinCornerScaledJacobian(const HexMesh& mesh, int hex)
{
  double smallest = 1.0;
  for (int c = 0; c < 8; ++c)
  {
    smallest = std::min(smallest, HexCornerScaledJacobian(mesh, hex, c));
  }
  return smallest;
}
/// Exact volume of the trilinear hexahedron.
double HexVolume(const HexMesh& mesh, int hex);
/// Σ of the hexes' exact volumes.
double HexMeshVolume(const HexMesh& mesh);
/// Number of hexes with a non-positive corner scaled Jacobian, and the smallest corner scaled Jacobian.
void HexQualityCensus(const HexMesh& mesh, int& inverted, double& smallest);
/// Reverses every hex (corners 1↔3, 5↔7) when the mesh's signed volume is negative; true when it did.
bool OrientHexesPositively(HexMesh& mesh);
/// The vertices joined to each vertex by a hex edge, sorted, once each.
std::vector<std::vector<int>> HexEdgeNeighbours(const HexMesh& mesh);

/// The singular edges of a hex mesh, by valence (the number of hexes around the edge): an interior edge is regular
/// with 4, an edge on the boundary (on a face used by one hex) with 2. Where they lie says what structure the
/// mesh has: the sweep's are the O-grid block corners swept around the longitude, the ball's the core cube's edges
/// and its corners' diagonals through the padding.
struct HexSingularEdges
{
  std::map<int, int> Interior; // valence ≠ 4 → number of interior edges with it
  std::map<int, int> Boundary; // valence ≠ 2 → number of boundary edges with it
  int InteriorCount() const;
  int BoundaryCount() const;
  /// (valence, count, valence, count, ...) for field data.
  static std::vector<double> Pairs(const std::map<int, int>& counts);
};
HexSingularEdges CountSingularEdges(const HexMesh& mesh);

/// Signed volume enclosed by a closed oriented polygon surface: quads as bilinear patches (exact), other faces
/// fanned into triangles.
double EnclosedVolume(const SurfaceMesh& mesh);
/// Whether the faces used by exactly one hex are exactly the faces of `quads` (as vertex sets) and every face is
/// shared by at most two hexes.
bool BoundaryEqualsQuads(const HexMesh& mesh, const SurfaceMesh& quads);

} // namespace cm
