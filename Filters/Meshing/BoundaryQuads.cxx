#include "BoundaryQuads.h"
#include "BoundaryQuadsSteps.h"

#include "CotanOperators.h"
#include "DomainGeometry.h"
#include "QuadSurfaceRelaxation.h"
#include "SparseCholesky.h"
#include "Timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

namespace cm
{

using namespace boundaryquads;

namespace
{

constexpr double Pi = 3.14159265358979323846;

/// The lattice, given in the flat domain's frame (x = M u), pulled back through the density-equalizing warp of
/// that domain when area balancing is asked for (DensityEqualizingWarp; y periodic with `period` > 0: the annulus's
/// cylinder), then brought to the map's frame (u = x / M). The conformal map stays; lattice points gather where it
/// shrinks the surface, and the coordinates `held` keep their values (points on the sides or loops).
bool PullBackLattice(const SurfaceMesh& mesh, const MeshTopology& topology, const std::array<std::vector<char>, 2>& fixed,
  double balance, double period, BoundaryQuadMesh& result, const std::vector<std::array<bool, 2>>& held,
  std::vector<Eigen::Vector2d>& lattice, std::string& error)
{
  if (balance > 0.0)
  {
    std::vector<Eigen::Vector2d> domain(result.Map);
    for (Eigen::Vector2d& x : domain)
    {
      x.x() *= result.Modulus;
    }
    DensityFlowOptions flow;
    flow.PeriodY = period;
    DensityEqualizingWarp warp;
    if (!warp.Build(topology.GetFaces(), mesh.Points, domain, fixed, std::min(balance, 1.0), flow, error))
    {
      return false;
    }
    warp.Pullback(lattice, held);
    result.AreaBalanceIterations = warp.NumberOfSteps();
  }
  for (Eigen::Vector2d& x : lattice)
  {
    x.x() /= result.Modulus;
  }
  return true;
}

/// The lattice (i / nu, j / nv) of the unit square, pulled back through the density-equalizing warp of the disk's
/// rectangle [0, M] × [0, 1] when area balancing is asked for (DensityEqualizingWarp): the conformal map stays, and
/// lattice points gather where it shrinks the surface. Points on the sides stay on them.
bool DiskLattice(const SurfaceMesh& mesh, const MeshTopology& topology, const std::array<std::vector<char>, 2>& fixed,
  double balance, BoundaryQuadMesh& result, std::vector<Eigen::Vector2d>& lattice, std::string& error)
{
  const int nu = result.NU, nv = result.NV;
  lattice.resize((nu + 1) * (nv + 1));
  std::vector<std::array<bool, 2>> held(lattice.size());
  for (int j = 0; j <= nv; ++j)
  {
    for (int i = 0; i <= nu; ++i)
    {
      lattice[j * (nu + 1) + i] = Eigen::Vector2d(result.Modulus * i / nu, double(j) / nv);
      held[j * (nu + 1) + i] = { i == 0 || i == nu, j == 0 || j == nv };
    }
  }
  return PullBackLattice(mesh, topology, fixed, balance, 0.0, result, held, lattice, error);
}

bool DiskQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::SparseMatrix<double>& laplacian,
  const BoundaryQuadOptions& options, BoundaryQuadMesh& result, std::string& error)
{
  const std::vector<int>& loop = topology.BoundaryLoops()[0];
  const int n = static_cast<int>(loop.size());
  const std::vector<double> turning = BoundaryTurningAngles(mesh, topology);
  std::array<int, 4> at{};
  if (options.Corners[0] >= 0 && options.Corners[1] >= 0 && options.Corners[2] >= 0 && options.Corners[3] >= 0)
  {
    for (int k = 0; k < 4; ++k)
    {
      const auto it = std::find(loop.begin(), loop.end(), options.Corners[k]);
      if (it == loop.end())
      {
        error = "corner vertex " + std::to_string(options.Corners[k]) + " is not on the boundary";
        return false;
      }
      at[k] = static_cast<int>(it - loop.begin());
    }
    const int s = at[0];
    for (int k = 1; k < 4; ++k)
    {
      if ((at[k] - s + n) % n <= (at[k - 1] - s + n) % n)
      {
        error = "the 4 corners must be distinct and in boundary order";
        return false;
      }
    }
  }
  else
  {
    at = ChooseDiskCorners(mesh, loop, turning, options.SharpTolerance, result.SharpCandidates,
      result.ReflexCandidates, result.SharpCorners, GridStep(mesh, options), &result.BendCorners);
  }
  for (int k = 0; k < 4; ++k)
  {
    result.Corners.push_back(loop[at[k]]);
    result.CornerQuads.push_back(1);
  }
  std::array<std::vector<int>, 4> sides;
  for (int k = 0; k < 4; ++k)
  {
    sides[k] = LoopPath(loop, at[k], at[(k + 1) % 4]);
  }
  // u = 0 on side 3, 1 on side 1; v = 0 on side 0, 1 on side 2; Neumann elsewhere.
  const int nv = mesh.NumberOfPoints();
  std::vector<char> fixedU(nv, 0), fixedV(nv, 0);
  MarkUnused(topology, fixedU);
  MarkUnused(topology, fixedV);
  Eigen::VectorXd valuesU = Eigen::VectorXd::Zero(nv), valuesV = Eigen::VectorXd::Zero(nv);
  for (int k = 0; k < 4; ++k)
  {
    for (int v : sides[k])
    {
      (k % 2 == 1 ? fixedU : fixedV)[v] = 1;
      (k % 2 == 1 ? valuesU : valuesV)[v] = (k == 1 || k == 2) ? 1.0 : 0.0;
    }
  }
  Eigen::VectorXd u, v;
  if (!SolveFixed(laplacian, fixedU, valuesU, nullptr, u, error) ||
    !SolveFixed(laplacian, fixedV, valuesV, nullptr, v, error))
  {
    return false;
  }
  result.EnergyU = u.dot(laplacian * u);
  result.EnergyV = v.dot(laplacian * v);
  result.Modulus = std::sqrt(result.EnergyV / result.EnergyU);
  result.Map.resize(nv);
  for (int i = 0; i < nv; ++i)
  {
    result.Map[i] = Eigen::Vector2d(u[i], v[i]);
  }
  const ImageLocator locator(ImageTriangles(topology, result.Map, nullptr, result.MapFlippedTriangles));

  const std::array<int, 2> counts = options.Counts[0] > 0 && options.Counts[1] > 0
    ? options.Counts
    : BoundaryQuadCounts(result.Modulus, options.TargetQuadCount, 1);
  result.NU = counts[0];
  result.NV = counts[1];
  // The side coordinate along each side: u on 0 and 2, v on 1 and 3; and whether it runs backwards anywhere.
  std::array<std::vector<double>, 4> t;
  for (int k = 0; k < 4; ++k)
  {
    const Eigen::VectorXd& coordinate = k % 2 == 0 ? u : v;
    const double direction = k < 2 ? 1.0 : -1.0;
    for (size_t m = 0; m < sides[k].size(); ++m)
    {
      t[k].push_back(coordinate[sides[k][m]]);
      if (m > 0 && direction * (t[k][m] - t[k][m - 1]) < 0.0)
      {
        ++result.NonMonotoneBoundary;
      }
    }
  }
  std::vector<Eigen::Vector2d> lattice;
  if (!DiskLattice(mesh, topology, { fixedU, fixedV }, options.AreaBalance, result, lattice, error))
  {
    return false;
  }
  PointAdder adder{ mesh, result };
  const int nu = result.NU, nvv = result.NV;
  for (int j = 0; j <= nvv; ++j)
  {
    for (int i = 0; i <= nu; ++i)
    {
      const double s = lattice[j * (nu + 1) + i].x(), r = lattice[j * (nu + 1) + i].y();
      const int corner = (j == 0 && i == 0) ? 0 : (j == 0 && i == nu) ? 1 : (j == nvv && i == nu) ? 2
        : (j == nvv && i == 0) ? 3 : -1;
      bool placed = true;
      if (corner >= 0)
      {
        const int c = loop[at[corner]];
        adder.Add(mesh.Points[c], i, j, BoundaryFace(topology, c, loop[(at[corner] + 1) % n]), 0);
      }
      else if (j == 0 || j == nvv)
      {
        placed = adder.AddOnPath(topology, sides[j == 0 ? 0 : 2], t[j == 0 ? 0 : 2], s, false, i, j, 0);
      }
      else if (i == 0 || i == nu)
      {
        placed = adder.AddOnPath(topology, sides[i == nu ? 1 : 3], t[i == nu ? 1 : 3], r, false, i, j, 0);
      }
      else
      {
        adder.AddInterior(locator, lattice[j * (nu + 1) + i], i, j);
      }
      if (!placed)
      {
        error = "the map does not reach a boundary lattice value (degenerate map)";
        return false;
      }
    }
  }
  for (int j = 0; j < nvv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const int p = j * (nu + 1) + i;
      result.Quads.push_back({ p, p + 1, p + nu + 2, p + nu + 1 });
    }
  }
  return true;
}

/// The closed integer 1-form dual to a shortest face path from loop `from` to loop `to`: ±1 on the edges it
/// crosses (including the two boundary edges where it starts and ends), 0 elsewhere; period ±1 around the core.
Eigen::VectorXd DualPathForm(const MeshTopology& topology, const std::vector<int>& edgeLoop, int from, int to)
{
  const int nf = topology.NumberOfFaces();
  std::vector<int> parentFace(nf, -2), parentEdge(nf, -1), queue;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (edgeLoop[e] == from)
    {
      const int f = topology.GetEdgeSide(e, 0).Face;
      if (parentFace[f] == -2)
      {
        parentFace[f] = -1;
        parentEdge[f] = e;
        queue.push_back(f);
      }
    }
  }
  Eigen::VectorXd omega = Eigen::VectorXd::Zero(topology.NumberOfEdges());
  for (size_t head = 0; head < queue.size(); ++head)
  {
    const int f = queue[head];
    for (int c = 0; c < topology.GetFaces().Degree(f); ++c)
    {
      const int e = topology.FaceEdge(f, c);
      if (edgeLoop[e] == to)
      {
        // Exit through e; then enter each face of the path through its parent edge.
        omega[e] = topology.LeftFace(e) == f ? 1.0 : -1.0;
        for (int g = f; g >= 0; g = parentFace[g])
        {
          omega[parentEdge[g]] = topology.LeftFace(parentEdge[g]) == g ? -1.0 : 1.0;
        }
        return omega;
      }
      if (topology.IsBoundaryEdge(e))
      {
        continue;
      }
      const int other = topology.LeftFace(e) == f ? topology.RightFace(e) : topology.LeftFace(e);
      if (other >= 0 && parentFace[other] == -2)
      {
        parentFace[other] = f;
        parentEdge[other] = e;
        queue.push_back(other);
      }
    }
  }
  return omega;
}

/// The annulus's lattice (i / nu, j / nv), pulled back through the density-equalizing warp of its flat cylinder
/// [0, M] × R/Z (periodic in v) when area balancing is asked for; points on the loops stay on them.
bool AnnulusLattice(const SurfaceMesh& mesh, const MeshTopology& topology, double balance, BoundaryQuadMesh& result,
  std::vector<Eigen::Vector2d>& lattice, std::string& error)
{
  const int nu = result.NU, nv = result.NV;
  lattice.resize((nu + 1) * nv);
  std::vector<std::array<bool, 2>> held(lattice.size());
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i <= nu; ++i)
    {
      lattice[j * (nu + 1) + i] = Eigen::Vector2d(result.Modulus * i / nu, double(j) / nv);
      held[j * (nu + 1) + i] = { i == 0 || i == nu, false };
    }
  }
  std::array<std::vector<char>, 2> fixed{ std::vector<char>(mesh.NumberOfPoints(), 0),
    std::vector<char>(mesh.NumberOfPoints(), 0) };
  for (const std::vector<int>& loop : topology.BoundaryLoops())
  {
    for (int b : loop)
    {
      fixed[0][b] = 1; // u is 0 or 1 on the loops
    }
  }
  return PullBackLattice(mesh, topology, fixed, balance, 1.0, result, held, lattice, error);
}

/// The annulus's map onto the flat cylinder [0, 1] × R/Z and its lattice.
bool AnnulusQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& weights,
  const Eigen::SparseMatrix<double>& laplacian, const BoundaryQuadOptions& options, BoundaryQuadMesh& result,
  std::string& error)
{
  const auto& loops = topology.BoundaryLoops();
  auto closed = [&](int l) {
    std::vector<int> path = loops[l];
    path.push_back(path.front());
    return path;
  };
  const int inner = PathLength(mesh, closed(1)) < PathLength(mesh, closed(0)) ? 1 : 0, outer = 1 - inner;
  const int nv = mesh.NumberOfPoints();
  std::vector<char> fixed(nv, 0);
  MarkUnused(topology, fixed);
  Eigen::VectorXd values = Eigen::VectorXd::Zero(nv);
  std::vector<int> edgeLoop(topology.NumberOfEdges(), -1);
  for (int l = 0; l < 2; ++l)
  {
    const std::vector<int> path = closed(l);
    for (size_t k = 0; k + 1 < path.size(); ++k)
    {
      edgeLoop[topology.FindEdge(path[k], path[k + 1])] = l;
      fixed[path[k]] = 1;
      values[path[k]] = l == outer ? 1.0 : 0.0;
    }
  }
  Eigen::VectorXd u;
  if (!SolveFixed(laplacian, fixed, values, nullptr, u, error))
  {
    return false;
  }
  // The conjugate: h = ω + df co-closed, L f = −δω, one vertex pinned (Neumann on both loops).
  const Eigen::VectorXd omega = DualPathForm(topology, edgeLoop, inner, outer);
  const Eigen::VectorXd source = -CotanCodifferential(topology, weights, omega).col(0);
  std::vector<char> pinned(nv, 0);
  MarkUnused(topology, pinned);
  pinned[loops[0][0]] = 1;
  Eigen::VectorXd f;
  if (!SolveFixed(laplacian, pinned, Eigen::VectorXd::Zero(nv), &source, f, error))
  {
    return false;
  }
  Eigen::VectorXd h = omega;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    h[e] += f[topology.EdgeVertices(e)[1]] - f[topology.EdgeVertices(e)[0]];
  }
  result.EnergyU = u.dot(laplacian * u);
  result.EnergyV = (weights.array() * h.array().square()).sum();
  result.Modulus = std::sqrt(result.EnergyV / result.EnergyU);
  result.Map.resize(nv);
  for (int i = 0; i < nv; ++i)
  {
    result.Map[i] = Eigen::Vector2d(u[i], f[i] - std::floor(f[i]));
  }
  int flipped = 0;
  ImageTriangles(topology, result.Map, &h, flipped);
  if (2 * flipped > topology.NumberOfFaces())
  {
    h = -h; // v runs the other way round: orientation-preserving (u, v)
    for (int i = 0; i < nv; ++i)
    {
      result.Map[i].y() = -f[i] - std::floor(-f[i]);
    }
  }
  const ImageLocator locator(ImageTriangles(topology, result.Map, &h, result.MapFlippedTriangles));

  const std::array<int, 2> counts = options.Counts[0] > 0 && options.Counts[1] > 0
    ? options.Counts
    : BoundaryQuadCounts(result.Modulus, options.TargetQuadCount, 3);
  result.NU = counts[0];
  result.NV = std::max(3, counts[1]);
  std::array<std::vector<int>, 2> paths{ closed(inner), closed(outer) };
  std::array<std::vector<double>, 2> t;
  for (int s = 0; s < 2; ++s)
  {
    t[s].push_back(result.Map[paths[s][0]].y());
    for (size_t k = 0; k + 1 < paths[s].size(); ++k)
    {
      t[s].push_back(t[s].back() + Along(topology, h, paths[s][k], paths[s][k + 1]));
    }
  }
  std::vector<Eigen::Vector2d> lattice;
  if (!AnnulusLattice(mesh, topology, options.AreaBalance, result, lattice, error))
  {
    return false;
  }
  PointAdder adder{ mesh, result };
  const int nu = result.NU, nvv = result.NV;
  for (int j = 0; j < nvv; ++j)
  {
    for (int i = 0; i <= nu; ++i)
    {
      const double s = lattice[j * (nu + 1) + i].x(), r = lattice[j * (nu + 1) + i].y();
      if (i == 0 || i == nu)
      {
        const int side = i == 0 ? 0 : 1;
        if (!adder.AddOnPath(topology, paths[side], t[side], r, true, i, j, side == 0 ? inner : outer))
        {
          error = "the conjugate does not wind once around a boundary loop (degenerate map)";
          return false;
        }
      }
      else
      {
        adder.AddInterior(locator, Eigen::Vector2d(s, r), i, j);
      }
    }
  }
  for (int j = 0; j < nvv; ++j)
  {
    const int next = (j + 1) % nvv;
    for (int i = 0; i < nu; ++i)
    {
      const int p = j * (nu + 1) + i, q = next * (nu + 1) + i;
      result.Quads.push_back({ p, p + 1, q + 1, q });
    }
  }
  return true;
}

/// Valences, the formula, boundary loops and folds of the quads.
} // namespace

int boundaryquads::CountFoldedQuads(const SurfaceMesh& mesh, const BoundaryQuadMesh& quads)
{
  int folded = 0;
  for (const auto& q : quads.Quads)
  {
    bool any = false;
    for (int c = 0; c < 4 && !any; ++c)
    {
      const Eigen::Vector3d& p = quads.Points[q[c]];
      const Eigen::Vector3d n = (quads.Points[q[(c + 1) % 4]] - p).cross(quads.Points[q[(c + 3) % 4]] - p);
      const int* v = mesh.Faces.Begin(quads.PointFace[q[c]]);
      any = n.dot((mesh.Points[v[1]] - mesh.Points[v[0]]).cross(mesh.Points[v[2]] - mesh.Points[v[0]])) < 0.0;
    }
    folded += any ? 1 : 0;
  }
  return folded;
}

namespace
{

void CheckQuads(const SurfaceMesh& mesh, BoundaryQuadMesh& result)
{
  const int np = static_cast<int>(result.Points.size());
  std::map<std::pair<int, int>, int> edges;
  for (const auto& q : result.Quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      ++edges[{ std::min(q[c], q[(c + 1) % 4]), std::max(q[c], q[(c + 1) % 4]) }];
    }
  }
  result.Valence.assign(np, 0);
  std::vector<int> boundaryEdges(np, 0);
  UnionFind components(np);
  for (const auto& [edge, count] : edges)
  {
    ++result.Valence[edge.first];
    ++result.Valence[edge.second];
    if (count == 1)
    {
      ++boundaryEdges[edge.first];
      ++boundaryEdges[edge.second];
      components.Union(edge.first, edge.second);
    }
  }
  result.IsCorner.assign(np, 0);
  result.FormulaSum = 0;
  result.InteriorSingular = result.BoundarySingular = 0; // counted afresh (RelaxFolds checks again)
  bool loopsOk = true;
  std::map<int, int> loopOfComponent;
  for (int p = 0; p < np; ++p)
  {
    const bool boundary = boundaryEdges[p] > 0;
    const int k = result.Valence[p];
    result.FormulaSum += boundary ? 3 - k : 4 - k;
    result.InteriorSingular += !boundary && k != 4 ? 1 : 0;
    result.BoundarySingular += boundary && k != 3 ? 1 : 0;
    result.IsCorner[p] = boundary && k != 3 ? 1 : 0; // convex (2) and reflex (4) corners
    if (boundary)
    {
      const auto [it, inserted] = loopOfComponent.emplace(components.Find(p), result.PointLoop[p]);
      loopsOk = loopsOk && boundaryEdges[p] == 2 && result.PointLoop[p] >= 0 && it->second == result.PointLoop[p];
    }
    else
    {
      loopsOk = loopsOk && result.PointLoop[p] < 0;
    }
  }
  result.QuadBoundaryLoops = static_cast<int>(loopOfComponent.size());
  std::vector<int> loopsSeen;
  for (const auto& entry : loopOfComponent)
  {
    loopsSeen.push_back(entry.second);
  }
  std::sort(loopsSeen.begin(), loopsSeen.end());
  loopsOk = loopsOk && result.QuadBoundaryLoops == result.BoundaryLoops &&
    std::unique(loopsSeen.begin(), loopsSeen.end()) == loopsSeen.end();
  result.ClosedBoundaryLoops = loopsOk;
  result.FormulaHolds = result.FormulaSum == 4 * result.EulerCharacteristic;
  result.FoldedQuads = CountFoldedQuads(mesh, result);
}

// General domains: whether the singular points are exactly the expected ones (the form's zeros, or the corner
// cones), with their valences.
void CheckFormSingularities(const SurfaceMesh& mesh, BoundaryQuadMesh& result)
{
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : mesh.Points)
  {
    box.extend(p);
  }
  const double tolerance = 1e-9 * box.diagonal().norm();
  int singular = 0;
  for (size_t p = 0; p < result.Points.size(); ++p)
  {
    singular += result.Valence[p] != (result.PointLoop[p] >= 0 ? 3 : 4) ? 1 : 0;
  }
  bool ok = singular == static_cast<int>(result.SingularPoints.size());
  for (size_t z = 0; z < result.SingularPoints.size() && ok; ++z)
  {
    bool found = false;
    for (size_t p = 0; p < result.Points.size() && !found; ++p)
    {
      found = (result.Points[p] - result.SingularPoints[z]).norm() <= tolerance &&
        result.Valence[p] == result.SingularValences[z];
    }
    ok = found;
  }
  result.SingularAtZeros = ok;
}

// General domains: the boundary points that are not of valence 3 (the boundary zeros of the form, with 2(m + 1)
// quads) as corners, by the input vertex they sit on.
void MarkFormCorners(const SurfaceMesh& mesh, BoundaryQuadMesh& result)
{
  result.Corners.clear();
  result.CornerQuads.clear();
  for (int p = 0; p < static_cast<int>(result.Points.size()); ++p)
  {
    if (!result.IsCorner[p])
    {
      continue;
    }
    const int* v = mesh.Faces.Begin(result.PointFace[p]);
    int vertex = v[0];
    for (int c = 1; c < 3; ++c)
    {
      if ((mesh.Points[v[c]] - result.Points[p]).norm() < (mesh.Points[vertex] - result.Points[p]).norm())
      {
        vertex = v[c];
      }
    }
    result.Corners.push_back(vertex);
    result.CornerQuads.push_back(result.Valence[p] - 1);
  }
}

// BoundaryQuadOptions::FoldRelaxation: the interior points of folded quads and their neighbours move on the
// surface (QuadSurfaceRelaxation::UnfoldSweep, the cube-map quads' rule). The boundary points stay where the map
// put them, on the input boundary. The checks are run again.
void RelaxFolds(const SurfaceMesh& mesh, const BoundaryQuadOptions& options, BoundaryQuadMesh& result)
{
  result.FoldedQuadsBeforeRelaxation = result.FoldedQuads;
  if (options.FoldRelaxation <= 0)
  {
    return;
  }
  const std::vector<std::array<int, 3>> triangles = TriangulateFaces(mesh);
  std::vector<Eigen::Vector3d> bary(result.Points.size());
  for (size_t p = 0; p < result.Points.size(); ++p)
  {
    const auto& t = triangles[result.PointFace[p]];
    ClosestPointOnTriangle(result.Points[p], mesh.Points[t[0]], mesh.Points[t[1]], mesh.Points[t[2]], bary[p]);
  }
  QuadSurfaceRelaxation moves(mesh.Points, triangles, result.Quads, result.Points, result.PointFace, bary);
  // The boundary points stay, and so do the interior singular points (the zeros of the double's quads).
  std::vector<char> fixed(result.Points.size(), 0);
  for (size_t p = 0; p < fixed.size(); ++p)
  {
    fixed[p] = result.PointLoop[p] >= 0 || (p < result.Valence.size() && result.Valence[p] != 4) ? 1 : 0;
  }
  result.RelaxationIterations = moves.Unfold(fixed, options.FoldRelaxation, true);
  CheckQuads(mesh, result);
}

// Boundary ears: triangles whose three vertices all lie on the boundary. With Dirichlet data on the boundary they
// can map to a segment (all three on one side of the rectangle, or on one loop of the annulus), which no weights
// change. Each gets one of its interior edges split at the midpoint (a new interior vertex; the surface, a
// piecewise-linear one, is unchanged), an edge chosen so that no face has two split edges; `parent` maps the
// refined faces back. Returns false when there is no ear.
bool SplitBoundaryEars(const SurfaceMesh& mesh, const MeshTopology& topology, SurfaceMesh& refined,
  std::vector<int>& parent)
{
  const FaceList& faces = topology.GetFaces();
  std::vector<char> onBoundary(mesh.NumberOfPoints(), 0);
  for (const auto& loop : topology.BoundaryLoops())
  {
    for (int v : loop)
    {
      onBoundary[v] = 1;
    }
  }
  std::vector<int> splitEdgeOfFace(faces.Size(), -1);
  std::vector<int> split; // edges
  for (int f = 0; f < faces.Size(); ++f)
  {
    const int* t = faces.Begin(f);
    if (!(onBoundary[t[0]] && onBoundary[t[1]] && onBoundary[t[2]]) || splitEdgeOfFace[f] >= 0)
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      const int left = topology.LeftFace(e), right = topology.RightFace(e);
      if (left >= 0 && right >= 0 && splitEdgeOfFace[left] < 0 && splitEdgeOfFace[right] < 0)
      {
        splitEdgeOfFace[left] = splitEdgeOfFace[right] = e;
        split.push_back(e);
        break;
      }
    }
  }
  if (split.empty())
  {
    return false;
  }
  refined.Points = mesh.Points;
  refined.Faces = FaceList();
  std::map<int, int> midpoint;
  for (int e : split)
  {
    const auto& ev = topology.EdgeVertices(e);
    midpoint[e] = static_cast<int>(refined.Points.size());
    refined.Points.push_back(0.5 * (mesh.Points[ev[0]] + mesh.Points[ev[1]]));
  }
  parent.clear();
  for (int f = 0; f < faces.Size(); ++f)
  {
    const int* t = faces.Begin(f);
    const int e = splitEdgeOfFace[f];
    int c = 0;
    while (e >= 0 && topology.FaceEdge(f, c) != e)
    {
      ++c;
    }
    if (e < 0)
    {
      refined.Faces.Add({ t[0], t[1], t[2] });
      parent.push_back(f);
      continue;
    }
    // Edge (t[c], t[c+1]) split at m: (t[c], m, t[c+2]) and (m, t[c+1], t[c+2]), orientation kept.
    const int a = t[c], b = t[(c + 1) % 3], d = t[(c + 2) % 3], m = midpoint[e];
    refined.Faces.Add({ a, m, d });
    refined.Faces.Add({ m, b, d });
    parent.push_back(f);
    parent.push_back(f);
  }
  return true;
}

} // namespace

bool ComputeBoundaryQuads(const SurfaceMesh& mesh, const MeshTopology& topology, const BoundaryQuadOptions& options,
  BoundaryQuadMesh& result, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  result = BoundaryQuadMesh();
  const int loops = static_cast<int>(topology.BoundaryLoops().size());
  result.BoundaryLoops = loops;
  result.EulerCharacteristic = topology.EulerCharacteristic();
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (mesh.Faces.Degree(f) != 3)
    {
      error = "face " + std::to_string(f) + " is not a triangle";
      return false;
    }
  }
  const bool givenCorners = options.Corners[0] >= 0;
  std::string notPolygon;
  const bool polygon = !givenCorners && topology.NumberOfComponents() == 1 && topology.Genus() == 0 &&
    HasRectilinearLoops(mesh, topology, options.SharpTolerance, &notPolygon);
  if (topology.NumberOfComponents() != 1 || loops < 1)
  {
    error = "the surface has " + std::to_string(topology.NumberOfComponents()) + " component(s) and " +
      std::to_string(loops) + " boundary loop(s): boundary-aligned quads need one connected surface with boundary";
    return false;
  }
  if (topology.Genus() != 0 || (loops > 2 && !polygon))
  {
    // No canonical flat domain: quads from the Schottky double.
    result.Domain = BoundaryDomain::General;
    // With sharp turns that alone satisfy Gauss–Bonnet on the double: quad corners there, from a cone grid map.
    BoundaryQuadMesh corners = result;
    std::string cornerError;
    if (CornerConeQuads(mesh, topology, options, corners, cornerError))
    {
      CheckQuads(mesh, corners);
      if (corners.FoldedQuads == 0 && corners.ClosedBoundaryLoops && corners.FormulaHolds)
      {
        result = std::move(corners);
      }
      else
      {
        cornerError = std::to_string(corners.FoldedQuads) + " quads folded against the surface";
      }
    }
    result.CornerConeFallback = result.CornerCones ? std::string() : cornerError;
    if (!result.CornerCones && !SymmetricFormQuads(mesh, topology, options, result, error))
    {
      error = "genus " + std::to_string(topology.Genus()) + " with " + std::to_string(loops) +
        " boundary loop(s)" + (notPolygon.empty() || topology.Genus() != 0 ? std::string() : " (" + notPolygon + ")") +
        ": " + error;
      return false;
    }
    CheckQuads(mesh, result);
    if (result.FoldedQuads > 0)
    {
      RelaxFolds(mesh, options, result); // the singular points stay where the map put them
    }
    CheckFormSingularities(mesh, result);
    MarkFormCorners(mesh, result);
    // The sharp turns, counted: the filter warns when they are not corners (the form's quads).
    const std::vector<double> turning = BoundaryTurningAngles(mesh, topology);
    for (const auto& loop : topology.BoundaryLoops())
    {
      for (const int v : loop)
      {
        const int quads = CornerQuadsOfTurn(turning[v], options.SharpTolerance);
        result.SharpCandidates += quads == 1 ? 1 : 0;
        result.ReflexCandidates += quads == 3 ? 1 : 0;
      }
    }
    result.TotalMs = MillisecondsSince(start);
    return true;
  }
  // Ears are split on a refined copy; the quads are reported on the input's faces.
  SurfaceMesh refined;
  std::vector<int> parent;
  const bool split = SplitBoundaryEars(mesh, topology, refined, parent);
  std::unique_ptr<MeshTopology> refinedTopology;
  if (split)
  {
    refinedTopology = std::make_unique<MeshTopology>(refined.NumberOfPoints(), refined.Faces);
  }
  const SurfaceMesh& work = split ? refined : mesh;
  const MeshTopology& workTopology = split ? *refinedTopology : topology;
  result.SplitEars = split ? static_cast<int>(refined.NumberOfFaces() - mesh.NumberOfFaces()) / 2 : 0;
  const Eigen::VectorXd weights = CotanWeights(workTopology, work.Points);
  const Eigen::SparseMatrix<double> laplacian = CotanLaplacian(workTopology, weights);
  result.Domain = loops == 1 ? BoundaryDomain::Disk : loops == 2 ? BoundaryDomain::Annulus : BoundaryDomain::Planar;
  bool ok = false;
  if (polygon)
  {
    BoundaryQuadMesh attempt = result;
    ok = PolygonQuads(work, workTopology, weights, laplacian, options, attempt, error);
    if (ok)
    {
      result = std::move(attempt);
    }
    else if (loops <= 2) // the rectangle or the cylinder, with the reason kept
    {
      result.PolygonFallback = error;
      error.clear();
    }
  }
  if (!ok && loops <= 2)
  {
    ok = loops == 1 ? DiskQuads(work, workTopology, laplacian, options, result, error)
                    : AnnulusQuads(work, workTopology, weights, laplacian, options, result, error);
  }
  if (!ok)
  {
    return false;
  }
  CheckQuads(work, result); // the children lie in their parents' planes: the same normals
  if (split)
  {
    for (int& f : result.PointFace)
    {
      f = f >= 0 ? parent[f] : f;
    }
    result.Map.resize(mesh.NumberOfPoints());
  }
  if (result.FoldedQuads > 0)
  {
    RelaxFolds(mesh, options, result);
  }
  result.TotalMs = MillisecondsSince(start);
  return true;
}

} // namespace cm
