// The steps of ComputeIntegerGridMap (IntegerGridMap.h), one file each: rounding the periods and the zero offsets
// to the lattice (GridMapRounding.cxx), the harmonic correction that realises them (GridMapCorrection.cxx), the
// untangling of the charts that still fold (GridMapUntangling.cxx) and the area balancing (AreaBalance.cxx).
// Internal to Filters/Meshing. Pure C++ (Eigen), no VTK.
#pragma once

#include "SparseCholesky.h"

#include "IntegerGridMap.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <chrono>
#include <string>
#include <vector>

namespace cm
{
namespace gridmap
{

// ---- Chart predicates (IntegerGridMap.cxx) ----

/// Whether the chart triangle of face f under the edge cochain `map` (E × 2) is positively oriented, with a margin
/// so that the fixed-point rounding of the vertex values (less than 2 units of 2^-FractionBits per coordinate)
/// cannot flip it.
bool ChartPositive(const MeshTopology& topology, const Eigen::MatrixXd& map, int f);

// ---- Rounding to the lattice (GridMapRounding.cxx) ----

/// The rounded periods and the closed cochain that realises them.
struct PeriodRounding
{
  /// θ_k = Σ r_k θ_k came from the caller's harmonic forms (then, without zeros, nothing is left to solve).
  bool HarmonicBasis = false;
  /// E × 2, closed, integer-period corrections θ · (rounded − raw periods).
  Eigen::MatrixXd PeriodFix;
};

/// Periods of `alpha` (= N_U du, N_V dv) on the tree-cotree generator loops, rounded (to even U-periods with
/// EvenLeaves or Sweepable; to the sweepable lattice with Sweepable): fills result.GeneratorLoops, RawPeriods,
/// GeneratorPeriods (and LeafEdges, Rows, Twist) and the correction cochain.
bool RoundPeriods(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::MatrixXd& alpha,
  const IntegerGridMapOptions& options, IntegerGridMap& result, PeriodRounding& rounding, std::string& error);

/// Offsets of the zeros to integer points: `tree` (n × 2) holds the period-corrected map integrated from zero 0;
/// fills result.ZeroShift (in grid units, relative to zero 0).
void RoundZeroOffsets(const Eigen::MatrixXd& tree, const std::vector<Zero>& zeros, bool separateZeros,
  IntegerGridMap& result);

// ---- The harmonic correction (GridMapCorrection.cxx) ----

/// Rigid disks around the zeros (in the grid metric |(dU, dV)| of the uncorrected forms).
struct ZeroDisks
{
  /// Per vertex: grid distance to the nearest zero, and the zero whose disk holds it or -1.
  std::vector<double> Distance;
  std::vector<int> Disk;
};

/// Multi-source Dijkstra from the zeros; the disk radius is at most 0.35 × the grid distance between the two
/// closest zeros, and the one-ring of every zero is in its disk. Sets result.DiskRadius. Fails when two zeros are
/// adjacent.
bool FindZeroDisks(const MeshTopology& topology, const Eigen::MatrixXd& alpha, const std::vector<Zero>& zeros,
  double zeroDiskRadius, IntegerGridMap& result, ZeroDisks& disks, std::string& error);

/// The correction φ (per vertex, U and V) of the rounded periods: pinned on the rigid disks (or at the root
/// without zeros), cotan-harmonic elsewhere.
struct HarmonicCorrection
{
  /// n × 2: the Dirichlet values of the pinned vertices.
  Eigen::MatrixXd FixedValue;
  /// Per vertex its unknown's index, or -1 (pinned or unused).
  std::vector<int> Unknown;
  int NumUnknowns = 0;
  /// Cotan weights per edge.
  Eigen::VectorXd Weights;
  /// The reduced cotan Laplacian, factored when a correction is solved or the areas are balanced.
  SparseCholesky Solver; // SimplicialLDLT with its factor on huge pages (SparseCholesky.h)
  /// n × 2: φ.
  Eigen::MatrixXd Phi;
};

/// Dirichlet data on the disks: φ = −χ_k + δ_k with dχ_k = the period correction on the disk (so the total
/// correction vanishes there) and δ_k the zero's rounding offset. Without zeros: pin the root. Sets
/// result.DiskVertices.
bool PinRigidDisks(const MeshTopology& topology, const std::vector<Zero>& zeros, const ZeroDisks& disks,
  const Eigen::MatrixXd& periodFix, int root, IntegerGridMap& result, HarmonicCorrection& correction,
  std::string& error);

/// Factors the reduced cotan Laplacian (when `factor`; sets result.FactorizationMs since `start`) and solves for
/// φ (when `solve`; else φ is the Dirichlet data).
bool SolveHarmonicCorrection(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::MatrixXd& periodFix,
  bool factor, bool solve, std::chrono::steady_clock::time_point start, IntegerGridMap& result,
  HarmonicCorrection& correction, std::string& error);

// ---- Untangling (GridMapUntangling.cxx) ----

/// Untangles the folds of `map` region by region (around the nearest zero within a few rings, else around the
/// folded face), growing each region until it embeds, while `budget` lasts (each solve charges its unknowns).
/// Returns the number of faces still folded.
int UntangleFolds(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points,
  const std::vector<int>& zeroIndex, const std::vector<Zero>& zeros, GridMapWorkBudget& budget,
  Eigen::MatrixXd& map, int& regions);

// ---- Area balancing (AreaBalance.cxx) ----

/// Balances the quad areas of the fold-free map `final` (IntegerGridMapOptions::AreaBalance) with the Laplacian
/// factored in `correction`; sets result.AreaDistortionBefore/After, AreaBalanceIterations and AreaBalanceMs.
void BalanceAreas(const SurfaceMesh& mesh, const MeshTopology& topology, const HarmonicCorrection& correction,
  const IntegerGridMapOptions& options, Eigen::MatrixXd& final, IntegerGridMap& result);

} // namespace gridmap
} // namespace cm
