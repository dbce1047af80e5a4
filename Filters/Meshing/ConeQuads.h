// Quad meshes with adaptive singularities (issue 13; seed 001): cones placed where the surface needs its
// resolution to change (ConePlacement.h) or given, their seamless grid map (ConeGridMap.h) and its quads
// (QuadExtraction.h), passed through the same validation gate as the Strebel quads (QuadMeshGate.h).
//
// Where the grid map folds, it folds in the star of a cone: a cone of valence k multiplies the angles there by
// k/4, so a star triangle wider than 4π/k at the cone cannot be a straight chart triangle. When the map folds,
// its extraction fails or its quads fail the gate, the map is computed again: at a 4% larger scale (the rounding
// of cones and translations depends on it) and with rigid disks around the cones (ConeGridMap.h), then with the
// stars of the cones of valence ≥ 5 refined
// (StarRefinement.h: widest edge split at its bisector until every angle subtended at the cone is at most
// f · 4π/k, f = 0.8, 0.6, 0.45), last, for a mesh with fewer than 4 triangles per target quad, on the input
// subdivided once at its edge midpoints (the same surface, four times the faces: a coarse mesh has too few
// unknowns near the cones). The stars refined at f = 0.8 come second, as they are what most often removes a
// fold. All attempts share one work bound (ConeQuadsOptions::WorkPerVertex). The first quads that pass are kept; they
// always refer to the input's faces. Closed, connected, oriented triangle meshes that passed ValidateSurface.
// Pure C++ (Eigen).
#pragma once

#include "ConeGridMap.h"
#include "ConePlacement.h"
#include "QuadExtraction.h"
#include "QuadLayout.h"
#include "QuadMeshGate.h"

#include <functional>
#include <string>
#include <vector>

namespace cm
{

struct ConeQuadsOptions
{
  /// Quads wanted (> 0).
  double TargetQuadCount = 4000.0;
  /// The divisor; empty: placed by PlaceCones with `Placement`.
  std::vector<Cone> Cones;
  ConePlacementOptions Placement;
  /// Placed cones on genus ≥ 1 are first kept this many target quad edges apart (MinSeparation = it over
  /// √TargetQuadCount, in units of √area, when that is below Placement.MinSeparation): cones a few quads apart
  /// can follow the surface's features. When no grid map of those cones passes, they are placed again
  /// Placement.MinSeparation apart. 0 or a separation not below Placement.MinSeparation: only the latter.
  double SeparationInTargetEdges = 3.0;
  /// The grid maps' ConeGridMapOptions::AreaBalance (0: the flat metric's quads).
  double AreaBalance = 0.0;
  /// After the gate: while some quad's scaled Jacobian (Verdict's) is below QualityTarget, the points of those quads
  /// and their edge neighbours are moved on the surface (QuadSurfaceRelaxation.h), each to the candidate that
  /// raises the worst quad at it without folding a corner against the surface; at most QualitySweeps sweeps.
  /// Connectivity is kept; the gate is run again and the moves undone if it fails. 0 sweeps: off.
  double QualityTarget = 0.3;
  int QualitySweeps = 10;
  /// The work bound of all grid maps together, both placements included, so that a surface on which every
  /// attempt fails fails in bounded time: a grid map charges its mesh's vertices times its factorizations (the
  /// fit, the rigid disks' refit, each stiffening solve), and none starts whose most work (2 + the stiffening
  /// iterations factorizations) would exceed the bound. Limit: WorkPerVertex × input vertices + WorkFloor; the
  /// first placement may use half of it, so that the second always gets a share. Counted in work, not seconds,
  /// so that the same input gives the same result on a busy machine.
  double WorkPerVertex = 30.0;
  double WorkFloor = 100000.0;
  /// Called with the fraction done (0 to 1) after each placement and before each grid map; returning false stops
  /// the work (QuadMeshFromCones returns false with error "aborted").
  std::function<bool(double)> Progress;
};

struct ConeQuadsResult
{
  /// The cones used (placed or given, valence-4 entries dropped) and, when placed, the placement.
  std::vector<Cone> Cones;
  bool Placed = false;
  ConePlacement Placement;
  /// The placement's MinSeparation that gave the quads (units of √area; 0 for given cones).
  double Separation = 0.0;
  /// The grid map that gave the quads (on the refined mesh when RefinedFaces > 0).
  ConeGridMap Map;
  int RefinedFaces = 0;
  /// Grid maps computed (the attempts), the work they were charged (ConeQuadsOptions::WorkPerVertex) and whether
  /// attempts were left out because the work bound was reached.
  int Attempts = 0;
  long long WorkUsed = 0;
  bool WorkBoundReached = false;
  /// PointFace, PointBarycentric and QuadFace refer to the input's faces; PointZero indexes Cones.
  QuadMesh Quads;
  QuadMeshCheck Check;
  QuadMeshGate Gate;
  /// The worst quad scaled Jacobian before the quality sweeps, the sweeps made and the points they moved.
  double MinScaledJacobianBeforeQuality = 0.0;
  int QualitySweeps = 0, QualityMovedPoints = 0;
  /// The T-mesh patch layout of the quads that passed: the motorcycle graph traced from the cones (QuadLayout.h).
  QuadLayout Layout;
  double PlacementMs = 0.0, GridMapMs = 0.0, ExtractionMs = 0.0;
};

/// Returns false with `error` set when no quad mesh passed the gate (the reason of the last attempt), or on
/// invalid options or a divisor that violates Gauss–Bonnet.
bool QuadMeshFromCones(const SurfaceMesh& mesh, const MeshTopology& topology, const ConeQuadsOptions& options,
  ConeQuadsResult& result, std::string& error);

} // namespace cm
