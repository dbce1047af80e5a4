#include "LinkingNumbers.h"

#include "DomainGeometry.h"

#include <algorithm>
#include <map>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cm
{

double GaussLinkingIntegral(const Polygon& a, const Polygon& b)
{
  const size_t na = a.size(), nb = b.size();
  if (na < 2 || nb < 2)
  {
    return 0.0;
  }
  std::vector<Eigen::Vector3d> u(nb), w(nb);
  std::vector<double> lu(nb), lw(nb);
  long double total = 0.0L;
  for (size_t i = 0; i < na; ++i)
  {
    const Eigen::Vector3d& p0 = a[i];
    const Eigen::Vector3d& p1 = a[(i + 1) % na];
    for (size_t k = 0; k < nb; ++k)
    {
      u[k] = b[k] - p0;
      w[k] = b[k] - p1;
      lu[k] = u[k].norm();
      lw[k] = w[k].norm();
    }
    double row = 0.0;
    for (size_t k = 0; k < nb; ++k)
    {
      const size_t k1 = k + 1 == nb ? 0 : k + 1;
      // Segment pair p0→p1, q0=b[k]→q1=b[k1]: the parallelogram y − x has corners
      // A = q0 − p0, B = q1 − p0, C = q1 − p1, D = q0 − p1, with (s, t) = (0,0), (0,1), (1,1), (1,0).
      const Eigen::Vector3d& A = u[k];
      const Eigen::Vector3d& B = u[k1];
      const Eigen::Vector3d& C = w[k1];
      const Eigen::Vector3d& D = w[k];
      const double la = lu[k], lb = lu[k1], lc = lw[k1], ld = lw[k];
      const double ac = A.dot(C);
      // Van Oosterom–Strackee for the triangles (A, B, C) and (A, C, D): tan(Ω/2) = num / den.
      const double num1 = A.dot(B.cross(C));
      const double den1 = la * lb * lc + A.dot(B) * lc + ac * lb + B.dot(C) * la;
      const double num2 = A.dot(C.cross(D));
      const double den2 = la * lc * ld + ac * ld + A.dot(D) * lc + C.dot(D) * la;
      // Ω/2 = atan2(num1, den1) + atan2(num2, den2), in (−π, π) because a planar parallelogram that misses the
      // origin subtends less than a hemisphere: one atan2 of the product of the two complex numbers.
      const double half = std::atan2(den1 * num2 + num1 * den2, den1 * den2 - num1 * num2);
      // The Gauss map of the positively oriented (s, t) square traverses A → D → C → B: the opposite sign.
      row -= 2.0 * half;
    }
    total += row;
  }
  return static_cast<double>(total / (4.0L * static_cast<long double>(M_PI)));
}

int LinkingNumber(const Polygon& a, const Polygon& b, double tolerance)
{
  const double value = GaussLinkingIntegral(a, b);
  const double rounded = std::round(value);
  if (!std::isfinite(value) || std::abs(value - rounded) > tolerance)
  {
    throw std::runtime_error("the Gauss linking integral of two pushed-off loops is " + std::to_string(value) +
      ", not within " + std::to_string(tolerance) +
      " of an integer: the loops intersect or nearly do (try a smaller push-off fraction or Method=Homology)");
  }
  return static_cast<int>(rounded);
}

SurfacePushOff::SurfacePushOff(const SurfaceMesh& mesh, double fraction)
  : Mesh(mesh)
  , Fraction(fraction)
{
  this->Triangles = TriangulateFaces(mesh);
  const int n = mesh.NumberOfPoints();
  this->StarOffsets.assign(n + 1, 0);
  for (const auto& t : this->Triangles)
  {
    for (int v : t)
    {
      ++this->StarOffsets[v + 1];
    }
  }
  for (int v = 0; v < n; ++v)
  {
    this->StarOffsets[v + 1] += this->StarOffsets[v];
  }
  this->StarTriangles.resize(this->StarOffsets[n]);
  std::vector<int> fill(this->StarOffsets.begin(), this->StarOffsets.end() - 1);
  for (int t = 0; t < static_cast<int>(this->Triangles.size()); ++t)
  {
    for (int v : this->Triangles[t])
    {
      this->StarTriangles[fill[v]++] = t;
    }
  }
  this->Directions.resize(n);
  this->HasDirection.assign(n, 0);
}

std::vector<int> SurfacePushOff::Star(int v) const
{
  return std::vector<int>(
    this->StarTriangles.begin() + this->StarOffsets[v], this->StarTriangles.begin() + this->StarOffsets[v + 1]);
}

double SurfacePushOff::ShortestEdge(int v) const
{
  double shortest = std::numeric_limits<double>::infinity();
  for (int i = this->StarOffsets[v]; i < this->StarOffsets[v + 1]; ++i)
  {
    for (int x : this->Triangles[this->StarTriangles[i]])
    {
      if (x != v)
      {
        shortest = std::min(shortest, (this->Mesh.Points[x] - this->Mesh.Points[v]).norm());
      }
    }
  }
  return shortest;
}

double SurfacePushOff::StarSolidAngle(const std::vector<int>& triangles, const Eigen::Vector3d& p) const
{
  double sum = 0.0;
  for (int t : triangles)
  {
    const auto& tri = this->Triangles[t];
    sum += SignedSolidAngle(
      this->Mesh.Points[tri[0]] - p, this->Mesh.Points[tri[1]] - p, this->Mesh.Points[tri[2]] - p);
  }
  return sum;
}

Eigen::Vector3d SurfacePushOff::EdgeBisector(int v, int x) const
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = this->StarOffsets[v]; i < this->StarOffsets[v + 1]; ++i)
  {
    const auto& tri = this->Triangles[this->StarTriangles[i]];
    if (tri[0] == x || tri[1] == x || tri[2] == x)
    {
      const Eigen::Vector3d& a = this->Mesh.Points[tri[0]];
      const Eigen::Vector3d cross = (this->Mesh.Points[tri[1]] - a).cross(this->Mesh.Points[tri[2]] - a);
      if (cross.norm() > 0.0)
      {
        sum += cross.normalized();
      }
    }
  }
  const double norm = sum.norm();
  return norm > 1e-9 ? Eigen::Vector3d(sum / norm) : Eigen::Vector3d::Zero();
}

std::vector<int> SurfacePushOff::FanBetween(int v, int a, int b) const
{
  // next[x] = y for every triangle (v, x, y) in orientation order: the link of v as a cycle.
  std::map<int, int> next;
  for (int i = this->StarOffsets[v]; i < this->StarOffsets[v + 1]; ++i)
  {
    const auto& tri = this->Triangles[this->StarTriangles[i]];
    const int c = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
    next[tri[(c + 1) % 3]] = tri[(c + 2) % 3];
  }
  auto arc = [&](int from, int to) {
    std::vector<int> path{ from };
    for (size_t guard = 0; guard <= next.size() && (path.size() == 1 || path.back() != to); ++guard)
    {
      const auto it = next.find(path.back());
      if (it == next.end())
      {
        return std::vector<int>();
      }
      path.push_back(it->second);
      if (path.back() == to)
      {
        break;
      }
    }
    return path.back() == to ? path : std::vector<int>();
  };
  if (a == b)
  {
    return { a };
  }
  std::vector<int> forward = arc(a, b);
  std::vector<int> backward = arc(b, a);
  std::reverse(backward.begin(), backward.end());
  if (forward.empty() || (!backward.empty() && backward.size() < forward.size()))
  {
    return backward;
  }
  return forward;
}

bool SurfacePushOff::SegmentCrosses(
  const Eigen::Vector3d& p, const Eigen::Vector3d& q, const std::vector<int>& triangles) const
{
  const Eigen::Vector3d pq = q - p;
  for (int t : triangles)
  {
    const auto& tri = this->Triangles[t];
    const Eigen::Vector3d& a = this->Mesh.Points[tri[0]];
    const Eigen::Vector3d& b = this->Mesh.Points[tri[1]];
    const Eigen::Vector3d& c = this->Mesh.Points[tri[2]];
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    const double scale = normal.norm() * std::max({ pq.norm(), (p - a).norm(), (q - a).norm() });
    const double tolerance = 1e-12 * scale;
    const double dp = normal.dot(p - a), dq = normal.dot(q - a);
    if ((dp > tolerance && dq > tolerance) || (dp < -tolerance && dq < -tolerance))
    {
      continue; // both ends strictly on one side of the plane
    }
    // Does the line p→q pass through the triangle? (Conservative near its edges.)
    const double s1 = pq.dot((a - p).cross(b - p));
    const double s2 = pq.dot((b - p).cross(c - p));
    const double s3 = pq.dot((c - p).cross(a - p));
    const double edgeTolerance = 1e-12 * pq.norm() * std::max({ (a - p).squaredNorm(), (b - p).squaredNorm(),
                                                  (c - p).squaredNorm() });
    const bool allPositive = s1 >= -edgeTolerance && s2 >= -edgeTolerance && s3 >= -edgeTolerance;
    const bool allNegative = s1 <= edgeTolerance && s2 <= edgeTolerance && s3 <= edgeTolerance;
    if (allPositive || allNegative)
    {
      return true;
    }
  }
  return false;
}

const SurfacePushOff::Direction& SurfacePushOff::VertexDirection(int v) const
{
  if (this->HasDirection[v])
  {
    return this->Directions[v];
  }
  const std::vector<int> star = this->Star(v);
  if (star.empty())
  {
    throw std::runtime_error("vertex " + std::to_string(v) + " is not used by any face");
  }
  const Eigen::Vector3d& pv = this->Mesh.Points[v];
  Eigen::Vector3d angleWeighted = Eigen::Vector3d::Zero(), areaWeighted = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> candidates;
  for (int t : star)
  {
    const auto& tri = this->Triangles[t];
    const int corner = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
    const Eigen::Vector3d ea = this->Mesh.Points[tri[(corner + 1) % 3]] - pv;
    const Eigen::Vector3d eb = this->Mesh.Points[tri[(corner + 2) % 3]] - pv;
    const Eigen::Vector3d cross = ea.cross(eb);
    const double norm = cross.norm();
    if (norm == 0.0)
    {
      continue;
    }
    angleWeighted += std::atan2(norm, ea.dot(eb)) * cross / norm;
    areaWeighted += cross;
    candidates.push_back(cross / norm);
  }
  candidates.insert(candidates.begin(), areaWeighted);
  candidates.insert(candidates.begin(), angleWeighted);
  const double step = this->Fraction * this->ShortestEdge(v);
  int best = -1;
  double bestMargin = -std::numeric_limits<double>::infinity(), firstMargin = bestMargin;
  for (size_t i = 0; i < candidates.size(); ++i)
  {
    if (candidates[i].norm() == 0.0)
    {
      continue;
    }
    const Eigen::Vector3d d = candidates[i].normalized();
    // Behind the surface the star subtends a positive solid angle, in front a negative one.
    const double behind = this->StarSolidAngle(star, pv - step * d);
    const double inFront = this->StarSolidAngle(star, pv + step * d);
    const double margin = std::min(behind, -inFront);
    if (i == 0)
    {
      firstMargin = margin;
    }
    if (margin > bestMargin)
    {
      bestMargin = margin;
      best = static_cast<int>(i);
    }
  }
  if (best < 0 || bestMargin <= 1e-3)
  {
    throw std::runtime_error("cannot push loops off the surface at vertex " + std::to_string(v) +
      ": no normal direction leaves the surface on both sides (a folded or needle-like vertex); use "
      "Method=Homology");
  }
  // Prefer the angle-weighted normal whenever it is nearly as good as the best candidate.
  const int chosen = firstMargin >= 0.5 * bestMargin ? 0 : best;
  this->Directions[v] = { candidates[chosen].normalized(), step };
  this->HasDirection[v] = 1;
  return this->Directions[v];
}

Polygon SurfacePushOff::Push(const std::vector<int>& walk, int side) const
{
  const int n = static_cast<int>(walk.size());
  if (n < 2)
  {
    throw std::invalid_argument("a closed walk needs at least two vertices");
  }
  std::vector<char> fan(n, 0);
  std::vector<double> scale(n, 1.0);
  std::vector<std::vector<int>> stars(n);
  for (int i = 0; i < n; ++i)
  {
    stars[i] = this->Star(walk[i]);
  }
  auto sideOk = [&](const std::vector<int>& star, const Eigen::Vector3d& p) {
    const double solidAngle = this->StarSolidAngle(star, p);
    return side < 0 ? solidAngle > 1e-3 : solidAngle < -1e-3;
  };
  for (int attempt = 0; attempt < 8 * n + 32; ++attempt)
  {
    // The points of each vertex: its pushed position, or its fan route from the incoming to the outgoing edge.
    std::vector<std::vector<Eigen::Vector3d>> groups(n);
    for (int i = 0; i < n; ++i)
    {
      const int v = walk[i], p = walk[(i + n - 1) % n], w = walk[(i + 1) % n];
      const Eigen::Vector3d& pv = this->Mesh.Points[v];
      if (!fan[i])
      {
        const Direction& d = this->VertexDirection(v);
        groups[i].push_back(pv + side * scale[i] * d.Step * d.Normal);
        continue;
      }
      const double shortest = this->ShortestEdge(v);
      const double along = 0.5 * shortest, lift = scale[i] * this->Fraction * shortest;
      for (int x : this->FanBetween(v, p, w))
      {
        const Eigen::Vector3d bisector = this->EdgeBisector(v, x);
        if (bisector.norm() == 0.0)
        {
          throw std::runtime_error("cannot push loops off the surface at edge " + std::to_string(v) + "-" +
            std::to_string(x) + ": its two faces fold onto each other; use Method=Homology");
        }
        const Eigen::Vector3d toward = (this->Mesh.Points[x] - pv).normalized();
        groups[i].push_back(pv + along * toward + side * lift * bisector);
      }
    }
    bool ok = true;
    bool tooSmall = false;
    for (int i = 0; i < n && ok; ++i)
    {
      const int j = (i + 1) % n;
      for (size_t k = 0; k < groups[i].size() && ok; ++k)
      {
        const bool inside = sideOk(stars[i], groups[i][k]);
        const bool crossing = k + 1 < groups[i].size() && this->SegmentCrosses(groups[i][k], groups[i][k + 1], stars[i]);
        if (!inside || crossing)
        {
          if (!fan[i] && !inside)
          {
            fan[i] = 1;
          }
          else
          {
            scale[i] *= 0.5;
          }
          ok = false;
        }
      }
      if (!ok)
      {
        tooSmall = tooSmall || scale[i] < 1.0 / 256;
        break;
      }
      std::vector<int> both = stars[i];
      both.insert(both.end(), stars[j].begin(), stars[j].end());
      std::sort(both.begin(), both.end());
      both.erase(std::unique(both.begin(), both.end()), both.end());
      if (this->SegmentCrosses(groups[i].back(), groups[j].front(), both))
      {
        if (!fan[i] || !fan[j])
        {
          fan[i] = fan[j] = 1;
        }
        else
        {
          scale[i] *= 0.5;
          scale[j] *= 0.5;
          tooSmall = scale[i] < 1.0 / 256;
        }
        ok = false;
      }
    }
    if (ok)
    {
      Polygon pushed;
      for (const auto& group : groups)
      {
        pushed.insert(pushed.end(), group.begin(), group.end());
      }
      return pushed;
    }
    if (tooSmall)
    {
      break;
    }
  }
  throw std::runtime_error("cannot push a loop off the surface near vertex " + std::to_string(walk[0]) +
    " without crossing it (folded or self-touching geometry); use Method=Homology");
}

LinkingAnalysis::LinkingAnalysis(
  const SurfaceMesh& mesh, const HomologyGenerators& generators, double pushOffFraction)
  : Mesh(mesh)
  , PushOff(mesh, pushOffFraction)
{
  const int n = static_cast<int>(generators.Loops.size());
  this->Outward.resize(n);
  for (int k = 0; k < n; ++k)
  {
    this->Outward[k] = this->PushOff.Push(generators.Loops[k], +1);
  }
  this->Linking.resize(n, n);
  for (int i = 0; i < n; ++i)
  {
    const Polygon loop = this->OnSurface(generators.Loops[i]);
    for (int j = 0; j < n; ++j)
    {
      this->Linking(i, j) = LinkingNumber(loop, this->Outward[j]);
    }
  }
}

Polygon LinkingAnalysis::OnSurface(const std::vector<int>& walk) const
{
  Polygon polygon;
  polygon.reserve(walk.size());
  for (int v : walk)
  {
    polygon.push_back(this->Mesh.Points[v]);
  }
  return polygon;
}

Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1> LinkingAnalysis::LinkingWithGenerators(
  const std::vector<std::vector<int>>& walks) const
{
  const int n = static_cast<int>(this->Outward.size());
  Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1> result = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1>::Zero(n);
  for (const std::vector<int>& walk : walks)
  {
    if (walk.size() < 2)
    {
      continue;
    }
    const Polygon loop = this->OnSurface(walk);
    for (int j = 0; j < n; ++j)
    {
      result[j] += LinkingNumber(loop, this->Outward[j]);
    }
  }
  return result;
}

bool LinkingAnalysis::Bounds(const std::vector<std::vector<int>>& walks, bool mod2) const
{
  const auto lk = this->LinkingWithGenerators(walks);
  for (int j = 0; j < lk.size(); ++j)
  {
    if (mod2 ? (lk[j] % 2 != 0) : (lk[j] != 0))
    {
      return false;
    }
  }
  return true;
}

} // namespace cm
