#include "HexSweep.h"

#include "EdgeKey.h"
#include "LinkingNumbers.h"

#include <algorithm>
#include <string>
#include <unordered_map>

namespace cm
{

namespace
{

// Quad adjacency of a closed quad surface: per undirected edge its (up to two) quads.
struct QuadAdjacency
{
  explicit QuadAdjacency(const SurfaceMesh& quads)
  {
    for (int f = 0; f < quads.NumberOfFaces(); ++f)
    {
      for (int c = 0; c < 4; ++c)
      {
        auto& entry = this->EdgeQuads[EdgeKey(quads.Faces.Vertex(f, c), quads.Faces.Vertex(f, (c + 1) % 4))];
        entry.push_back(f);
      }
    }
  }
  const std::vector<int>* Quads(int a, int b) const
  {
    const auto it = this->EdgeQuads.find(EdgeKey(a, b));
    return it == this->EdgeQuads.end() ? nullptr : &it->second;
  }
  std::unordered_map<std::uint64_t, std::vector<int>> EdgeQuads;
};

// The corner of quad f at vertex v, or −1.
int CornerOf(const SurfaceMesh& quads, int f, int v)
{
  for (int c = 0; c < 4; ++c)
  {
    if (quads.Faces.Vertex(f, c) == v)
    {
      return c;
    }
  }
  return -1;
}

// In a valence-4 quad mesh, the edge leaving v straight on from u → v: the neighbour of v that shares no quad
// with the edge u–v. −1 if there is none.
int StraightOn(const SurfaceMesh& quads, const QuadAdjacency& adjacency, int u, int v)
{
  const std::vector<int>* around = adjacency.Quads(u, v);
  if (!around || around->size() != 2)
  {
    return -1;
  }
  // The two quads at u–v give v's side neighbours; v's quads not containing u give the rest.
  std::vector<int> sides;
  for (int f : *around)
  {
    const int c = CornerOf(quads, f, v);
    const int next = quads.Faces.Vertex(f, (c + 1) % 4), prev = quads.Faces.Vertex(f, (c + 3) % 4);
    sides.push_back(next == u ? prev : next);
  }
  // The straight neighbour w: the quad at v–sides[0] other than around[0] contains w.
  const std::vector<int>* beyond = adjacency.Quads(v, sides[0]);
  if (!beyond || beyond->size() != 2)
  {
    return -1;
  }
  const int f = (*beyond)[0] == (*around)[0] || (*beyond)[0] == (*around)[1] ? (*beyond)[1] : (*beyond)[0];
  const int c = CornerOf(quads, f, v);
  const int next = quads.Faces.Vertex(f, (c + 1) % 4), prev = quads.Faces.Vertex(f, (c + 3) % 4);
  const int w = next == sides[0] ? prev : next;
  return (w == u || w == sides[0] || w == sides[1]) ? -1 : w;
}

// The straight loop through the edge a → b: vertices until it closes (or −1 entries on failure).
std::vector<int> StraightLoop(const SurfaceMesh& quads, const QuadAdjacency& adjacency, int a, int b)
{
  std::vector<int> loop{ a };
  int u = a, v = b;
  const int limit = quads.NumberOfPoints();
  while (v != a)
  {
    if (static_cast<int>(loop.size()) > limit || v < 0)
    {
      return {};
    }
    loop.push_back(v);
    const int w = StraightOn(quads, adjacency, u, v);
    u = v;
    v = w;
  }
  // A straight loop closes properly only if it comes back along its first edge's direction.
  if (StraightOn(quads, adjacency, u, a) != loop[1])
  {
    return {};
  }
  return loop;
}

Polygon OnSurface(const SurfaceMesh& mesh, const std::vector<int>& walk)
{
  Polygon polygon;
  for (int v : walk)
  {
    polygon.push_back(mesh.Points[v]);
  }
  return polygon;
}

// A torus grid has χ = 0 and valence 4 everywhere.
bool CheckTorusGrid(const SurfaceMesh& quads, const QuadAdjacency& adjacency, std::string& error)
{
  const int n = quads.NumberOfPoints(), numQuads = quads.NumberOfFaces();
  std::vector<int> valence(n, 0);
  for (const auto& [key, around] : adjacency.EdgeQuads)
  {
    ++valence[static_cast<int>(key >> 32)];
    ++valence[static_cast<int>(key & 0xffffffffu)];
  }
  const int numEdges = static_cast<int>(adjacency.EdgeQuads.size());
  const int euler = n - numEdges + numQuads;
  if (euler != 0)
  {
    error = "the quad surface has genus " + std::to_string((2 - euler) / 2) +
      "; sweeping needs a solid torus (genus 1)";
    return false;
  }
  for (int v = 0; v < n; ++v)
  {
    if (valence[v] != 4)
    {
      error = "vertex " + std::to_string(v) + " has valence " + std::to_string(valence[v]) +
        "; a sweepable torus grid has valence 4 everywhere";
      return false;
    }
  }

  return true;
}

// The meridian loop through quad 0's corner 0: of the two straight loops there (along its edges 0→1 and 0→3), the
// one that bounds in the solid, decided by linking numbers of pushed-off loops. Empty with `error` otherwise.
std::vector<int> FindMeridianLoop(
  const SurfaceMesh& quads, const QuadAdjacency& adjacency, double pushOffFraction, std::string& error)
{
  const int v0 = quads.Faces.Vertex(0, 0);
  const std::vector<int> first = StraightLoop(quads, adjacency, v0, quads.Faces.Vertex(0, 1));
  const std::vector<int> second = StraightLoop(quads, adjacency, v0, quads.Faces.Vertex(0, 3));
  if (first.empty() || second.empty())
  {
    error = "the quad edges do not form straight loops (not a torus grid)";
    return {};
  }
  // Meridian: bounds in the solid, so it does not link the other loop pushed outward, while the other one goes
  // around the solid (possibly several times, when the rows twist) and links the meridian's outward push-off.
  int lkFirstSecond = 0, lkSecondFirst = 0;
  try
  {
    SurfacePushOff pushOff(quads, pushOffFraction);
    lkFirstSecond = LinkingNumber(OnSurface(quads, first), pushOff.Push(second, +1));
    lkSecondFirst = LinkingNumber(OnSurface(quads, second), pushOff.Push(first, +1));
  }
  catch (const std::exception& e)
  {
    error = std::string("could not decide which loops are meridians: ") + e.what();
    return {};
  }
  const std::vector<int>* meridian = nullptr;
  if (lkFirstSecond == 0 && lkSecondFirst != 0)
  {
    meridian = &first;
  }
  else if (lkSecondFirst == 0 && lkFirstSecond != 0)
  {
    meridian = &second;
  }
  else
  {
    error = "neither family of quad-edge loops is made of meridians (linking numbers " +
      std::to_string(lkFirstSecond) + ", " + std::to_string(lkSecondFirst) +
      "): make the quads from a Strebel differential with the Meridians class";
    return {};
  }
  return *meridian;
}

// The rows of the grid: row 0 the meridian loop, row 1 across the quads on one side, then straight on until the
// rows come back to row 0 (the last entry of `rows` is row 0 again, possibly rotated by the twist).
bool TraceRows(const SurfaceMesh& quads, const QuadAdjacency& adjacency, const std::vector<int>& meridian,
  std::vector<std::vector<int>>& rows, std::string& error)
{
  const int n = quads.NumberOfPoints();
  const int m = static_cast<int>(meridian.size());
  rows = { meridian };
  std::vector<int> rowOf(n, -1);
  for (int v : meridian)
  {
    if (rowOf[v] >= 0)
    {
      error = "the meridian loop through vertex " + std::to_string(v) + " is not simple";
      return false;
    }
    rowOf[v] = 0;
  }
  const std::vector<int> row0 = rows[0];
  const std::vector<int>* start = adjacency.Quads(row0[0], row0[1]);
  if (!start || start->size() != 2)
  {
    error = "the quad surface is not closed";
    return false;
  }
  {
    const int f = (*start)[0];
    const int c = CornerOf(quads, f, row0[0]);
    const int next = quads.Faces.Vertex(f, (c + 1) % 4), prev = quads.Faces.Vertex(f, (c + 3) % 4);
    std::vector<int> row1(m, -1);
    row1[0] = next == row0[1] ? prev : next;
    for (int p = 0; p + 1 < m; ++p)
    {
      // The quad on the same side of edge p → p + 1: the one containing row1[p].
      const std::vector<int>* around = adjacency.Quads(row0[p], row0[p + 1]);
      int fourth = -1;
      for (int g : *around)
      {
        if (CornerOf(quads, g, row1[p]) >= 0)
        {
          for (int c2 = 0; c2 < 4; ++c2)
          {
            const int w = quads.Faces.Vertex(g, c2);
            if (w != row0[p] && w != row0[p + 1] && w != row1[p])
            {
              fourth = w;
            }
          }
        }
      }
      if (fourth < 0)
      {
        error = "the quads along the meridian loop through vertex " + std::to_string(row0[0]) +
          " do not form a row (not a torus grid)";
        return false;
      }
      row1[p + 1] = fourth;
    }
    rows.push_back(row1);
  }
  while (true)
  {
    const std::vector<int>& current = rows.back();
    if (rowOf[current[0]] == 0)
    {
      break;
    }
    const int j = static_cast<int>(rows.size()) - 1;
    for (int v : current)
    {
      if (rowOf[v] >= 0)
      {
        error = "vertex " + std::to_string(v) + " lies on two rows (not a torus grid)";
        return false;
      }
      rowOf[v] = j;
    }
    const std::vector<int>& previous = rows[j - 1];
    std::vector<int> next(m);
    for (int p = 0; p < m; ++p)
    {
      next[p] = StraightOn(quads, adjacency, previous[p], current[p]);
      if (next[p] < 0)
      {
        error = "no straight transverse edge at vertex " + std::to_string(current[p]);
        return false;
      }
    }
    rows.push_back(next);
    if (static_cast<int>(rows.size()) > n / m + 1)
    {
      error = "the transverse loops do not close (not a torus grid)";
      return false;
    }
  }
  return true;
}

} // namespace

bool ReadSweepStructure(
  const SurfaceMesh& quads, double pushOffFraction, SweepStructure& structure, std::string& error)
{
  structure = SweepStructure();
  const int n = quads.NumberOfPoints(), numQuads = quads.NumberOfFaces();
  for (int f = 0; f < numQuads; ++f)
  {
    if (quads.Faces.Degree(f) != 4)
    {
      error = "cell " + std::to_string(f) + " is not a quad";
      return false;
    }
  }
  const QuadAdjacency adjacency(quads);
  if (!CheckTorusGrid(quads, adjacency, error))
  {
    return false;
  }
  const std::vector<int> meridian = FindMeridianLoop(quads, adjacency, pushOffFraction, error);
  if (meridian.empty())
  {
    return false;
  }
  const int m = static_cast<int>(meridian.size());
  structure.LeafEdges = m;
  if (m % 4 != 0)
  {
    error = "the meridian loops have " + std::to_string(m) +
      " edges, not a multiple of 4: make the quads with the sweepable option (vtkQuadFromFoliation::Sweepable)";
    return false;
  }

  std::vector<std::vector<int>> rows;
  if (!TraceRows(quads, adjacency, meridian, rows, error))
  {
    return false;
  }
  const std::vector<int>& row0 = rows[0];
  const int numRows = static_cast<int>(rows.size()) - 1;
  const std::vector<int>& back = rows.back();
  const int twist = static_cast<int>(std::find(row0.begin(), row0.end(), back[0]) - row0.begin());
  for (int p = 0; p < m; ++p)
  {
    if (back[p] != row0[(p + twist) % m])
    {
      error = "the rows do not close up with a constant twist (not a torus grid)";
      return false;
    }
  }
  if (numRows * m != n)
  {
    error = "the rows cover " + std::to_string(numRows * m) + " of " + std::to_string(n) + " vertices";
    return false;
  }
  const int k = m / 4;
  if (twist % k != 0)
  {
    error = "the quad rows twist by " + std::to_string(twist) + " edges once around the longitude, not a multiple " +
      "of a quarter of the meridian (" + std::to_string(k) + " edges): make the quads with the sweepable option";
    return false;
  }
  structure.Rows = numRows;
  structure.Twist = twist;
  structure.GridVertex.resize(static_cast<size_t>(numRows) * m);
  for (int j = 0; j < numRows; ++j)
  {
    std::copy(rows[j].begin(), rows[j].end(), structure.GridVertex.begin() + static_cast<size_t>(j) * m);
  }
  return true;
}

} // namespace cm
