// Strebel differentials of a closed triangle surface (DESIGN.md §4.4). Orientable case: Φ = ω² where Im ω = h is
// the harmonic representative of an integral cohomology class c and ω = −*h + i h; every horizontal leaf is a
// closed curve, a level set of the circle-valued harmonic function s = ∫ h mod 1, and the critical leaves through
// the zeros of ω cut the surface into cylinders. The class is chosen on a canonical homology basis adapted to the
// solid the surface bounds (a_i bound inside it, b_i outside: DESIGN.md §4.6, by linking numbers) or given as
// explicit integer periods. Pure C++ (Eigen), no VTK.
//
// The general (pants-decomposition, 3g − 3 cylinder) Strebel differential is a later mode (StrebelMode).
#pragma once

#include "HolomorphicForms.h"
#include "MeshTopology.h"
#include "StrebelFoliation.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace cm
{

enum class StrebelMode
{
  /// Φ = ω² with Im ω harmonic with integer periods: one family of closed leaves, ≤ 3g − 3 cylinders.
  Orientable = 0,
};

enum class StrebelClass
{
  /// c vanishes on the loops that bound inside the solid (a_i) and is 1 on each b_i: the leaves are
  /// meridian-type curves (each bounds inside the solid in homology).
  Meridians = 0,
  /// c vanishes on the loops that bound outside the solid (b_i) and is 1 on each a_i: longitude-type leaves.
  Longitudes = 1,
  /// c given as integer periods on a_1..a_g, b_1..b_g.
  Explicit = 2,
};

/// "meridians", "longitudes", "explicit".
const char* StrebelClassName(StrebelClass c);

struct StrebelOptions
{
  StrebelMode Mode = StrebelMode::Orientable;
  StrebelClass Class = StrebelClass::Meridians;
  /// Explicit: 2g integers (given as reals so that non-integers can be rejected), periods on a_1..a_g, b_1..b_g.
  std::vector<double> Periods;
  /// Leaf rows per unit of c (the resolution of a quad mesh downstream): heights, circumferences and lengths in
  /// the |Φ| metric are reported × Scale, areas × Scale². Must be positive.
  double Scale = 1.0;
  HodgeStarEstimate HodgeStar = HodgeStarEstimate::Symmetrized;
  /// Holomorphic forms of this mesh already computed with the same HodgeStar and the default canonical cycles
  /// (e.g. vtkHolomorphicOneForm's); not owned. They replace the forms step (its factorization) when their genus
  /// and edge count fit the mesh; otherwise the forms are computed.
  const HolomorphicForms* Forms = nullptr;
  /// Use the canonical basis adapted to the solid (a_i bound inside, b_i outside) for explicit periods too; when
  /// the surface does not bound a solid, explicit periods fall back to the tree-cotree canonical basis (with a
  /// warning). Meridians and longitudes always need the solid.
  bool AdaptCyclesToSolid = true;
  /// Push-off distance for the linking numbers, as a fraction of the shortest edge at each vertex.
  double PushOffFraction = 0.05;
  /// Critical levels whose values differ by less than (their zeros' 1-ring variations of s, summed) × this factor
  /// form one thick critical level: the discretization only locates a zero within its 1-ring, so a saddle
  /// connection would otherwise show up as a spurious cylinder thinner than the mesh resolves (a sliver). Sliver
  /// bands are not cylinders (their area joins the nearest cylinder) and heights are measured between the thick
  /// levels' values. 0 keeps every level apart (the exact cylinders of the piecewise-linear leaf coordinate).
  double CriticalLevelTolerance = 1.0;
  /// Foliation picture: horizontal leaves at s = (j + ½)/n and vertical trajectories spaced 1/n in the |Φ|
  /// metric; 0: no picture.
  int LeavesPerUnit = 16;
  /// At most this many vertical trajectories per cylinder.
  int MaximumTrajectoriesPerCylinder = 2048;
  /// Called with the fraction done (0..1) after each phase, if set.
  std::function<void(double)> Progress;
};

struct StrebelCylinder
{
  /// In the |Φ| metric, × Scale (areas × Scale²).
  double Height = 0.0, Circumference = 0.0, Area = 0.0;
  /// |∮ *h| on the core leaf × Scale: equals Circumference up to the discretization of the Hodge star.
  double StarPeriod = 0.0;
  /// How often each canonical cycle (a_1..a_g, b_1..b_g) crosses the core leaf towards increasing s (± its
  /// intersection number with the core curve): Σ_cylinders Height × CoreCrossings[i] = Scale × c_i.
  std::vector<int> CoreCrossings;
  /// The core leaf's level s in [0, 1), and its number of band components and faces.
  double CoreLevel = 0.0;
  int BandComponents = 0;
  int Faces = 0;
};

struct StrebelResult
{
  int Genus = 0;
  StrebelMode Mode = StrebelMode::Orientable;
  StrebelClass Class = StrebelClass::Meridians;
  double Scale = 1.0;
  /// The canonical basis the class refers to: a_1..a_g, b_1..b_g as closed vertex walks.
  std::vector<std::vector<int>> ACycles, BCycles;
  /// "solid" (a_i bound inside the solid, b_i outside) or "tree-cotree" (ComputeHolomorphicForms' basis).
  std::string CycleBasis;
  /// The surface bounds a solid in the linking-number sense (the analysis succeeded), and if so, per cycle
  /// (a_1..a_g, b_1..b_g): 1 bounds inside, 2 bounds outside, 0 neither.
  bool BoundsSolid = false;
  std::vector<int> CycleBounds;
  /// Why the surface was not recognised as bounding a solid (empty when it was, or when not attempted).
  std::string SolidError;
  /// The class: integer periods of h on a_1..a_g, b_1..b_g; and its coordinates y in the harmonic basis
  /// (h = Σ y_k Harmonic_k, Harmonic_k dual to the tree-cotree generators).
  Eigen::VectorXi Periods, HarmonicCoordinates;
  /// Edge cochains (low → high): h = Im ω and its conjugate *h (Re ω = −*h).
  Eigen::VectorXd H, StarH;
  /// Per vertex: the leaf coordinate s = ∫_root^v h mod 1, in [0, 1).
  std::vector<double> LeafCoordinate;
  /// Per edge: the integer n_e with s(hi) + n_e − s(lo) = h(e) up to rounding.
  std::vector<int> EdgeOffset;
  /// Zeros of ω (orders sum to 2g − 2; Φ = ω² has twice these orders).
  std::vector<Zero> Zeros;
  /// Distinct critical values (s at the zeros; levels that agree within their zeros' resolution form one thick
  /// level, represented by its most precisely known zero), increasing; the number of levels merged into another
  /// and the largest spread of s inside a thick level.
  std::vector<double> CriticalValues;
  int MergedLevels = 0;
  double LargestLevelSpread = 0.0;
  std::vector<StrebelCylinder> Cylinders;
  /// Per face: the cylinder holding its largest part.
  std::vector<int> FaceCylinder;
  /// ∫ |h|² dA (× Scale²): the total area in the |Φ| metric.
  double TotalArea = 0.0;
  /// max over edges |s(hi) − s(lo) − h(e) − round(...)| (continuity of the leaf coordinate mod 1), max over the
  /// canonical cycles |∮ h − c|, and the worst face circulation of h relative to max |h(e)|.
  double ContinuityError = 0.0, PeriodError = 0.0, ClosednessError = 0.0;
  /// Critical graph; foliation picture (horizontal leaves then vertical trajectories). Lengths unscaled.
  std::vector<FoliationPolyline> CriticalGraph, Leaves, Trajectories;
  /// Non-fatal notes for the user (e.g. the explicit class fell back to the tree-cotree basis).
  std::vector<std::string> Warnings;
  /// Milliseconds: holomorphic forms, solid analysis (linking numbers), class and leaf coordinate, cylinders,
  /// picture.
  /// Whether StrebelOptions::Forms was used instead of computing the forms.
  bool ReusedForms = false;
  double FormsMs = 0.0, SolidMs = 0.0, ClassMs = 0.0, CylindersMs = 0.0, PictureMs = 0.0;
};

enum class StrebelStatus
{
  Ok = 0,
  InvalidInput = 1, ///< genus 0, a bad class, a surface that does not bound a solid for meridians/longitudes
  Failed = 2,       ///< numerical failure
};

/// Computes the Strebel differential of a closed, connected, oriented manifold triangle mesh that passed
/// ValidateSurface, with its connectivity `topology`. On failure `error` says why.
StrebelStatus ComputeStrebelDifferential(const SurfaceMesh& mesh, const MeshTopology& topology,
  const StrebelOptions& options, StrebelResult& result, std::string& error);

/// The canonical basis adapted to the solid Ω bounded by the closed surface (either orientation): rows of
/// `a` (g × 2g) are a Z-basis of the generator combinations that bound inside Ω, rows of `b` of those that bound
/// outside, with a·b = Id for the intersection matrix `intersection` of the generator loops. Linking numbers of
/// pushed-off loops (Filters/Core LinkingAnalysis). Returns false with `error` when the surface does not bound
/// a solid in that sense (self-intersections, inconsistent linking numbers).
bool SolidAdaptedBasis(const SurfaceMesh& mesh, const MeshTopology& topology, const HomologyGenerators& generators,
  const Eigen::MatrixXi& intersection, double pushOffFraction, Eigen::MatrixXi& a, Eigen::MatrixXi& b,
  std::string& error);

} // namespace cm
