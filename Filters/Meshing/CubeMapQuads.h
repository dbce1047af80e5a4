// Box-type quad meshes of closed genus-0 surfaces from their spherical map (DESIGN.md §4.12): the surface of the
// integer box [0, n_x] × [0, n_y] × [0, n_z], 8 corners of valence 3, every other vertex of valence 4, carried to
// the sphere by the central projection of the cube (equiangular cubed sphere) and back to the surface by point
// location in the spherical image. Pure C++ (Eigen), no VTK.
//
// Layout (Documentation/GenusZero.md):
//  - the box axes are the surface's principal axes (area-weighted covariance), placed on the sphere by the
//    rotation that best aligns the spherical image with the surface's directions from its centroid (Kabsch);
//  - (n_x, n_y, n_z) ∝ the surface's extents along those axes, scaled to the target quad count;
//  - lattice point (i, j, k) goes to R · normalize(tan t_x(i), tan t_y(j), tan t_z(k)) with t ∈ [−π/4, π/4] the
//    equiangular coordinate (t(0) = −π/4, t(n) = π/4, so the box faces are the cube's central projection);
//  - area balancing reparametrizes t along each box axis, the same on all four patches that run along it (so grid
//    lines stay continuous across patch edges): t_i is where the surface-area fraction of the four patches equals
//    the sphere-area fraction of the uniform t_i. On a round sphere this is the identity; on a bunny it gives the
//    bands through the ears more grid lines.
#pragma once

#include "DensityEqualizingMap.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace cm
{

struct CubeMapOptions
{
  /// Quads wanted: 2(n_x n_y + n_y n_z + n_z n_x) is made close to it. Ignored when Counts are all set.
  int TargetQuadCount = 6000;
  /// Subdivision counts along the box axes (largest extent first); 0: from the proportions.
  std::array<int, 3> Counts{ 0, 0, 0 };
  /// 0: the plain equiangular grid; 1: full per-axis area balancing; in between, a blend.
  double AreaBalance = 1.0;
  /// Compose the given spherical map with the area-equalizing map of the sphere (DensityEqualizingMap.h) before
  /// the layout, so that the grid samples the surface area-uniformly (protrusions that the conformal map shrinks
  /// to specks get their share). Off: the layout on the given (conformal) map.
  bool AreaEqualizing = true;
  /// By default only the zonal speck steps: on the shared models the diffusion flow changed the quads' Hausdorff
  /// distance by < 0.1% at 200–500 ms (Documentation/GenusZero.md).
  DensityEqualizingOptions AreaEqualizingOptions = [] {
    DensityEqualizingOptions o;
    o.MaxIterations = 0;
    return o;
  }();
  /// Post-layout untangling of the quad points on the input surface (connectivity kept, so the box structure stays
  /// exact): at most this many sweeps over the points of folded quads and their neighbours, each moved in its
  /// tangent plane towards its neighbours' mean or its quads' centroids' mean, projected back to the closest
  /// surface point near it, kept only if its worst corner improves. Stops when nothing folds (so a layout without
  /// folds, e.g. the round sphere's, is untouched); measured to stall within 5 sweeps. 0: off.
  int SurfaceRelaxation = 10;
  /// Then, when nothing folds, the quads whose scaled Jacobian is below QualityTarget and their neighbours are
  /// moved on the surface while that raises the worst quad at them (QuadSurfaceRelaxation::RaiseWorstQuads, as
  /// the cone quads do), never folding a corner; at most QualitySweeps sweeps (0: off). The round sphere's and the
  /// ellipsoid's quads (0.866, 0.847) are untouched.
  double QualityTarget = 0.3;
  int QualitySweeps = 10;
};

struct CubeMapQuadMesh
{
  std::vector<Eigen::Vector3d> Points;       // on the surface
  std::vector<Eigen::Vector3d> SpherePoints; // their spherical images
  std::vector<std::array<int, 4>> Quads;     // outward oriented, like the input
  std::vector<std::array<int, 3>> Lattice;   // (i, j, k) of each point on the box surface
  std::vector<int> PointFace;                // input triangle containing each point
  std::vector<Eigen::Vector3d> PointBarycentric; // the point's barycentric coordinates in PointFace
  std::vector<int> QuadPatch;                // box face: 0 −x, 1 +x, 2 −y, 3 +y, 4 −z, 5 +z
  std::vector<int> Valence;                  // quads around each point
  std::vector<double> ScaledJacobian;        // per quad, min over corners (see QuadScaledJacobian)

  std::array<int, 3> Counts{ 0, 0, 0 };
  Eigen::Matrix3d Axes = Eigen::Matrix3d::Identity();  // principal axes of the surface (columns)
  Eigen::Vector3d Extents = Eigen::Vector3d::Zero();   // the surface's extents along them
  Eigen::Matrix3d Frame = Eigen::Matrix3d::Identity(); // the box axes on the sphere (columns, det +1)
  std::array<std::vector<double>, 3> GridAngles;       // t_axis(i), i = 0..n_axis
  /// The spherical map of the input vertices that the layout used (the given one, or its area-equalized image);
  /// SpherePoints are located in its triangles.
  std::vector<Eigen::Vector3d> VertexSphere;
  bool AreaEqualized = false;       // AreaEqualizing asked for and the equalizing map succeeded
  int AreaEqualizingIterations = 0;
  double MinAreaRatioBefore = 0.0, MinAreaRatio = 0.0; // min over faces of image fraction / surface fraction
  double AreaEqualizingMs = 0.0;

  /// Surface relaxation: sweeps done (0 when off or nothing folded), folded quads before it, and the coverage (max
  /// distance of a surface sample to its nearest quad point, over the mean quad edge) before and after.
  int RelaxationIterations = 0;
  int FoldedQuadsBeforeRelaxation = 0;
  double CoverageBefore = 0.0, Coverage = 0.0;
  /// The quality sweeps made (CubeMapOptions::QualitySweeps) and the smallest quad scaled Jacobian before them.
  int QualitySweeps = 0;
  double MinScaledJacobianBeforeQuality = 0.0;
  double RelaxationMs = 0.0;

  int Valence3Vertices = 0;
  int IrregularVertices = 0; // valence ≠ 4
  bool ClosedManifold = false; // every directed quad edge once, its reverse once
  int FoldedQuads = 0;         // quads with a corner whose normal opposes the input surface normal there
  double MinScaledJacobian = 0.0, MeanScaledJacobian = 0.0;
  /// max/min over the six patches of (patch surface area / patch quad count).
  double PatchQuadAreaSpread = 0.0;
  int LocationFallbacks = 0; // grid points located by the exhaustive search
  double LocateMs = 0.0, TotalMs = 0.0;
};

/// Builds the box-type quad mesh of `mesh` (a closed genus-0 triangle surface) from its spherical map `sphere`
/// (unit vectors per vertex, bijective). False with `error` set on bad arguments.
bool ComputeCubeMapQuads(const SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& sphere,
  const CubeMapOptions& options, CubeMapQuadMesh& result, std::string& error);

/// (n_x, n_y, n_z) ∝ extents with 2(n_x n_y + n_y n_z + n_z n_x) ≈ target, each ≥ 1.
std::array<int, 3> CubeCounts(const Eigen::Vector3d& extents, int targetQuads);

/// min over the corners of (e_next × e_prev) · N / (|e_next| |e_prev|), N the unit normal of the quad's
/// diagonals' cross product: 1 for a square, sin θ at a corner of angle θ, ≤ 0 when folded.
double QuadScaledJacobian(
  const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3);
/// The smallest QuadScaledJacobian of `quads` (1 for none) and, when asked, how many are ≤ 0 (non-convex).
double MinQuadScaledJacobian(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads, int* nonPositive = nullptr);

/// Hausdorff distances between quads (bilinear patches) and a triangle surface, densely sampled both ways
/// (cm::MeasureQuadSurfaceDistances): quads to the surface (`forward`), the surface to the quads (`backward`).
void QuadSurfaceHausdorff(const SurfaceMesh& surface, const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads, double& forward, double& backward);

} // namespace cm
