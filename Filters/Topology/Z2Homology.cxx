#include "Z2Homology.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <stdexcept>

namespace cm
{

namespace
{

std::array<int, 3> Sorted(std::array<int, 3> t)
{
  std::sort(t.begin(), t.end());
  return t;
}

// The triangles of the complex (sorted vertex triples, in sorted order) with their tetrahedra, and the four
// triangles of each tetrahedron.
struct TriangleComplex
{
  std::vector<std::array<int, 3>> Triangles;
  std::vector<std::array<int, 2>> TriangleTets; // up to two, -1 when absent
  std::vector<std::array<int, 4>> TetTriangles;
};

TriangleComplex TrianglesOfTetrahedra(const TetrahedralMesh& mesh)
{
  const int numTets = static_cast<int>(mesh.Tetrahedra.size());
  std::vector<std::pair<std::array<int, 3>, int>> faceRecords;
  faceRecords.reserve(4 * static_cast<size_t>(numTets));
  for (int t = 0; t < numTets; ++t)
  {
    const auto& q = mesh.Tetrahedra[t];
    faceRecords.push_back({ Sorted({ q[1], q[2], q[3] }), t });
    faceRecords.push_back({ Sorted({ q[0], q[2], q[3] }), t });
    faceRecords.push_back({ Sorted({ q[0], q[1], q[3] }), t });
    faceRecords.push_back({ Sorted({ q[0], q[1], q[2] }), t });
  }
  std::sort(faceRecords.begin(), faceRecords.end());
  TriangleComplex complex;
  complex.TetTriangles.resize(numTets);
  std::vector<int> tetFill(numTets, 0);
  for (size_t i = 0; i < faceRecords.size();)
  {
    size_t j = i;
    const int id = static_cast<int>(complex.Triangles.size());
    complex.Triangles.push_back(faceRecords[i].first);
    std::array<int, 2> owners{ -1, -1 };
    int count = 0;
    while (j < faceRecords.size() && faceRecords[j].first == faceRecords[i].first)
    {
      if (count < 2)
      {
        owners[count] = faceRecords[j].second;
      }
      ++count;
      const int t = faceRecords[j].second;
      complex.TetTriangles[t][tetFill[t]++] = id;
      ++j;
    }
    if (count > 2)
    {
      throw std::runtime_error("a triangle of the tetrahedral mesh is shared by " + std::to_string(count) +
        " tetrahedra");
    }
    complex.TriangleTets.push_back(owners);
    i = j;
  }
  return complex;
}

// Collapses tetrahedra through free triangles (triangles of exactly one remaining tetrahedron); returns which
// triangles remain.
std::vector<char> CollapseTetrahedra(const TriangleComplex& complex)
{
  const int numTets = static_cast<int>(complex.TetTriangles.size());
  const int numTriangles = static_cast<int>(complex.Triangles.size());
  std::vector<char> tetAlive(numTets, 1), triangleAlive(numTriangles, 1);
  std::vector<int> triangleCount(numTriangles, 0);
  for (int f = 0; f < numTriangles; ++f)
  {
    triangleCount[f] = (complex.TriangleTets[f][0] >= 0) + (complex.TriangleTets[f][1] >= 0);
  }
  std::deque<int> queue;
  for (int f = 0; f < numTriangles; ++f)
  {
    if (triangleCount[f] == 1)
    {
      queue.push_back(f);
    }
  }
  while (!queue.empty())
  {
    const int f = queue.front();
    queue.pop_front();
    if (!triangleAlive[f] || triangleCount[f] != 1)
    {
      continue;
    }
    int t = complex.TriangleTets[f][0];
    if (t < 0 || !tetAlive[t])
    {
      t = complex.TriangleTets[f][1];
    }
    tetAlive[t] = 0;
    triangleAlive[f] = 0;
    for (int g : complex.TetTriangles[t])
    {
      if (g != f && --triangleCount[g] == 1)
      {
        queue.push_back(g);
      }
    }
  }
  return triangleAlive;
}

} // namespace

Z2DomainHomology::Z2DomainHomology(const TetrahedralMesh& mesh)
{
  const int numPoints = static_cast<int>(mesh.Points.size());

  // Triangles of the complex and their tetrahedra.
  const TriangleComplex complex = TrianglesOfTetrahedra(mesh);
  const int numTriangles = static_cast<int>(complex.Triangles.size());
  this->NumTriangles = numTriangles;

  // Edges of the complex (from the triangles; isolated points do not matter for H1).
  this->IndexEdges(numPoints, complex.Triangles);
  std::vector<std::array<int, 3>> triangleEdges(numTriangles);
  for (int f = 0; f < numTriangles; ++f)
  {
    const auto& t = complex.Triangles[f];
    triangleEdges[f] = { this->EdgeId(t[0], t[1]), this->EdgeId(t[0], t[2]), this->EdgeId(t[1], t[2]) };
  }

  std::vector<char> triangleAlive = CollapseTetrahedra(complex);
  const std::vector<char> edgeAlive = this->CollapseTriangles(triangleEdges, triangleAlive);
  const int numNonTree = this->IndexNonTreeEdges(numPoints, edgeAlive);
  this->ReduceTriangleBoundaries(triangleEdges, triangleAlive, numNonTree);
  this->Betti1 = numNonTree - static_cast<int>(this->Relations.size());
}

void Z2DomainHomology::IndexEdges(int numPoints, const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<std::array<int, 2>> edgeKeys;
  edgeKeys.reserve(3 * triangles.size());
  for (const auto& t : triangles)
  {
    edgeKeys.push_back({ t[0], t[1] });
    edgeKeys.push_back({ t[0], t[2] });
    edgeKeys.push_back({ t[1], t[2] });
  }
  std::sort(edgeKeys.begin(), edgeKeys.end());
  edgeKeys.erase(std::unique(edgeKeys.begin(), edgeKeys.end()), edgeKeys.end());
  this->Edges = edgeKeys;
  const int numEdges = static_cast<int>(this->Edges.size());
  this->VertexEdgeOffsets.assign(numPoints + 1, 0);
  for (const auto& e : this->Edges)
  {
    ++this->VertexEdgeOffsets[e[0] + 1];
    ++this->VertexEdgeOffsets[e[1] + 1];
  }
  for (int v = 0; v < numPoints; ++v)
  {
    this->VertexEdgeOffsets[v + 1] += this->VertexEdgeOffsets[v];
  }
  this->VertexEdges.resize(this->VertexEdgeOffsets[numPoints]);
  std::vector<int> fill(this->VertexEdgeOffsets.begin(), this->VertexEdgeOffsets.end() - 1);
  for (int e = 0; e < numEdges; ++e)
  {
    this->VertexEdges[fill[this->Edges[e][0]]++] = e;
    this->VertexEdges[fill[this->Edges[e][1]]++] = e;
  }
}

std::vector<char> Z2DomainHomology::CollapseTriangles(
  const std::vector<std::array<int, 3>>& triangleEdges, std::vector<char>& triangleAlive)
{
  // The 2-skeleton is all that matters for H1: collapse triangles through free edges.
  const int numEdges = static_cast<int>(this->Edges.size());
  const int numTriangles = static_cast<int>(triangleEdges.size());
  std::vector<int> edgeTriangleOffsets(numEdges + 1, 0), edgeTriangles;
  for (int f = 0; f < numTriangles; ++f)
  {
    for (int e : triangleEdges[f])
    {
      ++edgeTriangleOffsets[e + 1];
    }
  }
  for (int e = 0; e < numEdges; ++e)
  {
    edgeTriangleOffsets[e + 1] += edgeTriangleOffsets[e];
  }
  edgeTriangles.resize(edgeTriangleOffsets[numEdges]);
  {
    std::vector<int> fill(edgeTriangleOffsets.begin(), edgeTriangleOffsets.end() - 1);
    for (int f = 0; f < numTriangles; ++f)
    {
      for (int e : triangleEdges[f])
      {
        edgeTriangles[fill[e]++] = f;
      }
    }
  }
  std::vector<int> edgeCount(numEdges, 0);
  for (int f = 0; f < numTriangles; ++f)
  {
    if (triangleAlive[f])
    {
      for (int e : triangleEdges[f])
      {
        ++edgeCount[e];
      }
    }
  }
  std::vector<char> edgeAlive(numEdges, 1);
  std::deque<int> queue;
  for (int e = 0; e < numEdges; ++e)
  {
    if (edgeCount[e] == 1)
    {
      queue.push_back(e);
    }
  }
  while (!queue.empty())
  {
    const int e = queue.front();
    queue.pop_front();
    if (!edgeAlive[e] || edgeCount[e] != 1)
    {
      continue;
    }
    int f = -1;
    for (int i = edgeTriangleOffsets[e]; i < edgeTriangleOffsets[e + 1]; ++i)
    {
      if (triangleAlive[edgeTriangles[i]])
      {
        f = edgeTriangles[i];
        break;
      }
    }
    triangleAlive[f] = 0;
    edgeAlive[e] = 0;
    std::array<int, 3> record{ e, -1, -1 };
    int k = 1;
    for (int g : triangleEdges[f])
    {
      if (g != e)
      {
        record[k++] = g;
        if (--edgeCount[g] == 1)
        {
          queue.push_back(g);
        }
      }
    }
    this->Collapses.push_back(record);
  }
  return edgeAlive;
}

int Z2DomainHomology::IndexNonTreeEdges(int numPoints, const std::vector<char>& edgeAlive)
{
  // Spanning forest of the surviving graph; the surviving non-tree edges generate H1 of the graph.
  const int numEdges = static_cast<int>(this->Edges.size());
  std::vector<char> reached(numPoints, 0);
  std::vector<char> inTree(numEdges, 0);
  for (int root = 0; root < numPoints; ++root)
  {
    if (reached[root])
    {
      continue;
    }
    reached[root] = 1;
    std::deque<int> bfs{ root };
    while (!bfs.empty())
    {
      const int v = bfs.front();
      bfs.pop_front();
      for (int i = this->VertexEdgeOffsets[v]; i < this->VertexEdgeOffsets[v + 1]; ++i)
      {
        const int e = this->VertexEdges[i];
        if (!edgeAlive[e])
        {
          continue;
        }
        const int w = this->Edges[e][0] == v ? this->Edges[e][1] : this->Edges[e][0];
        if (!reached[w])
        {
          reached[w] = 1;
          inTree[e] = 1;
          bfs.push_back(w);
        }
      }
    }
  }
  this->NonTreeIndex.assign(numEdges, -1);
  int numNonTree = 0;
  for (int e = 0; e < numEdges; ++e)
  {
    if (edgeAlive[e] && !inTree[e])
    {
      this->NonTreeIndex[e] = numNonTree++;
    }
  }
  return numNonTree;
}

void Z2DomainHomology::ReduceTriangleBoundaries(const std::vector<std::array<int, 3>>& triangleEdges,
  const std::vector<char>& triangleAlive, int numNonTree)
{
  // Relations: boundaries of the surviving triangles, reduced to distinct pivots (largest entry).
  this->PivotRelation.assign(numNonTree, -1);
  for (size_t f = 0; f < triangleEdges.size(); ++f)
  {
    if (!triangleAlive[f])
    {
      continue;
    }
    ++this->NumRemainingTriangles;
    SparseZ2 row;
    for (int e : triangleEdges[f])
    {
      if (this->NonTreeIndex[e] >= 0)
      {
        row.push_back(this->NonTreeIndex[e]);
      }
    }
    std::sort(row.begin(), row.end());
    while (!row.empty() && this->PivotRelation[row.back()] >= 0)
    {
      AddInto(row, this->Relations[this->PivotRelation[row.back()]]);
    }
    if (!row.empty())
    {
      this->PivotRelation[row.back()] = static_cast<int>(this->Relations.size());
      this->Relations.push_back(std::move(row));
    }
  }
}

void Z2DomainHomology::AddInto(SparseZ2& target, const SparseZ2& source)
{
  SparseZ2 sum;
  sum.reserve(target.size() + source.size());
  std::set_symmetric_difference(target.begin(), target.end(), source.begin(), source.end(), std::back_inserter(sum));
  target.swap(sum);
}

int Z2DomainHomology::EdgeId(int a, int b) const
{
  if (a > b)
  {
    std::swap(a, b);
  }
  if (a < 0 || b + 1 >= static_cast<int>(this->VertexEdgeOffsets.size()))
  {
    return -1;
  }
  for (int i = this->VertexEdgeOffsets[a]; i < this->VertexEdgeOffsets[a + 1]; ++i)
  {
    const int e = this->VertexEdges[i];
    if (this->Edges[e][0] == a && this->Edges[e][1] == b)
    {
      return e;
    }
  }
  return -1;
}

Z2DomainHomology::SparseZ2 Z2DomainHomology::Reduced(const std::vector<std::vector<int>>& walks) const
{
  // The cycle as a Z2 edge set, carried through the collapses, then restricted to the non-tree edges and reduced.
  std::map<int, char> chain;
  for (const std::vector<int>& walk : walks)
  {
    const size_t n = walk.size();
    for (size_t i = 0; i < n && n >= 2; ++i)
    {
      const int e = this->EdgeId(walk[i], walk[(i + 1) % n]);
      if (e < 0)
      {
        throw std::invalid_argument("vertices " + std::to_string(walk[i]) + " and " +
          std::to_string(walk[(i + 1) % n]) + " are not joined by an edge of the tetrahedral mesh");
      }
      chain[e] ^= 1;
    }
  }
  std::vector<char> in(this->Edges.size(), 0);
  for (const auto& [e, c] : chain)
  {
    in[e] = c;
  }
  for (const auto& record : this->Collapses)
  {
    if (in[record[0]])
    {
      in[record[0]] = 0;
      in[record[1]] ^= 1;
      in[record[2]] ^= 1;
    }
  }
  SparseZ2 row;
  for (size_t e = 0; e < in.size(); ++e)
  {
    if (in[e] && this->NonTreeIndex[e] >= 0)
    {
      row.push_back(this->NonTreeIndex[e]);
    }
  }
  while (!row.empty() && this->PivotRelation[row.back()] >= 0)
  {
    AddInto(row, this->Relations[this->PivotRelation[row.back()]]);
  }
  return row;
}

bool Z2DomainHomology::Bounds(const std::vector<std::vector<int>>& walks) const
{
  return this->Reduced(walks).empty();
}

IntegerMatrix Z2DomainHomology::BoundingCombinations(
  const std::vector<std::vector<std::vector<int>>>& cycles) const
{
  const int n = static_cast<int>(cycles.size());
  // Tracked elimination of the residues: a residue that reduces to zero gives a bounding combination.
  std::vector<SparseZ2> rows;
  std::vector<std::vector<char>> masks;
  std::map<int, int> pivot; // largest entry -> row
  std::vector<std::vector<char>> kernel;
  for (int k = 0; k < n; ++k)
  {
    SparseZ2 row = this->Reduced(cycles[k]);
    std::vector<char> mask(n, 0);
    mask[k] = 1;
    for (;;)
    {
      while (!row.empty() && this->PivotRelation[row.back()] >= 0)
      {
        AddInto(row, this->Relations[this->PivotRelation[row.back()]]);
      }
      if (row.empty())
      {
        break;
      }
      const auto it = pivot.find(row.back());
      if (it == pivot.end())
      {
        break;
      }
      AddInto(row, rows[it->second]);
      for (int j = 0; j < n; ++j)
      {
        mask[j] ^= masks[it->second][j];
      }
    }
    if (row.empty())
    {
      kernel.push_back(mask);
    }
    else
    {
      pivot[row.back()] = static_cast<int>(rows.size());
      rows.push_back(std::move(row));
      masks.push_back(mask);
    }
  }
  IntegerMatrix result(kernel.size(), n);
  for (size_t i = 0; i < kernel.size(); ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      result(i, j) = kernel[i][j];
    }
  }
  return result;
}

} // namespace cm
