// Boundary-aligned quads of a disk whose sharp boundary turns make a rectilinear polygon (BoundaryQuads.h): an
// L-shape, a U, a staircase — convex right-angle corners (one quad) and reflex ones (three quads), with
// #convex − #reflex = 4. Pure C++ (Eigen).
//
// 1. The flat metric with boundary angles π/2 at the convex corners, 3π/2 at the reflex ones and π elsewhere
//    (ComputeConeMetric: discrete conformal, exact angles). A flat disk develops isometrically into the plane, and
//    with these angles its boundary is a rectilinear polygon: side k has the flat length ℓ_k = Σ e^{(u_a+u_b)/2}|ab|
//    over its edges and turns left (convex) or right (reflex) at each corner. This fixes the m − 3 conformal
//    parameters of the polygon that a rectangle's single modulus cannot.
// 2. The side lengths scaled to the target area and rounded to positive integers that still close the polygon
//    (Σ of the signed horizontal and of the vertical lengths 0): corners at integer points.
// 3. The map: u harmonic with u = the side's x on every vertical side, Neumann on the horizontal ones; v likewise
//    (the rectangle's two mixed solves, now with one constant per side). Corners are fixed in both.
// 4. The quads are the unit squares inside the integer polygon: interior lattice points located in the image
//    triangles, side points interpolated along the input boundary, corners the corner vertices themselves.
#include "BoundaryQuadsSteps.h"

#include "ConeMetric.h"

#include <map>

namespace cm
{
namespace boundaryquads
{

namespace
{

constexpr double Pi = 3.14159265358979323846;

const std::array<Eigen::Vector2i, 4> Step{ Eigen::Vector2i(1, 0), Eigen::Vector2i(0, 1), Eigen::Vector2i(-1, 0),
  Eigen::Vector2i(0, -1) };

/// The boundary loop ordered with the surface on its left (counter-clockwise seen from the normal side).
std::vector<int> CounterClockwiseLoop(const MeshTopology& topology, std::vector<int> loop)
{
  const int a = loop[0], b = loop[1];
  const int* v = topology.GetFaces().Begin(BoundaryFace(topology, a, b));
  const int c = v[0] == a ? 0 : v[1] == a ? 1 : 2;
  if (v[(c + 1) % 3] != b)
  {
    std::reverse(loop.begin() + 1, loop.end());
  }
  return loop;
}

/// Rounds x_k (> 0) to integers n_k ≥ 1 with Σ_k sign_k n_k = 0 over the sides of one axis, changing the roundings
/// that cost least.
bool RoundClosed(const std::vector<double>& x, const std::vector<int>& sign, std::vector<int>& n)
{
  n.resize(x.size());
  long residual = 0;
  for (size_t k = 0; k < x.size(); ++k)
  {
    n[k] = std::max(1, static_cast<int>(std::lround(x[k])));
    residual += sign[k] * n[k];
  }
  while (residual != 0)
  {
    // Change one n_k by δ = −sign_k · sgn(residual): the one whose rounding error grows least.
    int best = -1;
    double bestCost = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < x.size(); ++k)
    {
      const int delta = residual > 0 ? -sign[k] : sign[k];
      if (n[k] + delta < 1)
      {
        continue;
      }
      const double cost = std::abs(n[k] + delta - x[k]) - std::abs(n[k] - x[k]);
      if (cost < bestCost)
      {
        bestCost = cost;
        best = static_cast<int>(k);
      }
    }
    if (best < 0)
    {
      return false;
    }
    const int delta = residual > 0 ? -sign[best] : sign[best];
    n[best] += delta;
    residual += sign[best] * delta;
  }
  return true;
}

/// Whether the closed axis-parallel polygon Q_0 … Q_{m−1} is simple: non-adjacent sides share no point.
bool SimplePolygon(const std::vector<Eigen::Vector2i>& q)
{
  const int m = static_cast<int>(q.size());
  auto box = [&](int k, int axis, bool high) {
    const int a = q[k][axis], b = q[(k + 1) % m][axis];
    return high ? std::max(a, b) : std::min(a, b);
  };
  for (int i = 0; i < m; ++i)
  {
    for (int j = i + 1; j < m; ++j)
    {
      if (j == i + 1 || (i == 0 && j == m - 1))
      {
        continue;
      }
      const bool overlap = box(i, 0, false) <= box(j, 0, true) && box(j, 0, false) <= box(i, 0, true) &&
        box(i, 1, false) <= box(j, 1, true) && box(j, 1, false) <= box(i, 1, true);
      if (overlap)
      {
        return false;
      }
    }
  }
  return true;
}

/// Crossings of the ray from (x, y) towards +x with the vertical sides, half-open in y: odd inside. (x, y) must not
/// lie on the polygon.
bool Inside(const std::vector<Eigen::Vector2i>& q, double x, double y)
{
  const int m = static_cast<int>(q.size());
  bool inside = false;
  for (int k = 0; k < m; ++k)
  {
    const Eigen::Vector2i& a = q[k];
    const Eigen::Vector2i& b = q[(k + 1) % m];
    if (a.x() == b.x() && a.x() > x && std::min(a.y(), b.y()) <= y && y < std::max(a.y(), b.y()))
    {
      inside = !inside;
    }
  }
  return inside;
}

/// The side k holding lattice point p in its interior, or −1.
int SideOf(const std::vector<Eigen::Vector2i>& q, const Eigen::Vector2i& p)
{
  const int m = static_cast<int>(q.size());
  for (int k = 0; k < m; ++k)
  {
    const Eigen::Vector2i& a = q[k];
    const Eigen::Vector2i& b = q[(k + 1) % m];
    const bool onX = a.x() == b.x() && p.x() == a.x() && std::min(a.y(), b.y()) < p.y() && p.y() < std::max(a.y(), b.y());
    const bool onY = a.y() == b.y() && p.y() == a.y() && std::min(a.x(), b.x()) < p.x() && p.x() < std::max(a.x(), b.x());
    if (onX || onY)
    {
      return k;
    }
  }
  return -1;
}

/// Steps 1–2: the integer polygon of the corners (positions in `loop`) and its directions.
bool IntegerPolygon(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<int>& loop,
  const std::vector<PolygonCorner>& corners, int target, std::vector<Eigen::Vector2i>& polygon,
  std::vector<int>& direction, std::string& error)
{
  std::vector<Cone> cones;
  for (const PolygonCorner& corner : corners)
  {
    cones.push_back({ loop[corner.Position], corner.Valence });
  }
  ConeMetricOptions metricOptions;
  metricOptions.ComputeHolonomy = metricOptions.ComputeAbelJacobi = false;
  ConeMetric metric;
  if (!ComputeConeMetric(mesh, topology, cones, metricOptions, metric, error))
  {
    error = "the flat metric of the polygon's corners failed: " + error;
    return false;
  }
  const int m = static_cast<int>(corners.size()), n = static_cast<int>(loop.size());
  std::vector<double> length(m, 0.0);
  direction.assign(m, 0);
  Eigen::Vector2d corner(0.0, 0.0);
  double area = 0.0;
  for (int k = 0, d = 0; k < m; ++k)
  {
    direction[k] = d;
    for (int p = corners[k].Position; p != corners[(k + 1) % m].Position; p = (p + 1) % n)
    {
      const int a = loop[p], b = loop[(p + 1) % n];
      length[k] += (mesh.Points[a] - mesh.Points[b]).norm() * std::exp(0.5 * (metric.U[a] + metric.U[b]));
    }
    const Eigen::Vector2d next = corner + length[k] * Step[d].cast<double>();
    area += 0.5 * (corner.x() * next.y() - next.x() * corner.y());
    corner = next;
    d = (d + (corners[(k + 1) % m].Valence == 1 ? 1 : 3)) % 4;
  }
  if (!(area > 0.0))
  {
    error = "the developed polygon has no positive area";
    return false;
  }
  const double scale = std::sqrt(target / area);
  std::array<std::vector<double>, 2> x;
  std::array<std::vector<int>, 2> sign, rounded;
  for (int k = 0; k < m; ++k)
  {
    x[direction[k] % 2].push_back(scale * length[k]);
    sign[direction[k] % 2].push_back(direction[k] < 2 ? 1 : -1);
  }
  if (!RoundClosed(x[0], sign[0], rounded[0]) || !RoundClosed(x[1], sign[1], rounded[1]))
  {
    error = "the polygon's side lengths cannot be rounded to a closed integer polygon";
    return false;
  }
  polygon.assign(m, Eigen::Vector2i(0, 0));
  std::array<int, 2> used{ 0, 0 };
  for (int k = 0; k + 1 < m; ++k)
  {
    const int axis = direction[k] % 2;
    polygon[k + 1] = polygon[k] + rounded[axis][used[axis]++] * Step[direction[k]];
  }
  if (!SimplePolygon(polygon))
  {
    error = "the rounded polygon of the corners overlaps itself (the developed disk is not embedded at this "
            "resolution)";
    return false;
  }
  return true;
}

} // namespace

std::vector<PolygonCorner> RectilinearCorners(const std::vector<int>& loop, const std::vector<double>& turning,
  double tolerance)
{
  std::vector<PolygonCorner> corners;
  int convex = 0, reflex = 0;
  for (int k = 0; k < static_cast<int>(loop.size()); ++k)
  {
    const double kappa = turning[loop[k]];
    if (std::abs(kappa - Pi / 2) < tolerance || std::abs(kappa + Pi / 2) < tolerance)
    {
      const bool isConvex = kappa > 0.0;
      corners.push_back({ k, isConvex ? 1 : 3 });
      (isConvex ? convex : reflex) += 1;
    }
  }
  return reflex >= 1 && convex - reflex == 4 ? corners : std::vector<PolygonCorner>{};
}

bool PolygonDiskQuads(const SurfaceMesh& mesh, const MeshTopology& topology,
  const Eigen::SparseMatrix<double>& laplacian, const BoundaryQuadOptions& options, BoundaryQuadMesh& result,
  std::string& error)
{
  const std::vector<int> loop = CounterClockwiseLoop(topology, topology.BoundaryLoops()[0]);
  const std::vector<PolygonCorner> corners =
    RectilinearCorners(loop, BoundaryTurningAngles(mesh, topology), options.SharpTolerance);
  if (corners.empty())
  {
    error = "the sharp boundary turns do not make a rectilinear polygon with a reflex corner";
    return false;
  }
  std::vector<Eigen::Vector2i> q;
  std::vector<int> direction;
  if (!IntegerPolygon(mesh, topology, loop, corners, options.TargetQuadCount, q, direction, error))
  {
    return false;
  }
  const int m = static_cast<int>(corners.size()), n = static_cast<int>(loop.size());
  std::vector<std::vector<int>> sides(m);
  for (int k = 0; k < m; ++k)
  {
    sides[k] = LoopPath(loop, corners[k].Position, corners[(k + 1) % m].Position);
  }
  // Step 3: u fixed on the vertical sides, v on the horizontal ones.
  const int nv = mesh.NumberOfPoints();
  std::vector<char> fixedU(nv, 0), fixedV(nv, 0);
  MarkUnused(topology, fixedU);
  MarkUnused(topology, fixedV);
  Eigen::VectorXd valuesU = Eigen::VectorXd::Zero(nv), valuesV = Eigen::VectorXd::Zero(nv);
  for (int k = 0; k < m; ++k)
  {
    const bool vertical = direction[k] % 2 == 1;
    for (int v : sides[k])
    {
      (vertical ? fixedU : fixedV)[v] = 1;
      (vertical ? valuesU : valuesV)[v] = vertical ? q[k].x() : q[k].y();
    }
  }
  Eigen::VectorXd u, v;
  if (!SolveFixed(laplacian, fixedU, valuesU, nullptr, u, error) ||
    !SolveFixed(laplacian, fixedV, valuesV, nullptr, v, error))
  {
    return false;
  }
  Eigen::Vector2i lo = q[0], hi = q[0];
  for (const auto& p : q)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d extent = (hi - lo).cast<double>();
  result.EnergyU = u.dot(laplacian * u);
  result.EnergyV = v.dot(laplacian * v);
  result.Modulus = extent.x() / extent.y(); // the bounding box's aspect: a polygon has m − 3 moduli
  result.Map.resize(nv);
  std::vector<Eigen::Vector2d> unit(nv);
  for (int i = 0; i < nv; ++i)
  {
    result.Map[i] = Eigen::Vector2d(u[i], v[i]);
    unit[i] = (result.Map[i] - lo.cast<double>()).cwiseQuotient(extent);
  }
  const ImageLocator locator(ImageTriangles(topology, unit, nullptr, result.MapFlippedTriangles));
  result.NU = hi.x() - lo.x();
  result.NV = hi.y() - lo.y();
  result.SharpCorners = true;
  for (const PolygonCorner& corner : corners)
  {
    (corner.Valence == 1 ? result.SharpCandidates : result.ReflexCandidates) += 1;
  }
  for (int k = 0; k < m; ++k)
  {
    result.Corners.push_back(loop[corners[k].Position]);
    result.CornerQuads.push_back(corners[k].Valence);
    for (size_t p = 1; p < sides[k].size(); ++p)
    {
      const int axis = direction[k] % 2;
      const double step = (axis == 0 ? u : v)[sides[k][p]] - (axis == 0 ? u : v)[sides[k][p - 1]];
      result.NonMonotoneBoundary += step * (direction[k] < 2 ? 1.0 : -1.0) < 0.0 ? 1 : 0;
    }
  }
  // Step 4: the lattice points of the closed polygon, then the unit squares inside it.
  const int width = result.NU + 1;
  std::vector<int> id(static_cast<size_t>(width) * (result.NV + 1), -1);
  PointAdder adder{ mesh, result };
  for (int j = lo.y(); j <= hi.y(); ++j)
  {
    for (int i = lo.x(); i <= hi.x(); ++i)
    {
      const Eigen::Vector2i p(i, j);
      const int before = static_cast<int>(result.Points.size());
      const auto corner = std::find(q.begin(), q.end(), p);
      const int side = corner == q.end() ? SideOf(q, p) : -1;
      if (corner != q.end())
      {
        const int k = static_cast<int>(corner - q.begin());
        const int c = loop[corners[k].Position];
        adder.Add(mesh.Points[c], i, j, BoundaryFace(topology, c, loop[(corners[k].Position + 1) % n]), 0);
      }
      else if (side >= 0)
      {
        const bool vertical = direction[side] % 2 == 1;
        std::vector<double> t;
        for (int w : sides[side])
        {
          t.push_back(vertical ? v[w] : u[w]);
        }
        if (!adder.AddOnPath(topology, sides[side], t, vertical ? j : i, false, i, j, 0))
        {
          error = "the map does not reach a boundary lattice value (degenerate map)";
          return false;
        }
      }
      else if (Inside(q, i, j))
      {
        adder.AddInterior(locator, (Eigen::Vector2d(i, j) - lo.cast<double>()).cwiseQuotient(extent), i, j);
      }
      if (static_cast<int>(result.Points.size()) > before)
      {
        id[static_cast<size_t>(j - lo.y()) * width + (i - lo.x())] = before;
      }
    }
  }
  for (int j = lo.y(); j < hi.y(); ++j)
  {
    for (int i = lo.x(); i < hi.x(); ++i)
    {
      if (!Inside(q, i + 0.5, j + 0.5))
      {
        continue;
      }
      const size_t p = static_cast<size_t>(j - lo.y()) * width + (i - lo.x());
      const std::array<int, 4> quad{ id[p], id[p + 1], id[p + width + 1], id[p + width] };
      if (*std::min_element(quad.begin(), quad.end()) < 0)
      {
        error = "a lattice point of the polygon was not placed";
        return false;
      }
      result.Quads.push_back(quad);
    }
  }
  return true;
}

} // namespace boundaryquads
} // namespace cm
