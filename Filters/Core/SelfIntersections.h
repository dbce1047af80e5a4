// Fast self-intersection detection for polygon surfaces: the faces' triangles (AppendFaceTriangles) are binned in
// a uniform grid and every nearby pair is tested; pairs sharing a vertex or an edge count only when they overlap
// beyond it (a fold). Runs in about linear time; TetGen's detection (-d) is far slower on large coplanar patches.
// Pure C++ (no VTK types).
#pragma once

#include "SurfaceMesh.h"

#include <array>
#include <vector>

namespace cm
{

/// Pairs of faces (lower id first; a face folded onto itself gives (f, f)) whose triangles intersect other than
/// in shared vertices and edges, at most `maxPairs` of them, in increasing order. An edge passing through another
/// face, also exactly through its edges or vertices, is reported; a vertex lying exactly on another face without
/// its edges crossing it (pure contact) is not.
std::vector<std::array<int, 2>> FindSelfIntersections(const SurfaceMesh& mesh, size_t maxPairs = 1000);

} // namespace cm
