// What is read from a constructed foliation: the level sets (the critical graph, regular horizontal leaves, core
// leaves) and the vertical trajectories traced along ±∇s, and the crossings of a walk with a cylinder's core leaf.
// The construction is in StrebelFoliation.cxx.
#include "StrebelFoliation.h"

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

double CircleValuedFoliation::FaceValueAt(int f, const Eigen::Vector3d& p) const
{
  const FaceList& faces = this->Topology.GetFaces();
  double lambda[3], unused[3];
  Barycentric(this->Mesh.Points[faces.Vertex(f, 0)], this->Mesh.Points[faces.Vertex(f, 1)],
    this->Mesh.Points[faces.Vertex(f, 2)], p, Eigen::Vector3d::Zero(), lambda, unused);
  return lambda[0] * this->CornerValue(f, 0) + lambda[1] * this->CornerValue(f, 1) +
    lambda[2] * this->CornerValue(f, 2);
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

// A vertical trajectory being traced: the polyline so far, where it is (inside face `Face` at `Point`, or at
// vertex `Vertex` when that is not -1, then `Face` is unset), the value of s there in the current unwrapping, and
// the rise of sign·s so far.
struct CircleValuedFoliation::VerticalTrace
{
  void Push(const Eigen::Vector3d& p, double value)
  {
    this->Line.Points.push_back(p);
    this->Line.LeafCoordinate.push_back(Fraction01(value));
  }

  FoliationPolyline Line;
  int Face = -1;
  Eigen::Vector3d Point;
  double Value = 0.0;
  double Progress = 0.0;
  int Vertex = -1;
};

FoliationPolyline CircleValuedFoliation::TraceVertical(int cylinder, int face, const Eigen::Vector3d& start,
  double sign, double budget, bool stopAtBoundary) const
{
  VerticalTrace trace;
  trace.Line.Kind = FoliationPolyline::Vertical;
  trace.Line.Cylinder = cylinder;
  trace.Face = face;
  trace.Point = start;
  trace.Value = this->FaceValueAt(trace.Face, trace.Point);
  trace.Push(trace.Point, trace.Value);
  const int maximumSteps = 8 * this->Topology.NumberOfFaces() + 1000;
  for (int step = 0; step < maximumSteps; ++step)
  {
    const bool goOn = trace.Vertex >= 0 ? this->StepFromVertex(trace, sign, budget)
                                        : this->StepThroughFace(trace, cylinder, sign, budget, stopAtBoundary);
    if (!goOn)
    {
      break;
    }
  }
  return std::move(trace.Line);
}

void CircleValuedFoliation::LeaveVertex(int v, double sign, int& nextFace, int& nextVertex) const
{
  const FaceList& faces = this->Topology.GetFaces();
  // The faces around a vertex, for leaving it.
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
}

bool CircleValuedFoliation::StepFromVertex(VerticalTrace& trace, double sign, double budget) const
{
  if (this->IsZero[trace.Vertex])
  {
    return false;
  }
  int nextFace, nextVertex;
  this->LeaveVertex(trace.Vertex, sign, nextFace, nextVertex);
  if (nextFace >= 0)
  {
    trace.Face = nextFace;
    trace.Point = this->Mesh.Points[trace.Vertex];
    trace.Value = this->FaceValueAt(trace.Face, trace.Point);
    trace.Vertex = -1;
    return true;
  }
  if (nextVertex < 0)
  {
    return false; // a local extremum of s
  }
  const int e = this->Topology.FindEdge(trace.Vertex, nextVertex);
  const double rise = std::abs(this->EdgeN[e] + this->S[this->Topology.EdgeVertices(e)[1]] -
    this->S[this->Topology.EdgeVertices(e)[0]]);
  if (trace.Progress + rise >= budget)
  {
    return false;
  }
  trace.Progress += rise;
  trace.Value += sign * rise;
  trace.Push(this->Mesh.Points[nextVertex], trace.Value);
  trace.Vertex = nextVertex;
  return true;
}

bool CircleValuedFoliation::StepThroughFace(
  VerticalTrace& trace, int cylinder, double sign, double budget, bool stopAtBoundary) const
{
  const FaceList& faces = this->Topology.GetFaces();
  const int f = trace.Face;
  const Eigen::Vector3d p = trace.Point;
  const Eigen::Vector3d d = sign * this->Gradient[f];
  const double speed = d.squaredNorm(); // rise of sign·s per unit of the parameter
  if (speed == 0.0)
  {
    return false;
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
    return false;
  }
  const double localValue = this->FaceValueAt(f, p);
  if (stopAtBoundary && this->StopAtCylinderBoundary(trace, cylinder, sign, d, speed, tau, localValue))
  {
    return false;
  }
  if (trace.Progress + speed * tau >= budget)
  {
    const double t = (budget - trace.Progress) / speed;
    trace.Push(p + t * d, localValue + sign * speed * t);
    return false;
  }
  trace.Progress += speed * tau;
  const Eigen::Vector3d q = p + tau * d;
  trace.Value = localValue + sign * speed * tau;
  trace.Push(q, trace.Value);
  return this->CrossEdge(trace, (exitCorner + 1) % 3, q, sign, budget);
}

bool CircleValuedFoliation::StopAtCylinderBoundary(VerticalTrace& trace, int cylinder, double sign,
  const Eigen::Vector3d& d, double speed, double tau, double localValue) const
{
  const int f = trace.Face;
  const Eigen::Vector3d p = trace.Point;
  // Levels crossed inside this face, in the direction of travel: stop where the next band is another cylinder.
  const double endValue = localValue + sign * speed * tau;
  const double lo = std::min(localValue, endValue), hi = std::max(localValue, endValue);
  const int first = this->BandOfValue(lo) + 1, last = this->BandOfValue(hi);
  for (int i = 0; i <= last - first; ++i)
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
      trace.Push(p + t * d, levelValue);
      return true;
    }
  }
  return false;
}

bool CircleValuedFoliation::CrossEdge(
  VerticalTrace& trace, int exitEdge, const Eigen::Vector3d& q, double sign, double budget) const
{
  const FaceList& faces = this->Topology.GetFaces();
  const int f = trace.Face;
  // Cross the edge opposite the exit corner.
  const int e = this->Topology.FaceEdge(f, exitEdge);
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
    return false;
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
    trace.Face = next;
    trace.Point = q;
    return true;
  }
  // Both faces push the trajectory onto the edge: follow it upwards to its higher end.
  const auto& ev = this->Topology.EdgeVertices(e);
  const double lowEnd = this->S[ev[0]], highEnd = this->EdgeN[e] + this->S[ev[1]];
  const double here = this->FaceValueAt(f, q) - this->EdgeOffsetInFace(f, e); // edge-local
  const int to = (sign > 0) == (highEnd >= lowEnd) ? ev[1] : ev[0];
  const double rise = std::abs((to == ev[1] ? highEnd : lowEnd) - here);
  if (trace.Progress + rise >= budget)
  {
    return false;
  }
  trace.Progress += rise;
  trace.Value += sign * rise;
  trace.Push(this->Mesh.Points[to], trace.Value);
  trace.Vertex = to;
  return true;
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
