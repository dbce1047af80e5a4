// Exact point-to-triangle-mesh distances for the Hausdorff check of the quad meshes (DESIGN.md §4.5): a uniform
// bucket grid of the triangles, searched in growing shells of cells around the query point until no unvisited
// cell can hold anything closer. Pure C++ (Eigen), no VTK.
#pragma once

#include <Eigen/Core>

#include <array>
#include <limits>
#include <vector>

namespace cm
{

/// Squared distance from p to the triangle (a, b, c) (closest point by the Voronoi regions of the triangle).
double PointTriangleDistance2(
  const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

class TriangleGrid
{
public:
  /// The triangles (indices into `points`) are copied; about one triangle per cell.
  TriangleGrid(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles);

  /// Squared distance from p to the closest triangle; stops early (returning some value ≤ `enough`) as soon as
  /// a triangle within sqrt(enough) is found: enough = 0 gives the exact minimum.
  double Distance2(const Eigen::Vector3d& p, double enough = 0.0) const;

private:
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero();
  double CellSize = 1.0;
  std::array<int, 3> Dims{ 1, 1, 1 };
  std::vector<int> CellStart, CellTriangles;
  mutable std::vector<unsigned> Stamp;
  mutable unsigned Query = 0;
};

/// max over `samples` of the distance to the triangles of `grid` (one-sided Hausdorff distance), and the index of
/// the sample where it occurs (-1 when all are 0). Each search stops at the first triangle within the running
/// maximum (such a sample cannot raise it), so most samples cost one or two triangle tests.
double MaxDistance(const TriangleGrid& grid, const std::vector<Eigen::Vector3d>& samples, int& where);

/// The two one-sided Hausdorff distances between a quad mesh and a triangle surface, and where each is reached.
struct QuadSurfaceDistances
{
  double QuadToSurface = 0.0, SurfaceToQuads = 0.0;
  Eigen::Vector3d QuadToSurfaceWhere = Eigen::Vector3d::Zero(), SurfaceToQuadsWhere = Eigen::Vector3d::Zero();
};

/// Dense samples both ways. A quad's surface is its bilinear patch: splitting it along one diagonal would make
/// the distance depend on which corner is listed first (on a quad bent over a crease, by half an edge). Each
/// quad is sampled on a (Subdivisions + 1)² lattice of its patch and measured against the triangles; every
/// triangle is sampled on a barycentric lattice of `Subdivisions` steps per edge and measured against the patches,
/// each as 2 Subdivisions² triangles (the bilinear patch is ruled: this is exact along the lattice lines and
/// within twist / (8 Subdivisions²) elsewhere).
QuadSurfaceDistances MeasureQuadSurfaceDistances(const std::vector<Eigen::Vector3d>& surfacePoints,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<Eigen::Vector3d>& quadPoints,
  const std::vector<std::array<int, 4>>& quads, int subdivisions = 4);

} // namespace cm
