#include "SurfaceDistance.h"

#include <algorithm>
#include <cmath>

namespace cm
{

double PointTriangleDistance2(
  const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return ap.squaredNorm(); // vertex a
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return bp.squaredNorm(); // vertex b
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double t = d1 / (d1 - d3);
    return (ap - t * ab).squaredNorm(); // edge ab
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return cp.squaredNorm(); // vertex c
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double t = d2 / (d2 - d6);
    return (ap - t * ac).squaredNorm(); // edge ac
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (bp - t * (c - b)).squaredNorm(); // edge bc
  }
  const double denominator = va + vb + vc;
  if (!(denominator > 0.0))
  {
    // Degenerate triangle: the closest of its edges.
    auto segment = [](const Eigen::Vector3d& q, const Eigen::Vector3d& s, const Eigen::Vector3d& e) {
      const Eigen::Vector3d d = e - s;
      const double l2 = d.squaredNorm();
      const double t = l2 > 0.0 ? std::clamp((q - s).dot(d) / l2, 0.0, 1.0) : 0.0;
      return (q - s - t * d).squaredNorm();
    };
    return std::min({ segment(p, a, b), segment(p, b, c), segment(p, c, a) });
  }
  const double v = vb / denominator, w = vc / denominator;
  return (ap - v * ab - w * ac).squaredNorm(); // interior
}

TriangleGrid::TriangleGrid(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles)
  : Points(points)
  , Triangles(triangles)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double edgeSum = 0.0;
  for (const auto& t : this->Triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      lo = lo.cwiseMin(points[t[c]]);
      hi = hi.cwiseMax(points[t[c]]);
      edgeSum += (points[t[(c + 1) % 3]] - points[t[c]]).norm();
    }
  }
  if (this->Triangles.empty())
  {
    lo.setZero();
    hi.setZero();
  }
  const Eigen::Vector3d extent = hi - lo;
  const double meanEdge = this->Triangles.empty() ? 1.0 : edgeSum / (3.0 * this->Triangles.size());
  // About two mean edges per cell, at most 256 cells per axis.
  this->CellSize = std::max({ 2.0 * meanEdge, extent.maxCoeff() / 256.0, 1e-300 });
  for (int k = 0; k < 3; ++k)
  {
    this->Dims[k] = std::max(1, static_cast<int>(std::ceil(extent[k] / this->CellSize)));
  }
  this->Origin = lo;
  const size_t numCells = static_cast<size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  auto cellRange = [&](const std::array<int, 3>& t, std::array<int, 3>& from, std::array<int, 3>& to) {
    for (int k = 0; k < 3; ++k)
    {
      double a = points[t[0]][k], b = a;
      for (int c = 1; c < 3; ++c)
      {
        a = std::min(a, points[t[c]][k]);
        b = std::max(b, points[t[c]][k]);
      }
      from[k] = std::clamp(static_cast<int>(std::floor((a - lo[k]) / this->CellSize)), 0, this->Dims[k] - 1);
      to[k] = std::clamp(static_cast<int>(std::floor((b - lo[k]) / this->CellSize)), 0, this->Dims[k] - 1);
    }
  };
  std::vector<int> count(numCells + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    for (size_t i = 0; i < this->Triangles.size(); ++i)
    {
      std::array<int, 3> from, to;
      cellRange(this->Triangles[i], from, to);
      for (int z = from[2]; z <= to[2]; ++z)
      {
        for (int y = from[1]; y <= to[1]; ++y)
        {
          for (int x = from[0]; x <= to[0]; ++x)
          {
            const size_t cell = (static_cast<size_t>(z) * this->Dims[1] + y) * this->Dims[0] + x;
            if (pass == 0)
            {
              ++count[cell + 1];
            }
            else
            {
              this->CellTriangles[this->CellStart[cell] + count[cell]++] = static_cast<int>(i);
            }
          }
        }
      }
    }
    if (pass == 0)
    {
      for (size_t c = 0; c < numCells; ++c)
      {
        count[c + 1] += count[c];
      }
      this->CellStart.assign(count.begin(), count.end());
      this->CellTriangles.resize(count[numCells]);
      std::fill(count.begin(), count.end(), 0);
    }
  }
  this->Stamp.assign(this->Triangles.size(), 0);
}

double TriangleGrid::Distance2(const Eigen::Vector3d& p, double enough) const
{
  double best = std::numeric_limits<double>::infinity();
  if (this->Triangles.empty())
  {
    return best;
  }
  if (++this->Query == 0)
  {
    std::fill(this->Stamp.begin(), this->Stamp.end(), 0);
    this->Query = 1;
  }
  std::array<int, 3> centre;
  for (int k = 0; k < 3; ++k)
  {
    centre[k] =
      std::clamp(static_cast<int>(std::floor((p[k] - this->Origin[k]) / this->CellSize)), 0, this->Dims[k] - 1);
  }
  // Distance from p to its (clamped) centre cell: non-zero only for points outside the grid.
  double outside2 = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double a = this->Origin[k] + centre[k] * this->CellSize, b = a + this->CellSize;
    const double d = std::max({ 0.0, a - p[k], p[k] - b });
    outside2 += d * d;
  }
  const double outside = std::sqrt(outside2);
  const int maxRing = std::max({ this->Dims[0], this->Dims[1], this->Dims[2] });
  for (int r = 0; r <= maxRing; ++r)
  {
    // Everything in shell r lies outside the box of the cells within Chebyshev distance r − 1 of the centre.
    if (r > 0)
    {
      double gap = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k)
      {
        const double a = this->Origin[k] + (centre[k] - (r - 1)) * this->CellSize;
        const double b = this->Origin[k] + (centre[k] + r) * this->CellSize;
        gap = std::min(gap, std::max(0.0, std::min(p[k] - a, b - p[k])));
      }
      gap = std::max(gap, (r - 1) * this->CellSize - outside);
      if (gap * gap >= best)
      {
        break;
      }
    }
    const int z0 = std::max(0, centre[2] - r), z1 = std::min(this->Dims[2] - 1, centre[2] + r);
    const int y0 = std::max(0, centre[1] - r), y1 = std::min(this->Dims[1] - 1, centre[1] + r);
    const int x0 = std::max(0, centre[0] - r), x1 = std::min(this->Dims[0] - 1, centre[0] + r);
    for (int z = z0; z <= z1; ++z)
    {
      for (int y = y0; y <= y1; ++y)
      {
        const bool inner = std::abs(z - centre[2]) < r && std::abs(y - centre[1]) < r;
        for (int x = x0; x <= x1; ++x)
        {
          if (inner && std::abs(x - centre[0]) < r)
          {
            x = centre[0] + r - 1; // skip the cells of earlier shells
            continue;
          }
          const size_t cell = (static_cast<size_t>(z) * this->Dims[1] + y) * this->Dims[0] + x;
          for (int i = this->CellStart[cell]; i < this->CellStart[cell + 1]; ++i)
          {
            const int t = this->CellTriangles[i];
            if (this->Stamp[t] == this->Query)
            {
              continue;
            }
            this->Stamp[t] = this->Query;
            const auto& tri = this->Triangles[t];
            best = std::min(best, PointTriangleDistance2(p, this->Points[tri[0]], this->Points[tri[1]], this->Points[tri[2]]));
            if (best <= enough)
            {
              return best;
            }
          }
        }
      }
    }
  }
  return best;
}

double MaxDistance(const TriangleGrid& grid, const std::vector<Eigen::Vector3d>& samples, int& where)
{
  double worst = 0.0;
  where = -1;
  for (size_t i = 0; i < samples.size(); ++i)
  {
    // Only whether this sample is farther than the running maximum matters: stop its search at that distance.
    const double d2 = grid.Distance2(samples[i], worst);
    if (d2 > worst)
    {
      worst = d2;
      where = static_cast<int>(i);
    }
  }
  return std::sqrt(worst);
}

namespace
{

Eigen::Vector3d Bilinear(const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& q, double s, double t)
{
  return (1.0 - s) * (1.0 - t) * points[q[0]] + s * (1.0 - t) * points[q[1]] + s * t * points[q[2]] +
    (1.0 - s) * t * points[q[3]];
}

} // namespace

QuadSurfaceDistances MeasureQuadSurfaceDistances(const std::vector<Eigen::Vector3d>& surfacePoints,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<Eigen::Vector3d>& quadPoints,
  const std::vector<std::array<int, 4>>& quads, int subdivisions)
{
  const int n = std::max(1, subdivisions);
  const int lattice = (n + 1) * (n + 1);
  std::vector<Eigen::Vector3d> quadSamples, patchPoints;
  std::vector<std::array<int, 3>> patchTriangles;
  quadSamples.reserve(lattice * quads.size());
  patchTriangles.reserve(2 * n * n * quads.size());
  for (const auto& q : quads)
  {
    const int base = static_cast<int>(quadSamples.size());
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; j <= n; ++j)
      {
        quadSamples.push_back(Bilinear(quadPoints, q, double(i) / n, double(j) / n));
      }
    }
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        const int k = base + i * (n + 1) + j;
        patchTriangles.push_back({ k, k + n + 1, k + n + 2 });
        patchTriangles.push_back({ k, k + n + 2, k + 1 });
      }
    }
  }
  std::vector<Eigen::Vector3d> surfaceSamples = surfacePoints;
  surfaceSamples.reserve(surfacePoints.size() + triangles.size() * (n + 1) * (n + 2) / 2);
  for (const auto& t : triangles)
  {
    // Barycentric lattice points other than the corners (those are the surface's points, already in).
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; i + j <= n; ++j)
      {
        if ((i == n) || (j == n) || (i == 0 && j == 0))
        {
          continue;
        }
        const double a = double(i) / n, b = double(j) / n;
        surfaceSamples.push_back(
          (1.0 - a - b) * surfacePoints[t[0]] + a * surfacePoints[t[1]] + b * surfacePoints[t[2]]);
      }
    }
  }
  QuadSurfaceDistances result;
  int where = -1;
  result.QuadToSurface = MaxDistance(TriangleGrid(surfacePoints, triangles), quadSamples, where);
  if (where >= 0)
  {
    result.QuadToSurfaceWhere = quadSamples[where];
  }
  result.SurfaceToQuads = MaxDistance(TriangleGrid(quadSamples, patchTriangles), surfaceSamples, where);
  if (where >= 0)
  {
    result.SurfaceToQuadsWhere = surfaceSamples[where];
  }
  return result;
}

} // namespace cm
