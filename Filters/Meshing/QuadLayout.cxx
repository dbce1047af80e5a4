// The motorcycle graph and patch layout of a quad mesh (QuadLayout.h). Pure C++.
#include "QuadLayout.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <unordered_map>

namespace cm
{

namespace
{

std::uint64_t EdgeKey(int a, int b)
{
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}

/// The quad mesh's edges and, per vertex, its neighbours and the pairs of neighbours that one quad joins at it.
struct QuadGraph
{
  QuadGraph(int points, const std::vector<std::array<int, 4>>& quads)
    : Neighbours(points)
    , Wedges(points)
    , OnBoundary(points, 0)
  {
    for (const auto& q : quads)
    {
      for (int c = 0; c < 4; ++c)
      {
        const int v = q[c], next = q[(c + 1) % 4], previous = q[(c + 3) % 4];
        this->Wedges[v].push_back({ previous, next });
        const auto [it, inserted] = this->Edge.emplace(EdgeKey(v, next), static_cast<int>(this->Quads.size()));
        if (inserted)
        {
          this->Quads.push_back(0);
          this->Neighbours[v].push_back(next);
          this->Neighbours[next].push_back(v);
        }
        ++this->Quads[it->second];
      }
    }
    for (const auto& [key, e] : this->Edge)
    {
      if (this->Quads[e] == 1)
      {
        this->OnBoundary[static_cast<int>(key >> 32)] = 1;
        this->OnBoundary[static_cast<int>(key & 0xffffffffu)] = 1;
      }
    }
  }

  int EdgeIndex(int a, int b) const
  {
    const auto it = this->Edge.find(EdgeKey(a, b));
    return it == this->Edge.end() ? -1 : it->second;
  }

  bool Irregular(int v) const
  {
    const size_t k = this->Neighbours[v].size();
    return !this->Neighbours[v].empty() && (this->OnBoundary[v] ? k != 3 : k != 4);
  }

  /// At a regular interior vertex v entered from u: the neighbour across from u (no quad joins it to u at v).
  int Straight(int v, int u) const
  {
    for (int w : this->Neighbours[v])
    {
      bool adjacent = w == u;
      for (const auto& [previous, next] : this->Wedges[v])
      {
        adjacent = adjacent || (previous == u && next == w) || (previous == w && next == u);
      }
      if (!adjacent)
      {
        return w;
      }
    }
    return -1;
  }

  std::vector<std::vector<int>> Neighbours;
  std::vector<std::vector<std::array<int, 2>>> Wedges;
  std::vector<char> OnBoundary;
  std::unordered_map<std::uint64_t, int> Edge;
  std::vector<int> Quads; // per edge: the quads at it
};

int Find(std::vector<int>& parent, int x)
{
  while (parent[x] != x)
  {
    x = parent[x] = parent[parent[x]];
  }
  return x;
}

/// Patches: the quads joined across every interior edge no trace runs along. Each patch is measured cut open along
/// the traces: F its quads, E its edges with a traced edge that it borders on both sides counted twice, V its fans
/// (maximal runs of its quads around a point not separated by a trace: a patch can touch one irregular point
/// several times). A fan of one quad is a corner, of three or more a concave point, a closed fan an inner point.
void CutPatches(const QuadGraph& graph, const std::vector<std::array<int, 4>>& quads, const std::vector<char>& traced,
  QuadLayout& layout)
{
  const int nq = static_cast<int>(quads.size());
  std::vector<int> parent(nq);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> firstQuad(graph.Quads.size(), -1);
  for (int f = 0; f < nq; ++f)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int e = graph.EdgeIndex(quads[f][c], quads[f][(c + 1) % 4]);
      if (!traced[e] && firstQuad[e] >= 0)
      {
        parent[Find(parent, f)] = Find(parent, firstQuad[e]);
      }
      firstQuad[e] = traced[e] || firstQuad[e] >= 0 ? firstQuad[e] : f;
    }
  }
  std::map<int, int> id;
  layout.QuadPatch.assign(nq, -1);
  for (int f = 0; f < nq; ++f)
  {
    const auto [it, inserted] = id.emplace(Find(parent, f), static_cast<int>(id.size()));
    layout.QuadPatch[f] = it->second;
  }
  layout.Patches = static_cast<int>(id.size());
  std::vector<int> faces(layout.Patches, 0), sides(layout.Patches, 0), fans(layout.Patches, 0);
  layout.PatchCorners.assign(layout.Patches, 0);
  layout.PatchConcave.assign(layout.Patches, 0);
  std::vector<std::vector<std::array<int, 2>>> around(graph.Neighbours.size()); // per point: (quad, corner)
  for (int f = 0; f < nq; ++f)
  {
    const int p = layout.QuadPatch[f];
    ++faces[p];
    for (int c = 0; c < 4; ++c)
    {
      const int e = graph.EdgeIndex(quads[f][c], quads[f][(c + 1) % 4]);
      sides[p] += traced[e] || graph.Quads[e] == 1 ? 2 : 1; // an inner edge is seen from both its quads
      around[quads[f][c]].push_back({ f, c });
    }
  }
  for (size_t v = 0; v < around.size(); ++v)
  {
    const std::vector<std::array<int, 2>>& wedges = around[v];
    const int n = static_cast<int>(wedges.size());
    std::vector<int> group(n), links(n, 0);
    std::iota(group.begin(), group.end(), 0);
    for (int i = 0; i < n; ++i)
    {
      const int next = quads[wedges[i][0]][(wedges[i][1] + 1) % 4];
      for (int j = 0; j < n; ++j)
      {
        const bool joined = quads[wedges[j][0]][(wedges[j][1] + 3) % 4] == next;
        if (joined && !traced[graph.EdgeIndex(static_cast<int>(v), next)])
        {
          group[Find(group, i)] = Find(group, j);
          ++links[i];
        }
      }
    }
    std::map<int, std::array<int, 2>> fan; // root → (quads, links)
    for (int i = 0; i < n; ++i)
    {
      fan[Find(group, i)][0] += 1;
      fan[Find(group, i)][1] += links[i];
    }
    for (const auto& [root, size] : fan)
    {
      const int p = layout.QuadPatch[wedges[root][0]];
      const bool closed = size[1] == size[0];
      ++fans[p];
      layout.PatchCorners[p] += !closed && size[0] == 1 ? 1 : 0;
      layout.PatchConcave[p] += !closed && size[0] >= 3 ? 1 : 0;
    }
  }
  layout.PatchEuler.assign(layout.Patches, 0);
  for (int p = 0; p < layout.Patches; ++p)
  {
    layout.PatchEuler[p] = fans[p] - sides[p] / 2 + faces[p];
    layout.RectangularPatches +=
      layout.PatchEuler[p] == 1 && layout.PatchCorners[p] == 4 && layout.PatchConcave[p] == 0 ? 1 : 0;
  }
}

} // namespace

QuadLayout ComputeQuadLayout(int points, const std::vector<std::array<int, 4>>& quads)
{
  QuadLayout layout;
  const QuadGraph graph(points, quads);
  std::vector<char> traced(graph.Quads.size(), 0);
  std::vector<int> passed(points, -1); // the first trace through each point; −2 at irregular points
  struct Head
  {
    int Trace, At, Next;
  };
  std::vector<Head> heads;
  std::vector<std::array<int, 2>> current; // per trace: where its head stands and where it goes next
  for (int v = 0; v < points; ++v)
  {
    if (!graph.Irregular(v))
    {
      continue;
    }
    ++layout.IrregularVertices;
    passed[v] = -2;
    for (int w : graph.Neighbours[v])
    {
      if (graph.Quads[graph.EdgeIndex(v, w)] == 2) // along the boundary the patches are already cut
      {
        heads.push_back({ static_cast<int>(layout.Traces.size()), v, w });
        current.push_back({ v, w });
        layout.Traces.push_back({ { v }, TraceEnd::Singular });
      }
    }
  }
  // One edge per trace per round, in trace order: who reaches a point first passes it.
  while (!heads.empty())
  {
    std::vector<Head> moving;
    for (const Head& head : heads)
    {
      QuadLayoutTrace& trace = layout.Traces[head.Trace];
      const int e = head.Next < 0 ? -1 : graph.EdgeIndex(head.At, head.Next);
      if (e < 0) // no straight continuation (a mesh that is not a manifold there): ends where it stands
      {
        trace.End = TraceEnd::Junction;
        continue;
      }
      if (traced[e]) // met head-on by a trace that took this edge first: ends where it stands
      {
        trace.End = TraceEnd::Meeting;
        continue;
      }
      traced[e] = 1;
      trace.Points.push_back(head.Next);
      const int v = head.Next;
      if (passed[v] == -2)
      {
        trace.End = TraceEnd::Singular;
      }
      else if (graph.OnBoundary[v])
      {
        trace.End = TraceEnd::Boundary;
      }
      else if (passed[v] >= 0)
      {
        // The trace that passed v first stands there heading back along this one's line: a head-on meeting.
        const std::array<int, 2>& other = current[passed[v]];
        trace.End = other[0] == v && other[1] == head.At ? TraceEnd::Meeting : TraceEnd::Junction;
      }
      else
      {
        passed[v] = head.Trace;
        current[head.Trace] = { v, graph.Straight(v, head.At) };
        moving.push_back({ head.Trace, v, current[head.Trace][1] });
      }
    }
    heads = std::move(moving);
  }
  layout.Traces.erase(std::remove_if(layout.Traces.begin(), layout.Traces.end(),
                        [](const QuadLayoutTrace& t) { return t.Points.size() < 2; }),
    layout.Traces.end());
  for (const QuadLayoutTrace& trace : layout.Traces)
  {
    layout.Junctions += trace.End == TraceEnd::Junction ? 1 : 0;
  }
  CutPatches(graph, quads, traced, layout);
  return layout;
}

} // namespace cm
