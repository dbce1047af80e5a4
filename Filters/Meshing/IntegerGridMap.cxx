#include "IntegerGridMap.h"

#include "CotanOperators.h"
#include "HomologyBasis.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <complex>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace cm
{

namespace
{

double MillisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Value of an edge cochain on the oriented edge a → b.
double Oriented(const MeshTopology& topology, const Eigen::VectorXd& form, int e, int a)
{
  return topology.EdgeVertices(e)[0] == a ? form[e] : -form[e];
}

// Breadth-first spanning tree of the used vertices from `root`: parent edge of every vertex (-1 at the root),
// in visiting order.
void SpanningTree(const MeshTopology& topology, int root, std::vector<int>& parentEdge, std::vector<int>& order)
{
  const int n = topology.NumberOfVertices();
  parentEdge.assign(n, -1);
  order.clear();
  std::vector<char> seen(n, 0);
  seen[root] = 1;
  order.push_back(root);
  for (size_t i = 0; i < order.size(); ++i)
  {
    const int v = order[i];
    for (int k = 0; k < topology.VertexDegree(v); ++k)
    {
      const int e = topology.VertexEdge(v, k);
      const auto& ev = topology.EdgeVertices(e);
      const int w = ev[0] == v ? ev[1] : ev[0];
      if (!seen[w])
      {
        seen[w] = 1;
        parentEdge[w] = e;
        order.push_back(w);
      }
    }
  }
}

// Integrates a closed cochain along the tree: value[root] = 0.
Eigen::VectorXd TreeIntegral(const MeshTopology& topology, const Eigen::VectorXd& form,
  const std::vector<int>& parentEdge, const std::vector<int>& order)
{
  Eigen::VectorXd value = Eigen::VectorXd::Zero(topology.NumberOfVertices());
  for (size_t i = 1; i < order.size(); ++i)
  {
    const int v = order[i];
    const int e = parentEdge[v];
    const auto& ev = topology.EdgeVertices(e);
    const int p = ev[0] == v ? ev[1] : ev[0];
    value[v] = value[p] + Oriented(topology, form, e, p);
  }
  return value;
}


// Whether the chart triangle of face f under the edge cochain `map` (E × 2) is positively oriented, with a margin
// so that the fixed-point rounding of the vertex values (less than 2 units of 2^-FractionBits per coordinate)
// cannot flip it.
bool ChartPositive(const MeshTopology& topology, const Eigen::MatrixXd& map, int f)
{
  const int e01 = topology.FaceEdge(f, 0), e20 = topology.FaceEdge(f, 2);
  const double s01 = topology.FaceEdgeSign(f, 0), s20 = topology.FaceEdgeSign(f, 2);
  const double u1 = s01 * map(e01, 0), v1 = s01 * map(e01, 1);
  const double u2 = -s20 * map(e20, 0), v2 = -s20 * map(e20, 1);
  const double cross = u1 * v2 - v1 * u2;
  const double perimeter = std::hypot(u1, v1) + std::hypot(u2, v2) + std::hypot(u2 - u1, v2 - v1);
  return cross > 16.0 * perimeter / static_cast<double>(IntegerGridMap::One);
}

// Re-embeds the k-ring of `center` where the map folds. The region's boundary ring keeps its values; the inner
// vertices are placed by a convex-combination (Tutte) map with Floater's mean-value weights of the surface, which
// are positive on any triangle mesh. At a zero of order m the embedding is done in the uniformizing coordinate
// ξ = (w − w_z)^{1/(m+1)}, w = ∫_z (dU + i dV), in which the zero is a regular point, with the zero pinned at
// ξ = 0; then w = w_z + ξ^{m+1}, so the zero keeps its value and its cone angle 2π(m + 1). The change is d of a
// function supported on the inner vertices: closedness, all periods and every zero value are unchanged.
// Returns true when every face of the region is then positively oriented (and commits the change).
bool UntangleRegion(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points,
  const std::vector<int>& zeroIndex, const std::vector<Zero>& zeros, int center, int k, Eigen::MatrixXd& map)
{
  const int n = topology.NumberOfVertices();
  const FaceList& faces = topology.GetFaces();
  std::vector<int> ring(n, -1);
  std::vector<int> order{ center };
  ring[center] = 0;
  for (size_t i = 0; i < order.size(); ++i)
  {
    const int v = order[i];
    if (ring[v] == k)
    {
      continue;
    }
    for (int j = 0; j < topology.VertexDegree(v); ++j)
    {
      const auto& ev = topology.EdgeVertices(topology.VertexEdge(v, j));
      const int w = ev[0] == v ? ev[1] : ev[0];
      if (ring[w] < 0)
      {
        ring[w] = ring[v] + 1;
        order.push_back(w);
      }
    }
  }
  const int zero = zeroIndex[center];
  const int m1 = zero >= 0 ? zeros[zero].Order + 1 : 1;
  // Region: a topological disk (χ = 1) without any other zero strictly inside.
  std::vector<int> regionEdges, regionFaces;
  for (int v : order)
  {
    if (v != center && zeroIndex[v] >= 0 && ring[v] < k)
    {
      return false;
    }
    for (int j = 0; j < topology.VertexDegree(v); ++j)
    {
      const int e = topology.VertexEdge(v, j);
      const auto& ev = topology.EdgeVertices(e);
      if (ev[0] == v && ring[ev[1]] >= 0)
      {
        regionEdges.push_back(e);
      }
      else if (ev[1] == v && ring[ev[0]] >= 0)
      {
        regionEdges.push_back(e);
      }
    }
  }
  std::sort(regionEdges.begin(), regionEdges.end());
  regionEdges.erase(std::unique(regionEdges.begin(), regionEdges.end()), regionEdges.end());
  for (int e : regionEdges)
  {
    for (int f : { topology.LeftFace(e), topology.RightFace(e) })
    {
      if (f >= 0 && ring[faces.Vertex(f, 0)] >= 0 && ring[faces.Vertex(f, 1)] >= 0 && ring[faces.Vertex(f, 2)] >= 0)
      {
        regionFaces.push_back(f);
      }
    }
  }
  std::sort(regionFaces.begin(), regionFaces.end());
  regionFaces.erase(std::unique(regionFaces.begin(), regionFaces.end()), regionFaces.end());
  if (static_cast<int>(order.size()) - static_cast<int>(regionEdges.size()) + static_cast<int>(regionFaces.size()) != 1)
  {
    return false;
  }
  // Local chart w = ∫_center (dU + i dV) (single-valued: the map is closed and the region simply connected).
  using C = std::complex<double>;
  std::vector<C> w(n, 0.0);
  {
    std::vector<char> done(n, 0);
    done[center] = 1;
    std::vector<int> stack{ center };
    for (size_t i = 0; i < stack.size(); ++i)
    {
      const int v = stack[i];
      for (int j = 0; j < topology.VertexDegree(v); ++j)
      {
        const int e = topology.VertexEdge(v, j);
        const auto& ev = topology.EdgeVertices(e);
        const int u = ev[0] == v ? ev[1] : ev[0];
        if (ring[u] >= 0 && !done[u])
        {
          done[u] = 1;
          const double sign = ev[0] == v ? 1.0 : -1.0;
          w[u] = w[v] + sign * C(map(e, 0), map(e, 1));
          stack.push_back(u);
        }
      }
    }
  }
  // Coordinates in which to embed: ξ on the boundary ring, continued along the annulus of rings k − 1 and k
  // (the (m+1)-th root nearest to the neighbour's), so that it winds once around 0.
  std::vector<C> xi(n, 0.0);
  if (m1 == 1)
  {
    for (int v : order)
    {
      xi[v] = w[v];
    }
  }
  else
  {
    if (k < 2)
    {
      return false;
    }
    std::vector<char> done(n, 0);
    int start = -1;
    for (int v : order)
    {
      if (ring[v] == k)
      {
        start = v;
        break;
      }
    }
    if (start < 0 || std::abs(w[start]) == 0.0)
    {
      return false;
    }
    xi[start] = std::pow(w[start], 1.0 / m1);
    done[start] = 1;
    std::vector<int> stack{ start };
    for (size_t i = 0; i < stack.size(); ++i)
    {
      const int v = stack[i];
      for (int j = 0; j < topology.VertexDegree(v); ++j)
      {
        const auto& ev = topology.EdgeVertices(topology.VertexEdge(v, j));
        const int u = ev[0] == v ? ev[1] : ev[0];
        if (ring[u] >= k - 1 && !done[u])
        {
          if (std::abs(w[u]) == 0.0)
          {
            return false;
          }
          const C root = std::pow(w[u], 1.0 / m1);
          C best = root;
          for (int r = 1; r < m1; ++r)
          {
            const C candidate = root * std::polar(1.0, 2.0 * M_PI * r / m1);
            if (std::abs(candidate - xi[v]) < std::abs(best - xi[v]))
            {
              best = candidate;
            }
          }
          xi[u] = best;
          done[u] = 1;
          stack.push_back(u);
        }
      }
    }
    for (int v : order)
    {
      if (ring[v] == k && !done[v])
      {
        return false;
      }
    }
  }
  // Mean-value weights: for the corner p of a face with angle θ, tan(θ/2) / |x_p − x_q| towards both q. The
  // free vertices are those strictly inside (the centre too unless it is a zero); with `pinRing` the one-ring
  // of the zero keeps the ξ values given in `xi`.
  auto embed = [&](bool pinRing, bool uniform, std::vector<C>& xiOut) -> bool {
    std::vector<int> local(n, -1);
    std::vector<int> inner;
    for (int v : order)
    {
      if (ring[v] < k && (ring[v] > 0 || zero < 0) && !(pinRing && ring[v] == 1))
      {
        local[v] = static_cast<int>(inner.size());
        inner.push_back(v);
      }
    }
    if (inner.empty())
    {
      return true;
    }
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<int>(inner.size()), 2);
    for (int f : regionFaces)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int p = faces.Vertex(f, c), q = faces.Vertex(f, (c + 1) % 3), r = faces.Vertex(f, (c + 2) % 3);
        if (local[p] < 0)
        {
          continue;
        }
        const Eigen::Vector3d a = points[q] - points[p], b = points[r] - points[p];
        const double t = std::tan(0.5 * std::atan2(a.cross(b).norm(), a.dot(b)));
        for (const auto& [other, length] : { std::pair<int, double>{ q, a.norm() }, std::pair<int, double>{ r, b.norm() } })
        {
          const double weight = uniform ? 1.0 : t / std::max(length, 1e-300);
          triplets.emplace_back(local[p], local[p], weight);
          if (local[other] >= 0)
          {
            triplets.emplace_back(local[p], local[other], -weight);
          }
          else
          {
            rhs(local[p], 0) += weight * xiOut[other].real();
            rhs(local[p], 1) += weight * xiOut[other].imag();
          }
        }
      }
    }
    Eigen::SparseMatrix<double> matrix(static_cast<int>(inner.size()), static_cast<int>(inner.size()));
    matrix.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
    solver.compute(matrix);
    if (solver.info() != Eigen::Success)
    {
      return false;
    }
    const Eigen::MatrixXd x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
    {
      return false;
    }
    for (size_t i = 0; i < inner.size(); ++i)
    {
      xiOut[inner[i]] = C(x(static_cast<int>(i), 0), x(static_cast<int>(i), 1));
    }
    return true;
  };
  // w = w_z + ξ^{m+1} (w_z = 0; w = ξ away from the zeros) on the moved vertices, and the check of every face.
  Eigen::MatrixXd candidate;
  auto accept = [&](const std::vector<C>& xiIn) -> bool {
    std::vector<C> placed = w;
    std::vector<char> moved(n, 0);
    for (int v : order)
    {
      if (ring[v] < k && (ring[v] > 0 || zero < 0))
      {
        C power = 1.0;
        for (int r = 0; r < m1; ++r)
        {
          power *= xiIn[v];
        }
        placed[v] = power;
        moved[v] = 1;
      }
    }
    candidate = map;
    for (int e : regionEdges)
    {
      const auto& ev = topology.EdgeVertices(e);
      if (moved[ev[0]] || moved[ev[1]])
      {
        const C d = placed[ev[1]] - placed[ev[0]];
        candidate(e, 0) = d.real();
        candidate(e, 1) = d.imag();
      }
    }
    for (int f : regionFaces)
    {
      if (!ChartPositive(topology, candidate, f))
      {
        return false;
      }
    }
    return true;
  };
  bool ok = false;
  for (const bool uniform : { false, true })
  {
    std::vector<C> first = xi;
    if (!embed(false, uniform, first))
    {
      return false;
    }
    ok = accept(first);
    if (!ok && zero >= 0)
    {
      // The corner angles at the zero are multiplied by m + 1: an obtuse corner of a simple zero folds. Spread
      // the one-ring evenly in angle around ξ = 0 (order and mean radius of the first embedding), then re-embed
      // the rest with the one-ring pinned.
      std::vector<std::pair<double, int>> around;
      double radius = 0.0;
      for (int v : order)
      {
        if (ring[v] == 1)
        {
          around.push_back({ std::arg(first[v]), v });
          radius += std::abs(first[v]);
        }
      }
      std::sort(around.begin(), around.end());
      const int valence = static_cast<int>(around.size());
      radius /= std::max(valence, 1);
      for (double blend : { 0.5, 1.0 })
      {
        if (ok || valence * (M_PI / m1) <= 2.0 * M_PI)
        {
          break;
        }
        std::vector<C> second = xi;
        for (int i = 0; i < valence; ++i)
        {
          const double even = around[0].first + 2.0 * M_PI * i / valence;
          const double angle = (1.0 - blend) * around[i].first + blend * even;
          const double r = (1.0 - blend) * std::abs(first[around[i].second]) + blend * radius;
          second[around[i].second] = std::polar(r, angle);
        }
        ok = embed(true, uniform, second) && accept(second);
      }
    }
    if (ok)
    {
      break;
    }
  }
  if (!ok)
  {
    return false;
  }
  map = std::move(candidate);
  return true;
}

// Untangles the folds of `map` region by region (around the nearest zero within a few rings, else around the
// folded face), growing each region until it embeds. Returns the number of faces still folded.
int UntangleFolds(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points,
  const std::vector<int>& zeroIndex, const std::vector<Zero>& zeros, Eigen::MatrixXd& map, int& regions)
{
  const int n = topology.NumberOfVertices();
  const FaceList& faces = topology.GetFaces();
  auto countFolded = [&]() {
    std::vector<int> folded;
    for (int f = 0; f < topology.NumberOfFaces(); ++f)
    {
      if (!ChartPositive(topology, map, f))
      {
        folded.push_back(f);
      }
    }
    return folded;
  };
  std::vector<int> folded = countFolded();
  std::vector<int> depth(n, -1);
  for (int pass = 0; pass < 10 && !folded.empty(); ++pass)
  {
    bool progress = false;
    for (int f : folded)
    {
      if (ChartPositive(topology, map, f))
      {
        continue; // untangled with an earlier region
      }
      // The nearest zero within 4 rings of the face, else the face's first corner.
      std::vector<int> visit;
      int center = -1;
      for (int c = 0; c < 3; ++c)
      {
        const int v = faces.Vertex(f, c);
        if (depth[v] < 0)
        {
          depth[v] = 0;
          visit.push_back(v);
        }
      }
      for (size_t i = 0; i < visit.size() && center < 0; ++i)
      {
        const int v = visit[i];
        if (zeroIndex[v] >= 0)
        {
          center = v;
          break;
        }
        if (depth[v] == 4)
        {
          continue;
        }
        for (int j = 0; j < topology.VertexDegree(v); ++j)
        {
          const auto& ev = topology.EdgeVertices(topology.VertexEdge(v, j));
          const int u = ev[0] == v ? ev[1] : ev[0];
          if (depth[u] < 0)
          {
            depth[u] = depth[v] + 1;
            visit.push_back(u);
          }
        }
      }
      for (int v : visit)
      {
        depth[v] = -1;
      }
      if (center < 0)
      {
        center = faces.Vertex(f, 0);
      }
      for (int k = zeroIndex[center] >= 0 ? 2 : 1; k <= 8; ++k)
      {
        if (UntangleRegion(topology, points, zeroIndex, zeros, center, k, map))
        {
          ++regions;
          progress = true;
          break;
        }
      }
    }
    folded = countFolded();
    if (!progress)
    {
      break;
    }
  }
  return static_cast<int>(folded.size());
}

// Signed area of face f's chart under the cochain `map`, in grid units².
double ChartArea(const MeshTopology& topology, const Eigen::MatrixXd& map, int f)
{
  const int e01 = topology.FaceEdge(f, 0), e20 = topology.FaceEdge(f, 2);
  const double s01 = topology.FaceEdgeSign(f, 0), s20 = topology.FaceEdgeSign(f, 2);
  const Eigen::Vector2d g1 = s01 * map.row(e01).transpose(), g2 = -s20 * map.row(e20).transpose();
  return 0.5 * (g1.x() * g2.y() - g1.y() * g2.x());
}

// Largest |log(r_f / r̄)| over the faces, r_f the chart area per unit surface area of face f and r̄ = total chart
// area / total surface area: 0 when every quad covers the same surface area.
double AreaDistortion(const MeshTopology& topology, const Eigen::MatrixXd& map, const std::vector<double>& areas)
{
  double chart = 0.0, surface = 0.0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    chart += ChartArea(topology, map, f);
    surface += areas[f];
  }
  const double mean = chart / surface;
  double worst = 0.0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    const double r = ChartArea(topology, map, f) / areas[f];
    worst = std::max(worst, r > 0.0 ? std::abs(std::log(r / mean)) : std::numeric_limits<double>::infinity());
  }
  return worst;
}

// Area balancing of a fold-free grid map (IntegerGridMapOptions::AreaBalance): local-global iterations of the
// as-rigid-as-possible energy Σ_f A_f ‖J_f − σ_f R_f‖² (Liu et al. 2008), J_f the Jacobian of face f's chart in an
// isometric frame of the triangle, R_f its closest rotation (local step), and target scales σ_f = λ_f^{1−β} s^β
// blending the map's own scale λ_f = √det J_f (β = 0: the map is already optimal) with one common scale s (β = 1:
// every quad the same size on the surface), normalised to the map's total chart area. The global step adds d of a
// function φ on the free vertices, solved with the Laplacian `solver` has factored (Σ of the per-face half
// cotangents below is CotanWeights): every period, every zero value and the pinned disks stay exact. A step that
// would fold a chart is halved until it does not (at most 8 times); iterating stops when none helps or when the
// energy decreases by less than 0.1%. Returns the number of iterations.
int BalanceChartAreas(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points,
  const std::vector<int>& unknown, int numUnknowns,
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& solver, double balance, int maxIterations,
  Eigen::MatrixXd& map)
{
  const int numFaces = topology.NumberOfFaces();
  const FaceList& faces = topology.GetFaces();
  // Isometric frame per face: X0 = 0, X1 = (l, 0), X2 = (p, q) with q > 0; side c runs from corner c to c + 1.
  std::vector<Eigen::Matrix2d> frameInverse(numFaces);
  std::vector<std::array<Eigen::Vector2d, 3>> side(numFaces);
  std::vector<std::array<double, 3>> halfCot(numFaces);
  std::vector<double> area(numFaces);
  for (int f = 0; f < numFaces; ++f)
  {
    const Eigen::Vector3d& p0 = points[faces.Vertex(f, 0)];
    const Eigen::Vector3d a = points[faces.Vertex(f, 1)] - p0, b = points[faces.Vertex(f, 2)] - p0;
    const double l = a.norm();
    const Eigen::Vector2d x1(l, 0.0), x2(a.dot(b) / l, a.cross(b).norm() / l);
    Eigen::Matrix2d frame;
    frame << x1, x2;
    frameInverse[f] = frame.inverse();
    side[f] = { x1, x2 - x1, -x2 };
    area[f] = 0.5 * l * x2.y();
    for (int c = 0; c < 3; ++c)
    {
      // The corner opposite side c is c + 2; its edges are −side(c + 2) and side(c + 1).
      const Eigen::Vector2d u = -side[f][(c + 2) % 3], v = side[f][(c + 1) % 3];
      halfCot[f][c] = 0.5 * u.dot(v) / std::abs(u.x() * v.y() - u.y() * v.x());
    }
  }
  auto sideValue = [&](const Eigen::MatrixXd& m, int f, int c) -> Eigen::Vector2d {
    return topology.FaceEdgeSign(f, c) * m.row(topology.FaceEdge(f, c)).transpose();
  };
  auto jacobian = [&](const Eigen::MatrixXd& m, int f) {
    Eigen::Matrix2d chart;
    chart << sideValue(m, f, 0), -sideValue(m, f, 2);
    return Eigen::Matrix2d(chart * frameInverse[f]);
  };

  std::vector<double> sigma(numFaces);
  double chartArea = 0.0, weighted = 0.0;
  for (int f = 0; f < numFaces; ++f)
  {
    const double det = std::max(jacobian(map, f).determinant(), 1e-300);
    sigma[f] = std::pow(det, 0.5 * (1.0 - balance));
    chartArea += det * area[f];
    weighted += sigma[f] * sigma[f] * area[f];
  }
  for (double& s : sigma)
  {
    s *= std::sqrt(chartArea / weighted);
  }

  const Eigen::MatrixXd base = map;
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(topology.NumberOfVertices(), 2);
  auto withDisplacement = [&](const Eigen::MatrixXd& displacement) {
    Eigen::MatrixXd m = base;
    for (int e = 0; e < topology.NumberOfEdges(); ++e)
    {
      const auto& ev = topology.EdgeVertices(e);
      m.row(e) += displacement.row(ev[1]) - displacement.row(ev[0]);
    }
    return m;
  };
  auto foldFree = [&](const Eigen::MatrixXd& m) {
    for (int f = 0; f < numFaces; ++f)
    {
      if (!ChartPositive(topology, m, f))
      {
        return false;
      }
    }
    return true;
  };
  int iterations = 0;
  double previousEnergy = std::numeric_limits<double>::infinity();
  for (; iterations < maxIterations; ++iterations)
  {
    // Local step: the target σ_f R_f per face, and the right-hand side of the global step L φ = b, with
    // b = Σ_sides w (δ_head − δ_tail)(σ_f R_f x_side − base_side).
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(numUnknowns, 2);
    double energy = 0.0;
    for (int f = 0; f < numFaces; ++f)
    {
      const Eigen::Matrix2d j = jacobian(map, f);
      const double angle = std::atan2(j(1, 0) - j(0, 1), j(0, 0) + j(1, 1));
      Eigen::Matrix2d target;
      target << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
      target *= sigma[f];
      energy += area[f] * (j - target).squaredNorm();
      for (int c = 0; c < 3; ++c)
      {
        const Eigen::RowVector2d r = halfCot[f][c] * (target * side[f][c] - sideValue(base, f, c)).transpose();
        const int tail = unknown[faces.Vertex(f, c)], head = unknown[faces.Vertex(f, (c + 1) % 3)];
        if (tail >= 0)
        {
          rhs.row(tail) -= r;
        }
        if (head >= 0)
        {
          rhs.row(head) += r;
        }
      }
    }
    if (energy > (1.0 - 1e-3) * previousEnergy)
    {
      break;
    }
    previousEnergy = energy;
    const Eigen::MatrixXd x = solver.solve(rhs);
    if (!x.allFinite())
    {
      break;
    }
    Eigen::MatrixXd next = Eigen::MatrixXd::Zero(phi.rows(), 2);
    for (int v = 0; v < static_cast<int>(unknown.size()); ++v)
    {
      if (unknown[v] >= 0)
      {
        next.row(v) = x.row(unknown[v]);
      }
    }
    // Keep the map fold-free: halve the step from the current displacement while the new one folds a chart.
    bool accepted = false;
    for (int halving = 0; halving <= 8 && !accepted; ++halving)
    {
      const Eigen::MatrixXd candidate = withDisplacement(next);
      if (foldFree(candidate))
      {
        phi = next;
        map = candidate;
        accepted = true;
      }
      else
      {
        next = 0.5 * (phi + next);
      }
    }
    if (!accepted)
    {
      break;
    }
  }
  return iterations;
}

} // namespace

namespace
{

long long ExtendedGcd(long long a, long long b, long long& x, long long& y)
{
  if (b == 0)
  {
    x = a >= 0 ? 1 : -1;
    y = 0;
    return std::llabs(a);
  }
  long long x1 = 0, y1 = 0;
  const long long g = ExtendedGcd(b, a % b, x1, y1);
  x = y1;
  y = x1 - (a / b) * y1;
  return g;
}

// Genus 1 (DESIGN.md §4.7): integer periods (U, V) on the two generator loops such that the leaf class m — the
// primitive combination with zero V-period — has U-period M = 4k > 0 and a class l with V-period g (the number of
// rows) has U-period a multiple of k. (m, l) is a Z-basis of H_1, so these two numbers fix the generator periods.
bool SweepableRounding(const std::vector<std::array<double, 2>>& raw, std::vector<std::array<long long, 2>>& rounded,
  IntegerGridMap& result, std::string& error)
{
  if (raw.size() != 2)
  {
    error = "the sweepable option needs a genus-1 surface (it has genus " + std::to_string(raw.size() / 2) + ")";
    return false;
  }
  const long long v1 = std::llround(raw[0][1]), v2 = std::llround(raw[1][1]);
  long long x = 0, y = 0;
  const long long rows = ExtendedGcd(v1, v2, x, y); // v1 x + v2 y = rows
  if (rows == 0)
  {
    error = "the leaf coordinate has no periods, so its leaves are not closed loops of one class";
    return false;
  }
  long long m1 = v2 / rows, m2 = -v1 / rows; // V-period of m: 0
  double leafPeriod = m1 * raw[0][0] + m2 * raw[1][0];
  if (leafPeriod < 0.0)
  {
    m1 = -m1;
    m2 = -m2;
    leafPeriod = -leafPeriod;
  }
  const long long k = std::max<long long>(1, std::llround(leafPeriod / 4.0));
  const long long leafEdges = 4 * k;
  const double twistPeriod = x * raw[0][0] + y * raw[1][0];
  const long long twist = k * std::llround(twistPeriod / static_cast<double>(k));
  const long long det = m1 * y - m2 * x; // ±1
  rounded.assign(2, { 0, 0 });
  rounded[0] = { (y * leafEdges - m2 * twist) / det, v1 };
  rounded[1] = { (m1 * twist - x * leafEdges) / det, v2 };
  result.LeafEdges = leafEdges;
  result.Rows = rows;
  result.Twist = ((twist % leafEdges) + leafEdges) % leafEdges;
  return true;
}

} // namespace

std::array<double, 2> GridScalesForQuadCount(double formArea, double targetQuads)
{
  const double n = std::sqrt(std::max(targetQuads, 1.0) / formArea);
  const double scaleV = std::max(1.0, std::round(n));
  return { std::max(targetQuads, 1.0) / (formArea * scaleV), scaleV };
}

double FormWedgeArea(const MeshTopology& topology, const Eigen::VectorXd& du, const Eigen::VectorXd& dv)
{
  Eigen::MatrixXd forms(du.size(), 2);
  forms.col(0) = du;
  forms.col(1) = dv;
  return WedgeMatrix(topology, forms)(0, 1);
}

std::array<std::array<std::int64_t, 2>, 3> FaceChart(const MeshTopology& topology, const IntegerGridMap& map, int f)
{
  std::array<std::array<std::int64_t, 2>, 3> chart;
  const FaceList& faces = topology.GetFaces();
  const int v0 = faces.Vertex(f, 0);
  chart[0] = map.Coordinates[v0];
  std::int64_t shift[2] = { 0, 0 };
  for (int c = 0; c < 2; ++c)
  {
    // Jump of the oriented edge corner c → c+1: dU(a→b) = U(b) − U(a) + J(a→b).
    const int e = topology.FaceEdge(f, c);
    const int sign = topology.FaceEdgeSign(f, c);
    for (int k = 0; k < 2; ++k)
    {
      shift[k] += sign * static_cast<std::int64_t>(map.EdgeJump[e][k]);
    }
    const int v = faces.Vertex(f, c + 1);
    for (int k = 0; k < 2; ++k)
    {
      chart[c + 1][k] = map.Coordinates[v][k] + shift[k] * IntegerGridMap::One;
    }
  }
  return chart;
}

bool ComputeIntegerGridMap(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::VectorXd& du,
  const Eigen::VectorXd& dv, const std::vector<Zero>& zeros, const IntegerGridMapOptions& options,
  IntegerGridMap& result, std::string& error)
{
  result = IntegerGridMap();
  const int n = topology.NumberOfVertices();
  const int numEdges = topology.NumberOfEdges();
  if (du.size() != numEdges || dv.size() != numEdges)
  {
    error = "the forms du, dv must have one value per edge (" + std::to_string(numEdges) + ")";
    return false;
  }
  if (!(options.ScaleU > 0.0) || !(options.ScaleV > 0.0) || !std::isfinite(options.ScaleU) ||
    !std::isfinite(options.ScaleV))
  {
    error = "the grid scales must be positive and finite";
    return false;
  }
  if (topology.NumberOfComponents() != 1 || !topology.BoundaryLoops().empty())
  {
    error = "the integer grid map needs a closed connected surface";
    return false;
  }
  for (const Zero& z : zeros)
  {
    if (z.Vertex < 0 || z.Vertex >= n || z.Order < 1)
    {
      error = "invalid zero (vertex " + std::to_string(z.Vertex) + ", order " + std::to_string(z.Order) + ")";
      return false;
    }
  }
  result.ScaleU = options.ScaleU;
  result.ScaleV = options.ScaleV;
  result.Zeros = zeros;
  result.ZeroIndex.assign(n, -1);
  for (size_t k = 0; k < zeros.size(); ++k)
  {
    if (result.ZeroIndex[zeros[k].Vertex] >= 0)
    {
      error = "vertex " + std::to_string(zeros[k].Vertex) + " is listed twice as a zero";
      return false;
    }
    result.ZeroIndex[zeros[k].Vertex] = static_cast<int>(k);
  }

  const auto start = std::chrono::steady_clock::now();
  Eigen::MatrixXd alpha(numEdges, 2);
  alpha.col(0) = options.ScaleU * du;
  alpha.col(1) = options.ScaleV * dv;

  // Periods on the tree-cotree generator loops, rounded; θ = Σ r_k θ_k corrects them exactly.
  // θ_k: the harmonic forms of the caller when given (then θ = Σ r_k θ_k is already the energy-minimising
  // correction of the periods and, without zeros, nothing is left to solve), else the dual cochains of fresh
  // tree-cotree generators (harmonically corrected by the solve below).
  const bool harmonicBasis = options.Generators && options.Harmonic && options.Harmonic->rows() == numEdges &&
    options.Harmonic->cols() == static_cast<Eigen::Index>(options.Generators->Loops.size());
  HomologyGenerators ownGenerators;
  if (!harmonicBasis)
  {
    ownGenerators = TreeCotreeGenerators(topology, mesh.Points);
  }
  const HomologyGenerators& generators = harmonicBasis ? *options.Generators : ownGenerators;
  const Eigen::MatrixXd theta = harmonicBasis ? *options.Harmonic : DualCohomologyBasis(topology, generators);
  const int numLoops = static_cast<int>(generators.Loops.size());
  Eigen::MatrixXd rounding = Eigen::MatrixXd::Zero(numLoops, 2);
  result.GeneratorLoops = generators.Loops;
  for (int k = 0; k < numLoops; ++k)
  {
    Chain chain;
    if (!ChainOfClosedWalk(topology, generators.Loops[k], chain, error))
    {
      return false;
    }
    const Eigen::VectorXd p = Periods(chain, alpha);
    std::array<long long, 2> rounded{};
    for (int c = 0; c < 2; ++c)
    {
      const bool even = c == 0 && (options.EvenLeaves || options.Sweepable);
      rounded[c] = even ? 2 * std::llround(p[c] / 2.0) : std::llround(p[c]);
    }
    result.RawPeriods.push_back({ p[0], p[1] });
    result.GeneratorPeriods.push_back(rounded);
  }
  if (options.Sweepable &&
    !SweepableRounding(result.RawPeriods, result.GeneratorPeriods, result, error))
  {
    return false;
  }
  for (int k = 0; k < numLoops; ++k)
  {
    for (int c = 0; c < 2; ++c)
    {
      rounding(k, c) = static_cast<double>(result.GeneratorPeriods[k][c]) - result.RawPeriods[k][c];
    }
  }
  const Eigen::MatrixXd periodFix = theta * rounding; // E × 2, closed, integer-period corrections

  // Tree from the first zero (or vertex 0): zero offsets relative to zero 0, rounded.
  int root = zeros.empty() ? 0 : zeros[0].Vertex;
  while (!topology.IsVertexUsed(root))
  {
    ++root;
  }
  std::vector<int> parentEdge, order;
  SpanningTree(topology, root, parentEdge, order);
  const Eigen::MatrixXd corrected = alpha + periodFix;
  Eigen::MatrixXd tree(n, 2);
  for (int c = 0; c < 2; ++c)
  {
    tree.col(c) = TreeIntegral(topology, corrected.col(c), parentEdge, order);
  }
  // Each zero goes to the nearest integer point; with SeparateZeros, to the nearest one at least two grid steps
  // (L1) from every zero placed before it, modulo the period lattice: two zeros one step apart could be joined by
  // two distinct quad edges (one on each sheet of their cones), which no polygon mesh can represent. The plain
  // rounding is kept when no candidate is free.
  result.ZeroShift.assign(zeros.size(), { 0.0, 0.0 });
  std::vector<std::array<long long, 2>> lattice{ { 0, 0 } };
  for (const auto& g : result.GeneratorPeriods)
  {
    const size_t count = lattice.size();
    for (size_t i = 0; i < count; ++i)
    {
      lattice.push_back({ lattice[i][0] + g[0], lattice[i][1] + g[1] });
      lattice.push_back({ lattice[i][0] - g[0], lattice[i][1] - g[1] });
    }
    if (lattice.size() > 729)
    {
      break; // enough translates for the nearby images
    }
  }
  std::vector<std::array<long long, 2>> placedZeros{ { 0, 0 } };
  for (size_t k = 1; k < zeros.size(); ++k)
  {
    const double px = tree(zeros[k].Vertex, 0), py = tree(zeros[k].Vertex, 1);
    std::vector<std::pair<double, std::array<long long, 2>>> candidates;
    for (int a = -1; a <= 1; ++a)
    {
      for (int b = -1; b <= 1; ++b)
      {
        const std::array<long long, 2> c{ std::llround(px) + a, std::llround(py) + b };
        candidates.push_back({ std::hypot(c[0] - px, c[1] - py), c });
      }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
      [](const auto& x, const auto& y) { return x.first < y.first; });
    std::array<long long, 2> chosen = candidates.front().second;
    for (const auto& [distance, c] : candidates)
    {
      if (!options.SeparateZeros)
      {
        break;
      }
      bool free = true;
      for (const auto& other : placedZeros)
      {
        for (const auto& l : lattice)
        {
          const long long dx = c[0] - other[0] + l[0], dy = c[1] - other[1] + l[1];
          if (std::llabs(dx) + std::llabs(dy) <= 1)
          {
            free = false;
          }
        }
      }
      if (free)
      {
        chosen = c;
        break;
      }
    }
    placedZeros.push_back(chosen);
    result.ZeroShift[k] = { static_cast<double>(chosen[0]) - px, static_cast<double>(chosen[1]) - py };
  }

  // Rigid disks around the zeros: multi-source Dijkstra in the grid metric |(dU, dV)|.
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> owner(n, -1);
  Eigen::VectorXd gridLength(numEdges);
  for (int e = 0; e < numEdges; ++e)
  {
    gridLength[e] = alpha.row(e).norm();
  }
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (size_t k = 0; k < zeros.size(); ++k)
  {
    dist[zeros[k].Vertex] = 0.0;
    owner[zeros[k].Vertex] = static_cast<int>(k);
    queue.push({ 0.0, zeros[k].Vertex });
  }
  double closest = std::numeric_limits<double>::infinity();
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v])
    {
      continue;
    }
    for (int i = 0; i < topology.VertexDegree(v); ++i)
    {
      const int e = topology.VertexEdge(v, i);
      const auto& ev = topology.EdgeVertices(e);
      const int w = ev[0] == v ? ev[1] : ev[0];
      const double nd = d + gridLength[e];
      if (owner[w] >= 0 && owner[w] != owner[v])
      {
        closest = std::min(closest, nd + dist[w]);
      }
      if (nd < dist[w])
      {
        dist[w] = nd;
        owner[w] = owner[v];
        queue.push({ nd, w });
      }
    }
  }
  const double radius = std::min(options.ZeroDiskRadius, 0.35 * closest);
  result.DiskRadius = zeros.empty() ? 0.0 : radius;
  std::vector<int> disk(n, -1);
  for (int v = 0; v < n; ++v)
  {
    if (owner[v] >= 0 && dist[v] < radius)
    {
      disk[v] = owner[v];
    }
  }
  for (size_t k = 0; k < zeros.size(); ++k)
  {
    const int z = zeros[k].Vertex;
    for (int i = 0; i < topology.VertexDegree(z); ++i)
    {
      const auto& ev = topology.EdgeVertices(topology.VertexEdge(z, i));
      const int w = ev[0] == z ? ev[1] : ev[0];
      if (disk[w] >= 0 && disk[w] != static_cast<int>(k))
      {
        error = "zeros at vertices " + std::to_string(z) + " and " + std::to_string(zeros[disk[w]].Vertex) +
          " are adjacent: refine the mesh";
        return false;
      }
      disk[w] = static_cast<int>(k);
    }
  }

  // Dirichlet data on the disks: φ = −χ_k + δ_k with dχ_k = θ-correction on the disk (so the total correction
  // vanishes there) and δ_k the zero's rounding offset. Without zeros: pin the root.
  Eigen::MatrixXd fixedValue = Eigen::MatrixXd::Zero(n, 2);
  std::vector<int> unknown(n, -1);
  int numUnknowns = 0;
  {
    std::vector<char> visited(n, 0);
    for (size_t k = 0; k < zeros.size(); ++k)
    {
      const int z = zeros[k].Vertex;
      std::vector<int> stack{ z };
      visited[z] = 1;
      fixedValue.row(z) = Eigen::RowVector2d(result.ZeroShift[k][0], result.ZeroShift[k][1]);
      for (size_t i = 0; i < stack.size(); ++i)
      {
        const int v = stack[i];
        for (int j = 0; j < topology.VertexDegree(v); ++j)
        {
          const int e = topology.VertexEdge(v, j);
          const auto& ev = topology.EdgeVertices(e);
          const int w = ev[0] == v ? ev[1] : ev[0];
          if (!visited[w] && disk[w] == static_cast<int>(k))
          {
            visited[w] = 1;
            const double sign = ev[0] == v ? 1.0 : -1.0;
            fixedValue.row(w) = fixedValue.row(v) - sign * periodFix.row(e);
            stack.push_back(w);
          }
        }
      }
      result.DiskVertices += static_cast<int>(stack.size());
    }
    for (int v = 0; v < n; ++v)
    {
      if (disk[v] >= 0 && !visited[v])
      {
        error = "the rigid disk around the zero at vertex " + std::to_string(zeros[disk[v]].Vertex) +
          " is not connected";
        return false;
      }
    }
  }
  for (int v = 0; v < n; ++v)
  {
    const bool pinned = zeros.empty() ? v == root : disk[v] >= 0;
    if (topology.IsVertexUsed(v) && !pinned)
    {
      unknown[v] = numUnknowns++;
    }
  }

  const Eigen::VectorXd weights = CotanWeights(topology, mesh.Points);
  const Eigen::MatrixXd divergence = CotanCodifferential(topology, weights, periodFix);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(numUnknowns, 2);
  for (int v = 0; v < n; ++v)
  {
    if (unknown[v] >= 0)
    {
      rhs.row(unknown[v]) = -divergence.row(v);
    }
  }
  for (int e = 0; e < numEdges; ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    for (int s = 0; s < 2; ++s)
    {
      const int a = ev[s], b = ev[1 - s];
      if (unknown[a] >= 0 && unknown[b] < 0)
      {
        rhs.row(unknown[a]) += weights[e] * fixedValue.row(b);
      }
    }
  }
  Eigen::MatrixXd phi = fixedValue;
  const bool balance = options.AreaBalance > 0.0; // needs the factorization even when no correction is solved
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  if (numUnknowns > 0 && (balance || !(harmonicBasis && zeros.empty())))
  {
    const Eigen::SparseMatrix<double> laplacian = ReducedCotanLaplacian(topology, weights, unknown, numUnknowns);
    solver.compute(laplacian);
    if (solver.info() != Eigen::Success)
    {
      error = "the cotan Laplacian of the grid-map correction could not be factored";
      return false;
    }
    result.FactorizationMs = MillisecondsSince(start);
  }
  if (numUnknowns > 0 && !(harmonicBasis && zeros.empty()))
  {
    const Eigen::MatrixXd x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
    {
      error = "the grid-map correction solve failed";
      return false;
    }
    for (int v = 0; v < n; ++v)
    {
      if (unknown[v] >= 0)
      {
        phi.row(v) = x.row(unknown[v]);
      }
    }
  }
  const auto solveStart = std::chrono::steady_clock::now();

  Eigen::MatrixXd correction = periodFix;
  for (int e = 0; e < numEdges; ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    correction.row(e) += phi.row(ev[1]) - phi.row(ev[0]);
  }
  Eigen::MatrixXd final = alpha + correction;
  // The discrete conjugate is least accurate right at the zeros, where |ω| → 0, and the cotan weights of obtuse
  // triangles are negative (no maximum principle for the correction): a few charts may fold there. Re-embed
  // those neighbourhoods with positive weights, in the uniformizing coordinate of the zero when there is one.
  result.UntangledFaces = 0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    result.UntangledFaces += ChartPositive(topology, final, f) ? 0 : 1;
  }
  const int folded = UntangleFolds(topology, mesh.Points, result.ZeroIndex, zeros, final, result.UntangledRegions);
  if (balance && folded == 0 && numUnknowns > 0)
  {
    std::vector<double> areas(topology.NumberOfFaces());
    const FaceList& faces = topology.GetFaces();
    for (int f = 0; f < topology.NumberOfFaces(); ++f)
    {
      const Eigen::Vector3d& p0 = mesh.Points[faces.Vertex(f, 0)];
      areas[f] = 0.5 * (mesh.Points[faces.Vertex(f, 1)] - p0).cross(mesh.Points[faces.Vertex(f, 2)] - p0).norm();
    }
    result.AreaDistortionBefore = AreaDistortion(topology, final, areas);
    const auto balanceStart = std::chrono::steady_clock::now();
    result.AreaBalanceIterations = BalanceChartAreas(topology, mesh.Points, unknown, numUnknowns, solver,
      std::min(options.AreaBalance, 1.0), options.AreaBalanceIterations, final);
    result.AreaBalanceMs = MillisecondsSince(balanceStart);
    result.AreaDistortionAfter = AreaDistortion(topology, final, areas);
  }
  correction = final - alpha;
  result.DU = final.col(0);
  result.DV = final.col(1);
  double alphaNorm = 0.0, correctionNorm = 0.0;
  for (int e = 0; e < numEdges; ++e)
  {
    alphaNorm += std::abs(weights[e]) * alpha.row(e).squaredNorm();
    correctionNorm += std::abs(weights[e]) * correction.row(e).squaredNorm();
  }
  result.RelativeCorrection = alphaNorm > 0.0 ? std::sqrt(correctionNorm / alphaNorm) : 0.0;

  // Exact representation: fixed-point vertex values along the tree, integer jumps per edge.
  Eigen::MatrixXd value(n, 2);
  for (int c = 0; c < 2; ++c)
  {
    value.col(c) = TreeIntegral(topology, final.col(c), parentEdge, order);
  }
  result.Coordinates.assign(n, { 0, 0 });
  for (int v = 0; v < n; ++v)
  {
    for (int c = 0; c < 2; ++c)
    {
      const double x = value(v, c);
      if (result.ZeroIndex[v] >= 0)
      {
        const double r = std::round(x);
        if (std::abs(x - r) > 1e-6)
        {
          error = "the zero at vertex " + std::to_string(v) + " is not at an integer point after the correction (" +
            std::to_string(x) + ")";
          return false;
        }
        result.Coordinates[v][c] = static_cast<std::int64_t>(r) * IntegerGridMap::One;
      }
      else
      {
        std::int64_t q = std::llround(x * static_cast<double>(IntegerGridMap::One));
        if ((q & 1) == 0)
        {
          q += 1; // odd: never on an integer or half-integer line
        }
        result.Coordinates[v][c] = q;
      }
    }
  }
  result.EdgeJump.assign(numEdges, { 0, 0 });
  for (int e = 0; e < numEdges; ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    for (int c = 0; c < 2; ++c)
    {
      const double jump = final(e, c) - (value(ev[1], c) - value(ev[0], c));
      const double r = std::round(jump);
      if (std::abs(jump - r) > 1e-6)
      {
        error = "the grid map is not closed at edge " + std::to_string(ev[0]) + "-" + std::to_string(ev[1]);
        return false;
      }
      result.EdgeJump[e][c] = static_cast<int>(r);
    }
  }
  // Exact closedness of the jumps, orientation of every chart and the total chart area.
  __int128 twiceArea = 0;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    int sum[2] = { 0, 0 };
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      for (int k = 0; k < 2; ++k)
      {
        sum[k] += topology.FaceEdgeSign(f, c) * result.EdgeJump[e][k];
      }
    }
    if (sum[0] != 0 || sum[1] != 0)
    {
      error = "the integer jumps of the grid map do not close around face " + std::to_string(f);
      return false;
    }
    const auto chart = FaceChart(topology, result, f);
    const __int128 ax = chart[1][0] - chart[0][0], ay = chart[1][1] - chart[0][1];
    const __int128 bx = chart[2][0] - chart[0][0], by = chart[2][1] - chart[0][1];
    const __int128 cross = ax * by - ay * bx;
    twiceArea += cross;
    double raw = 0.0;
    {
      // Wedge of the uncorrected forms on the face: α_U(e01) α_V(e02) − α_V(e01) α_U(e02).
      const int e01 = topology.FaceEdge(f, 0), e20 = topology.FaceEdge(f, 2);
      const double s01 = topology.FaceEdgeSign(f, 0), s20 = topology.FaceEdgeSign(f, 2);
      const double u1 = s01 * alpha(e01, 0), v1 = s01 * alpha(e01, 1);
      const double u2 = -s20 * alpha(e20, 0), v2 = -s20 * alpha(e20, 1);
      raw = u1 * v2 - v1 * u2;
    }
    if (raw <= 0.0)
    {
      ++result.RawInvertedFaces;
    }
    if (cross <= 0 || raw <= 0.0)
    {
      if (cross <= 0)
      {
        ++result.InvertedFaces;
      }
      const int v = topology.GetFaces().Vertex(f, 0);
      result.InvertedZeroDistance = std::max(result.InvertedZeroDistance, dist[v]);
    }
  }
  const __int128 unit = static_cast<__int128>(IntegerGridMap::One) * IntegerGridMap::One;
  // The exact area is an integer up to the odd-value shifts of the vertices (≤ 2^-24 each): round.
  const long double area = static_cast<long double>(twiceArea) / static_cast<long double>(2 * unit);
  result.GridArea = std::llround(area);
  result.SolveMs = MillisecondsSince(solveStart);
  return true;
}

} // namespace cm
