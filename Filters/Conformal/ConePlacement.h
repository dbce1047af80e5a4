// Where to put the cones of a quad-mesh metric (DESIGN.md §4.11, seed 001 step 1): a greedy curvature
// prescription in the spirit of Ben-Chen–Gotsman–Bunin 2008 ("Conformal flattening by curvature prescription and
// metric scaling"). Where a flat metric shrinks the surface most (u smallest) the surface wants positive curvature
// (a valence-3 cone), where it stretches most (u largest) negative curvature (valence 5 or more).
//
// 1. Gauss–Bonnet first: the curvature 2πχ that no cone carries yet is spread evenly by area (a metric of constant
//    curvature in the conformal class), and cones are placed one at a time at the extremes of its conformal factor
//    (genus 0: eight valence-3 cones; genus ≥ 2: valence-NegativeValence cones; genus 1: none) until the divisor's
//    index is 4χ and the metric is flat. On genus ≥ 2 each of them is then placed again with the others fixed
//    (GaussBonnetSweeps), kept when the spread goes down, and the zeros of two holomorphic forms are tried
//    instead (ZerosOfForms).
// 2. Then valence-3/5 pairs at the minimum and the maximum of u while the area factor e^{2u} spreads over more
//    than TargetAreaDistortion and the budget MaxSingularities allows.
//    Cones of valence ≥ 5 at a vertex with an angle wider than 1.5 · 4π/k, whose star would fold in the quads'
//    charts, move to a vertex nearby without one (OpenConeStars).
// 3. Genus ≥ 1: the cones move towards the Abel–Jacobi condition μ(D − 4(φ)) ≡ 0 (seed 001; Zheng et al. 2021):
//    the displacements of least norm that cancel the residual to first order, Σ_c (k_c − 4) ζ(p_c) δz_c = −r,
//    each cone then walked along edges to the vertex nearest its target, the metric solved again; kept while the
//    holonomy (the exact test of the discrete metric) improves. Cones sit at vertices, so an error of the order
//    of the edge length stays: the result reports it (ConeMetric::MaxHolonomyDeviation).
// Every cone keeps MinSeparation from the others, in the flat metric (SeparationInFlatMetric). Closed surfaces
// only. Pure C++ (Eigen).
#pragma once

#include "ConeMetric.h"

namespace cm
{

struct ConePlacementOptions
{
  /// Largest number of cones (the valence-3/5 pairs stop there; the cones Gauss–Bonnet needs always come).
  /// −1: those cones and 12 more (genus g with valence-8 cones: 2g − 2 + 12).
  int MaxSingularities = -1;
  /// Stop adding pairs when the spread of the area factor (ConePlacement::Spread) is at most this (ln 4: the
  /// middle 90% of the surface has area factors within 4×).
  double TargetAreaDistortion = 1.3862943611198906;
  /// Genus ≥ 2: after the Gauss–Bonnet cones are placed, each is placed again at the extreme of u with the others
  /// fixed, for at most GaussBonnetSweeps rounds (until none moves), when there are at most GaussBonnetSweepCones
  /// of them (each round costs one solve per cone); kept only if the spread goes down. 0 rounds: off.
  int GaussBonnetSweeps = 3;
  int GaussBonnetSweepCones = 12;
  /// Genus ≥ 2: then the zeros of two holomorphic forms (the sum of the basis forms, the meridian class) are
  /// tried as the divisor (valence 4 + 4 · order, a flat metric of trivial holonomy); one replaces the placed cones
  /// when its cones keep MinSeparation and its spread is lower.
  bool ZerosOfForms = true;
  /// Valence of the negative cones that genus ≥ 2 needs (8: index −4, the 2g − 2 simple zeros of a holomorphic
  /// 1-form; 6: index −2, twice as many, the zeros of a quadratic differential). Must be ≥ 5.
  int NegativeValence = 8;
  /// Smallest distance between two cones, as a fraction of √(surface area).
  double MinSeparation = 0.08;
  /// Measure that distance in the flat metric of the cones placed so far (normalised to the surface's area: the
  /// quads' metric, in which a cone of angle 4π shrinks its surroundings) rather than in R³.
  bool SeparationInFlatMetric = true;
  /// Before the Abel–Jacobi moves, a cone of valence k ≥ 5 at a vertex with an angle wider than 1.5 · 4π/k (a chart
  /// angle wider than 1.5π: its star folds) moves to the vertex within two edge rings with the smallest widest
  /// angle, keeping MinSeparation; the moves then step only onto vertices without such an angle.
  bool OpenConeStars = true;
  /// Largest number of Abel–Jacobi moves (genus ≥ 1; 0: none), and the holonomy deviation (radians) at which
  /// they stop.
  int AbelJacobiIterations = 8;
  double HolonomyTolerance = 1e-3;
  ConeMetricOptions Metric;
};

struct ConePlacement
{
  std::vector<Cone> Cones;
  /// The cone metric of Cones (holonomy and Abel–Jacobi residual included on genus ≥ 1).
  ConeMetric Metric;
  /// The spread of the area factor that the pairs reduce: ln(e^{2u} at the 95th area percentile / at the 5th),
  /// over the vertices farther than MinSeparation / 2 from every cone; after each valence-3/5 pair (the first
  /// entry: before any pair), and at the end (with the cones moved for Abel–Jacobi).
  std::vector<double> SpreadHistory;
  /// The spread with the Gauss–Bonnet cones as first placed and after their sweeps (empty: no sweep).
  std::vector<double> GaussBonnetSpreads;
  /// The zeros-of-forms candidate that replaced the Gauss–Bonnet cones (0: the sum of the basis forms, 1: the
  /// meridian class), or −1.
  int GaussBonnetForm = -1;
  double Spread = 0.0;
  /// MaxHolonomyDeviation before the Abel–Jacobi moves and after each (genus ≥ 1).
  std::vector<double> HolonomyHistory;
  int Solves = 0;
  double Ms = 0.0;
};

/// Places cones on a closed, connected, oriented manifold triangle mesh that passed ValidateSurface. Returns false
/// with `error` set on a surface with boundary, invalid options or a failed solve.
bool PlaceCones(const SurfaceMesh& mesh, const MeshTopology& topology, const ConePlacementOptions& options,
  ConePlacement& result, std::string& error);

} // namespace cm
