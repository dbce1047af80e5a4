// The corners and the flat metric of the polygon map (BoundaryQuadsPolygon.h): the loops' corners (sharp turns,
// chosen ones on smooth loops), the linear flat metric of those corners, the holes' orientation from its parallel
// field, and the turning of chosen hole corners until the holes' sides are parallel to the outer loop's. Pure C++.
#include "BoundaryQuadsPolygon.h"

#include "BoundaryQuads.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <limits>

namespace cm
{
namespace boundaryquads
{

namespace
{

constexpr double Pi = 3.14159265358979323846;

/// The 4 reflex corners of a smooth hole: at arc lengths Offset + kP/4 (P its length), each at its nearest loop
/// vertex with the spread towards the exact point (PolygonCorner::Spread).
void ChooseHoleCorners(LoopPolygon& loop)
{
  const int n = static_cast<int>(loop.Vertices.size());
  const std::vector<double>& arc = loop.Arc;
  const double length = arc[n];
  loop.Corners.clear();
  for (int k = 0; k < 4; ++k)
  {
    const double t = std::fmod(std::fmod(loop.Offset + k * length / 4.0, length) + length, length);
    const int next = std::clamp(static_cast<int>(std::lower_bound(arc.begin(), arc.end(), t) - arc.begin()), 1, n);
    const double along = (t - arc[next - 1]) / std::max(arc[next] - arc[next - 1], 1e-300); // in [0, 1]
    const int nearest = along > 0.5 ? next % n : next - 1;
    const double spread = along > 0.5 ? along - 1.0 : along;
    loop.Corners.push_back({ nearest, 3, spread });
  }
  std::sort(loop.Corners.begin(), loop.Corners.end(),
    [](const PolygonCorner& a, const PolygonCorner& b) { return a.Position < b.Position; });
  loop.Corners.erase(std::unique(loop.Corners.begin(), loop.Corners.end(),
                       [](const PolygonCorner& a, const PolygonCorner& b) { return a.Position == b.Position; }),
    loop.Corners.end()); // a loop too short for 4 corners: refused by the caller
}

/// The parallel field of the flat metric (transported along a dual spanning tree), turned so that the outer loop's
/// mean direction is +x: `theta` per face the angle of that field (the developing map's +x) in the face's frame.
/// Each hole gets its Rotation (the deviation of its mean direction from a quarter turn) and the Start direction of
/// its first side.
void OrientHoles(const SurfaceMesh& mesh, const MeshTopology& topology, const MetricContext& context,
  const Eigen::VectorXd& u, std::vector<LoopPolygon>& loops, std::vector<double>& theta)
{
  const std::vector<conegrid::FaceFrame>& frames = context.Frames;
  const Eigen::VectorXd& weights = context.Weights;
  auto firstEdge = [&](const LoopPolygon& loop) { // the first edge after the whole turn of corner 0
    const int n = static_cast<int>(loop.Vertices.size());
    const int from = (loop.Corners[0].Position + (loop.Corners[0].Spread > 0.0 ? 1 : 0)) % n;
    const int a = loop.Vertices[from], b = loop.Vertices[(from + 1) % n];
    return std::make_pair(BoundaryFace(topology, a, b), Eigen::Vector3d(mesh.Points[b] - mesh.Points[a]));
  };
  theta.assign(topology.NumberOfFaces(), 0.0);
  std::vector<char> reached(topology.NumberOfFaces(), 0);
  const auto [start, startEdge] = firstEdge(loops[0]);
  theta[start] = conegrid::AngleInFrame(frames[start], startEdge);
  reached[start] = 1;
  std::deque<int> queue{ start };
  while (!queue.empty())
  {
    const int f = queue.front();
    queue.pop_front();
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      const int left = topology.LeftFace(e), right = topology.RightFace(e);
      const int g = left == f ? right : left;
      if (g < 0 || reached[g])
      {
        continue;
      }
      // Left → right: Levi-Civita (the angle to the shared edge kept) plus ★du.
      const int lo = topology.EdgeVertices(e)[0], hi = topology.EdgeVertices(e)[1];
      const Eigen::Vector3d edge = mesh.Points[hi] - mesh.Points[lo];
      const double transport = conegrid::AngleInFrame(frames[right], edge) -
        conegrid::AngleInFrame(frames[left], edge) + weights[e] * (u[hi] - u[lo]);
      theta[g] = theta[f] + (left == f ? transport : -transport);
      reached[g] = 1;
      queue.push_back(g);
    }
  }
  // Each loop's direction mod π/2: the flat-length-weighted mean of e^{4iφ} over its edges (φ an edge's angle to
  // the field), the edges inside a spread corner left out. A single edge's angle is off by the edge's share of ★du
  // that the transport across the vertex fans does not see, up to 0.2 rad; the mean is not.
  std::vector<double> mean(loops.size(), 0.0);
  for (size_t j = 0; j < loops.size(); ++j)
  {
    const LoopPolygon& loop = loops[j];
    const int n = static_cast<int>(loop.Vertices.size());
    std::vector<char> inside(n, 0); // edge k runs from vertex k to k + 1
    for (const PolygonCorner& corner : loop.Corners)
    {
      inside[corner.Spread > 0.0 ? corner.Position : (corner.Position + n - 1) % n] = corner.Spread != 0.0;
    }
    std::complex<double> sum(0.0, 0.0);
    for (int k = 0; k < n; ++k)
    {
      const int a = loop.Vertices[k], b = loop.Vertices[(k + 1) % n], face = BoundaryFace(topology, a, b);
      const Eigen::Vector3d edge = mesh.Points[b] - mesh.Points[a];
      const double phi = conegrid::AngleInFrame(frames[face], edge) - theta[face];
      sum += inside[k] ? 0.0 : edge.norm() * std::exp(0.5 * (u[a] + u[b])) * std::polar(1.0, 4.0 * phi);
    }
    mean[j] = std::arg(sum) / 4.0;
  }
  for (double& t : theta)
  {
    t += mean[0]; // the outer loop's mean direction is the field's +x
  }
  for (size_t j = 1; j < loops.size(); ++j)
  {
    const double rotation = std::remainder(mean[j] - mean[0], Pi / 2);
    const auto [face, edge] = firstEdge(loops[j]);
    const double turns = (conegrid::AngleInFrame(frames[face], edge) - theta[face] - rotation) / (Pi / 2);
    loops[j].Start = ((static_cast<int>(std::round(turns)) % 4) + 4) % 4;
    loops[j].Rotation = rotation;
  }
}

/// The log conformal factor u of the flat metric with the corners' angles, to first order: L u = κ − K (L the
/// cotan Laplacian, K the angle defects 2π − Σθ inside and the turning π − Σθ on the boundary, κ = ±π/2 at the
/// convex and reflex corners; Σ (κ − K) = 0 by Gauss–Bonnet), one vertex pinned. This is the metric whose connection
/// the transport of OrientHoles (Levi-Civita plus ★du) is: its holonomy around every inner vertex is exactly 0, so
/// the field is the same along any path and the fit's target integrates to the polygons.
bool LinearFlatMetric(const MetricContext& context, const std::vector<LoopPolygon>& loops, Eigen::VectorXd& u,
  std::string& error)
{
  if (!context.Solver->ok())
  {
    error = "the cotan Laplacian could not be factored (not positive definite)";
    return false;
  }
  Eigen::VectorXd rhs = context.MinusK;
  for (const LoopPolygon& loop : loops)
  {
    const int n = static_cast<int>(loop.Vertices.size());
    for (const PolygonCorner& corner : loop.Corners)
    {
      const double kappa = corner.Valence == 1 ? Pi / 2 : -Pi / 2, spread = std::abs(corner.Spread);
      rhs[loop.Vertices[corner.Position]] += (1.0 - spread) * kappa;
      rhs[loop.Vertices[(corner.Position + (corner.Spread > 0.0 ? 1 : n - 1)) % n]] += spread * kappa;
    }
  }
  u = context.Solver->Solve(Eigen::VectorXd::Zero(rhs.size()), &rhs); // the fixed vertices' rhs is not read
  return true;
}

} // namespace

/// Every vertex of every loop's right-angle turns; the outer loop first. A hole with no right-angle turn gets 4
/// chosen reflex corners (a reflex corner on a smooth stretch makes three quads of about 60°, not a flat one as a
/// convex corner would). With 3 or more loops and none an outer polygon, the smooth loop that turns most (the outer
/// circle of a flat plate; ties: the longest) becomes the outer one, with the 4 convex corners of a smooth disk
/// (ChooseDiskCorners; `gridStep` > 0 for its bend rule). Empty when the turns do not make an outer polygon (index
/// 4) and holes (index −4), or make a disk with no reflex corner (the rectangle's case) or a smooth annulus (the
/// cylinder's).
std::vector<LoopPolygon> LoopPolygons(const SurfaceMesh& mesh, const MeshTopology& topology, double tolerance,
  double gridStep, std::string* reason)
{
  auto refuse = [&](const std::string& why) {
    if (reason)
    {
      *reason = why;
    }
    return std::vector<LoopPolygon>();
  };
  const std::vector<double> turning = BoundaryTurningAngles(mesh, topology);
  const int count = static_cast<int>(topology.BoundaryLoops().size());
  std::vector<LoopPolygon> loops(count);
  std::vector<double> total(count, 0.0);
  int outer = -1, reflex = 0;
  for (int l = 0; l < count; ++l)
  {
    LoopPolygon& polygon = loops[l];
    polygon.Loop = l;
    polygon.Vertices = topology.BoundaryLoops()[l]; // follows the faces' orientation: the surface on its left
    polygon.Arc = LoopArc(mesh, polygon.Vertices);
    const int n = static_cast<int>(polygon.Vertices.size());
    for (int k = 0; k < n; ++k)
    {
      const double kappa = turning[polygon.Vertices[k]];
      total[l] += kappa;
      if (std::abs(kappa - Pi / 2) < tolerance || std::abs(kappa + Pi / 2) < tolerance)
      {
        polygon.Corners.push_back({ k, kappa > 0.0 ? 1 : 3 });
        polygon.Index += kappa > 0.0 ? 1 : -1;
        reflex += kappa > 0.0 ? 0 : 1;
      }
    }
    outer = outer < 0 && polygon.Index == 4 ? l : outer;
  }
  if (outer < 0 && count >= 3)
  {
    for (int l = 0; l < count; ++l)
    {
      const bool better = outer < 0 || total[l] > total[outer] + 1e-9 ||
        (std::abs(total[l] - total[outer]) <= 1e-9 && loops[l].Arc.back() > loops[outer].Arc.back());
      outer = loops[l].Corners.empty() && better ? l : outer;
    }
    // Convex corners on a loop that turns concavely overall (a sphere with three small holes) would fold their
    // quads: such a surface needs interior singular vertices, which this map does not make.
    if (outer >= 0 && total[outer] > 0.0)
    {
      int sharp = 0, reflexCandidates = 0;
      bool sharpRule = false;
      const std::array<int, 4> at = ChooseDiskCorners(
        mesh, loops[outer].Vertices, turning, tolerance, sharp, reflexCandidates, sharpRule, gridStep);
      for (int position : at)
      {
        loops[outer].Corners.push_back({ position, 1 });
      }
      std::sort(loops[outer].Corners.begin(), loops[outer].Corners.end(),
        [](const PolygonCorner& a, const PolygonCorner& b) { return a.Position < b.Position; });
      for (size_t k = 1; k < loops[outer].Corners.size(); ++k)
      {
        if (loops[outer].Corners[k].Position == loops[outer].Corners[k - 1].Position)
        {
          return refuse("loop " + std::to_string(outer) + " is too short for 4 corners");
        }
      }
      loops[outer].Index = 4;
      loops[outer].Chosen = true;
    }
    else
    {
      return refuse(outer < 0 ? "no loop is a sharp outer polygon or smooth"
                              : "no loop turns convexly (the one that turns most, loop " + std::to_string(outer) +
            ", turns by " + std::to_string(total[outer]) + " rad): convex corners would fold their quads");
    }
  }
  if (outer < 0)
  {
    return refuse("no loop is an outer polygon (right-angle turns with #convex - #reflex = 4)");
  }
  for (int l = 0; l < count; ++l)
  {
    LoopPolygon& polygon = loops[l];
    if (l != outer && polygon.Corners.empty())
    {
      polygon.Chosen = true;
      ChooseHoleCorners(polygon);
      polygon.Index = -static_cast<int>(polygon.Corners.size());
      reflex += 4;
    }
    if (l != outer && polygon.Index != -4)
    {
      return refuse(polygon.Chosen ? "loop " + std::to_string(l) + " is too short for 4 corners"
                                   : "loop " + std::to_string(l) + "'s right-angle turns give #convex - #reflex = " +
            std::to_string(polygon.Index) + " (a hole needs -4)");
    }
  }
  if (count == 1 && reflex == 0)
  {
    return refuse("a disk with no reflex corner (the rectangle's case)");
  }
  std::swap(loops[0], loops[outer]);
  return loops;
}

/// The flat metric of the corners (LinearFlatMetric) and the holes' orientation (OrientHoles). The chosen corners
/// of a smooth hole are then moved along it until its sides are parallel to the outer loop's: moving them by Δs
/// turns the hole's sides by about −2πΔs / P (a circle's inscribed square; continuous, since a corner lies between
/// vertices), so Offset += Rotation · P / 2π, the direction reversed if the rotation grows; at most 6 such steps
/// (the holes' metrics interact a little), and the best corners seen are kept.
bool TurnChosenHoles(const SurfaceMesh& mesh, const MeshTopology& topology, const MetricContext& context,
  std::vector<LoopPolygon>& loops, Eigen::VectorXd& u, std::vector<double>& theta, std::string& error)
{
  const size_t count = loops.size();
  auto solve = [&]() {
    if (!LinearFlatMetric(context, loops, u, error))
    {
      return false;
    }
    OrientHoles(mesh, topology, context, u, loops, theta);
    return true;
  };
  auto worst = [&]() {
    double rotation = 0.0;
    for (size_t j = 1; j < count; ++j)
    {
      rotation = std::max(rotation, std::abs(loops[j].Rotation));
    }
    return rotation;
  };
  auto place = [&](size_t j, double offset) {
    loops[j].Offset = offset;
    ChooseHoleCorners(loops[j]);
    if (loops[j].Size() != 4)
    {
      error = "loop " + std::to_string(loops[j].Loop) + " is too short for 4 corners";
      return false;
    }
    return true;
  };
  if (!solve())
  {
    return false;
  }
  std::vector<double> best(count), direction(count, 1.0), before(count, Pi);
  std::transform(loops.begin(), loops.end(), best.begin(), [](const LoopPolygon& l) { return l.Offset; });
  double bestWorst = worst();
  bool atBest = true; // the metric and the field in `u`, `theta` are those of the best corners
  for (int iteration = 0; iteration < 6; ++iteration)
  {
    bool turned = false;
    for (size_t j = 1; j < count; ++j)
    {
      LoopPolygon& hole = loops[j];
      if (!hole.Chosen || std::abs(hole.Rotation) < 0.01)
      {
        continue;
      }
      direction[j] *= std::abs(hole.Rotation) > before[j] ? -1.0 : 1.0;
      before[j] = std::abs(hole.Rotation);
      if (!place(j, hole.Offset + direction[j] * hole.Rotation * hole.Arc.back() / (2.0 * Pi)))
      {
        return false;
      }
      turned = true;
    }
    if (!turned)
    {
      break;
    }
    if (!solve())
    {
      return false;
    }
    atBest = worst() < bestWorst;
    if (atBest)
    {
      bestWorst = worst();
      std::transform(loops.begin(), loops.end(), best.begin(), [](const LoopPolygon& l) { return l.Offset; });
    }
  }
  if (atBest)
  {
    return true;
  }
  for (size_t j = 1; j < count; ++j)
  {
    if (loops[j].Chosen && !place(j, best[j]))
    {
      return false;
    }
  }
  return solve();
}

} // namespace boundaryquads
} // namespace cm
