// Connectivity of a polygon surface: unique edges oriented from lower to higher vertex id, the signed face-edge
// incidence, boundary loops and connected components. Pure C++ (no VTK types).
#pragma once

#include "SurfaceMesh.h"

#include <array>
#include <vector>

namespace cm
{

/// One side of an edge: face `Face` traverses the edge between its corners `Corner` and `Corner + 1`;
/// `Forward` says whether it goes from the edge's lower to its higher vertex id.
struct EdgeSide
{
  int Face;
  int Corner;
  bool Forward;
};

class MeshTopology
{
public:
  /// Builds the connectivity of `faces` over vertices 0..numberOfVertices-1. Faces must index valid vertices and
  /// not repeat a vertex (ValidateSurface reports both); anything else (non-manifold edges, flipped faces) is
  /// represented faithfully so that validation can describe it. Throws std::invalid_argument on bad indices.
  MeshTopology(int numberOfVertices, const FaceList& faces);

  int NumberOfVertices() const { return this->NumVertices; }
  int NumberOfEdges() const { return static_cast<int>(this->Edges.size()); }
  int NumberOfFaces() const { return this->Faces.Size(); }
  const FaceList& GetFaces() const { return this->Faces; }

  /// Endpoints of edge e, lower id first.
  const std::array<int, 2>& EdgeVertices(int e) const { return this->Edges[e]; }
  /// Edge between corner c and c+1 of face f, and +1/-1 when the face traverses it low→high / high→low.
  int FaceEdge(int f, int corner) const { return this->FaceEdges[this->Faces.Offsets[f] + corner]; }
  int FaceEdgeSign(int f, int corner) const { return this->FaceEdgeSigns[this->Faces.Offsets[f] + corner]; }
  /// All face sides of edge e (two on a manifold interior edge, one on the boundary, more when non-manifold).
  int NumberOfEdgeSides(int e) const { return this->SideOffsets[e + 1] - this->SideOffsets[e]; }
  const EdgeSide& GetEdgeSide(int e, int i) const { return this->Sides[this->SideOffsets[e] + i]; }
  /// For an oriented manifold: the face traversing e low→high (left of the edge) and high→low (right), or -1.
  int LeftFace(int e) const { return this->Left[e]; }
  int RightFace(int e) const { return this->Right[e]; }
  bool IsBoundaryEdge(int e) const { return this->NumberOfEdgeSides(e) == 1; }

  /// Edge between vertices u and v, or -1.
  int FindEdge(int u, int v) const;
  /// Edges incident to vertex v.
  int VertexDegree(int v) const { return this->VertexEdgeOffsets[v + 1] - this->VertexEdgeOffsets[v]; }
  int VertexEdge(int v, int i) const { return this->VertexEdgeList[this->VertexEdgeOffsets[v] + i]; }
  /// Vertices used by at least one face.
  int NumberOfUsedVertices() const { return this->NumUsedVertices; }
  bool IsVertexUsed(int v) const { return this->VertexEdgeOffsets[v + 1] > this->VertexEdgeOffsets[v]; }

  /// Boundary loops as closed vertex loops following the faces' orientation (meaningful on manifolds).
  const std::vector<std::vector<int>>& BoundaryLoops() const { return this->Loops; }
  /// Connected components of faces (faces sharing an edge are connected).
  int NumberOfComponents() const { return this->NumComponents; }
  int FaceComponent(int f) const { return this->FaceComponents[f]; }

  /// χ = V − E + F over used vertices.
  int EulerCharacteristic() const;
  /// Genus of a connected orientable surface, (2 − χ − b) / 2.
  int Genus() const;

private:
  // The construction steps, in order.
  void BuildEdges();
  void BuildEdgeFaces();
  void BuildVertexEdges();
  void BuildComponents();
  void BuildBoundaryLoops();

  int NumVertices = 0;
  int NumUsedVertices = 0;
  FaceList Faces;
  std::vector<std::array<int, 2>> Edges;
  std::vector<int> FaceEdges;
  std::vector<int> FaceEdgeSigns;
  std::vector<int> SideOffsets;
  std::vector<EdgeSide> Sides;
  std::vector<int> Left, Right;
  std::vector<int> VertexEdgeOffsets, VertexEdgeList;
  std::vector<std::vector<int>> Loops;
  int NumComponents = 0;
  std::vector<int> FaceComponents;
};

/// Disjoint-set forest with path halving; used for components and vertex fans.
class UnionFind
{
public:
  explicit UnionFind(int n);
  int Find(int i);
  bool Union(int a, int b);

private:
  std::vector<int> Parent;
};

} // namespace cm
