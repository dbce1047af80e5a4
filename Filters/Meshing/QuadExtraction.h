// Quad mesh of an integer grid map (DESIGN.md §4.5): the arrangement of the integer iso-lines U ∈ Z, V ∈ Z of
// a grid atlas: per triangle a chart, per edge the transition between the charts on its two sides, a rotation by
// a quarter turn and an integer translation (translations only for the maps of IntegerGridMap.h, quarter turns
// too for the cone grid maps of ConeGridMap.h). The approach follows the ideas of libQEx (Ebke, Bommes, Campen, Kobbelt 2013):
// find the grid points per triangle, trace each of their outgoing iso-line edges through the triangles to the
// next grid point, and read the faces off the resulting half-edge graph by turning left at every vertex.
//
// Everything is exact integer arithmetic on the fixed-point charts: a grid point is identified by where it lies
// (inside a face, on an edge, or at a zero vertex) and its integer coordinates in that element's chart, so a
// point found from two triangles is the same point. Vertices that are not zeros are never on an integer or
// half-integer line (IntegerGridMap makes their coordinates odd), so iso-lines cross edges in their interiors
// and pass through vertices only at singular vertices (the zeros of ω, of valence 4(m + 1), or the cones of a
// cone metric, of valence k for cone angle kπ/2).
// Pure C++ (Eigen), no VTK.
#pragma once

#include "IntegerGridMap.h"
#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cm
{

/// The transition from one face's chart to its neighbour's: p ↦ R^Rotation p + Translation, R the rotation by
/// +90°, Translation in fixed point (a multiple of IntegerGridMap::One).
struct GridTransition
{
  int Rotation = 0;
  std::array<std::int64_t, 2> Translation{ 0, 0 };
};

/// T(p) = R^Rotation p + Translation, exactly.
std::array<std::int64_t, 2> ApplyTransition(const GridTransition& T, const std::array<std::int64_t, 2>& p);

/// A seamless integer grid map given chart by chart, in the fixed point of IntegerGridMap (× One).
struct GridAtlas
{
  /// Per face, (U, V) of its corners, counter-clockwise for a map that does not fold.
  std::vector<std::array<std::array<std::int64_t, 2>, 3>> Charts;
  /// Per face and corner c: the transition to the chart of the face across the edge of corners c → c + 1.
  std::vector<std::array<GridTransition, 3>> Across;
  /// Per vertex: the index of the singular vertex (zero or cone) it is, or -1. Singular vertices are at integer
  /// points of every chart; no other vertex is on an integer or half-integer line.
  std::vector<int> SingularIndex;
  int NumberOfSingular = 0;
};

/// The atlas of a translation-only map: the face charts of FaceChart and the translations between them.
GridAtlas AtlasOfGridMap(const MeshTopology& topology, const IntegerGridMap& map);

struct QuadMesh
{
  std::vector<Eigen::Vector3d> Points;
  /// Counter-clockwise (the surface's orientation), corner 0 → 1 along +U or a rotation of it.
  std::vector<std::array<int, 4>> Quads;
  /// Per point: the input triangle holding it and its barycentric coordinates there; the number of quad edges at
  /// it (its valence); the zero of ω or cone it lies on (index into the grid map's zeros or the atlas's singular
  /// vertices) or -1.
  std::vector<int> PointFace;
  std::vector<Eigen::Vector3d> PointBarycentric;
  std::vector<int> Valence;
  std::vector<int> PointZero;
  /// Unique quad edges (lower point id first) and their colour: 0 (red) along a leaf (V constant, a U step),
  /// 1 (blue) across the leaves (U constant, a V step). With quarter-turn transitions the colour is that of the
  /// chart the edge was traced in (a cone of odd valence makes any global colouring impossible).
  std::vector<std::array<int, 2>> Edges;
  std::vector<int> EdgeColor;
  /// Per quad: the input triangle containing its centre (the image of the unit square's centre).
  std::vector<int> QuadFace;
  /// Diagnostics: faces of the half-edge graph that are not quads (dropped), half-edges whose trace ended
  /// inconsistently (not matching the reverse trace), traces that left the mesh or ran too long.
  int NonQuadFaces = 0;
  int InconsistentHalfEdges = 0;
  int FailedTraces = 0;
  double ExtractionMs = 0.0;
};

/// Extracts the quad mesh of `map` on `mesh` (the same mesh and topology the map was computed on). Returns false
/// with `error` set when the map cannot be extracted (folded charts, tracing failures).
bool ExtractQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const IntegerGridMap& map,
  QuadMesh& result, std::string& error);

/// The same on an atlas (every chart must be positively oriented).
bool ExtractQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const GridAtlas& atlas,
  QuadMesh& result, std::string& error);

/// Combinatorial checks of a closed quad mesh: every edge in exactly two quads with opposite orientations, every
/// vertex link a single cycle, no repeated vertex in a quad.
struct QuadMeshCheck
{
  bool ClosedManifold = false;
  /// Every quad has colours alternating 0, 1, 0, 1 around it.
  bool Colorable = false;
  int BoundaryEdges = 0, NonManifoldEdges = 0, BadVertexLinks = 0, DegenerateQuads = 0;
  /// Σ_v (4 − k(v)) − 4χ: 0 for every closed quad mesh (Gauss–Bonnet), checked on the actual combinatorics.
  int GaussBonnetResidual = 0;
  int EulerCharacteristic = 0;
};

QuadMeshCheck CheckQuadMesh(const QuadMesh& quads);

} // namespace cm
