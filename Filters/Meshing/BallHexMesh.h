// Hex mesh of the solid bounded by a closed genus-0 surface, from its box-type cube-map quads (DESIGN.md §4.12,
// Documentation/GenusZero.md "Ball hex mesh"). Pure C++ over Filters/Volume, no VTK.
//
// The quads are the surface of the integer box B = [0, n_x] × [0, n_y] × [0, n_z]; the hexes are the unit cells of
// B's lattice, carried into the solid Ω by the inverse of a volumetric harmonic map Ω → B:
//  1. every surface vertex gets its point on ∂B: its spherical image, turned into the box frame, is centrally
//     projected onto the cube and the equiangular (area-balanced) grid angles are inverted — the inverse of the
//     map that made the quads, so a quad point's lattice (i, j, k) is its boundary value up to interpolation error;
//  2. TetGen tetrahedralizes Ω; the three coordinates u: Ω → B are cotan-harmonic with those boundary values;
//  3. each interior lattice point is located among the image tetrahedra u(T) and interpolated back to Ω;
//     boundary lattice points are the quad points themselves (same ids, same coordinates);
//  4. Knupp untangling, guarded smoothing and the monotone quality descent improve the interior, boundary fixed.
//
// Padding (default): the lattice box is shrunk into B by δ on every side and one layer of hexes joins each
// surface quad to its lattice copy on the shrunk box's boundary, so no hex has two faces on the surface. Without
// it the cells along B's edges and corners have two or three faces on a smooth surface and flatten.
#pragma once

#include "CubeMapQuads.h"
#include "HexMesh.h"
#include "HexMeshImprovement.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace cm
{

struct BallHexOptions
{
  /// One layer of hexes along the boundary (hex count n_x n_y n_z + Q instead of n_x n_y n_z).
  bool Padding = true;
  /// Thickness of the padding layer in the parameter box, in units of the shrunk box's cell along its shortest
  /// axis (1: the padding hexes are as thick as their inner neighbours).
  double PaddingThickness = 1.0;
  /// TetGen switches of the solid's tetrahedralization; must keep the boundary ("pY").
  std::string TetGenSwitches = "pYq1.5Q";
  /// Untangling, smoothing and quality descent (Filters/Volume/HexMeshImprovement.h); Sweeps = 0 disables.
  HexImprovementOptions Improvement;
};

struct BallHexResult
{
  /// The quad points first (ids 0..P−1, same coordinates), then the interior lattice points.
  HexMesh Mesh;
  std::array<int, 3> Counts{ 0, 0, 0 };
  int QuadPoints = 0, PaddingHexes = 0;
  /// δ: the lattice box is [δ, n − δ] along each axis of B (0 without padding).
  double PaddingOffset = 0.0;
  /// The helper tetrahedral mesh and the lattice points not found among its images (placed by the discrete
  /// harmonic map of the hex-edge graph instead).
  int Tetrahedra = 0, TetPoints = 0, NotLocated = 0;
  /// Hexes with a non-positive corner scaled Jacobian and the smallest corner scaled Jacobian, after the
  /// harmonic placement and after improvement; the mean over hexes of the smallest corner scaled Jacobian.
  int InvertedBeforeImprovement = 0, Inverted = 0;
  double MinScaledJacobianBeforeImprovement = 0.0, MinScaledJacobian = 0.0, MeanScaledJacobian = 0.0;
  int ImprovementSweeps = 0, ImprovedVertices = 0;
  /// The faces of exactly one hex are exactly the quads.
  bool BoundaryMatchesQuads = false;
  /// Σ of the trilinear hexes' exact volumes; the volume the bilinear quads enclose.
  double Volume = 0.0, QuadSurfaceVolume = 0.0;
  double TetGenMs = 0.0, HarmonicMapMs = 0.0, LocateMs = 0.0, ImproveMs = 0.0, TotalMs = 0.0;
};

enum class BallHexStatus
{
  Ok = 0,
  InvalidInput = 1, ///< inconsistent arguments, or TetGen refused the surface
  Failed = 2,       ///< numerical failure
};

/// The point of ∂B = ∂([0, n_x] × [0, n_y] × [0, n_z]) that the cube-map layout assigns to the unit vector
/// `spherePoint`: the inverse of CubeMapQuads' lattice → sphere map, piecewise linear in the grid angles.
Eigen::Vector3d CubeBoundaryCoordinate(const CubeMapQuadMesh& layout, const Eigen::Vector3d& spherePoint);

/// The hex mesh of the solid bounded by `surface` (closed, outward oriented, genus 0) whose boundary is the quad
/// mesh `quads` (ComputeCubeMapQuads of `surface` and its spherical map `sphere`, one unit vector per vertex).
BallHexStatus BuildBallHexMesh(const SurfaceMesh& surface, const std::vector<Eigen::Vector3d>& sphere,
  const CubeMapQuadMesh& quads, const BallHexOptions& options, BallHexResult& result, std::string& error);

} // namespace cm
