// Construction of the foliation: the face-local unwrapping of s, the (thick) critical levels, the pieces of the
// faces between the levels, and their gluing into band components and cylinders with their heights, areas and
// core leaves. The leaves and trajectories read from it are in StrebelTrajectories.cxx.
#include "StrebelFoliation.h"

#include "CotanOperators.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cm
{

namespace
{

// Fraction of a triangle whose linear function (sorted corner values a ≤ b ≤ c) is below x.
double FractionBelow(double a, double b, double c, double x)
{
  if (x <= a)
  {
    return 0.0;
  }
  if (x >= c)
  {
    return 1.0;
  }
  if (x <= b)
  {
    return (x - a) * (x - a) / ((b - a) * (c - a));
  }
  return 1.0 - (c - x) * (c - x) / ((c - a) * (c - b));
}

} // namespace

// What the gluing steps of the construction share: the classes of pieces (band components and cylinders), the
// adjacent pieces, the level-set nodes of the vertices and edges, and the band components' cylinders and bands.
struct CircleValuedFoliation::Gluing
{
  explicit Gluing(int numPieces)
    : Bands(numPieces)
    , Cylinders(numPieces)
  {
  }
  /// The node of an edge crossing at an edge-local level copy.
  int CrossingNode(int e, int edgeLevel) const;

  UnionFind Bands, Cylinders;
  std::vector<std::array<int, 2>> PieceLinks; // adjacent pieces (across edges and level segments)
  std::vector<int> VertexNode;                // per vertex: its node (zeros on their level), else -1
  std::vector<int> EdgeFirstLevel, EdgeFirstNode;
  std::vector<int> ComponentCylinder, ComponentBand; // per band component
};

int CircleValuedFoliation::Gluing::CrossingNode(int e, int edgeLevel) const
{
  const int index = this->EdgeFirstNode[e] + edgeLevel - this->EdgeFirstLevel[e];
  if (index < this->EdgeFirstNode[e] || index >= this->EdgeFirstNode[e + 1])
  {
    throw std::logic_error("level crossing outside its edge's range");
  }
  return index;
}

int CircleValuedFoliation::FloorDiv(int a, int b) const
{
  const int q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

double CircleValuedFoliation::LevelValue(int levelCopy) const
{
  const int k = this->NumLevels();
  const int m = this->FloorDiv(levelCopy, k);
  return m + this->Levels[levelCopy - m * k];
}

double CircleValuedFoliation::CornerValue(int f, int c) const
{
  return this->CornerOffset(f, c) + this->S[this->Topology.GetFaces().Vertex(f, c)];
}

int CircleValuedFoliation::Position(int offset, int v) const
{
  const auto it = std::upper_bound(this->Levels.begin(), this->Levels.end(), this->S[v]);
  return offset * this->NumLevels() + static_cast<int>(it - this->Levels.begin()) - 1;
}

int CircleValuedFoliation::Compare(int offset, int v, int levelCopy) const
{
  const int k = this->NumLevels();
  const int m = this->FloorDiv(levelCopy, k);
  if (offset != m)
  {
    return offset < m ? -1 : 1;
  }
  const double t = this->Levels[levelCopy - m * k];
  if (this->S[v] != t)
  {
    return this->S[v] < t ? -1 : 1;
  }
  return this->VertexLevel[v] == levelCopy - m * k ? 0 : 1;
}

int CircleValuedFoliation::PieceIndex(int f, int band) const
{
  const int count = this->PieceOffset[f + 1] - this->PieceOffset[f];
  if (count == 0)
  {
    return -1;
  }
  const int i = std::clamp(band - this->FirstBand[f], 0, count - 1);
  return this->PieceOffset[f] + i;
}

int CircleValuedFoliation::BandOfValue(double value) const
{
  const double m = std::floor(value);
  const auto it = std::upper_bound(this->Levels.begin(), this->Levels.end(), value - m);
  return static_cast<int>(m) * this->NumLevels() + static_cast<int>(it - this->Levels.begin()) - 1;
}

int CircleValuedFoliation::EdgeOffsetInFace(int f, int e) const
{
  for (int c = 0; c < 3; ++c)
  {
    if (this->Topology.FaceEdge(f, c) == e)
    {
      return this->CornerOffset(f, this->Topology.FaceEdgeSign(f, c) > 0 ? c : (c + 1) % 3);
    }
  }
  throw std::logic_error("edge not in face");
}

Eigen::Vector3d CircleValuedFoliation::EdgePoint(int e, double value) const
{
  const auto& ev = this->Topology.EdgeVertices(e);
  const double lo = this->S[ev[0]], hi = this->EdgeN[e] + this->S[ev[1]];
  const double lambda = hi == lo ? 0.5 : std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
  return (1.0 - lambda) * this->Mesh.Points[ev[0]] + lambda * this->Mesh.Points[ev[1]];
}

double CircleValuedFoliation::BandWidth(int k) const
{
  return (k + 1 < this->NumLevels() ? this->Levels[k + 1] : this->Levels[0] + 1.0) - this->Levels[k];
}

double CircleValuedFoliation::MainWidth(int k) const
{
  if (this->BandIsSliver[k])
  {
    return 0.0;
  }
  const int numLevels = this->NumLevels();
  double width = this->ClusterValue[this->LevelCluster[(k + 1) % numLevels]] -
    this->ClusterValue[this->LevelCluster[k]];
  width -= std::floor(width);
  return width > 0.0 ? width : 1.0;
}

int CircleValuedFoliation::BandOfPiece(int p) const
{
  const int numLevels = this->NumLevels();
  const int b = this->Pieces[p].Band;
  return b - this->FloorDiv(b, numLevels) * numLevels;
}

CircleValuedFoliation::CircleValuedFoliation(const SurfaceMesh& mesh, const MeshTopology& topology,
  const std::vector<double>& s, const std::vector<int>& edgeOffset, const std::vector<Zero>& zeros,
  const Eigen::VectorXd& form, const Eigen::VectorXd& conjugate, const std::vector<double>& zeroTolerance)
  : Mesh(mesh)
  , Topology(topology)
  , S(s)
  , EdgeN(edgeOffset)
{
  this->UnwrapFaces();
  this->FindLevels(zeros);
  this->ClusterLevels(zeros, zeroTolerance);
  this->ComputeFaceVectors(form, conjugate);
  this->SplitFacesIntoPieces();
  Gluing gluing(static_cast<int>(this->Pieces.size()));
  this->GluePiecesAcrossEdges(gluing);
  this->FindLevelSetNodes(gluing);
  this->FindLevelSegments(gluing);
  this->GluePiecesAcrossRegularLeaves(gluing);
  this->NumberCylinders(gluing);
  this->AssignSliverPieces(gluing);
  this->MeasureCylinders(gluing);
  this->FindCoreLeaves(gluing);
}

void CircleValuedFoliation::UnwrapFaces()
{
  const FaceList& faces = this->Topology.GetFaces();
  const int numFaces = this->Topology.NumberOfFaces();

  // Face-local unwrapping: corner offsets relative to corner 0.
  this->Offsets.assign(3 * numFaces, 0);
  for (int f = 0; f < numFaces; ++f)
  {
    if (faces.Degree(f) != 3)
    {
      throw std::runtime_error("the foliation needs a triangle mesh (face " + std::to_string(f) + ")");
    }
    int offset = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int e = this->Topology.FaceEdge(f, c);
      offset += this->Topology.FaceEdgeSign(f, c) > 0 ? this->EdgeN[e] : -this->EdgeN[e];
      if (c < 2)
      {
        this->Offsets[3 * f + c + 1] = offset;
      }
    }
    if (offset != 0)
    {
      throw std::runtime_error("the leaf coordinate does not close up around face " + std::to_string(f) +
        " (the 1-form is not closed)");
    }
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int c = 0; c < 3; ++c)
    {
      lo = std::min(lo, this->CornerValue(f, c));
      hi = std::max(hi, this->CornerValue(f, c));
    }
    if (hi - lo >= 1.0)
    {
      throw std::runtime_error("face " + std::to_string(f) + " spans a whole period of the leaf coordinate: the "
        "mesh is too coarse for this class (refine it or use a class with smaller periods)");
    }
  }
}

void CircleValuedFoliation::FindLevels(const std::vector<Zero>& zeros)
{
  const int numVertices = this->Topology.NumberOfVertices();

  // Levels: the distinct values of the zeros; without zeros one regular cut at s = 0.
  this->IsZero.assign(numVertices, 0);
  for (const Zero& z : zeros)
  {
    this->IsZero[z.Vertex] = 1;
    this->Levels.push_back(this->S[z.Vertex]);
  }
  std::sort(this->Levels.begin(), this->Levels.end());
  this->Levels.erase(std::unique(this->Levels.begin(), this->Levels.end()), this->Levels.end());
  this->CriticalLevels = this->Levels;
  this->HasCriticalLevels = !this->Levels.empty();
  if (this->Levels.empty())
  {
    this->Levels.push_back(0.0);
  }
  this->VertexLevel.assign(numVertices, -1);
  for (const Zero& z : zeros)
  {
    this->VertexLevel[z.Vertex] = static_cast<int>(
      std::lower_bound(this->Levels.begin(), this->Levels.end(), this->S[z.Vertex]) - this->Levels.begin());
  }
}

void CircleValuedFoliation::ClusterLevels(const std::vector<Zero>& zeros, const std::vector<double>& zeroTolerance)
{
  const int numLevels = this->NumLevels();

  // Clusters of levels closer than the resolution of their zeros' values: the bands between them are slivers
  // (part of one thick critical level), the others main bands, measured between the clusters' values.
  std::vector<double> levelTolerance(numLevels, 0.0);
  if (zeroTolerance.size() == zeros.size())
  {
    for (size_t i = 0; i < zeros.size(); ++i)
    {
      double& t = levelTolerance[this->VertexLevel[zeros[i].Vertex]];
      t = std::max(t, zeroTolerance[i]);
    }
  }
  this->BandIsSliver.assign(numLevels, 0);
  if (this->HasCriticalLevels && numLevels >= 2)
  {
    int widest = 0, slivers = 0;
    for (int k = 0; k < numLevels; ++k)
    {
      if (this->BandWidth(k) <= levelTolerance[k] + levelTolerance[(k + 1) % numLevels])
      {
        this->BandIsSliver[k] = 1;
        ++slivers;
      }
      widest = this->BandWidth(k) > this->BandWidth(widest) ? k : widest;
    }
    if (slivers == numLevels)
    {
      this->BandIsSliver[widest] = 0;
    }
  }
  this->LevelCluster.assign(numLevels, -1);
  {
    int start = 0;
    while (this->BandIsSliver[start])
    {
      ++start;
    }
    std::vector<int> best;
    int cluster = -1;
    for (int i = 0; i < numLevels; ++i)
    {
      const int k = (start + 1 + i) % numLevels;
      if (i == 0 || !this->BandIsSliver[(k + numLevels - 1) % numLevels])
      {
        ++cluster;
        best.push_back(k);
        this->ClusterSpread.push_back(0.0);
      }
      else
      {
        this->ClusterSpread[cluster] += this->BandWidth((k + numLevels - 1) % numLevels);
        ++this->NumMerged;
      }
      this->LevelCluster[k] = cluster;
      if (levelTolerance[k] < levelTolerance[best[cluster]])
      {
        best[cluster] = k;
      }
    }
    for (int c = 0; c <= cluster; ++c)
    {
      this->ClusterValue.push_back(this->Levels[best[c]]);
      this->MaxMerge = std::max(this->MaxMerge, this->ClusterSpread[c]);
    }
  }
  if (this->HasCriticalLevels)
  {
    this->CriticalLevels = this->ClusterValue;
    std::sort(this->CriticalLevels.begin(), this->CriticalLevels.end());
  }
}

void CircleValuedFoliation::ComputeFaceVectors(const Eigen::VectorXd& form, const Eigen::VectorXd& conjugate)
{
  const FaceList& faces = this->Topology.GetFaces();
  const int numFaces = this->Topology.NumberOfFaces();

  // Per-face vectors of ds and *ds.
  this->Gradient.resize(numFaces);
  this->ConjugateVector.resize(numFaces);
  this->Normal.resize(numFaces);
  this->FaceArea.resize(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    const Eigen::Vector3d& a = this->Mesh.Points[faces.Vertex(f, 0)];
    const Eigen::Vector3d cross =
      (this->Mesh.Points[faces.Vertex(f, 1)] - a).cross(this->Mesh.Points[faces.Vertex(f, 2)] - a);
    this->FaceArea[f] = 0.5 * cross.norm();
    this->Normal[f] = cross.normalized();
    this->Gradient[f] = FaceVector(this->Topology, this->Mesh.Points, f, form);
    this->ConjugateVector[f] = FaceVector(this->Topology, this->Mesh.Points, f, conjugate);
    this->Total += this->FaceArea[f] * this->Gradient[f].squaredNorm();
  }
}

void CircleValuedFoliation::SplitFacesIntoPieces()
{
  const FaceList& faces = this->Topology.GetFaces();
  const int numFaces = this->Topology.NumberOfFaces();

  // Pieces: face f meets the band copies FirstBand[f] .. FirstBand[f] + count − 1.
  this->FirstBand.assign(numFaces, 0);
  this->PieceOffset.assign(numFaces + 1, 0);
  for (int f = 0; f < numFaces; ++f)
  {
    int low = std::numeric_limits<int>::max(), high = std::numeric_limits<int>::min();
    double values[3];
    for (int c = 0; c < 3; ++c)
    {
      const int v = faces.Vertex(f, c), o = this->CornerOffset(f, c);
      low = std::min(low, this->LowBand(o, v));
      high = std::max(high, this->HighBand(o, v));
      values[c] = this->CornerValue(f, c);
    }
    std::sort(values, values + 3);
    this->FirstBand[f] = low;
    const double density = this->FaceArea[f] * this->Gradient[f].squaredNorm();
    for (int b = low; b <= high; ++b)
    {
      const double fraction = FractionBelow(values[0], values[1], values[2], this->LevelValue(b + 1)) -
        FractionBelow(values[0], values[1], values[2], this->LevelValue(b));
      this->Pieces.push_back({ f, b, density * std::max(0.0, fraction) });
    }
    this->PieceOffset[f + 1] = static_cast<int>(this->Pieces.size());
  }
}

void CircleValuedFoliation::GluePiecesAcrossEdges(Gluing& gluing) const
{
  const int numLevels = this->NumLevels();

  // Pieces of the same band copy glued across edges (the edge's open range meets the band).
  for (int e = 0; e < this->Topology.NumberOfEdges(); ++e)
  {
    if (this->Topology.NumberOfEdgeSides(e) != 2)
    {
      continue;
    }
    const int f0 = this->Topology.GetEdgeSide(e, 0).Face, f1 = this->Topology.GetEdgeSide(e, 1).Face;
    const int o0 = this->EdgeOffsetInFace(f0, e), o1 = this->EdgeOffsetInFace(f1, e);
    const auto& ev = this->Topology.EdgeVertices(e);
    const int low = std::min(this->LowBand(o0, ev[0]), this->LowBand(o0 + this->EdgeN[e], ev[1]));
    const int high = std::max(this->HighBand(o0, ev[0]), this->HighBand(o0 + this->EdgeN[e], ev[1]));
    for (int b = low; b <= high; ++b)
    {
      const int p0 = this->PieceIndex(f0, b), p1 = this->PieceIndex(f1, b + numLevels * (o1 - o0));
      gluing.Bands.Union(p0, p1);
      gluing.Cylinders.Union(p0, p1);
      gluing.PieceLinks.push_back({ p0, p1 });
    }
  }
}

void CircleValuedFoliation::FindLevelSetNodes(Gluing& gluing)
{
  const int numVertices = this->Topology.NumberOfVertices();
  const int numEdges = this->Topology.NumberOfEdges();

  // Level-set nodes: zeros on their own level, and edge crossings (edge-local level copies strictly between the
  // edge's ends).
  gluing.VertexNode.assign(numVertices, -1);
  for (int v = 0; v < numVertices; ++v)
  {
    if (this->VertexLevel[v] >= 0)
    {
      gluing.VertexNode[v] = static_cast<int>(this->Nodes.size());
      Node node;
      node.Vertex = v;
      this->Nodes.push_back(node);
      this->NodePoints.push_back(this->Mesh.Points[v]);
    }
  }
  gluing.EdgeFirstLevel.assign(numEdges, 0);
  gluing.EdgeFirstNode.assign(numEdges + 1, 0);
  for (int e = 0; e < numEdges; ++e)
  {
    gluing.EdgeFirstNode[e] = static_cast<int>(this->Nodes.size());
    const auto& ev = this->Topology.EdgeVertices(e);
    // Order the ends by value (offset, s); equal values have no crossing between them.
    int lowVertex = ev[0], lowOffset = 0, highVertex = ev[1], highOffset = this->EdgeN[e];
    if (highOffset < 0 || (highOffset == 0 && this->S[ev[1]] < this->S[ev[0]]))
    {
      std::swap(lowVertex, highVertex);
      std::swap(lowOffset, highOffset);
    }
    const int first = this->Position(lowOffset, lowVertex) + 1;
    const int last = this->HighBand(highOffset, highVertex);
    gluing.EdgeFirstLevel[e] = first;
    for (int l = first; l <= last; ++l)
    {
      Node node;
      node.Edge = e;
      node.EdgeLevel = l;
      this->Nodes.push_back(node);
      this->NodePoints.push_back(this->EdgePoint(e, this->LevelValue(l)));
    }
  }
  gluing.EdgeFirstNode[numEdges] = static_cast<int>(this->Nodes.size());
}

void CircleValuedFoliation::FindLevelSegments(Gluing& gluing)
{
  const FaceList& faces = this->Topology.GetFaces();
  const int numFaces = this->Topology.NumberOfFaces();
  const int numLevels = this->NumLevels();

  // Segments: in every face, at every level copy strictly between its first and last piece.
  UnionFind nodeSets(static_cast<int>(this->Nodes.size()));
  for (int f = 0; f < numFaces; ++f)
  {
    const int count = this->PieceOffset[f + 1] - this->PieceOffset[f];
    for (int l = this->FirstBand[f] + 1; l < this->FirstBand[f] + count; ++l)
    {
      int cmp[3], ends[2], numEnds = 0;
      for (int c = 0; c < 3; ++c)
      {
        cmp[c] = this->Compare(this->CornerOffset(f, c), faces.Vertex(f, c), l);
        if (cmp[c] == 0 && numEnds < 2)
        {
          ends[numEnds++] = gluing.VertexNode[faces.Vertex(f, c)];
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        if (cmp[c] * cmp[(c + 1) % 3] == -1 && numEnds < 2)
        {
          const int e = this->Topology.FaceEdge(f, c);
          ends[numEnds++] = gluing.CrossingNode(e, l - numLevels * this->EdgeOffsetInFace(f, e));
        }
      }
      if (numEnds != 2)
      {
        throw std::logic_error("a level segment of face " + std::to_string(f) + " does not have two ends");
      }
      this->LevelSegments.push_back({ f, l, ends[0], ends[1] });
      nodeSets.Union(ends[0], ends[1]);
    }
  }
  std::vector<char> criticalSet(this->Nodes.size(), 0);
  for (size_t i = 0; i < this->Nodes.size(); ++i)
  {
    if (this->Nodes[i].Vertex >= 0)
    {
      criticalSet[nodeSets.Find(static_cast<int>(i))] = 1;
    }
  }
  this->NodeCritical.resize(this->Nodes.size());
  for (size_t i = 0; i < this->Nodes.size(); ++i)
  {
    this->NodeCritical[i] = criticalSet[nodeSets.Find(static_cast<int>(i))];
  }
}

void CircleValuedFoliation::GluePiecesAcrossRegularLeaves(Gluing& gluing) const
{
  // Regular leaves at the levels glue the pieces on their two sides into one cylinder.
  for (const Segment& segment : this->LevelSegments)
  {
    const int below = this->PieceIndex(segment.Face, segment.LevelCopy - 1);
    const int above = this->PieceIndex(segment.Face, segment.LevelCopy);
    if (!this->NodeCritical[segment.A])
    {
      gluing.Cylinders.Union(below, above);
    }
    gluing.PieceLinks.push_back({ below, above });
  }
}

void CircleValuedFoliation::NumberCylinders(Gluing& gluing)
{
  const int numPieces = static_cast<int>(this->Pieces.size());

  // Number the cylinders (classes with a piece in a main band) and band components in order of their first
  // piece (face order).
  std::vector<int> cylinderOfRoot(numPieces, -1), componentOfRoot(numPieces, -1);
  this->PieceCylinder.assign(numPieces, -1);
  this->PieceBandComponent.assign(numPieces, -1);
  for (int p = 0; p < numPieces; ++p)
  {
    if (this->BandIsSliver[this->BandOfPiece(p)])
    {
      continue;
    }
    int& cylinder = cylinderOfRoot[gluing.Cylinders.Find(p)];
    if (cylinder < 0)
    {
      cylinder = static_cast<int>(this->CylinderList.size());
      this->CylinderList.emplace_back();
    }
    int& component = componentOfRoot[gluing.Bands.Find(p)];
    if (component < 0)
    {
      component = static_cast<int>(gluing.ComponentCylinder.size());
      gluing.ComponentCylinder.push_back(cylinder);
      gluing.ComponentBand.push_back(this->BandOfPiece(p));
    }
    this->PieceCylinder[p] = cylinder;
    this->PieceBandComponent[p] = component;
  }
}

void CircleValuedFoliation::AssignSliverPieces(const Gluing& gluing)
{
  const int numPieces = static_cast<int>(this->Pieces.size());
  const std::vector<std::array<int, 2>>& pieceLinks = gluing.PieceLinks;

  // Sliver pieces (inside a thick critical level) go to the nearest cylinder (breadth-first over adjacent pieces).
  std::vector<int> linkOffsets(numPieces + 1, 0), links(2 * pieceLinks.size());
  for (const auto& link : pieceLinks)
  {
    ++linkOffsets[link[0] + 1];
    ++linkOffsets[link[1] + 1];
  }
  for (int p = 0; p < numPieces; ++p)
  {
    linkOffsets[p + 1] += linkOffsets[p];
  }
  std::vector<int> fill(linkOffsets.begin(), linkOffsets.end() - 1);
  for (const auto& link : pieceLinks)
  {
    links[fill[link[0]]++] = link[1];
    links[fill[link[1]]++] = link[0];
  }
  std::vector<int> queue;
  for (int p = 0; p < numPieces; ++p)
  {
    if (this->PieceCylinder[p] >= 0)
    {
      queue.push_back(p);
    }
  }
  for (size_t head = 0; head < queue.size(); ++head)
  {
    const int p = queue[head];
    for (int i = linkOffsets[p]; i < linkOffsets[p + 1]; ++i)
    {
      if (this->PieceCylinder[links[i]] < 0)
      {
        this->PieceCylinder[links[i]] = this->PieceCylinder[p];
        queue.push_back(links[i]);
      }
    }
  }
}

void CircleValuedFoliation::MeasureCylinders(const Gluing& gluing)
{
  const int numFaces = this->Topology.NumberOfFaces();
  const int numPieces = static_cast<int>(this->Pieces.size());

  for (int p = 0; p < numPieces; ++p)
  {
    if (this->PieceCylinder[p] < 0)
    {
      throw std::logic_error("a piece of the surface is in no cylinder");
    }
    this->CylinderList[this->PieceCylinder[p]].Area += this->Pieces[p].Area;
  }
  this->CylinderCoreComponent.assign(this->CylinderList.size(), -1);
  for (size_t c = 0; c < gluing.ComponentCylinder.size(); ++c)
  {
    FoliationCylinder& cylinder = this->CylinderList[gluing.ComponentCylinder[c]];
    cylinder.Height += this->MainWidth(gluing.ComponentBand[c]);
    ++cylinder.BandComponents;
    int& core = this->CylinderCoreComponent[gluing.ComponentCylinder[c]];
    if (core < 0 || this->BandWidth(gluing.ComponentBand[c]) > this->BandWidth(gluing.ComponentBand[core]))
    {
      core = static_cast<int>(c);
    }
  }
  this->FaceCylinders.assign(numFaces, -1);
  for (int f = 0; f < numFaces; ++f)
  {
    int best = -1;
    for (int p = this->PieceOffset[f]; p < this->PieceOffset[f + 1]; ++p)
    {
      if (best < 0 || this->Pieces[p].Area > this->Pieces[best].Area)
      {
        best = p;
      }
    }
    if (best >= 0)
    {
      this->FaceCylinders[f] = this->PieceCylinder[best];
      ++this->CylinderList[this->PieceCylinder[best]].Faces;
    }
  }
}

void CircleValuedFoliation::FindCoreLeaves(const Gluing& gluing)
{
  const int numLevels = this->NumLevels();
  const int numPieces = static_cast<int>(this->Pieces.size());

  // Core leaves: the middle of each cylinder's widest band component; the period of *ds and the |Φ| length.
  std::vector<std::vector<std::pair<int, int>>>& coreFaces = this->CoreFaces;
  coreFaces.resize(this->CylinderList.size());
  this->CoreValue.resize(this->CylinderList.size());
  for (int p = 0; p < numPieces; ++p)
  {
    const int cylinder = this->PieceCylinder[p];
    if (this->PieceBandComponent[p] == this->CylinderCoreComponent[cylinder])
    {
      coreFaces[cylinder].push_back({ this->Pieces[p].Face, this->FloorDiv(this->Pieces[p].Band, numLevels) });
    }
  }
  for (size_t c = 0; c < this->CylinderList.size(); ++c)
  {
    FoliationCylinder& cylinder = this->CylinderList[c];
    cylinder.Circumference = cylinder.Height > 0.0 ? cylinder.Area / cylinder.Height : 0.0;
    const int k = gluing.ComponentBand[this->CylinderCoreComponent[c]];
    const double y = this->Levels[k] + 0.5 * this->BandWidth(k);
    cylinder.CoreLevel = Fraction01(y);
    this->CoreValue[c] = y;
    const RegularSegments leaf = this->RegularLevelSet(y, coreFaces[c]);
    this->CoreNodes.push_back(leaf.Keys);
    std::sort(this->CoreNodes.back().begin(), this->CoreNodes.back().end());
    double period = 0.0, length = 0.0;
    for (size_t i = 0; i < leaf.Segments.size(); ++i)
    {
      const int f = leaf.Face[i];
      const Eigen::Vector3d t = leaf.Points[leaf.Segments[i][1]] - leaf.Points[leaf.Segments[i][0]];
      const double orientation = t.dot(this->Gradient[f].cross(this->Normal[f])) >= 0.0 ? 1.0 : -1.0;
      period += orientation * this->ConjugateVector[f].dot(t);
      length += this->Gradient[f].norm() * t.norm();
    }
    cylinder.StarPeriod = std::abs(period);
    cylinder.CoreLength = length;
  }
}

} // namespace cm
