// Integer grid map of the natural coordinate of an orientable Strebel differential Φ = ω² (DESIGN.md §4.5).
//
// Input: two closed 1-forms as edge cochains (oriented low → high vertex id), du = Re ω = −*h (along the leaves)
// and dv = Im ω = h (across the leaves), and the zeros of ω at vertices. Output: the closed cochains
//   dU = N_U du + c_U,  dV = N_V dv + c_V
// whose periods on every homology cycle are integers and whose integrals between any two zeros are integers, with
// c the smallest (cotan Dirichlet energy) correction that is zero on a small disk around every zero, so that the
// cone structure of ω at its zeros is kept exactly (a correction that does not vanish there would move the
// branch points off the vertices). U and V are then circle-valued functions (R/Z) with integer translations as
// transition maps, and their integer iso-lines are a quad mesh (QuadExtraction.h). Where the corrected map still
// folds a chart (next to a zero, or where negative cotan weights of obtuse triangles break the maximum principle),
// the neighbourhood is re-embedded by a mean-value Tutte map, in the uniformizing coordinate (w − w_z)^{1/(m+1)}
// around a zero of order m: d of a function supported inside the neighbourhood, so every period and every zero
// value stays exact.
//
// The map is stored exactly: per vertex a fixed-point value (multiples of 2^-FractionBits grid units) and per
// edge an integer jump, so every face chart, every chart transition and every predicate of the extraction is
// exact integer arithmetic. Vertices that are not zeros are placed off every integer and half-integer line
// (their fixed-point values are odd: a shift of at most 2^-FractionBits grid units); zeros are exactly at
// integer points. Pure C++ (Eigen), no VTK.
#pragma once

#include "HolomorphicForms.h"
#include "HomologyBasis.h"
#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace cm
{

/// A deterministic bound on the work of the grid maps and their untangling, shared by every attempt of one quad
/// meshing (QuadMeshFromForms): a grid map charges GridMapWorkPerVertex per vertex of its mesh (the Laplacian
/// factorization and solves), every untangling solve the number of its unknowns. Counted in work, not in seconds,
/// so that the same input gives the same result on a busy machine.
struct GridMapWorkBudget
{
  static constexpr long long GridMapWorkPerVertex = 4;
  long long Used = 0;
  long long Limit = std::numeric_limits<long long>::max();
  bool Exhausted() const { return this->Used >= this->Limit; }
};

struct IntegerGridMapOptions
{
  /// Grid steps per unit of du and dv (the quad edge is 1/Scale in the |ω| metric). Both must be positive.
  double ScaleU = 1.0, ScaleV = 1.0;
  /// Round the periods of dU to even integers (every closed loop, in particular every leaf, then crosses an even
  /// number of U iso-lines: even quad counts along the leaves).
  bool EvenLeaves = false;
  /// Genus 1 only: round so that the grid can be swept into a hex mesh (DESIGN.md §4.7). The leaf loops (level
  /// sets of V, the primitive class m with zero V-period) get a U-period M that is a positive multiple of 4
  /// (M = 4k edges per leaf), and a class l with V-period equal to the number of rows gets a U-period (the twist
  /// accumulated once around) that is a multiple of k: a whole number of quarter turns of the leaf loop.
  /// Implies EvenLeaves.
  bool Sweepable = false;
  /// Place every zero at least two grid steps (L1, modulo the periods) from the zeros placed before it, moving it
  /// to a nearby integer point if needed: two zeros one step apart can be joined by two distinct quad edges (one
  /// on each sheet of their cones), which a polygon mesh cannot represent. QuadMeshFromForms retries with it when a
  /// quad mesh is not a closed manifold.
  bool SeparateZeros = false;
  /// Area balancing β in [0, 1]: 0 keeps the natural coordinate of ω (quads are unit squares of the |ω| metric, so
  /// their size on the surface is 1/(Scale |ω|) and they grow large where |ω| is small, e.g. on protrusions); 1
  /// deforms the map towards quads of equal surface area by as-rigid-as-possible iterations (the quads are then
  /// no longer conformal and their rows no longer exactly the leaves, but the periods, the zeros, the rigid disks
  /// and so the valences, the quad count and sweepability are unchanged). Between: target quad sizes
  /// (1/|ω|)^{1−β}. The change is d of a function and never folds a chart (steps are halved to avoid it).
  double AreaBalance = 0.0;
  /// Largest number of local-global iterations of the area balancing (it stops earlier when the energy decreases
  /// by less than 0.1%).
  int AreaBalanceIterations = 100;
  /// Radius of the rigid disk around each zero, in grid units (at most 0.35 × the grid distance between the two
  /// closest zeros). The one-ring of a zero is always rigid.
  double ZeroDiskRadius = 1.0;
  /// Optional, both or neither: tree-cotree generators of this mesh and harmonic 1-forms dual to them
  /// (E × 2g, ∮_{γ_j} h_k = δ_jk), e.g. HolomorphicForms::Generators and ::Harmonic. The periods are then
  /// corrected with these harmonic forms, which makes the Laplacian solve unnecessary when there are no zeros;
  /// otherwise the generators are recomputed and their dual cochains harmonically corrected.
  const HomologyGenerators* Generators = nullptr;
  const Eigen::MatrixXd* Harmonic = nullptr;
  /// Optional: the work budget this map charges and whose end stops its untangling. Without one the untangling
  /// gets 40 solve unknowns per vertex (and a floor of 200 000) for itself.
  GridMapWorkBudget* Budget = nullptr;
};

struct IntegerGridMap
{
  static constexpr int FractionBits = 24;
  static constexpr std::int64_t One = std::int64_t(1) << FractionBits;

  double ScaleU = 1.0, ScaleV = 1.0;
  /// Final cochains dU, dV (grid units), per edge low → high.
  Eigen::VectorXd DU, DV;
  /// Per vertex (U, V) in fixed point (× One); per edge (lo, hi) the integer jumps t with
  /// dU(e) = U(hi) − U(lo) + t_U(e) exactly (likewise V), after fixed-point rounding.
  std::vector<std::array<std::int64_t, 2>> Coordinates;
  std::vector<std::array<int, 2>> EdgeJump;
  /// Zeros of ω, and per vertex the index of its zero or -1.
  std::vector<Zero> Zeros;
  std::vector<int> ZeroIndex;
  /// Tree-cotree generator loops used for the periods and the rounded integer periods of dU and dV on them.
  std::vector<std::vector<int>> GeneratorLoops;
  std::vector<std::array<long long, 2>> GeneratorPeriods;
  /// Before rounding: periods of N_U du, N_V dv on the generator loops.
  std::vector<std::array<double, 2>> RawPeriods;
  /// Sweepable maps only: edges per leaf loop (M = 4k), rows (the V-period of l) and twist (U-period of l,
  /// a multiple of k, taken in [0, M)).
  long long LeafEdges = 0, Rows = 0, Twist = 0;
  /// Rounding offsets of the zeros (relative to zero 0) in grid units, and the largest of them.
  std::vector<std::array<double, 2>> ZeroShift;
  /// ∫ dU ∧ dV = the signed area of all face charts: an exact integer (cup product of the integer periods),
  /// the number of quads of the grid.
  long long GridArea = 0;
  /// Faces whose chart triangle is not positively oriented (the map folds there; 0 for a valid map).
  int InvertedFaces = 0;
  /// Faces where N_U du ∧ N_V dv (before any correction) is not positive, and the largest grid distance from
  /// an inverted face (either kind) to the nearest zero (diagnostics: the discrete conjugate is least accurate
  /// next to the zeros).
  int RawInvertedFaces = 0;
  double InvertedZeroDistance = 0.0;
  /// Faces folded by the corrected map before untangling, and the neighbourhoods re-embedded to untangle them
  /// (mean-value Tutte maps, in the uniformizing coordinate ξ = (w − w_z)^{1/(m+1)} around a zero).
  int UntangledFaces = 0;
  int UntangledRegions = 0;
  /// Unknowns of all the untangling's solves, and whether it stopped because the work budget ran out.
  long long UntangleWork = 0;
  bool UntangleStopped = false;
  /// Rigid disks: radius used (grid units) and vertices pinned.
  double DiskRadius = 0.0;
  int DiskVertices = 0;
  /// ‖c‖ / ‖N du, N dv‖ in the cotan norm: the relative size of the correction.
  double RelativeCorrection = 0.0;
  /// Area balancing (IntegerGridMapOptions::AreaBalance > 0): iterations done and, before and after, the largest
  /// |log| of a face's grid area per unit surface area relative to the mean (0: all quads the same size). All 0
  /// when the map still folds after the untangling (then it is not balanced; QuadMeshFromForms retries).
  int AreaBalanceIterations = 0;
  double AreaDistortionBefore = 0.0, AreaDistortionAfter = 0.0;
  double FactorizationMs = 0.0, SolveMs = 0.0, AreaBalanceMs = 0.0;
};

/// Chooses (ScaleU, ScaleV) for about `targetQuads` quads on a surface where ∫ du ∧ dv = `formArea` (> 0):
/// ScaleV = max(1, round(√(targetQuads / formArea))) is an integer so that N_V dv keeps the integer periods of
/// h (the quad rows are exactly the leaves), and ScaleU = targetQuads / (formArea · ScaleV).
std::array<double, 2> GridScalesForQuadCount(double formArea, double targetQuads);

/// ∫ du ∧ dv over the surface (Whitney wedge per face): ‖h‖² for du = −*h, dv = h.
double FormWedgeArea(const MeshTopology& topology, const Eigen::VectorXd& du, const Eigen::VectorXd& dv);

/// Computes the integer grid map of a closed, connected, oriented manifold triangle mesh. Returns false with
/// `error` set on inconsistent input or a numerical failure.
bool ComputeIntegerGridMap(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, const std::vector<Zero>& zeros, const IntegerGridMapOptions& options,
  IntegerGridMap& result, std::string& error);

/// Chart of face f: (U, V) of its three corners in fixed point, translated consistently (corner 0 at its vertex
/// value). Exact.
std::array<std::array<std::int64_t, 2>, 3> FaceChart(
  const MeshTopology& topology, const IntegerGridMap& map, int f);

} // namespace cm
