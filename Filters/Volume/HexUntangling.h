// Untangling a hex mesh with a fixed boundary by minimizing a regularized distortion energy (Garanzha, Kaporin,
// Kudryavtseva, Protais, Ray, Sokolov 2021, "Foldover-free maps in 50 lines of code"). Each hex corner is an
// element with the Jacobian J = [x_a − x_c, x_b − x_c, x_d − x_c] / h (its three edges, h the hex's size in the
// placement) and the energy
//
//   f_ε(J) = (1 − λ) tr(JᵀJ) / (3 χ(det J, ε)^{2/3}) + λ (det² J + 1) / (2 χ(det J, ε)),
//   χ(D, ε) = (D + √(ε² + D²)) / 2,
//
// the shape term (the inverse of the mean ratio, scale-free) and the volume term, both finite for every J while
// ε > 0: χ is a smooth positive stand-in for det J that tends to det J where det J > 0 and to 0 where it is not.
// The sum over all corners is minimized over the free points (L-BFGS) for a sequence of ε chosen from the
// smallest determinant and the energy's decrease; as ε → 0 the minimizers' determinants must all become positive
// for the energy to stay bounded. A local descent (Knupp's, HexMeshImprovement.h) moves one vertex against the
// others and stalls where several must move together; this moves all of them at once. Pure C++ (Eigen).
#pragma once

#include "HexMesh.h"

namespace cm
{

struct HexUntanglingOptions
{
  /// Outer iterations (values of ε) and L-BFGS iterations per ε (an inexact minimization is enough: ε changes).
  int OuterIterations = 60;
  int InnerIterations = 40;
  /// The floor of σ, the relative energy decrease that sets how fast ε falls. The paper's 0.1 lowers ε by about 5%
  /// per round when few corners are inverted; 0.3 untangled the spot's ball mesh in 14 rounds instead of 45 (0.7 s
  /// against 4.1 s, the same quality); 0.7 left it tangled.
  double MinimumDecrease = 0.3;
  /// A region's ε sequence stops when its count of inverted corners has not reached a new low for this many rounds
  /// (then a wider region follows, with the paper's 0.1).
  int StallIterations = 12;
  /// The work bound: at most this many evaluations of the energy of every corner of the mesh (counted in corner
  /// evaluations, so that it does not depend on the machine).
  double WorkPerCorner = 150.0;
  /// λ: the weight of the volume term (0: shape only).
  double VolumeWeight = 0.1;
  /// L-BFGS memory (pairs kept).
  int Memory = 7;
};

struct HexUntanglingStatistics
{
  int InvertedBefore = 0, InvertedAfter = 0; // hexes with a non-positive corner determinant
  int Regions = 0, OuterIterations = 0, InnerIterations = 0, EnergyEvaluations = 0;
  long long CornerEvaluations = 0; // Σ over the energy evaluations of the corners evaluated
  double Ms = 0.0;
};

/// Untangles `mesh` in place, points below `numFixed` fixed. Returns true when no hex corner is inverted at the
/// end. The points are changed only if the result has fewer inverted hexes than the input (else restored).
bool UntangleHexMeshGlobally(HexMesh& mesh, int numFixed, const HexUntanglingOptions& options,
  HexUntanglingStatistics& statistics);

} // namespace cm
