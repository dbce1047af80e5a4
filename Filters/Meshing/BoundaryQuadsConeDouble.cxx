// Boundary-aligned quads with corners at the sharp boundary turns, for any topology: the symmetric part of a cone
// grid map of the Schottky double (Documentation/BoundaryQuads.md, "Corners on the double").
//
// On the double D a boundary corner of interior angle kπ/2 (k quads) is a point of total angle kπ: a cone of
// valence 2k (2 at a convex corner, 6 at a reflex one). The cone grid map A of that divisor on D (ConeGridMap.h:
// per face a chart, across cut edges rotations by quarter turns and integer translations) is not symmetric, but
// with the mirror charts M_F = ρ A_{σF} (ρ(x, y) = (x, −y), corners matched through σ), whose transitions are
// (−r', ρ t') for A's (r', t') across the mirror edge, rotated face by face into A's gauge, N_F = R^{k_F} M_F with
// k_G − k_F ≡ r − (−r') on every edge (solvable when the two cross fields agree, which the symmetric metric makes
// them do), the sum S_F = A_F + N_F is again a seamless grid map: the same rotations, integer translations, the
// cones (fixed or swapped by σ) at integer points. On a boundary edge, where σF is F's neighbour, S = (I + R^j ρ) A
// + const with j = k_F − r_e: for even j the edge lies exactly on an integer iso-line; the global rotation of the
// gauge is chosen so that it does on every boundary edge. Then the same extraction and first-sheet quads as the
// form quads (BoundaryQuadsSymmetric.cxx). Pure C++ (Eigen), no VTK.
#include "BoundaryQuadsSteps.h"
#include "ConeGridMap.h"
#include "DoubleCover.h"
#include "QuadExtraction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>

namespace cm
{
namespace boundaryquads
{
namespace
{

using i64 = std::int64_t;
using Point = std::array<i64, 2>;

Point Rotate(const Point& p, int r)
{
  return ApplyTransition({ r & 3, { 0, 0 } }, p);
}

Point Reflect(const Point& p)
{
  return { p[0], -p[1] };
}

int CornerOf(const FaceList& faces, int f, int v)
{
  for (int c = 0; c < 3; ++c)
  {
    if (faces.Vertex(f, c) == v)
    {
      return c;
    }
  }
  return -1;
}

// The face across the edge of corner c → c + 1 of f.
int Across(const MeshTopology& topology, int f, int c)
{
  const int e = topology.FaceEdge(f, c);
  return topology.LeftFace(e) == f ? topology.RightFace(e) : topology.LeftFace(e);
}

// Per face of the double its mirror image σF.
bool MirrorFaces(const MeshTopology& topology, const std::vector<int>& involution, std::vector<int>& mirror)
{
  const FaceList& faces = topology.GetFaces();
  std::map<std::array<int, 3>, int> byVertices;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    std::array<int, 3> key{ faces.Vertex(f, 0), faces.Vertex(f, 1), faces.Vertex(f, 2) };
    std::sort(key.begin(), key.end());
    byVertices[key] = f;
  }
  mirror.assign(topology.NumberOfFaces(), -1);
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    std::array<int, 3> key{ involution[faces.Vertex(f, 0)], involution[faces.Vertex(f, 1)],
      involution[faces.Vertex(f, 2)] };
    std::sort(key.begin(), key.end());
    const auto it = byVertices.find(key);
    if (it == byVertices.end())
    {
      return false;
    }
    mirror[f] = it->second;
  }
  return true;
}

// The mirror atlas's transition across the edge of corner c of f: (−r', ρ t') of A's across the mirror edge.
GridTransition MirrorTransition(const MeshTopology& topology, const GridAtlas& atlas, const std::vector<int>& mirror,
  const std::vector<int>& involution, int f, int c)
{
  const FaceList& faces = topology.GetFaces();
  const int a = involution[faces.Vertex(f, c)], b = involution[faces.Vertex(f, (c + 1) % 3)];
  const int g = mirror[f];
  int side = 0;
  while (!((faces.Vertex(g, side) == a && faces.Vertex(g, (side + 1) % 3) == b) ||
    (faces.Vertex(g, side) == b && faces.Vertex(g, (side + 1) % 3) == a)))
  {
    ++side;
  }
  const GridTransition& T = atlas.Across[g][side];
  return { (4 - T.Rotation) & 3, Reflect(T.Translation) };
}

// The gauge of the mirror charts: k_G ≡ k_F + r − m across every edge (r A's rotation, m the mirror atlas's), by
// breadth-first search from face 0. False when some edge disagrees.
bool SolveMirrorGauge(const MeshTopology& topology, const GridAtlas& atlas, const std::vector<int>& mirror,
  const std::vector<int>& involution, std::vector<int>& gauge, std::string& error)
{
  const int numFaces = topology.NumberOfFaces();
  gauge.assign(numFaces, -1);
  gauge[0] = 0;
  std::queue<int> queue;
  queue.push(0);
  while (!queue.empty())
  {
    const int f = queue.front();
    queue.pop();
    for (int c = 0; c < 3; ++c)
    {
      const int g = Across(topology, f, c);
      const int k = (gauge[f] + atlas.Across[f][c].Rotation - MirrorTransition(topology, atlas, mirror, involution, f,
                                                               c).Rotation + 8) & 3;
      if (gauge[g] < 0)
      {
        gauge[g] = k;
        queue.push(g);
      }
      else if (gauge[g] != k)
      {
        error = "the cross field and its mirror image do not agree (faces " + std::to_string(f) + ", " +
          std::to_string(g) + ")";
        return false;
      }
    }
  }
  return true;
}

// Every vertex that is not singular one fixed-point unit off the integer lines: (1, 1) in one chart, rotated with
// the transitions around its fan (a rotation of (1, 1) is (±1, ±1), odd in both coordinates).
void ShiftOffIntegerLines(const MeshTopology& topology, GridAtlas& atlas)
{
  const FaceList& faces = topology.GetFaces();
  const int numFaces = topology.NumberOfFaces();
  std::vector<char> shifted(static_cast<size_t>(numFaces) * 3, 0);
  for (int f0 = 0; f0 < numFaces; ++f0)
  {
    for (int c0 = 0; c0 < 3; ++c0)
    {
      const int v = faces.Vertex(f0, c0);
      if (shifted[3 * f0 + c0] || atlas.SingularIndex[v] >= 0)
      {
        continue;
      }
      Point delta{ 1, 1 };
      int f = f0;
      for (int guard = 0; guard <= topology.VertexDegree(v); ++guard)
      {
        const int c = CornerOf(faces, f, v);
        atlas.Charts[f][c][0] += delta[0];
        atlas.Charts[f][c][1] += delta[1];
        shifted[3 * f + c] = 1;
        delta = Rotate(delta, atlas.Across[f][(c + 2) % 3].Rotation);
        f = Across(topology, f, (c + 2) % 3);
        if (f == f0)
        {
          break;
        }
      }
    }
  }
}

} // namespace

bool SymmetrizeConeAtlas(const MeshTopology& topology, const std::vector<int>& involution, const GridAtlas& atlas,
  GridAtlas& result, std::string& error)
{
  const FaceList& faces = topology.GetFaces();
  const int numFaces = topology.NumberOfFaces();
  std::vector<int> mirror;
  if (!MirrorFaces(topology, involution, mirror))
  {
    error = "the involution does not map faces to faces";
    return false;
  }
  for (size_t v = 0; v < atlas.SingularIndex.size(); ++v)
  {
    if ((atlas.SingularIndex[v] >= 0) != (atlas.SingularIndex[involution[v]] >= 0))
    {
      error = "the cone at vertex " + std::to_string(v) + " has no mirror cone";
      return false;
    }
  }
  std::vector<int> gauge;
  if (!SolveMirrorGauge(topology, atlas, mirror, involution, gauge, error))
  {
    return false;
  }
  // Sum charts for each global rotation K of the gauge; the one that puts every boundary edge on an integer line.
  const auto& charts = atlas.Charts;
  auto sumCharts = [&](int K) {
    std::vector<std::array<Point, 3>> sum(numFaces);
    for (int f = 0; f < numFaces; ++f)
    {
      const int g = mirror[f];
      for (int c = 0; c < 3; ++c)
      {
        const Point m = Rotate(Reflect(charts[g][CornerOf(faces, g, involution[faces.Vertex(f, c)])]), gauge[f] + K);
        sum[f][c] = { charts[f][c][0] + m[0], charts[f][c][1] + m[1] };
      }
    }
    return sum;
  };
  auto onIsoLine = [&](const std::vector<std::array<Point, 3>>& sum) {
    for (int f = 0; f < numFaces; ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (Across(topology, f, c) != mirror[f])
        {
          continue; // not a boundary edge of the surface
        }
        const Point& p = sum[f][c];
        const Point& q = sum[f][(c + 1) % 3];
        const bool horizontal = p[1] == q[1] && p[1] % IntegerGridMap::One == 0 && p[0] != q[0];
        const bool vertical = p[0] == q[0] && p[0] % IntegerGridMap::One == 0 && p[1] != q[1];
        if (!horizontal && !vertical)
        {
          return false;
        }
      }
    }
    return true;
  };
  // Of the rotations that do, the one with the fewest folded charts (the other adds a map turned by a half turn
  // against A, whose sum with A collapses).
  auto inverted = [](const std::vector<std::array<Point, 3>>& sum) {
    return static_cast<int>(std::count_if(sum.begin(), sum.end(), [](const auto& c) { return !PositiveChart(c); }));
  };
  int bestK = -1, fewest = numFaces + 1;
  for (int K = 0; K < 4; ++K)
  {
    const std::vector<std::array<Point, 3>> candidate = sumCharts(K);
    const int count = onIsoLine(candidate) ? inverted(candidate) : numFaces + 1;
    if (count < fewest)
    {
      fewest = count;
      bestK = K;
    }
  }
  if (bestK < 0)
  {
    error = "no rotation of the mirror gauge puts every boundary edge on an integer iso-line (a loop turned by "
            "45 degrees in the cross field)";
    return false;
  }
  const std::vector<std::array<Point, 3>> sum = sumCharts(bestK);
  // Transitions of the sum: A's rotation, the translation read off a shared vertex (and checked on the other).
  result = GridAtlas();
  result.SingularIndex = atlas.SingularIndex;
  result.NumberOfSingular = atlas.NumberOfSingular;
  result.Across.assign(numFaces, {});
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int g = Across(topology, f, c);
      const int r = atlas.Across[f][c].Rotation;
      Point t{ 0, 0 };
      for (int end = 0; end < 2; ++end)
      {
        const int v = faces.Vertex(f, (c + end) % 3);
        const Point p = Rotate(sum[f][(c + end) % 3], r);
        const Point& q = sum[g][CornerOf(faces, g, v)];
        const Point here{ q[0] - p[0], q[1] - p[1] };
        if (end == 1 && here != t)
        {
          error = "the symmetric charts disagree across an edge of face " + std::to_string(f);
          return false;
        }
        t = here;
      }
      result.Across[f][c] = { r, t };
    }
  }
  result.Charts = sum;
  ShiftOffIntegerLines(topology, result);
  return true;
}


bool CornerConeQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const BoundaryQuadOptions& options,
  BoundaryQuadMesh& result, std::string& error)
{
  const DoubleCover cover = BuildDoubleCover(mesh, topology);
  const MeshTopology doubled(cover.Mesh.NumberOfPoints(), cover.Mesh.Faces);
  // The divisor of the double: a cone of valence 2k at a boundary turn of about π − kπ/2 (k quads).
  const std::vector<double> turning = BoundaryTurningAngles(mesh, topology);
  std::vector<Cone> cones;
  int sum = 0;
  // Corners closer than a grid step along their loop (a staircase of small steps) cannot each be a quad corner.
  const double step = GridStep(mesh, options);
  double closest = std::numeric_limits<double>::infinity();
  for (const auto& loop : topology.BoundaryLoops())
  {
    const std::vector<double> arc = LoopArc(mesh, loop);
    double first = -1.0, last = -1.0;
    for (size_t k = 0; k < loop.size(); ++k)
    {
      if (CornerQuadsOfTurn(turning[loop[k]], options.SharpTolerance) != 2)
      {
        closest = last >= 0.0 ? std::min(closest, arc[k] - last) : closest;
        first = first >= 0.0 ? first : arc[k];
        last = arc[k];
      }
    }
    closest = first >= 0.0 && last > first ? std::min(closest, arc[loop.size()] - last + first) : closest;
  }
  if (closest < step)
  {
    error = "two sharp turns are closer than a grid step along their loop (" + std::to_string(closest) + " < " +
      std::to_string(step) + "): too fine for quad corners at this count";
    return false;
  }
  for (const auto& loop : topology.BoundaryLoops())
  {
    for (const int v : loop)
    {
      const int quads = CornerQuadsOfTurn(turning[v], options.SharpTolerance);
      if (quads != 2)
      {
        cones.push_back({ v, 2 * quads });
        sum += 4 - 2 * quads;
      }
    }
  }
  if (cones.empty() || sum != 4 * doubled.EulerCharacteristic())
  {
    error = "the sharp turns (" + std::to_string(cones.size()) + ") alone do not make a divisor of the double: "
      "Σ(4 − k) = " + std::to_string(sum) + ", not 4χ = " + std::to_string(4 * doubled.EulerCharacteristic());
    return false;
  }
  const int target = options.Counts[0] > 0 && options.Counts[1] > 0 ? options.Counts[0] * options.Counts[1]
                                                                    : options.TargetQuadCount;
  ConeGridMapOptions mapOptions;
  mapOptions.TargetQuadCount = 0.5 * target; // the symmetric part doubles every length: 4 × on the double's 2 sheets
  mapOptions.AreaBalance = options.AreaBalance;
  ConeGridMap map;
  GridAtlas atlas;
  QuadMesh quads;
  if (!ComputeConeGridMap(cover.Mesh, doubled, cones, mapOptions, map, error))
  {
    return false;
  }
  if (map.InvertedFaces > 0)
  {
    error = "the cone grid map of the double folds " + std::to_string(map.InvertedFaces) + " triangles";
    return false;
  }
  if (!SymmetrizeConeAtlas(doubled, cover.Involution, map.Atlas, atlas, error))
  {
    return false;
  }
  const int inverted = static_cast<int>(
    std::count_if(atlas.Charts.begin(), atlas.Charts.end(), [](const auto& c) { return !PositiveChart(c); }));
  if (inverted > 0)
  {
    error = "the symmetric part of the cone grid map folds " + std::to_string(inverted) + " triangles";
    return false;
  }
  if (!ExtractQuads(cover.Mesh, doubled, atlas, quads, error))
  {
    return false;
  }
  const QuadMeshCheck check = CheckQuadMesh(quads);
  if (!check.ClosedManifold)
  {
    error = "the quads of the double are not a closed manifold";
    return false;
  }
  FirstSheetQuads(mesh, topology, cover, quads, result);
  result.CornerCones = true;
  result.FormsGenus = doubled.Genus();
  result.SingularPoints.clear();
  result.SingularValences.clear();
  for (const Cone& cone : cones)
  {
    result.SingularPoints.push_back(mesh.Points[cone.Vertex]);
    result.SingularValences.push_back(cone.Valence / 2 + 1); // k quads at the corner: edge valence k + 1
  }
  result.Lattice.assign(result.Points.size(), { -1, -1 });
  return true;
}

} // namespace boundaryquads
} // namespace cm
