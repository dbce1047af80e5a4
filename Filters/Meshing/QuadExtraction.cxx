#include "QuadExtraction.h"

#include "Timing.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
#include <unordered_map>

namespace cm
{

namespace
{

using i64 = std::int64_t;
using i128 = __int128;
using Point = std::array<i64, 2>;
constexpr i64 One = IntegerGridMap::One;

// Unit steps of the four iso-line directions, counter-clockwise: +U, +V, −U, −V.
constexpr int StepU[4] = { 1, 0, -1, 0 };
constexpr int StepV[4] = { 0, 1, 0, -1 };

// Coordinates (a, b) rotated by −90°·d: motion in direction d is +a along the line b = const. Orientation
// preserving, so counter-clockwise charts stay counter-clockwise.
inline std::array<i64, 2> Rotate(const Point& p, int d)
{
  switch (d)
  {
    case 0:
      return { p[0], p[1] };
    case 1:
      return { p[1], -p[0] };
    case 2:
      return { -p[0], -p[1] };
    default:
      return { -p[1], p[0] };
  }
}

inline i128 Cross(i64 ax, i64 ay, i64 bx, i64 by)
{
  return static_cast<i128>(ax) * by - static_cast<i128>(ay) * bx;
}

inline i64 FloorDiv(i64 a, i64 b)
{
  i64 q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0)))
  {
    --q;
  }
  return q;
}

struct Key
{
  int Kind; // 0 face interior, 1 edge interior, 2 zero vertex
  int Id;
  i64 U, V; // integer grid coordinates in the element's chart
  bool operator==(const Key& o) const { return Kind == o.Kind && Id == o.Id && U == o.U && V == o.V; }
};

struct KeyHash
{
  size_t operator()(const Key& k) const
  {
    size_t h = static_cast<size_t>(k.Kind) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<size_t>(k.Id) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= static_cast<size_t>(k.U) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= static_cast<size_t>(k.V) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    return h;
  }
};

// Where a point lies: face, chart position in that face, and whether it is inside (Kind 0), on the edge of
// corner Index → Index+1 (Kind 1) or at corner Index (Kind 2).
struct Location
{
  int Face = -1;
  Point P{ 0, 0 };
  int Kind = 0;
  int Index = 0;
};

class Extractor
{
public:
  Extractor(const SurfaceMesh& mesh, const MeshTopology& topology, const GridAtlas& atlas)
    : Mesh(mesh)
    , Topology(topology)
    , Atlas(atlas)
    , Charts(atlas.Charts)
  {
  }

  int Corner(int f, int v) const
  {
    const FaceList& faces = this->Topology.GetFaces();
    for (int c = 0; c < 3; ++c)
    {
      if (faces.Vertex(f, c) == v)
      {
        return c;
      }
    }
    return -1;
  }

  // The face across the edge of corner c → c+1 of f, and the transition from f's chart to its chart.
  int Neighbor(int f, int c, GridTransition& transition) const
  {
    const int e = this->Topology.FaceEdge(f, c);
    const int g = this->Topology.LeftFace(e) == f ? this->Topology.RightFace(e) : this->Topology.LeftFace(e);
    if (g < 0)
    {
      return -1;
    }
    transition = this->Atlas.Across[f][c];
    return g;
  }

  // Walks from a point of face f (whose open ray in direction d enters f's interior) along the iso-line in
  // direction d to `target` (given in f's chart). Returns false when the walk fails. On success d is the
  // direction in the chart of out.Face.
  bool March(int f, Point target, int& d, Location& out) const
  {
    for (int step = 0; step < 1000000; ++step)
    {
      std::array<std::array<i64, 2>, 3> r;
      for (int c = 0; c < 3; ++c)
      {
        r[c] = Rotate(this->Charts[f][c], d);
      }
      const auto t = Rotate(target, d);
      const i64 b = t[1];
      int exitEdge = -1;
      for (int c = 0; c < 3; ++c)
      {
        const auto& A = r[c];
        const auto& B = r[(c + 1) % 3];
        if (B[1] > A[1] && A[1] < b && b < B[1])
        {
          exitEdge = c;
          break;
        }
      }
      int cmp;
      if (exitEdge >= 0)
      {
        const auto& A = r[exitEdge];
        const auto& B = r[(exitEdge + 1) % 3];
        const i128 value =
          static_cast<i128>(t[0] - A[0]) * (B[1] - A[1]) - static_cast<i128>(b - A[1]) * (B[0] - A[0]);
        cmp = value < 0 ? -1 : (value > 0 ? 1 : 0);
      }
      else
      {
        // The line leaves through a vertex (a singular vertex): the farthest vertex on the line.
        int corner = -1;
        for (int c = 0; c < 3; ++c)
        {
          if (r[c][1] == b && (corner < 0 || r[c][0] > r[corner][0]))
          {
            corner = c;
          }
        }
        if (corner < 0)
        {
          return false; // the line misses the face: the walk started outside it
        }
        cmp = t[0] < r[corner][0] ? -1 : (t[0] > r[corner][0] ? 1 : 0);
        if (cmp == 0)
        {
          out = { f, target, 2, corner };
          return true;
        }
        if (cmp > 0)
        {
          return false; // would pass through a singular vertex that is not the target
        }
        out = { f, target, 0, 0 };
        return true;
      }
      if (cmp < 0)
      {
        out = { f, target, 0, 0 };
        return true;
      }
      if (cmp == 0)
      {
        out = { f, target, 1, exitEdge };
        return true;
      }
      GridTransition transition;
      const int g = this->Neighbor(f, exitEdge, transition);
      if (g < 0)
      {
        return false;
      }
      target = ApplyTransition(transition, target);
      d = (d + transition.Rotation) & 3;
      f = g;
    }
    return false;
  }

  // The face from which a point on an edge (Location kind 1) continues in direction d (of loc.Face's chart),
  // the point and the direction in that face's chart.
  bool StartOnEdge(const Location& loc, int& d, int& face, Point& p) const
  {
    const auto A = Rotate(this->Charts[loc.Face][loc.Index], d);
    const auto B = Rotate(this->Charts[loc.Face][(loc.Index + 1) % 3], d);
    if (B[1] < A[1])
    {
      face = loc.Face;
      p = loc.P;
      return true;
    }
    if (B[1] == A[1])
    {
      return false;
    }
    GridTransition transition;
    face = this->Neighbor(loc.Face, loc.Index, transition);
    p = ApplyTransition(transition, loc.P);
    d = (d + transition.Rotation) & 3;
    return face >= 0;
  }

  // An edge point is keyed in the chart of the edge's left face (the face traversing it low → high).
  Key KeyOf(const Location& loc) const
  {
    if (loc.Kind == 0)
    {
      return { 0, loc.Face, loc.P[0] / One, loc.P[1] / One };
    }
    const FaceList& faces = this->Topology.GetFaces();
    if (loc.Kind == 1)
    {
      const int e = this->Topology.FaceEdge(loc.Face, loc.Index);
      Point p = loc.P;
      if (this->Topology.LeftFace(e) != loc.Face)
      {
        GridTransition transition;
        this->Neighbor(loc.Face, loc.Index, transition);
        p = ApplyTransition(transition, p);
      }
      return { 1, e, FloorDiv(p[0], One), FloorDiv(p[1], One) };
    }
    const int v = faces.Vertex(loc.Face, loc.Index);
    return { 2, this->Atlas.SingularIndex[v], 0, 0 };
  }

  // The rotation from the chart of face f to the chart of the home face of an edge point on the edge of corner c
  // of f (0 when f is the home face).
  int RotationToHome(int f, int c, int home) const
  {
    if (f == home)
    {
      return 0;
    }
    GridTransition transition;
    this->Neighbor(f, c, transition);
    return transition.Rotation & 3;
  }

  Eigen::Vector3d Barycentric(const Location& loc) const
  {
    const auto& c = this->Charts[loc.Face];
    if (loc.Kind == 2)
    {
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      b[loc.Index] = 1.0;
      return b;
    }
    const double x1 = static_cast<double>(c[1][0] - c[0][0]), y1 = static_cast<double>(c[1][1] - c[0][1]);
    const double x2 = static_cast<double>(c[2][0] - c[0][0]), y2 = static_cast<double>(c[2][1] - c[0][1]);
    const double px = static_cast<double>(loc.P[0] - c[0][0]), py = static_cast<double>(loc.P[1] - c[0][1]);
    const double det = x1 * y2 - y1 * x2;
    const double l1 = (px * y2 - py * x2) / det;
    const double l2 = (x1 * py - y1 * px) / det;
    Eigen::Vector3d b(1.0 - l1 - l2, l1, l2);
    for (int k = 0; k < 3; ++k)
    {
      b[k] = std::clamp(b[k], 0.0, 1.0);
    }
    return b / b.sum();
  }

  const SurfaceMesh& Mesh;
  const MeshTopology& Topology;
  const GridAtlas& Atlas;
  const std::vector<std::array<Point, 3>>& Charts;
};

struct Slot
{
  int Face;
  int Direction;
  Point P; // start point in Face's chart
};

// The grid points: the index of each by where it lies (Key), its home location, and the grid point of every zero.
struct GridPoints
{
  std::unordered_map<Key, int, KeyHash> Index;
  std::vector<Location> Home;
  std::vector<int> ZeroPoint;
};

// The half-edge graph of the iso-lines: the outgoing slots of grid point p, counter-clockwise, are
// Slots[SlotOffset[p]] … Slots[SlotOffset[p + 1] − 1] (one half-edge each); per half-edge its source and target
// grid points and its twin (the reverse slot at the target).
struct IsoLineGraph
{
  std::vector<int> SlotOffset;
  std::vector<Slot> Slots;
  std::vector<int> Source, Target, Twin;
};

// 1. Grid points, with a home location each: the integer points of every face chart, inside it, on one of its
// edges or at a corner (which must be a zero).
bool FindGridPoints(const Extractor& ex, const GridAtlas& atlas, GridPoints& points, std::string& error)
{
  const int numFaces = ex.Topology.NumberOfFaces();
  const FaceList& faces = ex.Topology.GetFaces();
  std::unordered_map<Key, int, KeyHash>& index = points.Index;
  std::vector<Location>& home = points.Home;
  std::vector<int>& zeroPoint = points.ZeroPoint;
  zeroPoint.assign(atlas.NumberOfSingular, -1);
  auto addPoint = [&](const Location& loc) {
    const Key key = ex.KeyOf(loc);
    auto [it, inserted] = index.emplace(key, static_cast<int>(home.size()));
    if (inserted)
    {
      home.push_back(loc);
      if (key.Kind == 2)
      {
        zeroPoint[key.Id] = it->second;
      }
    }
  };
  for (int f = 0; f < numFaces; ++f)
  {
    const auto& c = ex.Charts[f];
    const i64 umin = std::min({ c[0][0], c[1][0], c[2][0] }), umax = std::max({ c[0][0], c[1][0], c[2][0] });
    const i64 vmin = std::min({ c[0][1], c[1][1], c[2][1] }), vmax = std::max({ c[0][1], c[1][1], c[2][1] });
    for (i64 k = FloorDiv(umin + One - 1, One); k * One <= umax; ++k)
    {
      for (i64 l = FloorDiv(vmin + One - 1, One); l * One <= vmax; ++l)
      {
        const Point q{ k * One, l * One };
        int zeroCount = 0, zeroEdge = -1, negative = 0;
        int zeroEdges[3];
        for (int i = 0; i < 3; ++i)
        {
          const auto& A = c[i];
          const auto& B = c[(i + 1) % 3];
          const i128 o = Cross(B[0] - A[0], B[1] - A[1], q[0] - A[0], q[1] - A[1]);
          if (o < 0)
          {
            ++negative;
          }
          else if (o == 0)
          {
            zeroEdges[zeroCount++] = i;
            zeroEdge = i;
          }
        }
        if (negative > 0)
        {
          continue;
        }
        if (zeroCount == 0)
        {
          addPoint({ f, q, 0, 0 });
        }
        else if (zeroCount == 1)
        {
          addPoint({ f, q, 1, zeroEdge });
        }
        else
        {
          // At a corner: the corner shared by the two edges i and i+1 is i+1.
          const int i = zeroEdges[0], j = zeroEdges[1];
          const int corner = (i + 1) % 3 == j ? j : i;
          if (atlas.SingularIndex[faces.Vertex(f, corner)] < 0)
          {
            error = "grid point at vertex " + std::to_string(faces.Vertex(f, corner)) +
              ", which is not a singular vertex";
            return false;
          }
          addPoint({ f, q, 2, corner });
        }
      }
    }
  }
  for (int v = 0; v < static_cast<int>(atlas.SingularIndex.size()); ++v)
  {
    if (atlas.SingularIndex[v] >= 0 && zeroPoint[atlas.SingularIndex[v]] < 0)
    {
      error = "the singular vertex " + std::to_string(v) + " is not a grid point";
      return false;
    }
  }
  return true;
}

// 2. Outgoing slots per grid point, counter-clockwise: the four directions at a point inside a face or on an edge,
// the 4(m + 1) directions around a zero (face by face). Sets result.PointZero.
bool CollectSlots(const Extractor& ex, const GridAtlas& atlas, const GridPoints& points, IsoLineGraph& graph,
  QuadMesh& result, std::string& error)
{
  const int numFaces = ex.Topology.NumberOfFaces();
  const FaceList& faces = ex.Topology.GetFaces();
  const int numPoints = static_cast<int>(points.Home.size());
  std::vector<int> vertexFace(ex.Mesh.NumberOfPoints(), -1);
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (vertexFace[faces.Vertex(f, c)] < 0)
      {
        vertexFace[faces.Vertex(f, c)] = f;
      }
    }
  }
  std::vector<int>& slotOffset = graph.SlotOffset;
  std::vector<Slot>& slots = graph.Slots;
  slotOffset.assign(numPoints + 1, 0);
  result.PointZero.assign(numPoints, -1);
  for (int p = 0; p < numPoints; ++p)
  {
    slotOffset[p] = static_cast<int>(slots.size());
    const Location& loc = points.Home[p];
    if (loc.Kind == 2)
    {
      const int z = faces.Vertex(loc.Face, loc.Index);
      result.PointZero[p] = atlas.SingularIndex[z];
      const int f0 = vertexFace[z];
      int f = f0;
      for (int guard = 0; guard < 100000; ++guard)
      {
        const int c = ex.Corner(f, z);
        const auto& P0 = ex.Charts[f][c];
        const auto& P1 = ex.Charts[f][(c + 1) % 3];
        const auto& P2 = ex.Charts[f][(c + 2) % 3];
        bool inside[4];
        for (int d = 0; d < 4; ++d)
        {
          inside[d] = Cross(P1[0] - P0[0], P1[1] - P0[1], StepU[d], StepV[d]) > 0 &&
            Cross(StepU[d], StepV[d], P2[0] - P0[0], P2[1] - P0[1]) > 0;
        }
        for (int d = 0; d < 4; ++d)
        {
          if (inside[d] && !inside[(d + 3) % 4])
          {
            for (int k = d; inside[k % 4] && k < d + 4; ++k)
            {
              slots.push_back({ f, k % 4, P0 });
            }
          }
        }
        // Next face counter-clockwise around z: across the edge of corner c+2 → c (ending at z).
        GridTransition transition;
        f = ex.Neighbor(f, (c + 2) % 3, transition);
        if (f < 0)
        {
          error = "the singular vertex " + std::to_string(z) + " is on the boundary";
          return false;
        }
        if (f == f0)
        {
          break;
        }
      }
    }
    else
    {
      for (int d = 0; d < 4; ++d)
      {
        Slot s{ loc.Face, d, loc.P };
        if (loc.Kind == 1)
        {
          if (!ex.StartOnEdge(loc, s.Direction, s.Face, s.P))
          {
            error = "an iso-line runs along a mesh edge";
            return false;
          }
        }
        slots.push_back(s);
      }
    }
  }
  slotOffset[numPoints] = static_cast<int>(slots.size());
  return true;
}

// 3. Trace every half-edge to the next grid point; its twin is the reverse slot there. Counts the failed traces
// and the half-edges that do not match their reverse trace (result.FailedTraces, InconsistentHalfEdges).
bool TraceHalfEdges(const Extractor& ex, const GridPoints& points, IsoLineGraph& graph, QuadMesh& result,
  std::string& error)
{
  const int numPoints = static_cast<int>(points.Home.size());
  const std::vector<int>& slotOffset = graph.SlotOffset;
  const std::vector<Slot>& slots = graph.Slots;
  const int numHalfEdges = static_cast<int>(slots.size());
  std::vector<int>& target = graph.Target;
  std::vector<int>& twin = graph.Twin;
  target.assign(numHalfEdges, -1);
  twin.assign(numHalfEdges, -1);
  for (int p = 0; p < numPoints; ++p)
  {
    for (int h = slotOffset[p]; h < slotOffset[p + 1]; ++h)
    {
      const Slot& s = slots[h];
      const Point goal{ s.P[0] + StepU[s.Direction] * One, s.P[1] + StepV[s.Direction] * One };
      Location end;
      int direction = s.Direction;
      if (!ex.March(s.Face, goal, direction, end))
      {
        ++result.FailedTraces;
        continue;
      }
      const auto it = points.Index.find(ex.KeyOf(end));
      if (it == points.Index.end())
      {
        ++result.FailedTraces;
        continue;
      }
      const int q = it->second;
      const int back = (direction + 2) % 4;
      int reverse = -1;
      if (points.Home[q].Kind == 2)
      {
        for (int r = slotOffset[q]; r < slotOffset[q + 1]; ++r)
        {
          if (slots[r].Face == end.Face && slots[r].Direction == back)
          {
            reverse = r;
          }
        }
      }
      else
      {
        // The slots of a regular point are in the directions of its home face's chart.
        const Location& home = points.Home[q];
        const int rotation = home.Kind == 1 ? ex.RotationToHome(end.Face, end.Index, home.Face) : 0;
        reverse = slotOffset[q] + (back + rotation) % 4;
      }
      target[h] = q;
      twin[h] = reverse;
    }
  }
  for (int h = 0; h < numHalfEdges; ++h)
  {
    if (twin[h] < 0 || twin[twin[h]] != h)
    {
      ++result.InconsistentHalfEdges;
    }
  }
  if (result.FailedTraces > 0 || result.InconsistentHalfEdges > 0)
  {
    error = std::to_string(result.FailedTraces) + " iso-line traces failed and " +
      std::to_string(result.InconsistentHalfEdges) + " half-edges do not match their reverse trace";
    return false;
  }
  return true;
}

// 4. Faces: turn left at every grid point (the slot before the reverse one, counter-clockwise). Every cycle of
// four half-edges is a quad (with the input triangle holding its centre); longer or shorter cycles are counted in
// result.NonQuadFaces. Sets the source point of every half-edge.
void ReadQuadFaces(const Extractor& ex, IsoLineGraph& graph, QuadMesh& result)
{
  const std::vector<int>& slotOffset = graph.SlotOffset;
  const std::vector<Slot>& slots = graph.Slots;
  const std::vector<int>& twin = graph.Twin;
  const int numPoints = static_cast<int>(slotOffset.size()) - 1;
  const int numHalfEdges = static_cast<int>(slots.size());
  std::vector<int>& source = graph.Source;
  source.resize(numHalfEdges);
  for (int p = 0; p < numPoints; ++p)
  {
    for (int h = slotOffset[p]; h < slotOffset[p + 1]; ++h)
    {
      source[h] = p;
    }
  }
  auto next = [&](int h) {
    const int r = twin[h];
    const int q = source[r];
    const int valence = slotOffset[q + 1] - slotOffset[q];
    return slotOffset[q] + (r - slotOffset[q] + valence - 1) % valence;
  };
  std::vector<char> used(numHalfEdges, 0);
  for (int h0 = 0; h0 < numHalfEdges; ++h0)
  {
    if (used[h0])
    {
      continue;
    }
    std::vector<int> cycle;
    int h = h0;
    while (!used[h] && cycle.size() < 64)
    {
      used[h] = 1;
      cycle.push_back(h);
      h = next(h);
    }
    if (cycle.size() != 4 || h != h0)
    {
      ++result.NonQuadFaces;
      continue;
    }
    result.Quads.push_back({ source[cycle[0]], source[cycle[1]], source[cycle[2]], source[cycle[3]] });
    // Centre of the unit square: half a step along the first edge, then half a step to its left.
    const Slot& s = slots[cycle[0]];
    Location mid, centre;
    int face = -1;
    Point p;
    int direction = s.Direction;
    bool ok = ex.March(s.Face, { s.P[0] + StepU[direction] * One / 2, s.P[1] + StepV[direction] * One / 2 },
      direction, mid);
    int left = (direction + 1) % 4;
    if (ok)
    {
      face = mid.Face;
      p = mid.P;
      if (mid.Kind == 1)
      {
        ok = ex.StartOnEdge(mid, left, face, p);
      }
    }
    ok = ok && ex.March(face, { p[0] + StepU[left] * One / 2, p[1] + StepV[left] * One / 2 }, left, centre);
    result.QuadFace.push_back(ok ? centre.Face : s.Face);
  }
}

// 5. Points (position, triangle and barycentric coordinates, valence), edges and colours.
void WritePointsAndEdges(const Extractor& ex, const GridPoints& points, const IsoLineGraph& graph, QuadMesh& result)
{
  const FaceList& faces = ex.Topology.GetFaces();
  const int numPoints = static_cast<int>(points.Home.size());
  const int numHalfEdges = static_cast<int>(graph.Slots.size());
  result.Points.resize(numPoints);
  result.PointFace.resize(numPoints);
  result.PointBarycentric.resize(numPoints);
  result.Valence.resize(numPoints);
  for (int p = 0; p < numPoints; ++p)
  {
    const Location& loc = points.Home[p];
    const Eigen::Vector3d b = ex.Barycentric(loc);
    result.PointFace[p] = loc.Face;
    result.PointBarycentric[p] = b;
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c)
    {
      x += b[c] * ex.Mesh.Points[faces.Vertex(loc.Face, c)];
    }
    result.Points[p] = x;
    result.Valence[p] = graph.SlotOffset[p + 1] - graph.SlotOffset[p];
  }
  for (int h = 0; h < numHalfEdges; ++h)
  {
    if (h < graph.Twin[h])
    {
      const int a = graph.Source[h], b = graph.Target[h];
      result.Edges.push_back({ std::min(a, b), std::max(a, b) });
      result.EdgeColor.push_back(graph.Slots[h].Direction % 2);
    }
  }
}

} // namespace

std::array<std::int64_t, 2> ApplyTransition(const GridTransition& T, const std::array<std::int64_t, 2>& p)
{
  std::array<std::int64_t, 2> q = p;
  for (int k = 0; k < (T.Rotation & 3); ++k)
  {
    q = { -q[1], q[0] };
  }
  return { q[0] + T.Translation[0], q[1] + T.Translation[1] };
}

GridAtlas AtlasOfGridMap(const MeshTopology& topology, const IntegerGridMap& map)
{
  GridAtlas atlas;
  const int numFaces = topology.NumberOfFaces();
  const FaceList& faces = topology.GetFaces();
  atlas.Charts.resize(numFaces);
  atlas.Across.resize(numFaces);
  // Shift[f][c]: chart of corner c minus its vertex value (the accumulated edge jumps).
  std::vector<std::array<Point, 3>> shift(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    const auto chart = FaceChart(topology, map, f);
    for (int c = 0; c < 3; ++c)
    {
      atlas.Charts[f][c] = chart[c];
      const auto& x = map.Coordinates[faces.Vertex(f, c)];
      shift[f][c] = { chart[c][0] - x[0], chart[c][1] - x[1] };
    }
  }
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      const int g = topology.LeftFace(e) == f ? topology.RightFace(e) : topology.LeftFace(e);
      if (g < 0)
      {
        continue;
      }
      const int v = faces.Vertex(f, c);
      int cg = 0;
      while (faces.Vertex(g, cg) != v)
      {
        ++cg;
      }
      atlas.Across[f][c].Translation = { shift[g][cg][0] - shift[f][c][0], shift[g][cg][1] - shift[f][c][1] };
    }
  }
  atlas.SingularIndex = map.ZeroIndex;
  atlas.NumberOfSingular = static_cast<int>(map.Zeros.size());
  return atlas;
}

bool ExtractQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const IntegerGridMap& map,
  QuadMesh& result, std::string& error)
{
  result = QuadMesh();
  if (map.InvertedFaces > 0)
  {
    error = "the integer grid map folds " + std::to_string(map.InvertedFaces) +
      " triangles (their charts are not positively oriented; " + std::to_string(map.RawInvertedFaces) +
      " already in the uncorrected forms; farthest " + std::to_string(map.InvertedZeroDistance) +
      " grid steps from a zero)" + (map.UntangleStopped ? "; the untangling stopped at its work bound" : "") +
      ": no valid quad mesh";
    return false;
  }
  return ExtractQuads(mesh, topology, AtlasOfGridMap(topology, map), result, error);
}

bool ExtractQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const GridAtlas& atlas,
  QuadMesh& result, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  result = QuadMesh();
  const Extractor ex(mesh, topology, atlas);
  GridPoints points;
  if (!FindGridPoints(ex, atlas, points, error))
  {
    return false;
  }
  IsoLineGraph graph;
  if (!CollectSlots(ex, atlas, points, graph, result, error) || !TraceHalfEdges(ex, points, graph, result, error))
  {
    return false;
  }
  ReadQuadFaces(ex, graph, result);
  WritePointsAndEdges(ex, points, graph, result);
  result.ExtractionMs = MillisecondsSince(start);
  if (result.NonQuadFaces > 0)
  {
    error = std::to_string(result.NonQuadFaces) + " faces of the iso-line graph are not quads";
    return false;
  }
  return true;
}

QuadMeshCheck CheckQuadMesh(const QuadMesh& quads)
{
  QuadMeshCheck check;
  const int numPoints = static_cast<int>(quads.Points.size());
  // Directed edges → count; undirected edge use.
  std::map<std::pair<int, int>, int> directed;
  std::map<std::pair<int, int>, int> colorOf;
  for (size_t e = 0; e < quads.Edges.size(); ++e)
  {
    colorOf[{ quads.Edges[e][0], quads.Edges[e][1] }] = quads.EdgeColor[e];
  }
  bool colorable = !quads.Quads.empty();
  for (const auto& q : quads.Quads)
  {
    bool degenerate = false;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        degenerate = degenerate || q[i] == q[j];
      }
    }
    if (degenerate)
    {
      ++check.DegenerateQuads;
    }
    int colors[4];
    for (int i = 0; i < 4; ++i)
    {
      const int a = q[i], b = q[(i + 1) % 4];
      ++directed[{ a, b }];
      const auto it = colorOf.find({ std::min(a, b), std::max(a, b) });
      colors[i] = it == colorOf.end() ? -1 : it->second;
    }
    if (!(colors[0] >= 0 && colors[0] == colors[2] && colors[1] == colors[3] && colors[0] != colors[1]))
    {
      colorable = false;
    }
  }
  std::map<std::pair<int, int>, int> undirected;
  for (const auto& [edge, count] : directed)
  {
    undirected[{ std::min(edge.first, edge.second), std::max(edge.first, edge.second) }] += count;
    if (count > 1)
    {
      ++check.NonManifoldEdges;
    }
  }
  for (const auto& [edge, count] : undirected)
  {
    const bool both = directed.count(edge) && directed.count({ edge.second, edge.first });
    if (count == 1)
    {
      ++check.BoundaryEdges;
    }
    else if (count > 2 || !both)
    {
      ++check.NonManifoldEdges;
    }
  }
  // Vertex links: the quads around a vertex, chained through their edges at the vertex, form one cycle.
  std::vector<std::vector<std::pair<int, int>>> fan(numPoints); // (incoming neighbour, outgoing neighbour)
  std::vector<int> valence(numPoints, 0);
  for (const auto& q : quads.Quads)
  {
    for (int i = 0; i < 4; ++i)
    {
      fan[q[i]].push_back({ q[(i + 3) % 4], q[(i + 1) % 4] });
    }
  }
  std::vector<char> usedPoint(numPoints, 0);
  for (int v = 0; v < numPoints; ++v)
  {
    valence[v] = static_cast<int>(fan[v].size());
    if (fan[v].empty())
    {
      continue;
    }
    usedPoint[v] = 1;
    // Quad with corner (prev, next) is followed (counter-clockwise around v) by the quad whose next == prev.
    std::map<int, int> byNext;
    for (size_t i = 0; i < fan[v].size(); ++i)
    {
      byNext[fan[v][i].second] = static_cast<int>(i);
    }
    size_t steps = 0;
    int i = 0;
    bool ok = byNext.size() == fan[v].size();
    do
    {
      const auto it = byNext.find(fan[v][i].first);
      if (it == byNext.end())
      {
        ok = false;
        break;
      }
      i = it->second;
      ++steps;
    } while (i != 0 && steps <= fan[v].size());
    if (!ok || steps != fan[v].size())
    {
      ++check.BadVertexLinks;
    }
  }
  int numUsed = 0, sum = 0;
  for (int v = 0; v < numPoints; ++v)
  {
    if (usedPoint[v])
    {
      ++numUsed;
      sum += 4 - valence[v];
    }
  }
  check.EulerCharacteristic =
    numUsed - static_cast<int>(undirected.size()) + static_cast<int>(quads.Quads.size());
  check.GaussBonnetResidual = sum - 4 * check.EulerCharacteristic;
  check.ClosedManifold = !quads.Quads.empty() && check.BoundaryEdges == 0 && check.NonManifoldEdges == 0 &&
    check.BadVertexLinks == 0 && check.DegenerateQuads == 0 && numUsed == numPoints;
  check.Colorable = colorable;
  return check;
}

} // namespace cm
