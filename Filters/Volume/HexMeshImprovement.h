// Placing and improving the interior vertices of a hex mesh whose boundary is fixed (DESIGN.md §4.7): the
// discrete harmonic map of the hex-edge graph for vertices no other method placed, Knupp untangling of inverted
// hexes, guarded Laplacian smoothing and a monotone scaled-Jacobian descent. Every step moves only vertices with
// id ≥ numFixed (the quad-mesh points come first). Pure C++ (Eigen), no VTK.
#pragma once

#include "HexMesh.h"
#include "HexUntangling.h"

#include <string>
#include <vector>

namespace cm
{

/// Places every vertex with placed[v] == 0 at the discrete harmonic map of the hex-edge graph (each the mean of
/// its `neighbours`), the placed ones fixed; the unplaced vertices' current positions are the starting guess.
/// Conjugate gradients with an incomplete Cholesky preconditioner (a direct factorization of a 3D grid
/// Laplacian fills in badly). False with `error` when it does not converge.
bool PlaceByGraphHarmonicMap(HexMesh& mesh, const std::vector<std::vector<int>>& neighbours,
  const std::vector<char>& placed, std::string& error);

struct HexImprovementOptions
{
  /// At most this many sweeps of each descent over the vertices of hexes below the target (the untangling
  /// phase: ten times as many).
  int Sweeps = 100;
  /// Guarded Laplacian smoothing passes between untangling and the quality descent.
  int SmoothingIterations = 10;
  /// Corner scaled Jacobian the quality descent aims at.
  double Target = 0.2;
  /// The global untangling (HexUntangling.h): 0 off, 1 when the local untangling leaves inverted hexes, 2 first.
  int GlobalUntangling = 1;
};

struct HexImprovementStatistics
{
  int Sweeps = 0;            // sweeps of both descents
  int ImprovedVertices = 0;  // vertices the quality descent moved
  int UntangleSweeps = 0, SmoothingPasses = 0, QualitySweeps = 0;
  /// Σ over sweeps of the vertices visited (the work done), per phase.
  long long UntangleVisits = 0, QualityVisits = 0;
  double UntangleMs = 0.0, SmoothingMs = 0.0, QualityMs = 0.0;
  HexUntanglingStatistics Global;
};

/// Untangles, smooths and improves the hex mesh in place, vertices below `numFixed` fixed. `neighbours` as
/// HexEdgeNeighbours. Moves never lower the worst scaled Jacobian of a vertex's hexes in the last two phases, nor
/// invert a hex that was not. The untangling stops when its count of inverted hexes has stalled for 50 sweeps, the
/// quality descent when its penalty fell by less than 2.5% over 10 sweeps (or at their sweep limits).
///
/// Speed (HexMeshImprovement.cxx): each hex's corner scaled Jacobians are cached and only the four corners a move
/// changes are recomputed; a vertex whose step failed is skipped until a vertex of its hexes moves (the step is a
/// function of those positions only); the untangling's line search evaluates each corner determinant as the
/// linear function of the step it is; the quality descent has the analytic gradient of its penalty over the
/// corners that depend on the vertex, and starts its line search at twice the step last taken there.
void ImproveHexMesh(HexMesh& mesh, int numFixed, const std::vector<std::vector<int>>& neighbours,
  const HexImprovementOptions& options, HexImprovementStatistics& statistics);

} // namespace cm
