// The patch layout of a quad mesh (issue 13's T-mesh): the motorcycle graph of its irregular vertices (Eppstein et
// al., "Motorcycle graphs: canonical quad mesh partitioning", 2008). From every irregular vertex a trace leaves
// along each of its edges, and all traces advance one edge per round, straight on through the regular vertices
// (at a valence-4 vertex, out along the edge opposite the one they came in by). A trace stops at another irregular
// vertex, at the boundary, where it meets a trace coming the other way along its line (the two make one segment),
// or where it meets a vertex some trace has already passed (a T-junction). The traces cut the surface into
// patches; each is a grid of n_a × n_b quads when it is a disk with 4 corners and none concave (a rectangle), and
// the T-junctions lie on their sides. Pure C++.
#pragma once

#include <array>
#include <vector>

namespace cm
{

enum class TraceEnd
{
  Singular = 0, // at an irregular vertex
  Boundary = 1, // on the mesh boundary
  Junction = 2, // on a vertex another trace (or itself) had passed: a T-junction
  Meeting = 3,  // head-on with a trace coming the other way along the same line: the two make one segment
};

struct QuadLayoutTrace
{
  /// The quad points along the trace, from its irregular start vertex to where it stopped.
  std::vector<int> Points;
  TraceEnd End = TraceEnd::Singular;
};

struct QuadLayout
{
  std::vector<QuadLayoutTrace> Traces;
  /// Per quad: its patch (0 .. Patches − 1), the quads joined across every edge no trace runs along.
  std::vector<int> QuadPatch;
  int Patches = 0;
  /// Traces that end at a T-junction (not counting head-on meetings), and patches that are rectangles (disk,
  /// 4 corners, none concave).
  int Junctions = 0;
  int RectangularPatches = 0;
  /// Per patch: its Euler characteristic (1 for a disk), corners (boundary points with one of its quads) and
  /// concave points (boundary points with three or more of its quads).
  std::vector<int> PatchEuler, PatchCorners, PatchConcave;
  /// Irregular vertices: interior valence ≠ 4, boundary valence ≠ 3.
  int IrregularVertices = 0;
};

/// The motorcycle graph and patches of a quad mesh (quads counter-clockwise, `points` vertices; a manifold mesh,
/// with or without boundary).
QuadLayout ComputeQuadLayout(int points, const std::vector<std::array<int, 4>>& quads);

} // namespace cm
