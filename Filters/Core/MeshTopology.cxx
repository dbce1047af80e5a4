#include "MeshTopology.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace cm
{

UnionFind::UnionFind(int n)
  : Parent(n)
{
  std::iota(this->Parent.begin(), this->Parent.end(), 0);
}

int UnionFind::Find(int i)
{
  while (this->Parent[i] != i)
  {
    this->Parent[i] = this->Parent[this->Parent[i]];
    i = this->Parent[i];
  }
  return i;
}

bool UnionFind::Union(int a, int b)
{
  a = this->Find(a);
  b = this->Find(b);
  if (a == b)
  {
    return false;
  }
  // Smaller root wins so that results do not depend on union order.
  if (a < b)
  {
    this->Parent[b] = a;
  }
  else
  {
    this->Parent[a] = b;
  }
  return true;
}

MeshTopology::MeshTopology(int numberOfVertices, const FaceList& faces)
  : NumVertices(numberOfVertices)
  , Faces(faces)
{
  for (int v : faces.Indices)
  {
    if (v < 0 || v >= numberOfVertices)
    {
      throw std::invalid_argument("face vertex id " + std::to_string(v) + " is out of range");
    }
  }
  this->BuildEdges();
  this->BuildEdgeFaces();
  this->BuildVertexEdges();
  this->BuildComponents();
  this->BuildBoundaryLoops();
}

void MeshTopology::BuildEdges()
{
  const FaceList& faces = this->Faces;
  const int numberOfVertices = this->NumVertices;
  const int numFaces = faces.Size();
  const int numSides = static_cast<int>(faces.Indices.size());
  // Group all face sides by their (low, high) vertex pair: a counting sort on the low vertex, then a sort of each
  // (short) bucket on the high one. Edges get ids in lexicographic (low, high) order, deterministically.
  std::vector<int> sideFace(numSides);
  std::vector<int> bucketStart(numberOfVertices + 1, 0);
  for (int f = 0; f < numFaces; ++f)
  {
    const int n = faces.Degree(f);
    for (int c = 0; c < n; ++c)
    {
      const int side = faces.Offsets[f] + c;
      sideFace[side] = f;
      ++bucketStart[std::min(faces.Indices[side], faces.Vertex(f, (c + 1) % n)) + 1];
    }
  }
  std::partial_sum(bucketStart.begin(), bucketStart.end(), bucketStart.begin());
  std::vector<std::pair<int, int>> sorted(numSides); // (high vertex, side), bucketed by low vertex
  {
    std::vector<int> fill(bucketStart.begin(), bucketStart.end() - 1);
    for (int f = 0; f < numFaces; ++f)
    {
      const int n = faces.Degree(f);
      for (int c = 0; c < n; ++c)
      {
        const int side = faces.Offsets[f] + c;
        const int u = faces.Indices[side], v = faces.Vertex(f, (c + 1) % n);
        sorted[fill[std::min(u, v)]++] = { std::max(u, v), side };
      }
    }
  }

  this->FaceEdges.assign(numSides, -1);
  this->FaceEdgeSigns.assign(numSides, 0);
  this->Sides.reserve(numSides);
  this->Edges.reserve(numSides / 2 + 1);
  this->SideOffsets.reserve(numSides / 2 + 2);
  for (int lo = 0; lo < numberOfVertices; ++lo)
  {
    const auto first = sorted.begin() + bucketStart[lo], last = sorted.begin() + bucketStart[lo + 1];
    std::sort(first, last);
    for (auto it = first; it != last; ++it)
    {
      const auto [hi, side] = *it;
      if (it == first || hi != (it - 1)->first)
      {
        this->SideOffsets.push_back(static_cast<int>(this->Sides.size()));
        this->Edges.push_back({ lo, hi });
      }
      const int e = static_cast<int>(this->Edges.size()) - 1;
      const int f = sideFace[side];
      const bool forward = faces.Indices[side] == lo;
      this->FaceEdges[side] = e;
      this->FaceEdgeSigns[side] = forward ? 1 : -1;
      this->Sides.push_back({ f, side - faces.Offsets[f], forward });
    }
  }
  this->SideOffsets.push_back(static_cast<int>(this->Sides.size()));
}

// The faces on the left (the edge runs along the face's orientation) and on the right of each edge.
void MeshTopology::BuildEdgeFaces()
{
  const int numEdges = this->NumberOfEdges();
  this->Left.assign(numEdges, -1);
  this->Right.assign(numEdges, -1);
  for (int e = 0; e < numEdges; ++e)
  {
    for (int i = 0; i < this->NumberOfEdgeSides(e); ++i)
    {
      const EdgeSide& s = this->GetEdgeSide(e, i);
      int& slot = s.Forward ? this->Left[e] : this->Right[e];
      if (slot < 0)
      {
        slot = s.Face;
      }
    }
  }
}

void MeshTopology::BuildVertexEdges()
{
  const int numberOfVertices = this->NumVertices;
  const int numEdges = this->NumberOfEdges();
  // Vertex → incident edges (CSR).
  this->VertexEdgeOffsets.assign(numberOfVertices + 1, 0);
  for (const auto& ev : this->Edges)
  {
    ++this->VertexEdgeOffsets[ev[0] + 1];
    ++this->VertexEdgeOffsets[ev[1] + 1];
  }
  std::partial_sum(
    this->VertexEdgeOffsets.begin(), this->VertexEdgeOffsets.end(), this->VertexEdgeOffsets.begin());
  this->VertexEdgeList.resize(2 * numEdges);
  std::vector<int> fill(this->VertexEdgeOffsets.begin(), this->VertexEdgeOffsets.end() - 1);
  for (int e = 0; e < numEdges; ++e)
  {
    this->VertexEdgeList[fill[this->Edges[e][0]]++] = e;
    this->VertexEdgeList[fill[this->Edges[e][1]]++] = e;
  }
  this->NumUsedVertices = 0;
  for (int v = 0; v < numberOfVertices; ++v)
  {
    this->NumUsedVertices += this->IsVertexUsed(v) ? 1 : 0;
  }
}

void MeshTopology::BuildComponents()
{
  const int numFaces = this->Faces.Size();
  const int numEdges = this->NumberOfEdges();
  // Components of faces through shared edges.
  UnionFind components(numFaces);
  for (int e = 0; e < numEdges; ++e)
  {
    for (int i = 1; i < this->NumberOfEdgeSides(e); ++i)
    {
      components.Union(this->GetEdgeSide(e, 0).Face, this->GetEdgeSide(e, i).Face);
    }
  }
  this->FaceComponents.assign(numFaces, -1);
  std::vector<int> label(numFaces, -1);
  for (int f = 0; f < numFaces; ++f)
  {
    const int root = components.Find(f);
    if (label[root] < 0)
    {
      label[root] = this->NumComponents++;
    }
    this->FaceComponents[f] = label[root];
  }
}

void MeshTopology::BuildBoundaryLoops()
{
  const int numberOfVertices = this->NumVertices;
  const int numEdges = this->NumberOfEdges();
  // Boundary loops: walks in the graph of boundary edges (one face side each), each started along its face's
  // direction and continued through another unused boundary edge at the vertex reached. Walking the undirected
  // graph (rather than following face orientation) also gives the right loops on non-orientable surfaces.
  std::vector<std::vector<int>> boundaryEdgesAt(numberOfVertices);
  for (int e = 0; e < numEdges; ++e)
  {
    if (this->IsBoundaryEdge(e))
    {
      boundaryEdgesAt[this->Edges[e][0]].push_back(e);
      boundaryEdgesAt[this->Edges[e][1]].push_back(e);
    }
  }
  std::vector<char> used(numEdges, 0);
  for (int start = 0; start < numEdges; ++start)
  {
    if (!this->IsBoundaryEdge(start) || used[start])
    {
      continue;
    }
    const EdgeSide& s = this->GetEdgeSide(start, 0);
    const int first = s.Forward ? this->Edges[start][0] : this->Edges[start][1];
    std::vector<int> loop{ first };
    int e = start, at = first;
    while (e >= 0)
    {
      used[e] = 1;
      at = this->Edges[e][0] == at ? this->Edges[e][1] : this->Edges[e][0];
      if (at == first)
      {
        break;
      }
      loop.push_back(at);
      int next = -1;
      for (int candidate : boundaryEdgesAt[at])
      {
        if (!used[candidate])
        {
          next = candidate;
          break;
        }
      }
      e = next;
    }
    this->Loops.push_back(std::move(loop));
  }
}

int MeshTopology::FindEdge(int u, int v) const
{
  if (u < 0 || v < 0 || u >= this->NumVertices || v >= this->NumVertices)
  {
    return -1;
  }
  for (int i = 0; i < this->VertexDegree(u); ++i)
  {
    const int e = this->VertexEdge(u, i);
    const auto& ev = this->Edges[e];
    if ((ev[0] == u && ev[1] == v) || (ev[0] == v && ev[1] == u))
    {
      return e;
    }
  }
  return -1;
}

int MeshTopology::EulerCharacteristic() const
{
  return this->NumUsedVertices - this->NumberOfEdges() + this->NumberOfFaces();
}

int MeshTopology::Genus() const
{
  return (2 - this->EulerCharacteristic() - static_cast<int>(this->Loops.size())) / 2;
}

} // namespace cm
