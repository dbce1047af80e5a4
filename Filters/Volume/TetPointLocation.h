// Point location in a mapped tetrahedral mesh (DESIGN.md §4.7, §4.12): each tetrahedron has an image in a
// parameter space (a harmonic map's values at its corners); a parameter point is pulled back to the solid by
// finding the tetrahedron whose image contains it and interpolating its physical corners barycentrically.
// Pure C++ (Eigen), no VTK.
#pragma once

#include "Tetrahedralization.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace cm
{

class MappedTetLocator
{
public:
  /// `cornerImages[t][k]`: the image of corner k of tetrahedron t (each tetrahedron in a frame of its own, so
  /// circle-valued maps can be lifted per tetrahedron). Images are binned in a uniform grid over [low, high];
  /// degenerate images (no inverse) are never found.
  MappedTetLocator(const TetrahedralMesh& tets, const std::vector<std::array<Eigen::Vector3d, 4>>& cornerImages,
    const Eigen::Vector3d& low, const Eigen::Vector3d& high);

  /// The preimage of parameter point p: among the tetrahedra whose image box contains p, the one whose smallest
  /// barycentric coordinate of p is largest; returns that coordinate (≥ 0 inside, slightly negative just
  /// outside; −∞ when no box contains p) and sets `position` to the barycentric interpolation in it.
  double Locate(const Eigen::Vector3d& p, Eigen::Vector3d& position) const;

  const Eigen::Vector3d& Low() const { return this->GridLow; }
  const Eigen::Vector3d& High() const { return this->GridHigh; }

private:
  struct Image
  {
    Eigen::Matrix3d Inverse; // barycentric λ1..λ3 of (p − p0)
    Eigen::Vector3d Origin, Low, High;
  };
  int CellOf(const Eigen::Vector3d& p, int axis) const;
  size_t Bucket(int a, int b, int c) const;

  const TetrahedralMesh& Tets;
  std::vector<Image> Images;
  int CellsPerAxis = 4;
  Eigen::Vector3d GridLow, GridHigh, CellSize;
  std::vector<std::vector<int>> Buckets;
};

} // namespace cm
