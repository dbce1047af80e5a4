#include "QuadSurfaceRelaxation.h"

#include "CubeMapQuads.h" // QuadScaledJacobian

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace cm
{

// Closest point of the triangle (a, b, c) to p and its barycentric coordinates (Ericson, Real-Time Collision
// Detection 5.1.5: by the Voronoi regions of the vertices and edges).
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
  const Eigen::Vector3d& c, Eigen::Vector3d& bary)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    bary = { 1, 0, 0 };
    return a;
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    bary = { 0, 1, 0 };
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double v = d1 / (d1 - d3);
    bary = { 1 - v, v, 0 };
    return a + v * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    bary = { 0, 0, 1 };
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double w = d2 / (d2 - d6);
    bary = { 1 - w, 0, w };
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    bary = { 0, 1 - w, w };
    return b + w * (c - b);
  }
  const double denominator = va + vb + vc;
  if (!(denominator > 0.0))
  {
    bary = { 1, 0, 0 }; // degenerate triangle
    return a;
  }
  const double v = vb / denominator, w = vc / denominator;
  bary = { 1 - v - w, v, w };
  return a + v * ab + w * ac;
}

QuadSurfaceRelaxation::QuadSurfaceRelaxation(const std::vector<Eigen::Vector3d>& surfacePoints,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<std::array<int, 4>>& quads,
  std::vector<Eigen::Vector3d>& points, std::vector<int>& pointFace, std::vector<Eigen::Vector3d>& pointBarycentric)
  : P(surfacePoints)
  , Triangles(triangles)
  , Quads(quads)
  , X(points)
  , Face(pointFace)
  , Bary(pointBarycentric)
{
  const int numFaces = static_cast<int>(this->Triangles.size());
  this->Normal.resize(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    const auto& t = this->Triangles[f];
    this->Normal[f] = (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).normalized();
  }
  // Face neighbours across each edge (an oriented manifold: the reverse edge is unique; -1 on the boundary).
  std::unordered_map<long long, int> edgeFace;
  const long long numPoints = static_cast<long long>(P.size());
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      edgeFace[this->Triangles[f][c] * numPoints + this->Triangles[f][(c + 1) % 3]] = f;
    }
  }
  this->FaceNeighbour.assign(numFaces, { -1, -1, -1 });
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const auto it = edgeFace.find(this->Triangles[f][(c + 1) % 3] * numPoints + this->Triangles[f][c]);
      this->FaceNeighbour[f][c] = it == edgeFace.end() ? -1 : it->second;
    }
  }
  this->Stamp.assign(numFaces, 0);
  const int n = static_cast<int>(this->X.size());
  this->Corners.assign(n, {});
  this->Neighbours.assign(n, {});
  for (int q = 0; q < static_cast<int>(this->Quads.size()); ++q)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int p = this->Quads[q][c];
      this->Corners[p].push_back({ q, c });
      this->Neighbours[p].push_back(this->Quads[q][(c + 1) % 4]);
    }
  }
}

double QuadSurfaceRelaxation::SurfaceCorner(int q, int c) const
{
  const auto& quad = this->Quads[q];
  const Eigen::Vector3d next = X[quad[(c + 1) % 4]] - X[quad[c]], prev = X[quad[(c + 3) % 4]] - X[quad[c]];
  const double scale = next.norm() * prev.norm();
  return scale > 0.0 ? next.cross(prev).dot(this->Normal[this->Face[quad[c]]]) / scale : -1.0;
}

double QuadSurfaceRelaxation::WorstSurfaceCornerAround(int p) const
{
  double worst = std::numeric_limits<double>::infinity();
  for (const auto& [q, c] : this->Corners[p])
  {
    worst = std::min({ worst, this->SurfaceCorner(q, c), this->SurfaceCorner(q, (c + 1) % 4),
      this->SurfaceCorner(q, (c + 3) % 4) });
  }
  return worst;
}

double QuadSurfaceRelaxation::QuadJacobian(int q) const
{
  const auto& quad = this->Quads[q];
  return QuadScaledJacobian(X[quad[0]], X[quad[1]], X[quad[2]], X[quad[3]]);
}

double QuadSurfaceRelaxation::WorstQuadAround(int p) const
{
  double worst = std::numeric_limits<double>::infinity();
  for (const auto& [q, c] : this->Corners[p])
  {
    worst = std::min(worst, this->QuadJacobian(q));
  }
  return worst;
}

int QuadSurfaceRelaxation::FoldedQuads() const
{
  int folded = 0;
  for (int q = 0; q < static_cast<int>(this->Quads.size()); ++q)
  {
    bool bad = false;
    for (int c = 0; c < 4; ++c)
    {
      bad = bad || !(this->SurfaceCorner(q, c) > 0.0);
    }
    folded += bad ? 1 : 0;
  }
  return folded;
}

std::vector<char> QuadSurfaceRelaxation::PointsAround(const std::function<bool(int)>& selected) const
{
  std::vector<char> active(this->X.size(), 0);
  for (int q = 0; q < static_cast<int>(this->Quads.size()); ++q)
  {
    if (!selected(q))
    {
      continue;
    }
    for (int c = 0; c < 4; ++c)
    {
      const int p = this->Quads[q][c];
      active[p] = 1;
      for (const auto& [r, k] : this->Corners[p])
      {
        active[this->Quads[r][(k + 1) % 4]] = 1;
      }
    }
  }
  return active;
}

// Closest surface point to x among the triangles reachable from `face` through triangles within `radius` of the
// best distance so far (so a point never jumps across a thin part to its other side).
Eigen::Vector3d QuadSurfaceRelaxation::Project(const Eigen::Vector3d& x, double radius, int& face, Eigen::Vector3d& bary)
{
  if (++this->Query == 0)
  {
    std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
    this->Query = 1;
  }
  auto closest = [&](int f, Eigen::Vector3d& b) {
    const auto& t = this->Triangles[f];
    return ClosestPointOnTriangle(x, P[t[0]], P[t[1]], P[t[2]], b);
  };
  Eigen::Vector3d best = closest(face, bary);
  double bestDistance = (best - x).norm();
  this->Queue.assign(1, face);
  this->Stamp[face] = this->Query;
  for (size_t i = 0; i < this->Queue.size() && i < 512; ++i)
  {
    for (int g : this->FaceNeighbour[this->Queue[i]])
    {
      if (g < 0 || this->Stamp[g] == this->Query)
      {
        continue;
      }
      this->Stamp[g] = this->Query;
      Eigen::Vector3d b;
      const Eigen::Vector3d y = closest(g, b);
      const double d = (y - x).norm();
      if (d < bestDistance)
      {
        bestDistance = d;
        best = y;
        bary = b;
        face = g;
      }
      if (d <= bestDistance + radius)
      {
        this->Queue.push_back(g);
      }
    }
  }
  return best;
}

int QuadSurfaceRelaxation::UnfoldSweep(const std::vector<char>& fixed, bool quadJacobian)
{
  constexpr double keep = 0.2; // a move may lower the worst corner it changes to this, not below
  std::vector<char> active = this->PointsAround([&](int q) {
    for (int c = 0; c < 4; ++c)
    {
      if (!(this->SurfaceCorner(q, c) > 0.0))
      {
        return true;
      }
    }
    return quadJacobian && !(this->QuadJacobian(q) > 0.0);
  });
  for (size_t p = 0; p < fixed.size() && p < active.size(); ++p)
  {
    active[p] = active[p] && !fixed[p];
  }
  return this->Sweep(
    active,
    [&](int p) {
      // With quadJacobian a corner folded against the surface ranks below every unfolded state (scaled Jacobians
      // are ≥ −1), so no move trades a surface fold for a convex quad.
      const double surface = this->WorstSurfaceCornerAround(p);
      if (!quadJacobian)
      {
        return surface;
      }
      return surface > 0.0 ? std::min(surface, this->WorstQuadAround(p)) : surface - 2.0;
    },
    [keep](double before, double after) { return before > 0.0 ? after >= std::min(before, keep) : after > before; });
}

int QuadSurfaceRelaxation::Unfold(const std::vector<char>& fixed, int maxSweeps, bool quadJacobian)
{
  const auto unfinished = [&]() {
    if (this->FoldedQuads() > 0)
    {
      return true;
    }
    for (int q = 0; quadJacobian && q < static_cast<int>(this->Quads.size()); ++q)
    {
      if (!(this->QuadJacobian(q) > 0.0))
      {
        return true;
      }
    }
    return false;
  };
  int sweeps = 0;
  while (sweeps < maxSweeps && unfinished())
  {
    ++sweeps;
    if (this->UnfoldSweep(fixed, quadJacobian) == 0)
    {
      break;
    }
  }
  return sweeps;
}

int QuadSurfaceRelaxation::RaiseWorstQuads(double target, int maxSweeps)
{
  // A candidate's worth: the worst quad at the point, or −1 when a corner it changes folds against the surface.
  const auto objective = [&](int p) { return this->WorstSurfaceCornerAround(p) > 0.0 ? this->WorstQuadAround(p) : -1.0; };
  const auto better = [](double was, double now) { return now > was; };
  const auto poor = [&](int q) { return this->QuadJacobian(q) < target; };
  const auto worst = [&]() {
    double smallest = 1.0;
    for (int q = 0; q < static_cast<int>(this->Quads.size()); ++q)
    {
      smallest = std::min(smallest, this->QuadJacobian(q));
    }
    return smallest;
  };
  int sweeps = 0;
  while (sweeps < maxSweeps && worst() < target)
  {
    ++sweeps;
    if (this->Sweep(this->PointsAround(poor), objective, better) == 0)
    {
      break;
    }
  }
  return sweeps;
}

int QuadSurfaceRelaxation::Sweep(const std::vector<char>& active, const std::function<double(int)>& objective,
  const std::function<bool(double, double)>& accept)
{
  int moved = 0;
  for (int p = 0; p < static_cast<int>(X.size()); ++p)
  {
    if (!active[p] || this->Corners[p].empty())
    {
      continue;
    }
    Eigen::Vector3d laplace = Eigen::Vector3d::Zero(), centroids = Eigen::Vector3d::Zero();
    double edge = 0.0;
    for (const auto& [q, c] : this->Corners[p])
    {
      const auto& quad = this->Quads[q];
      laplace += X[quad[(c + 1) % 4]];
      edge += (X[quad[(c + 1) % 4]] - X[p]).norm();
      centroids += 0.25 * (X[quad[0]] + X[quad[1]] + X[quad[2]] + X[quad[3]]);
    }
    const double k = static_cast<double>(this->Corners[p].size());
    laplace /= k;
    centroids /= k;
    edge /= k;
    const double before = objective(p);
    const Eigen::Vector3d& normal = this->Normal[this->Face[p]];
    const Eigen::Vector3d x0 = X[p], b0 = this->Bary[p];
    const int f0 = this->Face[p];
    // Candidates: both targets at full, half and quarter step; the one with the best objective.
    double bestAfter = before;
    Eigen::Vector3d bestX = x0, bestB = b0;
    int bestF = f0;
    for (const Eigen::Vector3d& target : { laplace, centroids })
    {
      Eigen::Vector3d d = target - x0;
      d -= normal * normal.dot(d);
      if (d.norm() > edge)
      {
        d *= edge / d.norm();
      }
      for (int attempt = 0; attempt < 3; ++attempt, d *= 0.5)
      {
        int face = f0;
        Eigen::Vector3d bary = b0;
        X[p] = this->Project(x0 + d, d.norm(), face, bary);
        this->Face[p] = face;
        const double after = objective(p);
        if (accept(before, after) && after > bestAfter)
        {
          bestAfter = after;
          bestX = X[p];
          bestB = bary;
          bestF = face;
        }
      }
    }
    X[p] = bestX;
    this->Face[p] = bestF;
    this->Bary[p] = bestB;
    moved += bestF != f0 || bestX != x0 ? 1 : 0;
  }
  return moved;
}

} // namespace cm
