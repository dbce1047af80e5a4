// Seamless integer grid map of a cone divisor (DESIGN.md §4.11, seed 001 steps 2–4; Documentation/ConeMetric.md
// §6): a quad mesh whose singular vertices are exactly the cones, a vertex of valence k for each cone of angle kπ/2.
//
// 1. Conformal factor and cross field. The flat metric e^{2u} g with the cone angles has L u = κ − K (L the cotan
//    Laplacian, K the angle defects, κ_v = (4 − k_v)π/2 at the cones): the discrete form of the linear equation
//    Δu = K that a flat conformal metric solves. Its connection differs from the surface's by the dual 1-form
//    α = ★du, so a cross field parallel for it is computed face by face: Levi-Civita transport across every edge
//    plus α, along a spanning tree of the dual graph, quarter-turn matchings on the other edges. Around a vertex
//    its holonomy is exactly κ_v; around the homology loops the rounding leaves the Abel–Jacobi residual of the
//    divisor, which a least-squares smoothing of the frame angles spreads over the surface.
// 2. Seamless map. The surface is cut along the edges of the dual tree's complement, pruned to the cut graph
//    (cones and homology loops). Per wedge (vertex copy) two unknowns (U, V), per cut edge an integer translation;
//    across a cut edge the charts are related by z ↦ i^r z + t (r its matching). The least-squares fit of
//    ∇(U, V) to the frame scaled by s e^u (Mixed-Integer Quadrangulation, Bommes–Zimmer–Kobbelt 2009) is solved
//    with the transition constraints eliminated and factored once; the cones are then rounded to integer points
//    and the remaining translations to integers, greedily one at a time (closest first), each rounding a
//    constraint added through the Schur complement of the one factorization.
// 3. Atlas. The map is stored in the fixed point of IntegerGridMap with every non-cone vertex off the integer and
//    half-integer lines and the transitions exact, for QuadExtraction.
// Closed, connected, oriented triangle meshes. Pure C++ (Eigen).
#pragma once

#include "ConeMetric.h"
#include "MeshTopology.h"
#include "QuadExtraction.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace cm
{

struct ConeGridMapOptions
{
  /// Quads wanted: the grid scale s makes the flat area s² ∫ e^{2u} dA equal to it.
  double TargetQuadCount = 4000.0;
  /// Rigid disks: the fit's weight of the faces within ConeDiskRadius grid steps of a cone (chart distance in the
  /// map before rounding) is multiplied by ConeDiskWeight (≤ 1, the default: none), so that rounding a cone moves
  /// its disk almost rigidly (QuadMeshFromCones tries 100 when the plain map fails).
  double ConeDiskRadius = 1.0;
  double ConeDiskWeight = 1.0;
  /// Largest number of local-stiffening solves after the rounding while the map folds (0: none).
  int StiffeningIterations = 10;
  /// In [0, 1]: the fit's target scale is e^{(1 − AreaBalance) u} instead of the flat metric's e^u (renormalised to
  /// the same quad count), so quads are more even in size where the cones leave the area factor uneven; the map is
  /// then no longer conformal away from the cones. 0: the flat metric's quads.
  double AreaBalance = 0.0;
};

struct ConeGridMap
{
  /// Set when ComputeConeGridMap refused the divisor (a cone off the surface, two cones at a vertex, Gauss–Bonnet
  /// violated) or the surface (not closed and connected) rather than failed.
  bool InvalidDivisor = false;
  GridAtlas Atlas;
  std::vector<Cone> Cones;
  /// Per vertex the log conformal factor u of the flat metric (mean 0 in the area-weighted sense of e^{2u}), times
  /// 1 − AreaBalance: the scale the fit targets.
  Eigen::VectorXd LogScale;
  /// Per face the cross field's angle in the face's frame (first edge along x), per edge the matching r_e: the
  /// chart of the right face is i^{r_e} × the chart of the left face (plus a translation) on cut edges.
  std::vector<double> FrameAngle;
  std::vector<int> Matching;
  /// Largest |holonomy − κ_v| (mod 2π) of the connection around a vertex: 0 up to rounding for a consistent
  /// solve. Largest frame mismatch left on an edge after the smoothing (the Abel–Jacobi residual, spread).
  double VertexHolonomyError = 0.0;
  double MaxFrameMismatch = 0.0;
  /// Grid steps per unit of flat length.
  double Scale = 1.0;
  /// Edges of the cut graph after pruning, and wedges (vertex copies).
  int CutEdges = 0;
  int Wedges = 0;
  /// Relative least-squares residual ‖∇P − target‖ / ‖target‖ (area-weighted) before and after rounding.
  double FitResidual = 0.0, RoundedFitResidual = 0.0;
  /// Largest change of a cone coordinate or translation by the rounding (grid units), and the solves done with
  /// the one factorization.
  double MaxRoundingShift = 0.0;
  int Solves = 0;
  /// Faces given the rigid-disk weight.
  int DiskFaces = 0;
  /// Faces the rounded map folded before the local stiffening, and the stiffening solves done.
  int FoldedBeforeStiffening = 0;
  int StiffeningIterations = 0;
  /// Faces whose chart is not positively oriented (0 for a map the extraction accepts).
  int InvertedFaces = 0;
  /// Σ chart areas in grid units: the number of quads.
  double GridArea = 0.0;
  double Ms = 0.0;
};

/// Computes the seamless grid map of the divisor `cones` (valences; Σ (4 − k) = 4χ) on a closed, connected,
/// oriented manifold triangle mesh that passed ValidateSurface. Returns false with `error` set on an invalid
/// divisor or a failed solve; a map that folds is returned with InvertedFaces > 0.
bool ComputeConeGridMap(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<Cone>& cones,
  const ConeGridMapOptions& options, ConeGridMap& result, std::string& error);

} // namespace cm
