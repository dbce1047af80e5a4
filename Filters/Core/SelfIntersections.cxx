#include "SelfIntersections.h"

#include "DomainGeometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

namespace cm
{

namespace
{

using Vec = Eigen::Vector3d;

int Sign(double value, double tolerance)
{
  return value > tolerance ? 1 : (value < -tolerance ? -1 : 0);
}

// Does the segment p–q cross the closed triangle (a, b, c): its ends strictly on opposite sides of the plane and
// the crossing point inside the triangle or on its boundary? (On a closed surface, passing exactly through an edge
// or a vertex of another part of the surface is a crossing or a contact, never an embedding.)
bool SegmentPiercesTriangle(const Vec& p, const Vec& q, const Vec& a, const Vec& b, const Vec& c, double scale)
{
  const Vec normal = (b - a).cross(c - a);
  const double tolerance = 1e-12 * normal.norm() * scale;
  const int sp = Sign(normal.dot(p - a), tolerance), sq = Sign(normal.dot(q - a), tolerance);
  if (sp == 0 || sq == 0 || sp == sq)
  {
    return false;
  }
  const Vec pq = q - p;
  const double t = 1e-12 * pq.norm() * scale * scale;
  const int s1 = Sign(pq.dot((a - p).cross(b - p)), t);
  const int s2 = Sign(pq.dot((b - p).cross(c - p)), t);
  const int s3 = Sign(pq.dot((c - p).cross(a - p)), t);
  const bool nonNegative = s1 >= 0 && s2 >= 0 && s3 >= 0;
  const bool nonPositive = s1 <= 0 && s2 <= 0 && s3 <= 0;
  return (nonNegative || nonPositive) && (s1 != 0 || s2 != 0 || s3 != 0);
}

// 2D helpers in the plane of a triangle (projection dropping the dominant normal axis).
struct Plane2
{
  int U, V;
  explicit Plane2(const Vec& normal)
  {
    int axis = 0;
    for (int k = 1; k < 3; ++k)
    {
      if (std::abs(normal[k]) > std::abs(normal[axis]))
      {
        axis = k;
      }
    }
    U = (axis + 1) % 3;
    V = (axis + 2) % 3;
  }
  Eigen::Vector2d operator()(const Vec& p) const { return { p[U], p[V] }; }
};

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a[0] * b[1] - a[1] * b[0];
}

// Is direction d strictly inside the convex cone spanned by u and w (angle < π)?
bool StrictlyInsideCone(const Eigen::Vector2d& d, const Eigen::Vector2d& u, const Eigen::Vector2d& w, double tol)
{
  const double orientation = Cross2(u, w);
  if (std::abs(orientation) <= tol)
  {
    return false;
  }
  const double s = orientation > 0 ? 1.0 : -1.0;
  return s * Cross2(u, d) > tol && s * Cross2(d, w) > tol;
}

bool StrictlyInsideTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
  const Eigen::Vector2d& c, double tol)
{
  const double o = Cross2(b - a, c - a);
  const double s = o > 0 ? 1.0 : -1.0;
  return s * Cross2(b - a, p - a) > tol && s * Cross2(c - b, p - b) > tol && s * Cross2(a - c, p - c) > tol;
}

bool SegmentsCrossProperly(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
  const Eigen::Vector2d& d, double tol)
{
  const double d1 = Cross2(b - a, c - a), d2 = Cross2(b - a, d - a);
  const double d3 = Cross2(d - c, a - c), d4 = Cross2(d - c, b - c);
  return ((d1 > tol && d2 < -tol) || (d1 < -tol && d2 > tol)) && ((d3 > tol && d4 < -tol) || (d3 < -tol && d4 > tol));
}

bool TrianglesIntersect(const std::array<int, 3>& ta, const std::array<int, 3>& tb, const std::vector<Vec>& points,
  double scale)
{
  int shared = 0;
  std::array<int, 3> sharedInA{ 0, 0, 0 }, sharedInB{ 0, 0, 0 };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (ta[i] == tb[j])
      {
        ++shared;
        sharedInA[i] = 1;
        sharedInB[j] = 1;
      }
    }
  }
  if (shared == 3)
  {
    return true; // the same triangle twice
  }
  const Vec a[3] = { points[ta[0]], points[ta[1]], points[ta[2]] };
  const Vec b[3] = { points[tb[0]], points[tb[1]], points[tb[2]] };
  const Vec na = (a[1] - a[0]).cross(a[2] - a[0]);
  const Vec nb = (b[1] - b[0]).cross(b[2] - b[0]);
  const double tolA = 1e-10 * na.norm() * scale, tolB = 1e-10 * nb.norm() * scale;
  int sb[3], sa[3];
  bool coplanar = true;
  for (int k = 0; k < 3; ++k)
  {
    sb[k] = Sign(na.dot(b[k] - a[0]), tolA);
    sa[k] = Sign(nb.dot(a[k] - b[0]), tolB);
    coplanar = coplanar && sb[k] == 0;
  }
  if (!coplanar)
  {
    // Quick rejection: all vertices of one strictly on one side of the other's plane (shared ones lie on it).
    auto oneSide = [](const int* s, const std::array<int, 3>& isShared) {
      int positive = 0, negative = 0;
      for (int k = 0; k < 3; ++k)
      {
        if (!isShared[k])
        {
          positive += s[k] > 0;
          negative += s[k] < 0;
        }
      }
      return positive == 0 || negative == 0;
    };
    if (oneSide(sb, sharedInB) || oneSide(sa, sharedInA))
    {
      return false;
    }
    if (shared == 2)
    {
      return false; // non-coplanar triangles on an edge meet only in it
    }
    if (shared == 1)
    {
      // Only the edges opposite the shared vertex can pierce the other triangle.
      int ia = 0, ib = 0;
      while (!sharedInA[ia])
      {
        ++ia;
      }
      while (!sharedInB[ib])
      {
        ++ib;
      }
      return SegmentPiercesTriangle(a[(ia + 1) % 3], a[(ia + 2) % 3], b[0], b[1], b[2], scale) ||
        SegmentPiercesTriangle(b[(ib + 1) % 3], b[(ib + 2) % 3], a[0], a[1], a[2], scale);
    }
    for (int k = 0; k < 3; ++k)
    {
      if (SegmentPiercesTriangle(a[k], a[(k + 1) % 3], b[0], b[1], b[2], scale) ||
        SegmentPiercesTriangle(b[k], b[(k + 1) % 3], a[0], a[1], a[2], scale))
      {
        return true;
      }
    }
    return false;
  }
  // Coplanar: overlap of the interiors in 2D.
  const Plane2 plane(na);
  Eigen::Vector2d p[3], q[3];
  for (int k = 0; k < 3; ++k)
  {
    p[k] = plane(a[k]);
    q[k] = plane(b[k]);
  }
  const double tol = 1e-12 * scale * scale;
  if (shared == 2)
  {
    // Folded onto each other: the two opposite vertices on the same side of the common edge.
    int ja = 0, jb = 0;
    while (sharedInA[ja])
    {
      ++ja;
    }
    while (sharedInB[jb])
    {
      ++jb;
    }
    const Eigen::Vector2d e0 = p[(ja + 1) % 3], e1 = p[(ja + 2) % 3];
    const double sA = Cross2(e1 - e0, p[ja] - e0), sB = Cross2(e1 - e0, q[jb] - e0);
    return (sA > tol && sB > tol) || (sA < -tol && sB < -tol);
  }
  if (shared == 1)
  {
    int ia = 0, ib = 0;
    while (!sharedInA[ia])
    {
      ++ia;
    }
    while (!sharedInB[ib])
    {
      ++ib;
    }
    const Eigen::Vector2d v = p[ia];
    const Eigen::Vector2d u1 = p[(ia + 1) % 3] - v, u2 = p[(ia + 2) % 3] - v;
    const Eigen::Vector2d w1 = q[(ib + 1) % 3] - v, w2 = q[(ib + 2) % 3] - v;
    return StrictlyInsideCone(w1, u1, u2, tol) || StrictlyInsideCone(w2, u1, u2, tol) ||
      StrictlyInsideCone(u1, w1, w2, tol) || StrictlyInsideCone(u2, w1, w2, tol) ||
      StrictlyInsideCone(w1 + w2, u1, u2, tol) || StrictlyInsideCone(u1 + u2, w1, w2, tol);
  }
  for (int i = 0; i < 3; ++i)
  {
    if (StrictlyInsideTriangle(p[i], q[0], q[1], q[2], tol) || StrictlyInsideTriangle(q[i], p[0], p[1], p[2], tol))
    {
      return true;
    }
    for (int j = 0; j < 3; ++j)
    {
      if (SegmentsCrossProperly(p[i], p[(i + 1) % 3], q[j], q[(j + 1) % 3], tol))
      {
        return true;
      }
    }
  }
  return false;
}

} // namespace

std::vector<std::array<int, 2>> FindSelfIntersections(const SurfaceMesh& mesh, size_t maxPairs)
{
  std::vector<int> triangleFace;
  const std::vector<std::array<int, 3>> triangles = TriangulateFaces(mesh, &triangleFace);
  const int numTriangles = static_cast<int>(triangles.size());
  if (numTriangles < 2)
  {
    return {};
  }
  std::vector<Eigen::AlignedBox3d> boxes(numTriangles);
  Eigen::AlignedBox3d all;
  double extent = 0.0;
  for (int t = 0; t < numTriangles; ++t)
  {
    for (int v : triangles[t])
    {
      boxes[t].extend(mesh.Points[v]);
    }
    all.extend(boxes[t]);
    extent += boxes[t].sizes().maxCoeff();
  }
  const double scale = std::max(all.sizes().maxCoeff(), 1e-300);
  // Cells of 1.5 times the mean triangle size (a few triangles each), the grid shifted off round coordinates so
  // that lattice-aligned meshes do not put every triangle on cell boundaries; at most ~32 cells per triangle.
  double cell = std::max(1.5 * extent / numTriangles, scale * 1e-6);
  const double maxCells = 4.0 * numTriangles + 64.0;
  while ((all.sizes() / cell).array().ceil().prod() > maxCells * 8.0)
  {
    cell *= 2.0;
  }
  const Eigen::Vector3d origin = all.min() - Eigen::Vector3d::Constant(0.3711 * cell);
  std::array<std::int64_t, 3> dims;
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(all.sizes()[k] / cell)) + 2);
  }
  auto cellOf = [&](const Eigen::Vector3d& p) {
    std::array<std::int64_t, 3> c;
    for (int k = 0; k < 3; ++k)
    {
      c[k] = std::min<std::int64_t>(dims[k] - 1, std::max<std::int64_t>(0, static_cast<std::int64_t>((p[k] - origin[k]) / cell)));
    }
    return c;
  };
  auto key = [&](const std::array<std::int64_t, 3>& c) { return (c[0] * dims[1] + c[1]) * dims[2] + c[2]; };
  std::vector<std::pair<std::int64_t, int>> entries;
  entries.reserve(4 * static_cast<size_t>(numTriangles));
  std::vector<std::array<std::int64_t, 3>> lo(numTriangles), hi(numTriangles);
  const double margin = 1e-9 * scale;
  for (int t = 0; t < numTriangles; ++t)
  {
    lo[t] = cellOf(boxes[t].min() - Eigen::Vector3d::Constant(margin));
    hi[t] = cellOf(boxes[t].max() + Eigen::Vector3d::Constant(margin));
    for (std::int64_t i = lo[t][0]; i <= hi[t][0]; ++i)
    {
      for (std::int64_t j = lo[t][1]; j <= hi[t][1]; ++j)
      {
        for (std::int64_t k = lo[t][2]; k <= hi[t][2]; ++k)
        {
          entries.push_back({ key({ i, j, k }), t });
        }
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  std::set<std::array<int, 2>> found;
  for (size_t begin = 0; begin < entries.size() && found.size() < maxPairs;)
  {
    size_t end = begin;
    while (end < entries.size() && entries[end].first == entries[begin].first)
    {
      ++end;
    }
    const std::int64_t here = entries[begin].first;
    for (size_t x = begin; x < end; ++x)
    {
      for (size_t y = x + 1; y < end; ++y)
      {
        const int s = entries[x].second, t = entries[y].second;
        // Each pair once: in the first cell of the overlap of their cell ranges.
        std::array<std::int64_t, 3> first;
        for (int k = 0; k < 3; ++k)
        {
          first[k] = std::max(lo[s][k], lo[t][k]);
        }
        if (key(first) != here)
        {
          continue;
        }
        Eigen::AlignedBox3d grown = boxes[s];
        grown.min().array() -= margin;
        grown.max().array() += margin;
        if (!grown.intersects(boxes[t]))
        {
          continue;
        }
        if (TrianglesIntersect(triangles[s], triangles[t], mesh.Points, scale))
        {
          const int fa = triangleFace[s], fb = triangleFace[t];
          found.insert({ std::min(fa, fb), std::max(fa, fb) });
        }
      }
    }
    begin = end;
  }
  return std::vector<std::array<int, 2>>(found.begin(), found.end());
}

} // namespace cm
