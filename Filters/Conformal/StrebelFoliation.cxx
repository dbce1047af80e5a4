#include "StrebelFoliation.h"

#include "CotanOperators.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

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

double Fraction01(double x)
{
  return x - std::floor(x);
}

long long NodeKey(int edge, int copy)
{
  return (static_cast<long long>(edge) << 24) ^ static_cast<long long>(copy + (1 << 23));
}

// Barycentric coordinates of p (in the plane of the triangle) and of a direction d.
void Barycentric(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
  const Eigen::Vector3d& p, const Eigen::Vector3d& d, double lambda[3], double dLambda[3])
{
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2);
  const double det = g11 * g22 - g12 * g12;
  auto solve = [&](const Eigen::Vector3d& x, double& l1, double& l2) {
    const double r1 = e1.dot(x), r2 = e2.dot(x);
    l1 = (g22 * r1 - g12 * r2) / det;
    l2 = (g11 * r2 - g12 * r1) / det;
  };
  solve(p - a, lambda[1], lambda[2]);
  lambda[0] = 1.0 - lambda[1] - lambda[2];
  solve(d, dLambda[1], dLambda[2]);
  dLambda[0] = -dLambda[1] - dLambda[2];
}

} // namespace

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

double CircleValuedFoliation::FaceValueAt(int f, const Eigen::Vector3d& p) const
{
  const FaceList& faces = this->Topology.GetFaces();
  double lambda[3], unused[3];
  Barycentric(this->Mesh.Points[faces.Vertex(f, 0)], this->Mesh.Points[faces.Vertex(f, 1)],
    this->Mesh.Points[faces.Vertex(f, 2)], p, Eigen::Vector3d::Zero(), lambda, unused);
  return lambda[0] * this->CornerValue(f, 0) + lambda[1] * this->CornerValue(f, 1) +
    lambda[2] * this->CornerValue(f, 2);
}

CircleValuedFoliation::CircleValuedFoliation(const SurfaceMesh& mesh, const MeshTopology& topology,
  const std::vector<double>& s, const std::vector<int>& edgeOffset, const std::vector<Zero>& zeros,
  const Eigen::VectorXd& form, const Eigen::VectorXd& conjugate, const std::vector<double>& zeroTolerance)
  : Mesh(mesh)
  , Topology(topology)
  , S(s)
  , EdgeN(edgeOffset)
{
  const FaceList& faces = topology.GetFaces();
  const int numFaces = topology.NumberOfFaces();
  const int numVertices = topology.NumberOfVertices();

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
      const int e = topology.FaceEdge(f, c);
      offset += topology.FaceEdgeSign(f, c) > 0 ? this->EdgeN[e] : -this->EdgeN[e];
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
  const int numLevels = this->NumLevels();
  this->VertexLevel.assign(numVertices, -1);
  for (const Zero& z : zeros)
  {
    this->VertexLevel[z.Vertex] = static_cast<int>(
      std::lower_bound(this->Levels.begin(), this->Levels.end(), this->S[z.Vertex]) - this->Levels.begin());
  }
  auto bandWidth = [&](int k) {
    return (k + 1 < numLevels ? this->Levels[k + 1] : this->Levels[0] + 1.0) - this->Levels[k];
  };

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
      if (bandWidth(k) <= levelTolerance[k] + levelTolerance[(k + 1) % numLevels])
      {
        this->BandIsSliver[k] = 1;
        ++slivers;
      }
      widest = bandWidth(k) > bandWidth(widest) ? k : widest;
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
        this->ClusterSpread[cluster] += bandWidth((k + numLevels - 1) % numLevels);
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
  // The height a band contributes to its cylinder.
  auto mainWidth = [&](int k) {
    if (this->BandIsSliver[k])
    {
      return 0.0;
    }
    double width = this->ClusterValue[this->LevelCluster[(k + 1) % numLevels]] -
      this->ClusterValue[this->LevelCluster[k]];
    width -= std::floor(width);
    return width > 0.0 ? width : 1.0;
  };

  // Per-face vectors of ds and *ds.
  this->Gradient.resize(numFaces);
  this->ConjugateVector.resize(numFaces);
  this->Normal.resize(numFaces);
  this->FaceArea.resize(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    const Eigen::Vector3d& a = mesh.Points[faces.Vertex(f, 0)];
    const Eigen::Vector3d cross = (mesh.Points[faces.Vertex(f, 1)] - a).cross(mesh.Points[faces.Vertex(f, 2)] - a);
    this->FaceArea[f] = 0.5 * cross.norm();
    this->Normal[f] = cross.normalized();
    this->Gradient[f] = FaceVector(topology, mesh.Points, f, form);
    this->ConjugateVector[f] = FaceVector(topology, mesh.Points, f, conjugate);
    this->Total += this->FaceArea[f] * this->Gradient[f].squaredNorm();
  }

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
  const int numPieces = static_cast<int>(this->Pieces.size());
  UnionFind bands(numPieces), cylinders(numPieces);
  std::vector<std::array<int, 2>> pieceLinks; // adjacent pieces (across edges and level segments)

  // Pieces of the same band copy glued across edges (the edge's open range meets the band).
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.NumberOfEdgeSides(e) != 2)
    {
      continue;
    }
    const int f0 = topology.GetEdgeSide(e, 0).Face, f1 = topology.GetEdgeSide(e, 1).Face;
    const int o0 = this->EdgeOffsetInFace(f0, e), o1 = this->EdgeOffsetInFace(f1, e);
    const auto& ev = topology.EdgeVertices(e);
    const int low = std::min(this->LowBand(o0, ev[0]), this->LowBand(o0 + this->EdgeN[e], ev[1]));
    const int high = std::max(this->HighBand(o0, ev[0]), this->HighBand(o0 + this->EdgeN[e], ev[1]));
    for (int b = low; b <= high; ++b)
    {
      const int p0 = this->PieceIndex(f0, b), p1 = this->PieceIndex(f1, b + numLevels * (o1 - o0));
      bands.Union(p0, p1);
      cylinders.Union(p0, p1);
      pieceLinks.push_back({ p0, p1 });
    }
  }

  // Level-set nodes: zeros on their own level, and edge crossings (edge-local level copies strictly between the
  // edge's ends).
  std::vector<int> vertexNode(numVertices, -1);
  for (int v = 0; v < numVertices; ++v)
  {
    if (this->VertexLevel[v] >= 0)
    {
      vertexNode[v] = static_cast<int>(this->Nodes.size());
      Node node;
      node.Vertex = v;
      this->Nodes.push_back(node);
      this->NodePoints.push_back(mesh.Points[v]);
    }
  }
  std::vector<int> edgeFirstLevel(topology.NumberOfEdges(), 0), edgeFirstNode(topology.NumberOfEdges() + 1, 0);
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    edgeFirstNode[e] = static_cast<int>(this->Nodes.size());
    const auto& ev = topology.EdgeVertices(e);
    // Order the ends by value (offset, s); equal values have no crossing between them.
    int lowVertex = ev[0], lowOffset = 0, highVertex = ev[1], highOffset = this->EdgeN[e];
    if (highOffset < 0 || (highOffset == 0 && this->S[ev[1]] < this->S[ev[0]]))
    {
      std::swap(lowVertex, highVertex);
      std::swap(lowOffset, highOffset);
    }
    const int first = this->Position(lowOffset, lowVertex) + 1;
    const int last = this->HighBand(highOffset, highVertex);
    edgeFirstLevel[e] = first;
    for (int l = first; l <= last; ++l)
    {
      Node node;
      node.Edge = e;
      node.EdgeLevel = l;
      this->Nodes.push_back(node);
      this->NodePoints.push_back(this->EdgePoint(e, this->LevelValue(l)));
    }
  }
  edgeFirstNode[topology.NumberOfEdges()] = static_cast<int>(this->Nodes.size());
  auto crossingNode = [&](int e, int edgeLevel) {
    const int index = edgeFirstNode[e] + edgeLevel - edgeFirstLevel[e];
    if (index < edgeFirstNode[e] || index >= edgeFirstNode[e + 1])
    {
      throw std::logic_error("level crossing outside its edge's range");
    }
    return index;
  };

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
          ends[numEnds++] = vertexNode[faces.Vertex(f, c)];
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        if (cmp[c] * cmp[(c + 1) % 3] == -1 && numEnds < 2)
        {
          const int e = topology.FaceEdge(f, c);
          ends[numEnds++] = crossingNode(e, l - numLevels * this->EdgeOffsetInFace(f, e));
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
  // Regular leaves at the levels glue the pieces on their two sides into one cylinder.
  for (const Segment& segment : this->LevelSegments)
  {
    const int below = this->PieceIndex(segment.Face, segment.LevelCopy - 1);
    const int above = this->PieceIndex(segment.Face, segment.LevelCopy);
    if (!this->NodeCritical[segment.A])
    {
      cylinders.Union(below, above);
    }
    pieceLinks.push_back({ below, above });
  }

  // Number the cylinders (classes with a piece in a main band) and band components in order of their first
  // piece (face order).
  auto bandOf = [&](int p) {
    const int b = this->Pieces[p].Band;
    return b - this->FloorDiv(b, numLevels) * numLevels;
  };
  std::vector<int> cylinderOfRoot(numPieces, -1), componentOfRoot(numPieces, -1);
  std::vector<int> componentCylinder, componentBand;
  this->PieceCylinder.assign(numPieces, -1);
  this->PieceBandComponent.assign(numPieces, -1);
  for (int p = 0; p < numPieces; ++p)
  {
    if (this->BandIsSliver[bandOf(p)])
    {
      continue;
    }
    int& cylinder = cylinderOfRoot[cylinders.Find(p)];
    if (cylinder < 0)
    {
      cylinder = static_cast<int>(this->CylinderList.size());
      this->CylinderList.emplace_back();
    }
    int& component = componentOfRoot[bands.Find(p)];
    if (component < 0)
    {
      component = static_cast<int>(componentCylinder.size());
      componentCylinder.push_back(cylinder);
      componentBand.push_back(bandOf(p));
    }
    this->PieceCylinder[p] = cylinder;
    this->PieceBandComponent[p] = component;
  }
  // Sliver pieces (inside a thick critical level) go to the nearest cylinder (breadth-first over adjacent pieces).
  {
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
  for (int p = 0; p < numPieces; ++p)
  {
    if (this->PieceCylinder[p] < 0)
    {
      throw std::logic_error("a piece of the surface is in no cylinder");
    }
    this->CylinderList[this->PieceCylinder[p]].Area += this->Pieces[p].Area;
  }
  this->CylinderCoreComponent.assign(this->CylinderList.size(), -1);
  for (size_t c = 0; c < componentCylinder.size(); ++c)
  {
    FoliationCylinder& cylinder = this->CylinderList[componentCylinder[c]];
    cylinder.Height += mainWidth(componentBand[c]);
    ++cylinder.BandComponents;
    int& core = this->CylinderCoreComponent[componentCylinder[c]];
    if (core < 0 || bandWidth(componentBand[c]) > bandWidth(componentBand[core]))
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
    const int k = componentBand[this->CylinderCoreComponent[c]];
    const double y = this->Levels[k] + 0.5 * bandWidth(k);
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

int CircleValuedFoliation::CoreCrossings(int cylinder, const std::vector<int>& walk) const
{
  const std::vector<long long>& core = this->CoreNodes.at(cylinder);
  const double y = this->CoreValue[cylinder];
  int crossings = 0;
  for (size_t i = 0; i < walk.size(); ++i)
  {
    const int v = walk[i], w = walk[(i + 1) % walk.size()];
    const int e = this->Topology.FindEdge(v, w);
    if (e < 0 || v == w)
    {
      throw std::invalid_argument("the walk is not closed along edges");
    }
    const auto& ev = this->Topology.EdgeVertices(e);
    const double lo = this->S[ev[0]], hi = this->EdgeN[e] + this->S[ev[1]];
    // The same classification as RegularLevelSet: a vertex counts as above the level copy m + y when
    // (its offset − m) + s ≥ y.
    for (int m = static_cast<int>(std::floor(std::min(lo, hi) - y)) - 1;
         m <= static_cast<int>(std::ceil(std::max(lo, hi) - y)) + 1; ++m)
    {
      const bool loAbove = (0 - m) + this->S[ev[0]] >= y;
      const bool hiAbove = (this->EdgeN[e] - m) + this->S[ev[1]] >= y;
      if (loAbove == hiAbove || !std::binary_search(core.begin(), core.end(), NodeKey(e, m)))
      {
        continue;
      }
      const bool upward = v == ev[0] ? hiAbove : loAbove;
      crossings += upward ? 1 : -1;
    }
  }
  return crossings;
}

CircleValuedFoliation::RegularSegments CircleValuedFoliation::RegularLevelSet(
  double y, const std::vector<std::pair<int, int>>& faceCopies) const
{
  RegularSegments out;
  std::unordered_map<long long, int> nodeOfKey;
  const FaceList& faces = this->Topology.GetFaces();
  for (const auto& [f, m] : faceCopies)
  {
    bool above[3];
    for (int c = 0; c < 3; ++c)
    {
      const int d = this->CornerOffset(f, c) - m;
      above[c] = d + this->S[faces.Vertex(f, c)] >= y;
    }
    int ends[2], numEnds = 0;
    for (int c = 0; c < 3; ++c)
    {
      if (above[c] != above[(c + 1) % 3])
      {
        const int e = this->Topology.FaceEdge(f, c);
        const int edgeCopy = m - this->EdgeOffsetInFace(f, e);
        const auto inserted = nodeOfKey.emplace(NodeKey(e, edgeCopy), static_cast<int>(out.Points.size()));
        if (inserted.second)
        {
          out.Points.push_back(this->EdgePoint(e, edgeCopy + y));
          out.Keys.push_back(NodeKey(e, edgeCopy));
        }
        if (numEnds < 2)
        {
          ends[numEnds++] = inserted.first->second;
        }
      }
    }
    if (numEnds == 2)
    {
      out.Segments.push_back({ ends[0], ends[1] });
      out.Face.push_back(f);
      out.Copy.push_back(m);
    }
  }
  return out;
}

std::vector<CircleValuedFoliation::Chain> CircleValuedFoliation::ChainSegments(
  int numNodes, const std::vector<std::array<int, 2>>& segments)
{
  std::vector<std::array<int, 2>> incident(numNodes, { -1, -1 });
  std::vector<int> degree(numNodes, 0);
  for (size_t i = 0; i < segments.size(); ++i)
  {
    for (int end : segments[i])
    {
      if (degree[end] < 2)
      {
        incident[end][degree[end]] = static_cast<int>(i);
      }
      ++degree[end];
    }
  }
  std::vector<char> used(segments.size(), 0);
  std::vector<Chain> chains;
  auto walk = [&](int startNode, int startSegment) {
    Chain chain;
    chain.Nodes.push_back(startNode);
    int node = startNode, segment = startSegment;
    while (segment >= 0 && !used[segment])
    {
      used[segment] = 1;
      chain.Segments.push_back(segment);
      node = segments[segment][0] == node ? segments[segment][1] : segments[segment][0];
      if (node == startNode)
      {
        break;
      }
      chain.Nodes.push_back(node);
      if (degree[node] != 2)
      {
        chain.Closed = false;
        break;
      }
      segment = incident[node][0] == segment ? incident[node][1] : incident[node][0];
    }
    if (node != startNode)
    {
      chain.Closed = false;
    }
    chains.push_back(std::move(chain));
  };
  // Open chains first (from nodes that are not of degree 2), then the loops.
  for (int n = 0; n < numNodes; ++n)
  {
    if (degree[n] != 2)
    {
      for (int i = 0; i < std::min(degree[n], 2); ++i)
      {
        if (!used[incident[n][i]])
        {
          walk(n, incident[n][i]);
        }
      }
    }
  }
  for (size_t i = 0; i < segments.size(); ++i)
  {
    if (!used[i])
    {
      walk(segments[i][0], static_cast<int>(i));
    }
  }
  return chains;
}

std::vector<FoliationPolyline> CircleValuedFoliation::CriticalGraph() const
{
  std::vector<FoliationPolyline> lines;
  if (!this->HasCriticalLevels)
  {
    return lines;
  }
  const int numNodes = static_cast<int>(this->Nodes.size());
  std::vector<std::vector<int>> incident(numNodes);
  for (size_t i = 0; i < this->LevelSegments.size(); ++i)
  {
    const Segment& segment = this->LevelSegments[i];
    if (this->NodeCritical[segment.A])
    {
      incident[segment.A].push_back(static_cast<int>(i));
      incident[segment.B].push_back(static_cast<int>(i));
    }
  }
  std::vector<char> used(this->LevelSegments.size(), 0);
  for (int start = 0; start < numNodes; ++start)
  {
    if (this->Nodes[start].Vertex < 0)
    {
      continue;
    }
    for (int first : incident[start])
    {
      if (used[first])
      {
        continue;
      }
      FoliationPolyline line;
      line.Kind = FoliationPolyline::Critical;
      const int level = this->VertexLevel[this->Nodes[start].Vertex];
      line.Level = level;
      line.Value = this->Levels[level];
      line.StartZero = this->Nodes[start].Vertex;
      line.Points.push_back(this->NodePoints[start]);
      int node = start, segment = first;
      for (;;)
      {
        used[segment] = 1;
        const Segment& s = this->LevelSegments[segment];
        node = s.A == node ? s.B : s.A;
        line.Points.push_back(this->NodePoints[node]);
        if (this->Nodes[node].Vertex >= 0 || incident[node].size() != 2)
        {
          line.EndZero = this->Nodes[node].Vertex;
          break;
        }
        segment = incident[node][0] == segment ? incident[node][1] : incident[node][0];
        if (used[segment])
        {
          break;
        }
      }
      line.LeafCoordinate.assign(line.Points.size(), this->Levels[level]);
      lines.push_back(std::move(line));
    }
  }
  return lines;
}

std::vector<FoliationPolyline> CircleValuedFoliation::HorizontalLeaves(int n) const
{
  std::vector<FoliationPolyline> lines;
  const int numFaces = this->Topology.NumberOfFaces();
  for (int j = 0; j < n; ++j)
  {
    const double y = (j + 0.5) / n;
    std::vector<std::pair<int, int>> faceCopies;
    for (int f = 0; f < numFaces; ++f)
    {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int c = 0; c < 3; ++c)
      {
        lo = std::min(lo, this->CornerValue(f, c));
        hi = std::max(hi, this->CornerValue(f, c));
      }
      for (int m = static_cast<int>(std::floor(lo - y)) - 1; m <= static_cast<int>(std::ceil(hi - y)) + 1; ++m)
      {
        faceCopies.push_back({ f, m });
      }
    }
    const RegularSegments level = this->RegularLevelSet(y, faceCopies);
    for (const Chain& chain : ChainSegments(static_cast<int>(level.Points.size()), level.Segments))
    {
      FoliationPolyline line;
      line.Kind = FoliationPolyline::Horizontal;
      line.Value = y;
      line.Closed = chain.Closed;
      for (int node : chain.Nodes)
      {
        line.Points.push_back(level.Points[node]);
      }
      line.LeafCoordinate.assign(line.Points.size(), y);
      if (!chain.Segments.empty())
      {
        const int s = chain.Segments.front();
        const int piece = this->PieceIndex(level.Face[s], this->BandOfValue(level.Copy[s] + y));
        line.Cylinder = piece >= 0 ? this->PieceCylinder[piece] : -1;
      }
      lines.push_back(std::move(line));
    }
  }
  return lines;
}

FoliationPolyline CircleValuedFoliation::TraceVertical(int cylinder, int face, const Eigen::Vector3d& start,
  double sign, double budget, bool stopAtBoundary) const
{
  FoliationPolyline line;
  line.Kind = FoliationPolyline::Vertical;
  line.Cylinder = cylinder;
  const FaceList& faces = this->Topology.GetFaces();
  auto push = [&](const Eigen::Vector3d& p, double value) {
    line.Points.push_back(p);
    line.LeafCoordinate.push_back(Fraction01(value));
  };
  int f = face;
  Eigen::Vector3d p = start;
  double value = this->FaceValueAt(f, p);
  push(p, value);
  double progress = 0.0;
  const int maximumSteps = 8 * this->Topology.NumberOfFaces() + 1000;
  // The faces around a vertex, for leaving it.
  auto leaveVertex = [&](int v, int& nextFace, int& nextVertex) {
    nextFace = -1;
    nextVertex = -1;
    double bestSlope = 0.0;
    for (int i = 0; i < this->Topology.VertexDegree(v); ++i)
    {
      const int e = this->Topology.VertexEdge(v, i);
      for (int side = 0; side < this->Topology.NumberOfEdgeSides(e); ++side)
      {
        const int g = this->Topology.GetEdgeSide(e, side).Face;
        int corner = 0;
        while (faces.Vertex(g, corner) != v)
        {
          ++corner;
        }
        const Eigen::Vector3d& pv = this->Mesh.Points[v];
        const Eigen::Vector3d a = this->Mesh.Points[faces.Vertex(g, (corner + 1) % 3)] - pv;
        const Eigen::Vector3d b = this->Mesh.Points[faces.Vertex(g, (corner + 2) % 3)] - pv;
        const Eigen::Vector3d d = sign * this->Gradient[g];
        if (d.squaredNorm() == 0.0)
        {
          continue;
        }
        // d = α a + β b with α, β ≥ 0: the direction enters the face at its corner v.
        const double aa = a.dot(a), ab = a.dot(b), bb = b.dot(b), det = aa * bb - ab * ab;
        const double alpha = (bb * a.dot(d) - ab * b.dot(d)) / det;
        const double beta = (aa * b.dot(d) - ab * a.dot(d)) / det;
        if (alpha >= 0.0 && beta >= 0.0)
        {
          nextFace = g;
          return;
        }
      }
      // Otherwise the steepest edge upwards.
      const int w = this->Topology.EdgeVertices(e)[0] == v ? this->Topology.EdgeVertices(e)[1]
                                                           : this->Topology.EdgeVertices(e)[0];
      const double rise = (this->Topology.EdgeVertices(e)[0] == v ? 1.0 : -1.0) *
        (this->EdgeN[e] + this->S[this->Topology.EdgeVertices(e)[1]] - this->S[this->Topology.EdgeVertices(e)[0]]);
      const double slope = sign * rise / (this->Mesh.Points[w] - this->Mesh.Points[v]).norm();
      if (slope > bestSlope)
      {
        bestSlope = slope;
        nextVertex = w;
      }
    }
  };
  int vertex = -1; // the trajectory is at this vertex (then `f` is unset)
  for (int step = 0; step < maximumSteps; ++step)
  {
    if (vertex >= 0)
    {
      if (this->IsZero[vertex])
      {
        break;
      }
      int nextFace, nextVertex;
      leaveVertex(vertex, nextFace, nextVertex);
      if (nextFace >= 0)
      {
        f = nextFace;
        p = this->Mesh.Points[vertex];
        value = this->FaceValueAt(f, p);
        vertex = -1;
        continue;
      }
      if (nextVertex < 0)
      {
        break; // a local extremum of s
      }
      const int e = this->Topology.FindEdge(vertex, nextVertex);
      const double rise = std::abs(this->EdgeN[e] + this->S[this->Topology.EdgeVertices(e)[1]] -
        this->S[this->Topology.EdgeVertices(e)[0]]);
      if (progress + rise >= budget)
      {
        break;
      }
      progress += rise;
      value += sign * rise;
      push(this->Mesh.Points[nextVertex], value);
      vertex = nextVertex;
      continue;
    }
    const Eigen::Vector3d d = sign * this->Gradient[f];
    const double speed = d.squaredNorm(); // rise of sign·s per unit of the parameter
    if (speed == 0.0)
    {
      break;
    }
    const int v0 = faces.Vertex(f, 0), v1 = faces.Vertex(f, 1), v2 = faces.Vertex(f, 2);
    double lambda[3], dLambda[3];
    Barycentric(this->Mesh.Points[v0], this->Mesh.Points[v1], this->Mesh.Points[v2], p, d, lambda, dLambda);
    double tau = std::numeric_limits<double>::infinity();
    int exitCorner = -1;
    for (int c = 0; c < 3; ++c)
    {
      if (dLambda[c] < 0.0)
      {
        const double t = std::max(lambda[c], 0.0) / -dLambda[c];
        if (t < tau)
        {
          tau = t;
          exitCorner = c;
        }
      }
    }
    if (exitCorner < 0)
    {
      break;
    }
    const double localValue = this->FaceValueAt(f, p);
    // Levels crossed inside this face, in the direction of travel: stop where the next band is another cylinder.
    if (stopAtBoundary)
    {
      const double endValue = localValue + sign * speed * tau;
      const double lo = std::min(localValue, endValue), hi = std::max(localValue, endValue);
      const int first = this->BandOfValue(lo) + 1, last = this->BandOfValue(hi);
      bool stopped = false;
      for (int i = 0; i <= last - first && !stopped; ++i)
      {
        const int l = sign > 0 ? first + i : last - i;
        const double levelValue = this->LevelValue(l);
        if (levelValue <= lo || levelValue >= hi)
        {
          continue;
        }
        const int beyond = this->PieceIndex(f, sign > 0 ? l : l - 1);
        if (beyond < 0 || this->PieceCylinder[beyond] != cylinder)
        {
          const double t = std::abs(levelValue - localValue) / speed;
          push(p + t * d, levelValue);
          stopped = true;
        }
      }
      if (stopped)
      {
        break;
      }
    }
    if (progress + speed * tau >= budget)
    {
      const double t = (budget - progress) / speed;
      push(p + t * d, localValue + sign * speed * t);
      break;
    }
    progress += speed * tau;
    const Eigen::Vector3d q = p + tau * d;
    value = localValue + sign * speed * tau;
    push(q, value);
    // Cross the edge opposite the exit corner.
    const int e = this->Topology.FaceEdge(f, (exitCorner + 1) % 3);
    int next = -1;
    for (int side = 0; side < this->Topology.NumberOfEdgeSides(e); ++side)
    {
      if (this->Topology.GetEdgeSide(e, side).Face != f)
      {
        next = this->Topology.GetEdgeSide(e, side).Face;
      }
    }
    if (next < 0)
    {
      break;
    }
    const Eigen::Vector3d dn = sign * this->Gradient[next];
    double ln[3], dln[3];
    Barycentric(this->Mesh.Points[faces.Vertex(next, 0)], this->Mesh.Points[faces.Vertex(next, 1)],
      this->Mesh.Points[faces.Vertex(next, 2)], q, dn, ln, dln);
    int opposite = 0;
    while (faces.Vertex(next, opposite) == this->Topology.EdgeVertices(e)[0] ||
      faces.Vertex(next, opposite) == this->Topology.EdgeVertices(e)[1])
    {
      ++opposite;
    }
    if (dln[opposite] > 0.0)
    {
      f = next;
      p = q;
      continue;
    }
    // Both faces push the trajectory onto the edge: follow it upwards to its higher end.
    const auto& ev = this->Topology.EdgeVertices(e);
    const double lowEnd = this->S[ev[0]], highEnd = this->EdgeN[e] + this->S[ev[1]];
    const double here = this->FaceValueAt(f, q) - this->EdgeOffsetInFace(f, e); // edge-local
    const int to = (sign > 0) == (highEnd >= lowEnd) ? ev[1] : ev[0];
    const double rise = std::abs((to == ev[1] ? highEnd : lowEnd) - here);
    if (progress + rise >= budget)
    {
      break;
    }
    progress += rise;
    value += sign * rise;
    push(this->Mesh.Points[to], value);
    vertex = to;
  }
  return line;
}

std::vector<FoliationPolyline> CircleValuedFoliation::VerticalTrajectories(int n, int maximumPerCylinder) const
{
  std::vector<FoliationPolyline> lines;
  const auto& coreFaces = this->CoreFaces;
  for (size_t c = 0; c < this->CylinderList.size(); ++c)
  {
    const FoliationCylinder& cylinder = this->CylinderList[c];
    // The core leaf at its own level (the band middle, possibly above 1 in the band's unwrapping).
    const double y = this->CoreValue[c];
    const RegularSegments leaf = this->RegularLevelSet(y, coreFaces[c]);
    const std::vector<Chain> chains = ChainSegments(static_cast<int>(leaf.Points.size()), leaf.Segments);
    // The longest chain in the |Φ| metric (there is one on an annulus).
    int best = -1;
    double bestLength = -1.0;
    std::vector<std::vector<double>> lengths(chains.size());
    for (size_t i = 0; i < chains.size(); ++i)
    {
      double total = 0.0;
      for (int s : chains[i].Segments)
      {
        const double l = this->Gradient[leaf.Face[s]].norm() *
          (leaf.Points[leaf.Segments[s][1]] - leaf.Points[leaf.Segments[s][0]]).norm();
        lengths[i].push_back(l);
        total += l;
      }
      if (total > bestLength)
      {
        bestLength = total;
        best = static_cast<int>(i);
      }
    }
    if (best < 0 || bestLength <= 0.0)
    {
      continue;
    }
    const Chain& chain = chains[best];
    const int count = std::clamp(static_cast<int>(std::lround(bestLength * n)), 1, maximumPerCylinder);
    const bool bounded = this->HasCriticalLevels;
    const double budget = bounded ? cylinder.Height + 1.0 : 0.5 * cylinder.Height;
    size_t segment = 0;
    double before = 0.0; // length of the chain before `segment`
    for (int i = 0; i < count; ++i)
    {
      const double target = (i + 0.5) / count * bestLength;
      while (segment + 1 < chain.Segments.size() && before + lengths[best][segment] < target)
      {
        before += lengths[best][segment];
        ++segment;
      }
      const int s = chain.Segments[segment];
      // Chain node i → node i+1 runs along segment i.
      const Eigen::Vector3d& from = leaf.Points[chain.Nodes[segment]];
      const Eigen::Vector3d& to =
        leaf.Points[segment + 1 < chain.Nodes.size() ? chain.Nodes[segment + 1] : chain.Nodes.front()];
      const double fraction =
        lengths[best][segment] > 0.0 ? std::clamp((target - before) / lengths[best][segment], 0.0, 1.0) : 0.5;
      const Eigen::Vector3d seed = from + fraction * (to - from);
      FoliationPolyline up = this->TraceVertical(static_cast<int>(c), leaf.Face[s], seed, 1.0, budget, bounded);
      FoliationPolyline down = this->TraceVertical(static_cast<int>(c), leaf.Face[s], seed, -1.0, budget, bounded);
      FoliationPolyline line;
      line.Kind = FoliationPolyline::Vertical;
      line.Cylinder = static_cast<int>(c);
      line.Value = (i + 0.5) / count;
      for (size_t k = down.Points.size(); k-- > 1;)
      {
        line.Points.push_back(down.Points[k]);
        line.LeafCoordinate.push_back(down.LeafCoordinate[k]);
      }
      line.Points.insert(line.Points.end(), up.Points.begin(), up.Points.end());
      line.LeafCoordinate.insert(line.LeafCoordinate.end(), up.LeafCoordinate.begin(), up.LeafCoordinate.end());
      if (line.Points.size() >= 2)
      {
        lines.push_back(std::move(line));
      }
    }
  }
  return lines;
}

} // namespace cm
