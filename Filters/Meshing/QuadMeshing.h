// The whole quad-meshing pipeline of DESIGN.md §4.4–4.5 on a closed triangle surface, in pure C++ (no VTK):
// holomorphic forms → the harmonic form h with integer periods c (the orientable Strebel differential
// Φ = ω², ω = −*h + i h) → integer grid map of ∫ω → quad extraction → combinatorial checks.
//
// The class c is given on the canonical basis a_1..a_g, b_1..b_g of ComputeHolomorphicForms; the default
// (0 on every a_i, 1 on every b_i) makes the leaves (level sets of ∫h) homologous to combinations of the a-cycles:
// on a torus the leaves are the a-curves and there are ScaleV rows of quads along the b direction.
#pragma once

#include "HolomorphicForms.h"
#include "IntegerGridMap.h"
#include "QuadExtraction.h"
#include "QuadMeshGate.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace cm
{

struct QuadMeshingOptions
{
  /// Target quad edge length in the units of the surface (> 0), or 0 to use TargetQuadCount.
  double TargetEdgeLength = 0.0;
  /// Target number of quads (used when TargetEdgeLength is 0).
  double TargetQuadCount = 1000.0;
  /// Even number of quad edges along every leaf loop (IntegerGridMapOptions::EvenLeaves).
  bool EvenLeaves = false;
  /// Genus 1: leaf loops of 4k edges and a twist of a multiple of k edges (IntegerGridMapOptions::Sweepable),
  /// what vtkHexSweep needs.
  bool Sweepable = false;
  /// Area balancing β in [0, 1] (IntegerGridMapOptions::AreaBalance): 0 keeps the natural coordinate of ω, 1 makes
  /// the quads about equally large on the surface.
  double AreaBalance = 0.0;
  /// When the quads pass every check but some fold against the surface: at most this many sweeps moving the points
  /// of folded quads and their neighbours on the surface (QuadSurfaceRelaxation::UnfoldSweep; the zeros' points
  /// stay, the connectivity is kept), then the gate again. 0: none.
  int FoldRelaxation = 10;
  /// Integer periods of h on a_1..a_g, b_1..b_g; empty: 0 on the a_i, 1 on the b_i.
  std::vector<int> ClassPeriods;
  HodgeStarEstimate HodgeStar = HodgeStarEstimate::Symmetrized;
  /// Called with the fraction done (0 to 1) after the forms and before each grid-scale attempt; returning false
  /// stops the meshing (it then fails with "aborted"). Optional.
  std::function<bool(double)> Progress;
};

struct QuadMeshingResult
{
  HolomorphicForms Forms;
  /// h (Im ω) and *h as edge cochains, the class used, ∫ du ∧ dv = ‖h‖² and the surface area.
  Eigen::VectorXd H, StarH;
  std::vector<int> ClassPeriods;
  double FormArea = 0.0, SurfaceArea = 0.0;
  std::vector<Zero> Zeros;
  /// Units of order cancelled between points of order −1 and the zeros beside them (CancelSpuriousZeros): the
  /// quads are singular only at the zeros left (Zeros).
  int CancelledZeroPairs = 0;
  /// The grid map. When it folded next to a zero, the faces around that zero were split at their centroids
  /// (RefinedFaces > 0 more faces than the input) and the map is on that refined mesh; the quads' PointFace,
  /// PointBarycentric and QuadFace always refer to the input faces.
  IntegerGridMap Map;
  int RefinedFaces = 0;
  /// Edges split at their midpoints before the map because two zeros' one-rings touched (SeparateAdjacentZeros;
  /// the refined mesh then carries the map, RefinedFaces counts its extra faces).
  int SeparatingSplits = 0;
  QuadMesh Quads;
  QuadMeshCheck Check;
  /// The validation gate (QuadMeshGate.h) the returned quads passed; on failure, that of the last attempt.
  QuadMeshGate Gate;
  /// Genus 1: the translation of the integer grid (grid units) with which the quads passed the gate, (0, 0) when
  /// the grid as computed passed.
  std::array<double, 2> GridShift{ 0.0, 0.0 };
  /// Folded quads of the attempt that passed before its fold relaxation, and the sweeps it took (0, 0 when the
  /// quads passed as extracted).
  int FoldedQuadsBeforeRelaxation = 0, RelaxationIterations = 0;
  /// The factor applied to the grid's ScaleU: 1, or that of the first retry (ScaleU × 1.04, × 0.96, ScaleV ± 1
  /// with ScaleU keeping the quad count, ScaleU × 1.08, × 0.92) for which the map untangled and the quads form a
  /// closed manifold (the rounding of periods and zeros depends on the scales).
  double ScaleFactor = 1.0;
  /// Whether that attempt kept the zeros two grid steps apart (IntegerGridMapOptions::SeparateZeros).
  bool SeparatedZeros = false;
  /// Work charged to the attempts' shared budget (GridMapWorkBudget), passed or not.
  long long WorkUsed = 0;
  double FormsMs = 0.0, GridMapMs = 0.0, ExtractionMs = 0.0;
};

/// Σ over faces of the triangle areas.
double SurfaceArea(const SurfaceMesh& mesh);

/// The forms du = −*h, dv = h of the class on the canonical basis of `forms` (see QuadMeshingOptions).
bool FoliationForms(const HolomorphicForms& forms, const std::vector<int>& classPeriods, Eigen::VectorXd& h,
  Eigen::VectorXd& starH, std::string& error);

/// Grid scales for the options: the target quad count is TargetQuadCount, or SurfaceArea / TargetEdgeLength².
std::array<double, 2> GridScales(const QuadMeshingOptions& options, double surfaceArea, double formArea);

/// How far (edge rings) a point of order −1 looks for the spurious zero it cancels against.
constexpr int SpuriousZeroRings = 2;

/// Quad mesh from given foliation forms du = −*h, dv = h and the zeros of ω (points of order −1 among them are
/// cancelled first: QuadMeshingResult::CancelledZeroPairs). When `result.Forms` already holds the
/// holomorphic forms of this mesh (as QuadMeshFromSurface leaves it), their harmonic basis corrects the periods
/// (IntegerGridMapOptions::Harmonic); otherwise pass a fresh result. Where the map folds next to a zero, the
/// faces around it are split and the map recomputed (QuadMeshingResult::RefinedFaces).
bool QuadMeshFromForms(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, const std::vector<Zero>& zeros, const QuadMeshingOptions& options,
  QuadMeshingResult& result, std::string& error);

/// The full pipeline on a validated closed, connected, oriented surface of genus ≥ 1.
bool QuadMeshFromSurface(const SurfaceMesh& mesh, const MeshTopology& topology, const QuadMeshingOptions& options,
  QuadMeshingResult& result, std::string& error);

} // namespace cm
