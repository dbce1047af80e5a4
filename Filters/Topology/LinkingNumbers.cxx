#include "LinkingNumbers.h"

#include "DomainGeometry.h"

#include <algorithm>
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

std::vector<int> SurfacePushOff::EdgeStar(int u, int w) const
{
  std::vector<int> star(this->StarTriangles.begin() + this->StarOffsets[u],
    this->StarTriangles.begin() + this->StarOffsets[u + 1]);
  star.insert(star.end(), this->StarTriangles.begin() + this->StarOffsets[w],
    this->StarTriangles.begin() + this->StarOffsets[w + 1]);
  std::sort(star.begin(), star.end());
  star.erase(std::unique(star.begin(), star.end()), star.end());
  return star;
}

const SurfacePushOff::Direction& SurfacePushOff::VertexDirection(int v) const
{
  if (this->HasDirection[v])
  {
    return this->Directions[v];
  }
  const std::vector<int> star(this->StarTriangles.begin() + this->StarOffsets[v],
    this->StarTriangles.begin() + this->StarOffsets[v + 1]);
  if (star.empty())
  {
    throw std::runtime_error("vertex " + std::to_string(v) + " is not used by any face");
  }
  const Eigen::Vector3d& pv = this->Mesh.Points[v];
  Eigen::Vector3d angleWeighted = Eigen::Vector3d::Zero(), areaWeighted = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> candidates;
  double shortest = std::numeric_limits<double>::infinity();
  for (int t : star)
  {
    const auto& tri = this->Triangles[t];
    const int corner = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
    const Eigen::Vector3d& a = this->Mesh.Points[tri[(corner + 1) % 3]];
    const Eigen::Vector3d& b = this->Mesh.Points[tri[(corner + 2) % 3]];
    const Eigen::Vector3d ea = a - pv, eb = b - pv;
    const Eigen::Vector3d cross = ea.cross(eb);
    const double norm = cross.norm();
    shortest = std::min({ shortest, ea.norm(), eb.norm() });
    if (norm == 0.0)
    {
      continue;
    }
    const double angle = std::atan2(norm, ea.dot(eb));
    angleWeighted += angle * cross / norm;
    areaWeighted += cross;
    candidates.push_back(cross / norm);
  }
  candidates.insert(candidates.begin(), areaWeighted);
  candidates.insert(candidates.begin(), angleWeighted);
  const double step = this->Fraction * shortest;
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
  const size_t n = walk.size();
  Polygon pushed;
  pushed.reserve(2 * n);
  std::vector<Eigen::Vector3d> points(n);
  for (size_t i = 0; i < n; ++i)
  {
    const Direction& d = this->VertexDirection(walk[i]);
    points[i] = this->Mesh.Points[walk[i]] + side * d.Step * d.Normal;
  }
  // The expected sign of the local solid angle: positive behind (side −1), negative in front (side +1).
  auto onSide = [&](double solidAngle) { return side < 0 ? solidAngle > 1e-3 : solidAngle < -1e-3; };
  for (size_t i = 0; i < n; ++i)
  {
    pushed.push_back(points[i]);
    const int u = walk[i], w = walk[(i + 1) % n];
    if (u == w)
    {
      continue;
    }
    const std::vector<int> star = this->EdgeStar(u, w);
    const Eigen::Vector3d middle = 0.5 * (points[i] + points[(i + 1) % n]);
    if (onSide(this->StarSolidAngle(star, middle)))
    {
      continue;
    }
    // Insert the pushed edge midpoint, along the normal of the faces at the edge.
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (int t : star)
    {
      const auto& tri = this->Triangles[t];
      const bool hasU = tri[0] == u || tri[1] == u || tri[2] == u;
      const bool hasW = tri[0] == w || tri[1] == w || tri[2] == w;
      if (hasU && hasW)
      {
        const Eigen::Vector3d& a = this->Mesh.Points[tri[0]];
        const Eigen::Vector3d cross = (this->Mesh.Points[tri[1]] - a).cross(this->Mesh.Points[tri[2]] - a);
        if (cross.norm() > 0.0)
        {
          normal += cross.normalized();
        }
      }
    }
    const double step = std::min(this->VertexDirection(u).Step, this->VertexDirection(w).Step);
    const Eigen::Vector3d extra =
      0.5 * (this->Mesh.Points[u] + this->Mesh.Points[w]) + side * step * normal.normalized();
    if (normal.norm() == 0.0 || !onSide(this->StarSolidAngle(star, extra)) ||
      !onSide(this->StarSolidAngle(star, 0.5 * (points[i] + extra))) ||
      !onSide(this->StarSolidAngle(star, 0.5 * (extra + points[(i + 1) % n]))))
    {
      throw std::runtime_error("cannot push the loop off the surface along edge " + std::to_string(u) + "-" +
        std::to_string(w) + " (a very sharp edge); use Method=Homology");
    }
    pushed.push_back(extra);
  }
  return pushed;
}

LinkingAnalysis::LinkingAnalysis(
  const SurfaceMesh& mesh, const HomologyGenerators& generators, double pushOffFraction)
  : PushOff(mesh, pushOffFraction)
{
  const int n = static_cast<int>(generators.Loops.size());
  std::vector<Polygon> inward(n);
  this->Outward.resize(n);
  for (int k = 0; k < n; ++k)
  {
    inward[k] = this->PushOff.Push(generators.Loops[k], -1);
    this->Outward[k] = this->PushOff.Push(generators.Loops[k], +1);
  }
  this->Linking.resize(n, n);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      this->Linking(i, j) = LinkingNumber(inward[i], this->Outward[j]);
    }
  }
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
    const Polygon pushed = this->PushOff.Push(walk, -1);
    for (int j = 0; j < n; ++j)
    {
      result[j] += LinkingNumber(pushed, this->Outward[j]);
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
