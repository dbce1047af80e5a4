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

} // namespace cm
