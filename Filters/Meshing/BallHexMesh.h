// Hex mesh of the solid bounded by a closed genus-0 surface, from its box-type cube-map quads (DESIGN.md §4.12,
// Documentation/GenusZero.md "Ball hex mesh"). Pure C++ over Filters/Volume, no VTK.
//
// The quads are the surface of the integer box B = [0, n_x] × [0, n_y] × [0, n_z]; the hexes are the unit cells of
// B's lattice, carried into the solid Ω by the inverse of a volumetric harmonic map u of Ω onto a parameter
// domain D:
//  1. TetGen tetrahedralizes the solid the quads bound (the hexes must fill exactly it); if folded quads make the
//     quad surface self-intersect, the input surface's solid;
//  2. the three coordinates of u are cotan-harmonic with the cube map as boundary values: D = B with each quad
//     point at its lattice (i, j, k) (input vertices: their sphere point centrally projected onto the cube, the
//     grid angles inverted, CubeBoundaryCoordinate), or D = the unit ball with each point at its sphere point;
//  3. each interior lattice node is located among the image tetrahedra u(T) and interpolated back to Ω;
//     boundary lattice nodes are the quad points themselves (same ids, same coordinates);
//  4. Knupp untangling, guarded smoothing and the monotone quality descent improve the interior, boundary fixed.
//
// Padding (default): the lattice is an inner box in D (B shrunk by δ, or in the ball a flat cube a·w), and one
// layer of hexes joins each surface quad to its lattice copy on the inner box's boundary, so no hex has two faces
// on the surface. Without it the cells along B's edges and corners have two or three faces on a smooth surface
// and flatten.
#pragma once

#include "CubeMapQuads.h"
#include "HexMesh.h"
#include "HexMeshImprovement.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace cm
{

/// The parameter domain of the volumetric harmonic map (see LatticeParameters in BallHexMesh.cxx).
enum class BallParameterDomain
{
  /// The solid box B with the cube map as boundary values; the lattice is B's, shrunk by δ when padded.
  Box = 0,
  /// The unit ball with the spherical map as boundary values; the lattice is the cube whose central projection
  /// made the quads, a flat inner cube joined radially to the sphere when padded (an O-grid).
  Ball = 1,
};

struct BallHexOptions
{
  /// Ball by default: on a round ball it gives the exact O-grid (min scaled Jacobian 1/√3, interior cells cubes),
  /// where the Box domain's pull-back of the lattice bends near B's edges (Documentation/GenusZero.md has both).
  BallParameterDomain Domain = BallParameterDomain::Ball;
  /// One layer of hexes along the boundary (hex count n_x n_y n_z + Q instead of n_x n_y n_z).
  bool Padding = true;
  /// Thickness of the padding layer in inner cells: Box, along the shortest axis (1: the padding hexes are as
  /// thick as their inner neighbours); Ball, along the diagonals at the inner cube's corners.
  double PaddingThickness = 1.0;
  /// TetCotanWeights' floor (a fraction of the mean weight). −∞ keeps the exact P1 weights, whose linear
  /// precision maps a round ball affinely onto the unit ball (the Ball domain's O-grid is then exact); a floor
  /// ≥ 0 restores the maximum principle on badly shaped tetrahedra at the price of that precision.
  double CotanWeightFloor = -std::numeric_limits<double>::infinity();
  /// TetGen switches of the solid's tetrahedralization; must keep the boundary ("pY").
  std::string TetGenSwitches = "pYq1.5Q";
  /// Untangling, smoothing and quality descent (Filters/Volume/HexMeshImprovement.h); Sweeps = 0 disables. The
  /// descent's target is just below the O-grid's 1/√3 = 0.577, which a round ball reaches by itself.
  HexImprovementOptions Improvement = DefaultImprovement();
  static HexImprovementOptions DefaultImprovement()
  {
    HexImprovementOptions improvement;
    improvement.Target = 0.55;
    return improvement;
  }
};

struct BallHexResult
{
  /// The quad points first (ids 0..P−1, same coordinates), then the interior lattice points.
  HexMesh Mesh;
  std::array<int, 3> Counts{ 0, 0, 0 };
  int QuadPoints = 0, PaddingHexes = 0;
  /// Padded: Box, the lattice box is [δ, n − δ] along each axis of B and this is δ; Ball, the inner cube's
  /// half-size a in the unit ball. 0 without padding.
  double PaddingOffset = 0.0;
  /// The helper tetrahedral mesh and the lattice points not found among its images (placed by the discrete
  /// harmonic map of the hex-edge graph instead).
  int Tetrahedra = 0, TetPoints = 0, NotLocated = 0;
  /// Whether the tetrahedra are those of the solid the quads bound (else the input surface's: the quad surface
  /// intersects itself).
  bool TetrahedralizedQuads = false;
  /// Hexes with a non-positive corner scaled Jacobian and the smallest corner scaled Jacobian, after the
  /// harmonic placement and after improvement; the mean over hexes of the smallest corner scaled Jacobian.
  int InvertedBeforeImprovement = 0, Inverted = 0;
  /// Inverted hexes of the O-grid placement and, when it inverts, of the thinned padding after improvement (−1:
  /// not tried); ThinnedPadding: that one was kept (BallHexMesh.cxx, ThinPadding).
  int InvertedOGrid = 0, InvertedThinned = -1;
  bool ThinnedPadding = false;
  double MinScaledJacobianBeforeImprovement = 0.0, MinScaledJacobian = 0.0, MeanScaledJacobian = 0.0;
  int ImprovementSweeps = 0, ImprovedVertices = 0;
  /// The improvement left more inverted hexes than the placement, which was kept instead.
  bool ImprovementReverted = false;
  /// The faces of exactly one hex are exactly the quads.
  bool BoundaryMatchesQuads = false;
  /// Edges of valence ≠ 4 inside, ≠ 2 on the boundary: with padding the core cube's 4(n_x + n_y + n_z) edges
  /// and its 8 corners' diagonals out to the surface corners, all valence 3.
  HexSingularEdges SingularEdges;
  /// Σ of the trilinear hexes' exact volumes; the volume the bilinear quads enclose.
  double Volume = 0.0, QuadSurfaceVolume = 0.0;
  double TetGenMs = 0.0, HarmonicMapMs = 0.0, LocateMs = 0.0, ImproveMs = 0.0, TotalMs = 0.0;
  /// Per phase of the improvement: the thinned padding's run (zero when not tried) and the one kept or, when the
  /// thinned padding lost, the O-grid's (ImproveMs is both).
  HexImprovementStatistics ThinnedImprovement, Improvement;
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

/// The same on quads computed before (ComputeCubeMapQuads of `surface`, e.g. the ones cmesh already gated): the
/// spherical map is the one the quads were laid out on, `quads.VertexSphere`; nothing of the quads is recomputed
/// and the hex mesh's boundary is exactly `quads` (its first points are `quads.Points`, its boundary faces
/// `quads.Quads`).
BallHexStatus BuildBallHexMesh(const SurfaceMesh& surface, const CubeMapQuadMesh& quads,
  const BallHexOptions& options, BallHexResult& result, std::string& error);

} // namespace cm
