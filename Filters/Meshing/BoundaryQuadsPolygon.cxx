// Boundary-aligned quads of a genus-0 surface whose sharp boundary turns make rectilinear polygons
// (BoundaryQuads.h): an L, a U, a staircase, a frame, a plate with rectangular or round holes. Convex right-angle
// corners get one quad, reflex ones three; the outer loop has #convex − #reflex = 4, every other loop (a hole) −4,
// so that Σ (2 − quads) = 4χ with no interior singular vertex. A hole with no right-angle turn gets 4 reflex
// corners, turned along it until its sides are parallel to the outer loop's. Pure C++ (Eigen).
//
// 1. The flat metric with boundary angles π/2 at the convex corners, 3π/2 at the reflex ones and π elsewhere, to
//    first order (LinearFlatMetric: L u = κ − K). With these angles every loop develops to a rectilinear polygon:
//    side k has the flat length ℓ_k = Σ e^{(u_a+u_b)/2}|ab| over its edges and turns left (convex) or right
//    (reflex) at each corner. This fixes the shape parameters of the polygon that a rectangle's single modulus
//    cannot. The parallel field of the metric (Levi-Civita plus ★du, exact for the linear metric: no holonomy
//    around inner vertices) gives each hole's orientation: its sides are turned by the nearest quarter turns,
//    and what is left (HoleRotationResidual) is spread over the domain by a harmonic twist of the field.
// 2. The side lengths scaled to the target area and rounded to positive integers that still close each polygon
//    (Σ of the signed horizontal and of the vertical lengths 0): corners at integer points.
// 3. The map: U, V fitted in least squares to the gradient of the flat metric's developing map (s e^u times the
//    field and its quarter turn), U fixed to the side's x on every vertical side, V to its y on every horizontal
//    one (on a planar domain the field is constant and this is the rectangle's two mixed harmonic solves). A
//    hole's position is the translation of least fit energy (on a planar domain: zero flux of ∇U through the
//    hole), rounded.
// 4. The quads are the unit squares inside the outer polygon and outside the holes: interior lattice points
//    located in the image triangles, side points interpolated along the input boundary (the side coordinate made
//    monotone), corners the corner vertices themselves.
#include "BoundaryQuadsPolygon.h"

#include <Eigen/Dense>
#include <complex>
#include <deque>

namespace cm
{
namespace boundaryquads
{

namespace
{

constexpr double Pi = 3.14159265358979323846;

const std::array<Eigen::Vector2i, 4> Step{ Eigen::Vector2i(1, 0), Eigen::Vector2i(0, 1), Eigen::Vector2i(-1, 0),
  Eigen::Vector2i(0, -1) };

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

/// Steps 1–2: each loop's flat side lengths, scaled to the target area and rounded to a closed integer polygon
/// from the origin.
bool IntegerPolygons(const SurfaceMesh& mesh, const Eigen::VectorXd& u, int target, std::vector<LoopPolygon>& loops,
  double& scale, std::string& error)
{
  double area = 0.0;
  for (LoopPolygon& loop : loops)
  {
    const int m = loop.Size(), n = static_cast<int>(loop.Vertices.size());
    loop.Length.assign(m, 0.0);
    loop.Direction.assign(m, 0);
    Eigen::Vector2d corner(0.0, 0.0);
    for (int k = 0, d = loop.Start; k < m; ++k)
    {
      loop.Direction[k] = d;
      loop.Sides.push_back(LoopPath(loop.Vertices, loop.Corners[k].Position, loop.Corners[(k + 1) % m].Position));
      for (size_t p = 1; p < loop.Sides[k].size(); ++p)
      {
        const int a = loop.Sides[k][p - 1], b = loop.Sides[k][p];
        loop.Length[k] += (mesh.Points[a] - mesh.Points[b]).norm() * std::exp(0.5 * (u[a] + u[b]));
      }
      const Eigen::Vector2d next = corner + loop.Length[k] * Step[d].cast<double>();
      area += 0.5 * (corner.x() * next.y() - next.x() * corner.y()); // holes run clockwise: negative
      corner = next;
      d = (d + (loop.Corners[(k + 1) % m].Valence == 1 ? 1 : 3)) % 4;
    }
  }
  if (!(area > 0.0))
  {
    error = "the developed polygons enclose no positive area";
    return false;
  }
  scale = std::sqrt(target / area);
  for (LoopPolygon& loop : loops)
  {
    std::array<std::vector<double>, 2> x;
    std::array<std::vector<int>, 2> sign, rounded;
    for (int k = 0; k < loop.Size(); ++k)
    {
      x[loop.Direction[k] % 2].push_back(scale * loop.Length[k]);
      sign[loop.Direction[k] % 2].push_back(loop.Direction[k] < 2 ? 1 : -1);
    }
    if (!RoundClosed(x[0], sign[0], rounded[0]) || !RoundClosed(x[1], sign[1], rounded[1]))
    {
      error = "the side lengths of loop " + std::to_string(loop.Loop) + " cannot be rounded to a closed polygon";
      return false;
    }
    loop.Q.assign(loop.Size(), Eigen::Vector2i(0, 0));
    std::array<int, 2> used{ 0, 0 };
    for (int k = 0; k + 1 < loop.Size(); ++k)
    {
      const int axis = loop.Direction[k] % 2;
      loop.Q[k + 1] = loop.Q[k] + rounded[axis][used[axis]++] * Step[loop.Direction[k]];
    }
  }
  return true;
}

/// Turns the parallel field by a harmonic angle that is each hole's Rotation on that hole and 0 on the outer loop,
/// so that the fit's target is parallel to every side it is held to: the twist between the loops is spread over the
/// domain instead of sheared into the faces along the holes.
bool UntwistField(const MeshTopology& topology, const Eigen::SparseMatrix<double>& laplacian,
  const std::vector<LoopPolygon>& loops, std::vector<double>& theta, std::string& error)
{
  bool twisted = false;
  for (size_t j = 1; j < loops.size(); ++j)
  {
    twisted = twisted || loops[j].Rotation != 0.0;
  }
  if (!twisted)
  {
    return true;
  }
  const int nv = topology.NumberOfVertices();
  std::vector<char> fixed(nv, 0);
  MarkUnused(topology, fixed);
  for (const LoopPolygon& loop : loops)
  {
    for (int w : loop.Vertices)
    {
      fixed[w] = 1;
    }
  }
  const DirichletSolver solver(laplacian, fixed);
  if (!solver.ok())
  {
    error = "the cotan Laplacian with the boundary fixed could not be factored (not positive definite)";
    return false;
  }
  Eigen::VectorXd values = Eigen::VectorXd::Zero(nv);
  for (size_t j = 1; j < loops.size(); ++j)
  {
    for (int w : loops[j].Vertices)
    {
      values[w] = -loops[j].Rotation;
    }
  }
  const Eigen::VectorXd twist = solver.Solve(values);
  const FaceList& faces = topology.GetFaces();
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    theta[f] += (twist[faces.Vertex(f, 0)] + twist[faces.Vertex(f, 1)] + twist[faces.Vertex(f, 2)]) / 3.0;
  }
  return true;
}

/// The right-hand sides of the fit min Σ_f A_f |∇U − a_f|² (and of V, b_f): per vertex i, Σ_f A_f ∇φ_i · a_f with
/// a_f = s e^{u_f} X_f, b_f = s e^{u_f} X_f^⊥, X_f the parallel field of OrientHoles (the developing map's +x):
/// the gradient of the flat metric's developing map scaled to the integer polygons. Near a corner whose angle the
/// map changes (a reflex corner on a smooth stretch: the map ~ z^{3/2}) this follows the flat metric where a harmonic
/// map with rounded side constants would take the generic z^{1/2} and fold.
std::array<Eigen::VectorXd, 2> FitLoad(const SurfaceMesh& mesh, const MeshTopology& topology,
  const std::vector<conegrid::FaceFrame>& frames, const Eigen::VectorXd& u, const std::vector<double>& theta,
  double scale)
{
  std::array<Eigen::VectorXd, 2> load{ Eigen::VectorXd::Zero(mesh.NumberOfPoints()),
    Eigen::VectorXd::Zero(mesh.NumberOfPoints()) };
  const FaceList& faces = topology.GetFaces();
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    const conegrid::FaceFrame& frame = frames[f];
    double mean = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      mean += u[faces.Vertex(f, c)] / 3.0;
    }
    const double size = scale * std::exp(mean);
    const Eigen::Vector2d a = size * Eigen::Vector2d(std::cos(theta[f]), std::sin(theta[f]));
    const Eigen::Vector2d b(-a.y(), a.x());
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector2d d = frame.Q[(c + 2) % 3] - frame.Q[(c + 1) % 3];
      const Eigen::Vector2d gradient = Eigen::Vector2d(-d.y(), d.x()) / (2.0 * frame.Area);
      load[0][faces.Vertex(f, c)] += frame.Area * gradient.dot(a);
      load[1][faces.Vertex(f, c)] += frame.Area * gradient.dot(b);
    }
  }
  return load;
}

/// Step 3 for one coordinate (axis 0: u, fixed on the vertical sides; 1: v, on the horizontal ones): the
/// least-squares fit to the developing map's gradient (`load`, FitLoad) with the sides fixed, the holes'
/// translations of least energy, rounded, applied to their corners; the coordinate per vertex.
bool SolveCoordinate(const MeshTopology& topology, const Eigen::SparseMatrix<double>& laplacian,
  const Eigen::VectorXd& load, int axis, std::vector<LoopPolygon>& loops, Eigen::VectorXd& coordinate,
  std::string& error)
{
  const int nv = topology.NumberOfVertices(), holes = static_cast<int>(loops.size()) - 1;
  std::vector<char> fixed(nv, 0);
  MarkUnused(topology, fixed);
  Eigen::VectorXd values = Eigen::VectorXd::Zero(nv);
  std::vector<Eigen::VectorXd> indicator(holes, Eigen::VectorXd::Zero(nv));
  for (size_t j = 0; j < loops.size(); ++j)
  {
    for (int k = 0; k < loops[j].Size(); ++k)
    {
      if (loops[j].Vertical(k) != (axis == 0))
      {
        continue;
      }
      for (int w : loops[j].Sides[k])
      {
        fixed[w] = 1;
        values[w] = loops[j].Q[k][axis];
        if (j > 0)
        {
          indicator[j - 1][w] = 1.0;
        }
      }
    }
  }
  const DirichletSolver solver(laplacian, fixed);
  if (!solver.ok())
  {
    error = "the cotan Laplacian with the boundary conditions could not be factored (not positive definite)";
    return false;
  }
  coordinate = solver.Solve(values, &load);
  if (holes == 0)
  {
    return true;
  }
  std::vector<Eigen::VectorXd> phi;
  for (const Eigen::VectorXd& one : indicator)
  {
    phi.push_back(solver.Solve(one));
  }
  // E(X) = ½ zᵀ L z − loadᵀ z with z = coordinate + Σ X_j φ_j: G X = Φᵀ (load − L coordinate).
  Eigen::MatrixXd gram(holes, holes);
  Eigen::VectorXd force(holes);
  const Eigen::VectorXd residual = load - laplacian * coordinate;
  for (int i = 0; i < holes; ++i)
  {
    const Eigen::VectorXd lphi = laplacian * phi[i];
    force[i] = phi[i].dot(residual);
    for (int j = 0; j < holes; ++j)
    {
      gram(i, j) = lphi.dot(phi[j]);
    }
  }
  const Eigen::VectorXd shift = gram.ldlt().solve(force);
  for (int j = 0; j < holes; ++j)
  {
    const int t = static_cast<int>(std::lround(shift[j]));
    coordinate += t * phi[j];
    for (Eigen::Vector2i& corner : loops[j + 1].Q)
    {
      corner[axis] += t;
    }
  }
  return true;
}

/// Whether the closed axis-parallel polygons are simple and apart: no two sides that are not consecutive in one
/// polygon share a point.
bool DisjointPolygons(const std::vector<LoopPolygon>& loops)
{
  struct Segment
  {
    Eigen::Vector2i Lo, Hi;
    int Loop, Side;
  };
  std::vector<Segment> segments;
  for (size_t j = 0; j < loops.size(); ++j)
  {
    for (int k = 0; k < loops[j].Size(); ++k)
    {
      segments.push_back(
        { loops[j].Q[k].cwiseMin(loops[j].End(k)), loops[j].Q[k].cwiseMax(loops[j].End(k)), int(j), k });
    }
  }
  for (size_t a = 0; a < segments.size(); ++a)
  {
    for (size_t b = a + 1; b < segments.size(); ++b)
    {
      const Segment &s = segments[a], &t = segments[b];
      const int m = loops[s.Loop].Size();
      const bool consecutive =
        s.Loop == t.Loop && ((s.Side + 1) % m == t.Side || (t.Side + 1) % m == s.Side);
      if (!consecutive && (s.Lo.array() <= t.Hi.array()).all() && (t.Lo.array() <= s.Hi.array()).all())
      {
        return false;
      }
    }
  }
  return true;
}

/// Crossings of the ray from (x, y) towards +x with the vertical sides of `loops` (all, or only loop `only`),
/// half-open in y: odd inside. (x, y) must not lie on a side.
bool Inside(const std::vector<LoopPolygon>& loops, double x, double y, int only = -1)
{
  bool inside = false;
  for (int j = 0; j < static_cast<int>(loops.size()); ++j)
  {
    for (int k = 0; k < loops[j].Size() && (only < 0 || only == j); ++k)
    {
      const Eigen::Vector2i &a = loops[j].Q[k], b = loops[j].End(k);
      if (a.x() == b.x() && a.x() > x && std::min(a.y(), b.y()) <= y && y < std::max(a.y(), b.y()))
      {
        inside = !inside;
      }
    }
  }
  return inside;
}

/// Where lattice point p lies on the polygons: (loop, corner index) or (loop, side index) or (−1, −1).
std::pair<int, int> CornerAt(const std::vector<LoopPolygon>& loops, const Eigen::Vector2i& p)
{
  for (int j = 0; j < static_cast<int>(loops.size()); ++j)
  {
    const auto it = std::find(loops[j].Q.begin(), loops[j].Q.end(), p);
    if (it != loops[j].Q.end())
    {
      return { j, static_cast<int>(it - loops[j].Q.begin()) };
    }
  }
  return { -1, -1 };
}

std::pair<int, int> SideAt(const std::vector<LoopPolygon>& loops, const Eigen::Vector2i& p)
{
  for (int j = 0; j < static_cast<int>(loops.size()); ++j)
  {
    for (int k = 0; k < loops[j].Size(); ++k)
    {
      const Eigen::Vector2i lo = loops[j].Q[k].cwiseMin(loops[j].End(k)), hi = loops[j].Q[k].cwiseMax(loops[j].End(k));
      if ((lo.array() <= p.array()).all() && (p.array() <= hi.array()).all())
      {
        return { j, k };
      }
    }
  }
  return { -1, -1 };
}

/// The side coordinate made monotone between its corners' values (running maximum, or minimum on a side that runs
/// towards −x or −y): near a corner whose angle the map changes much (a reflex corner on a smooth stretch, the map
/// ~ z^{3/2}) the discrete solution can step back along the side, and the side's lattice points must stay in order.
void MonotoneAlongSide(std::vector<double>& t, bool increasing)
{
  const double first = t.front(), last = t.back();
  for (size_t k = 1; k + 1 < t.size(); ++k)
  {
    t[k] = increasing ? std::clamp(std::max(t[k], t[k - 1]), first, last)
                      : std::clamp(std::min(t[k], t[k - 1]), last, first);
  }
}

/// Step 4: the lattice points of the domain and the unit squares inside it.
bool PolygonLattice(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<LoopPolygon>& loops,
  const Eigen::VectorXd& u, const Eigen::VectorXd& v, BoundaryQuadMesh& result, std::string& error)
{
  Eigen::Vector2i lo = loops[0].Q[0], hi = lo;
  for (const Eigen::Vector2i& p : loops[0].Q)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d extent = (hi - lo).cast<double>();
  std::vector<Eigen::Vector2d> unit(topology.NumberOfVertices());
  for (int i = 0; i < topology.NumberOfVertices(); ++i)
  {
    unit[i] = (Eigen::Vector2d(u[i], v[i]) - lo.cast<double>()).cwiseQuotient(extent);
  }
  const ImageLocator locator(ImageTriangles(topology, unit, nullptr, result.MapFlippedTriangles));
  result.NU = hi.x() - lo.x();
  result.NV = hi.y() - lo.y();
  result.Modulus = extent.x() / extent.y(); // the bounding box's aspect: a polygon has more moduli
  const int width = result.NU + 1;
  std::vector<int> id(static_cast<size_t>(width) * (result.NV + 1), -1);
  PointAdder adder{ mesh, result };
  for (int j = lo.y(); j <= hi.y(); ++j)
  {
    for (int i = lo.x(); i <= hi.x(); ++i)
    {
      const Eigen::Vector2i p(i, j);
      const int before = static_cast<int>(result.Points.size());
      const auto [cornerLoop, corner] = CornerAt(loops, p);
      const auto [sideLoop, side] = cornerLoop < 0 ? SideAt(loops, p) : std::make_pair(-1, -1);
      if (cornerLoop >= 0)
      {
        const LoopPolygon& loop = loops[cornerLoop];
        const int position = loop.Corners[corner].Position;
        const int c = loop.Vertices[position];
        adder.Add(mesh.Points[c], i, j,
          BoundaryFace(topology, c, loop.Vertices[(position + 1) % loop.Vertices.size()]), loop.Loop);
      }
      else if (sideLoop >= 0)
      {
        const LoopPolygon& loop = loops[sideLoop];
        const bool vertical = loop.Vertical(side);
        std::vector<double> t;
        for (int w : loop.Sides[side])
        {
          t.push_back(vertical ? v[w] : u[w]);
        }
        MonotoneAlongSide(t, loop.Direction[side] < 2);
        if (!adder.AddOnPath(topology, loop.Sides[side], t, vertical ? j : i, false, i, j, loop.Loop))
        {
          error = "the map does not reach a boundary lattice value (degenerate map)";
          return false;
        }
      }
      else if (Inside(loops, i, j))
      {
        adder.AddInterior(locator, (p - lo).cast<double>().cwiseQuotient(extent), i, j);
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
      if (!Inside(loops, i + 0.5, j + 0.5))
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

} // namespace

bool HasRectilinearLoops(const SurfaceMesh& mesh, const MeshTopology& topology, double tolerance, std::string* reason)
{
  return !LoopPolygons(mesh, topology, tolerance, 0.0, reason).empty();
}

bool PolygonQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& weights,
  const Eigen::SparseMatrix<double>& laplacian, const BoundaryQuadOptions& options, BoundaryQuadMesh& result,
  std::string& error)
{
  std::vector<LoopPolygon> loops = LoopPolygons(mesh, topology, options.SharpTolerance, GridStep(mesh, options));
  if (loops.empty())
  {
    error = "the right-angle boundary turns do not make rectilinear polygons (an outer loop with #convex − "
            "#reflex = 4, holes with −4)";
    return false;
  }
  const MetricContext context(mesh, topology, weights, laplacian, loops[0].Vertices[0]);
  Eigen::VectorXd flat;
  std::vector<double> theta;
  if (!TurnChosenHoles(mesh, topology, context, loops, flat, theta, error))
  {
    return false;
  }
  result.HoleRotationResidual = 0.0;
  for (size_t j = 0; j < loops.size(); ++j)
  {
    result.HoleRotationResidual = std::max(result.HoleRotationResidual, j > 0 ? std::abs(loops[j].Rotation) : 0.0);
    result.ChosenCorners += loops[j].Chosen ? loops[j].Size() : 0;
  }
  Eigen::VectorXd u, v;
  double scale = 1.0;
  if (!IntegerPolygons(mesh, flat, options.TargetQuadCount, loops, scale, error))
  {
    return false;
  }
  if (!UntwistField(topology, laplacian, loops, theta, error))
  {
    return false;
  }
  const std::array<Eigen::VectorXd, 2> load = FitLoad(mesh, topology, context.Frames, flat, theta, scale);
  if (!SolveCoordinate(topology, laplacian, load[0], 0, loops, u, error) ||
    !SolveCoordinate(topology, laplacian, load[1], 1, loops, v, error))
  {
    return false;
  }
  if (!DisjointPolygons(loops))
  {
    error = "the rounded polygons of the corners overlap (the developed surface is not embedded at this "
            "resolution)";
    return false;
  }
  for (size_t j = 1; j < loops.size(); ++j)
  {
    bool nested = false;
    for (size_t i = 1; i < loops.size(); ++i)
    {
      nested = nested || (i != j && Inside(loops, loops[j].Q[0].x(), loops[j].Q[0].y(), int(i)));
    }
    if (!Inside(loops, loops[j].Q[0].x(), loops[j].Q[0].y(), 0) || nested)
    {
      error = "the rounded hole of loop " + std::to_string(loops[j].Loop) + " is not inside the outer polygon";
      return false;
    }
  }
  result.EnergyU = u.dot(laplacian * u);
  result.EnergyV = v.dot(laplacian * v);
  result.Map.resize(mesh.NumberOfPoints());
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    result.Map[i] = Eigen::Vector2d(u[i], v[i]);
  }
  result.SharpCorners = result.ChosenCorners == 0;
  result.PolygonMap = true;
  for (const LoopPolygon& loop : loops)
  {
    for (int k = 0; k < loop.Size(); ++k)
    {
      result.Corners.push_back(loop.Vertices[loop.Corners[k].Position]);
      result.CornerQuads.push_back(loop.Corners[k].Valence);
      (loop.Corners[k].Valence == 1 ? result.SharpCandidates : result.ReflexCandidates) += 1;
      for (size_t p = 1; p < loop.Sides[k].size(); ++p)
      {
        const Eigen::VectorXd& along = loop.Vertical(k) ? v : u;
        const double step = along[loop.Sides[k][p]] - along[loop.Sides[k][p - 1]];
        result.NonMonotoneBoundary += step * (loop.Direction[k] < 2 ? 1.0 : -1.0) < 0.0 ? 1 : 0;
      }
    }
  }
  return PolygonLattice(mesh, topology, loops, u, v, result, error);
}

} // namespace boundaryquads
} // namespace cm
