// Boundary-aligned quads of simple open surfaces (issue 15, first piece; DESIGN.md §4.13): a topological disk is
// mapped conformally onto a rectangle with 4 boundary corners, an annulus onto a flat cylinder; the quads are the
// integer lattice of the scaled map, carried back to the surface by point location in the image triangles.
// Pure C++ (Eigen), no VTK. See Documentation/BoundaryQuads.md.
//
// The maps (cotan Laplacian L, one sparse factorization per solve, CotanOperators.h / SparseCholesky.h):
//  - Disk, corners c0..c3 in boundary order, sides s_k = c_k → c_{k+1}: u harmonic with u = 0 on s3, u = 1 on s1
//    and zero Neumann on s0, s2; v harmonic with v = 0 on s0, v = 1 on s2, Neumann on s1, s3. Two mixed solves
//    rather than the harmonic conjugate: both are vertex functions that put the whole boundary exactly on the
//    square's sides (the conjugate of a P1 function lives on faces/edge midpoints, not on vertices). The
//    rectangle is [0, M] × [0, 1] with M = 1/E_u = E_v in the continuum (E = ∫|∇·|²); the discrete modulus is
//    their geometric mean M = sqrt(E_v / E_u) (exact for linear u, v; exactly 1 on a 4-fold symmetric disk).
//  - Annulus, loops A (shorter, u = 0) and B (u = 1): u harmonic; v the circle-valued harmonic conjugate,
//    normalized to period 1: h = ω + df with ω the closed integer 1-form dual to a face path from A to B (period 1
//    around the core) and L f = −δω (one vertex pinned, Neumann on both loops), v = f mod 1. The flux of *du is
//    P = E_u = 1/E_h; the cylinder is [0, 1] × R/PZ, ConformalModulus = height/circumference = sqrt(E_h / E_u)
//    (log 2 / 2π for r ∈ [1, 2]).
// The map is checked fold-free: MapFlippedTriangles counts image triangles of signed area ≤ 0.
//
// The quads: n_u × n_v lattice cells of (n_u u, n_v v) with n_u / n_v ≈ the modulus and n_u n_v ≈ the target.
// Interior lattice points are located in the image triangles (uniform bucket grid) and interpolated
// barycentrically on the surface; boundary lattice points are interpolated along the input boundary edges at the
// point where u or v reaches the lattice value, so they lie on the input boundary to rounding; the disk's 4 lattice
// corners are the corner vertices themselves.
//
//  - Genus 0 with loops whose sharp turns make rectilinear polygons (one outer, the others holes, a smooth hole
//    getting 4 chosen reflex corners; a disk needs a reflex corner, else it is the rectangle above)
//    (BoundaryQuadsPolygon.cxx): the flat metric with angles π/2, 3π/2 at the corners (to first order) develops
//    each loop onto its polygon; the side lengths, scaled and rounded to closed integer polygons, give one
//    constant per side of a least-squares fit to the developing map's gradient, each hole placed where the fit
//    energy is least; the quads are the unit squares of the domain.
//
// The formula checked (Gauss–Bonnet of a quad mesh with boundary, each quad a unit square; IMR 2017 / seed 003):
//     Σ_interior (4 − k) + Σ_boundary (3 − k) = 4χ,
// k the edge valence (on the boundary 3 − k = 2 − (incident quads): seed 003's boundary term 2 − n_c with n_c the
// number of quads at the corner). χ = 1 for the disk: 4 corners of valence 2 give 4; χ = 0 for the annulus.
#pragma once

#include "HolomorphicForms.h"
#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace cm
{

enum class BoundaryDomain
{
  Disk,    // genus 0, 1 boundary loop → rectangle
  Annulus, // genus 0, 2 boundary loops → flat cylinder (or a rectilinear frame)
  Planar,  // genus 0, ≥ 3 boundary loops → a rectilinear polygon with rectilinear holes
  General, // any other surface with boundary → quads of a symmetric form of the double (BoundaryQuadsSymmetric.cxx)
};

struct BoundaryQuadOptions
{
  /// Quads wanted: n_u n_v ≈ this.
  int TargetQuadCount = 4000;
  /// (n_u, n_v); both > 0 override TargetQuadCount.
  std::array<int, 2> Counts{ 0, 0 };
  /// Disk corners (input vertex ids on the boundary); all four ≥ 0 override the choice below.
  std::array<int, 4> Corners{ -1, -1, -1, -1 };
  /// A boundary vertex is a sharp convex corner when its turning angle π − Σ(incident angles) is within this of
  /// π/2 (a reflex one: within this of −π/2). When the sharp corners make a rectilinear polygon with a reflex corner
  /// (#convex − #reflex = 4: an L, a U, a staircase) the disk maps onto that polygon with all of them as corners.
  /// Otherwise, with ≥ 4 sharp convex corners the 4 that turn most are the rectangle's corners, else the shape
  /// rule (ChooseDiskCorners).
  double SharpTolerance = 0.7853981633974483; // π/4
  /// Disks and annuli: area balancing β in [0, 1] of the rectangle or cylinder map: 0 keeps the conformal map's
  /// lattice, β > 0 pulls it back through the density-equalizing flow of the rectangle (periodic around the
  /// cylinder; DensityEqualizingWarp), towards quads of equal surface area at 1 (protrusions, which the conformal
  /// map shrinks, get their share). The corners, the sides and the counts are unchanged. Polygon maps are not
  /// balanced; the symmetric forms' grid maps are, as the closed surfaces' (IntegerGridMapOptions::AreaBalance).
  double AreaBalance = 0.0;
  /// When quads fold against the surface: at most this many sweeps moving the interior points of folded quads
  /// and their neighbours on the surface (QuadSurfaceRelaxation.h; boundary points stay). 0: none.
  int FoldRelaxation = 10;
};

struct BoundaryQuadMesh
{
  BoundaryDomain Domain = BoundaryDomain::Disk;
  int BoundaryLoops = 0;
  int EulerCharacteristic = 0;
  /// Disk: the rectangle corners (input vertex ids, boundary order, c0 → (0,0), c1 → (M,0), c2 → (M,1), c3 → (0,1));
  /// a rectilinear polygon's corners, in boundary order with the surface on the left.
  std::vector<int> Corners;
  /// Per corner the quads that meet there: 1 at a convex corner, 3 at a reflex one.
  std::vector<int> CornerQuads;
  /// The map is onto the rectilinear polygons of the sharp turns (BoundaryQuadsPolygon.cxx); else why they were
  /// not used (empty when there are none), and the largest rotation of a hole's sides from a quarter turn in the
  /// flat metric (radians; 0 for a planar domain with axis-parallel holes).
  bool PolygonMap = false;
  std::string PolygonFallback;
  double HoleRotationResidual = 0.0;
  /// Reflex corners chosen on smooth holes (4 per hole with no right-angle turn), not at sharp turns.
  int ChosenCorners = 0;
  bool SharpCorners = false;   // the corners are sharp boundary turns (else the shape or bend rule chose them)
  bool BendCorners = false;    // the bend rule chose them
  int SharpCandidates = 0;     // boundary vertices turning by π/2 ± SharpTolerance
  int ReflexCandidates = 0;    // boundary vertices turning by −π/2 ± SharpTolerance (not represented: reported)
  double EnergyU = 0.0, EnergyV = 0.0; // disk: E_u, E_v; annulus: E_u, E_h
  /// Disk: M (rectangle width/height; a polygon: its bounding box's); annulus: height/circumference.
  double Modulus = 0.0;
  /// Per input vertex: (u, v) ∈ [0, 1]² (v mod 1 on the annulus).
  std::vector<Eigen::Vector2d> Map;
  int MapFlippedTriangles = 0; // image triangles of signed area ≤ 0 (0: the discrete map is fold-free)
  int AreaBalanceIterations = 0; // of BoundaryQuadOptions::AreaBalance (disks)
  /// Boundary ears (triangles with all three vertices on the boundary) whose interior edge was split before the map
  /// (a refined copy; PointFace refers to the input faces).
  int SplitEars = 0;
  int NonMonotoneBoundary = 0; // boundary edges where the side coordinate goes backwards

  int NU = 0, NV = 0;
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 2>> Lattice; // (i, j) per point
  std::vector<int> PointFace;              // input triangle the point was interpolated in (or next to)
  std::vector<int> PointLoop;              // input boundary loop the point lies on, −1 inside
  std::vector<std::array<int, 4>> Quads;   // oriented like the input
  std::vector<int> Valence;                // edge valence per point
  std::vector<int> IsCorner;               // 1 on boundary points of valence ≠ 3 (2 convex, 4 reflex corners)
  int LocationFallbacks = 0;               // interior lattice points in no image triangle (nearest one used)

  // Checks of the result.
  int QuadBoundaryLoops = 0;
  bool ClosedBoundaryLoops = false; // each input loop is exactly one closed quad boundary loop
  int FoldedQuads = 0;              // quads with a corner whose normal opposes the input triangle's normal
  int FoldedQuadsBeforeRelaxation = 0; // FoldedQuads before the FoldRelaxation sweeps
  int RelaxationIterations = 0;     // those sweeps
  int InteriorSingular = 0;         // interior points of valence ≠ 4
  int BoundarySingular = 0;         // boundary points of valence ≠ 3 (the disk's corners)
  int FormulaSum = 0;               // Σ_int (4 − k) + Σ_bdry (3 − k)
  bool FormulaHolds = false;        // FormulaSum == 4χ
  double MaxBoundaryDistance = 0.0; // boundary quad points to the input boundary edge they were placed on
  /// General domains (quads of a symmetric form ζ of the double): the double's genus, which candidate form gave the
  /// quads (a basis form k < genus, genus for their sum, then combinations of the first form with the second and
  /// third: ζ0 − ζk, ζ0 + ζk / 2, ζ0 / 2 + ζk), its zeros on the surface (vertex ids of the mesh the
  /// map was made on: the input's, or new ones beyond them at chord midpoints and refinements; each interior zero
  /// has a mirror image on the double) and the largest move of a
  /// boundary point onto the input boundary (the extraction leaves it within 2^-24 grid units beside it).
  int FormsGenus = 0;
  int SymmetricForm = -1;
  std::vector<Zero> FormZeros;
  /// The singular points these quads must have, where and with which edge valence: a zero of order m in the
  /// interior 4(m + 1), on the boundary 2(m + 1) + 1; a corner of k quads k + 1 (CornerCones).
  std::vector<Eigen::Vector3d> SingularPoints;
  std::vector<int> SingularValences;
  /// Every singular point of the quads is one of SingularPoints with its valence, and every one of those is one.
  bool SingularAtZeros = false;
  /// The map is the symmetric part of a cone grid map of the double with cones at the sharp boundary turns (the
  /// corners are quad corners: BoundaryQuadsConeDouble.cxx) rather than of a symmetric form's grid map.
  bool CornerCones = false;
  std::string CornerConeFallback; // why not (empty when CornerCones)
  double BoundarySnap = 0.0;
  /// Faces added by splitting wide angles at the zeros where the map folded (the quads refer to the input faces).
  int RefinedFaces = 0;
  double TotalMs = 0.0;
};

/// Builds the boundary-aligned quads of `mesh` (triangles, a valid oriented manifold with one component, genus 0
/// and 1 or 2 boundary loops, or more when every loop's right-angle turns make a rectilinear polygon; `topology`
/// its connectivity). False with `error` set otherwise or when a solve fails.
bool ComputeBoundaryQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const BoundaryQuadOptions& options,
  BoundaryQuadMesh& result, std::string& error);

/// Turning angle π − Σ(angles of the incident triangles at v) per boundary vertex (0 elsewhere): π/2 at a convex
/// right-angle corner, −π/2 at a reflex one, ≈ 2π/n on a smooth boundary of n vertices.
std::vector<double> BoundaryTurningAngles(const SurfaceMesh& mesh, const MeshTopology& topology);

/// The disk's 4 corners, as positions in `loop`, increasing:
///  - sharp rule: when ≥ 4 loop vertices turn by π/2 ± tolerance, the 4 that turn most (ties: lower loop position);
///  - shape rule (smooth boundary): with a ≥ b the half-extents of the boundary along its two principal axes, the
///    loop is split by arc length into arcs of fractions α, β, α, β (α + β = ½) starting at the loop vertex
///    nearest the bounding-box corner (+a, +b), with α = a / 2(a + b) or b / 2(a + b), whichever puts the other
///    three corners nearer the box corners: the rectangle's aspect then follows the domain's (a disk: quarters).
///  - bend rule (with `gridStep` > 0, instead of the shape rule when it is clearly better): the 4 positions, an
///    eighth of the loop apart, where the boundary turns most across one grid step (the turning of the loop
///    vertices within ±gridStep/2 of arc length). A rectangle's corner quad has an angle of about π minus that
///    turning, so a corner on a straight stretch flattens its quad; used when its flattest corner turns at least
///    0.05 rad more than the shape rule's (`*bend` set).
/// Then rotated so that sides 0 and 2 are the longer pair (the rectangle's width M ≥ 1 on elongated domains).
std::array<int, 4> ChooseDiskCorners(const SurfaceMesh& mesh, const std::vector<int>& loop,
  const std::vector<double>& turning, double tolerance, int& sharpCandidates, int& reflexCandidates, bool& sharp,
  double gridStep = 0.0, bool* bend = nullptr);

/// (n_u, n_v) with n_u / n_v ≈ aspect and n_u n_v ≈ target, n_u ≥ 1, n_v ≥ minV.
std::array<int, 2> BoundaryQuadCounts(double aspect, int target, int minV);

} // namespace cm
