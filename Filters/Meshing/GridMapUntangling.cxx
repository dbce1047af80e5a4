// Untangling of the integer grid map (IntegerGridMap.h). The discrete conjugate is least accurate right at the
// zeros, where |ω| → 0, and the cotan weights of obtuse triangles are negative (no maximum principle for the
// correction): a few charts may fold there. Those neighbourhoods are re-embedded with positive weights, in the
// uniformizing coordinate of the zero when there is one; the change is d of a function supported inside the
// neighbourhood, so every period and every zero value stays exact.
#include "IntegerGridMapSteps.h"

#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <complex>

namespace cm
{
namespace gridmap
{

namespace
{

using C = std::complex<double>;


// The k-ring of a vertex where the map folds, to be re-embedded. Everything is stored per region vertex (its
// position in Order), so that one attempt costs in proportion to the region, not to the mesh: Index maps a mesh
// vertex to that position (-1 outside), one array for all regions, cleared again by RegionIndexClear.
struct FoldRegion
{
  int Center = -1;
  int K = 0;
  /// The zero at the centre or -1, and m + 1 for a zero of order m (1 away from the zeros).
  int Zero = -1;
  int M1 = 1;
  /// The region's vertices breadth first and their rings (0 at the centre); its edges and faces (sorted).
  std::vector<int> Order;
  std::vector<int> Rings;
  std::vector<int> Edges, Faces;
  std::vector<int>* Index = nullptr;

  int Local(int v) const { return (*this->Index)[v]; }
  int Ring(int v) const
  {
    const int i = (*this->Index)[v];
    return i < 0 ? -1 : this->Rings[i];
  }
  int Size() const { return static_cast<int>(this->Order.size()); }
};

// Clears the region's entries of the shared index on every way out of an attempt.
struct RegionIndexClear
{
  FoldRegion& Region;
  ~RegionIndexClear()
  {
    for (int v : this->Region.Order)
    {
      (*this->Region.Index)[v] = -1;
    }
  }
};

// The k-ring of `center`: a topological disk (χ = 1) without any other zero strictly inside, else false.
bool GrowFoldRegion(const MeshTopology& topology, const std::vector<int>& zeroIndex, const std::vector<Zero>& zeros,
  int center, int k, FoldRegion& region)
{
  const FaceList& faces = topology.GetFaces();
  region.Center = center;
  region.K = k;
  std::vector<int>& index = *region.Index;
  std::vector<int>& order = region.Order;
  std::vector<int>& rings = region.Rings;
  order = { center };
  rings = { 0 };
  index[center] = 0;
  for (size_t i = 0; i < order.size(); ++i)
  {
    const int v = order[i];
    if (rings[i] == k)
    {
      continue;
    }
    for (int j = 0; j < topology.VertexDegree(v); ++j)
    {
      const auto& ev = topology.EdgeVertices(topology.VertexEdge(v, j));
      const int w = ev[0] == v ? ev[1] : ev[0];
      if (index[w] < 0)
      {
        index[w] = static_cast<int>(order.size());
        order.push_back(w);
        rings.push_back(rings[i] + 1);
      }
    }
  }
  auto ring = [&region](int v) { return region.Ring(v); };
  region.Zero = zeroIndex[center];
  region.M1 = region.Zero >= 0 ? zeros[region.Zero].Order + 1 : 1;
  // Region: a topological disk (χ = 1) without any other zero strictly inside.
  std::vector<int>& regionEdges = region.Edges;
  std::vector<int>& regionFaces = region.Faces;
  regionEdges.clear();
  regionFaces.clear();
  for (int v : order)
  {
    if (v != center && zeroIndex[v] >= 0 && ring(v) < k)
    {
      return false;
    }
    for (int j = 0; j < topology.VertexDegree(v); ++j)
    {
      const int e = topology.VertexEdge(v, j);
      const auto& ev = topology.EdgeVertices(e);
      if (ev[0] == v && ring(ev[1]) >= 0)
      {
        regionEdges.push_back(e);
      }
      else if (ev[1] == v && ring(ev[0]) >= 0)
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
      if (f >= 0 && ring(faces.Vertex(f, 0)) >= 0 && ring(faces.Vertex(f, 1)) >= 0 && ring(faces.Vertex(f, 2)) >= 0)
      {
        regionFaces.push_back(f);
      }
    }
  }
  std::sort(regionFaces.begin(), regionFaces.end());
  regionFaces.erase(std::unique(regionFaces.begin(), regionFaces.end()), regionFaces.end());
  return static_cast<int>(order.size()) - static_cast<int>(regionEdges.size()) +
    static_cast<int>(regionFaces.size()) == 1;
}

// Local chart w = ∫_center (dU + i dV) (single-valued: the map is closed and the region simply connected), per
// region vertex.
std::vector<C> LocalChart(const MeshTopology& topology, const FoldRegion& region, const Eigen::MatrixXd& map)
{
  std::vector<C> w(region.Size(), 0.0);
  std::vector<char> done(region.Size(), 0);
  done[region.Local(region.Center)] = 1;
  std::vector<int> stack{ region.Center };
  for (size_t i = 0; i < stack.size(); ++i)
  {
    const int v = stack[i];
    for (int j = 0; j < topology.VertexDegree(v); ++j)
    {
      const int e = topology.VertexEdge(v, j);
      const auto& ev = topology.EdgeVertices(e);
      const int u = ev[0] == v ? ev[1] : ev[0];
      const int lu = region.Local(u);
      if (lu >= 0 && !done[lu])
      {
        done[lu] = 1;
        const double sign = ev[0] == v ? 1.0 : -1.0;
        w[lu] = w[region.Local(v)] + sign * C(map(e, 0), map(e, 1));
        stack.push_back(u);
      }
    }
  }
  return w;
}

// Coordinates in which to embed: ξ on the boundary ring, continued along the annulus of rings k − 1 and k
// (the (m+1)-th root nearest to the neighbour's), so that it winds once around 0.
bool UniformizingCoordinates(const MeshTopology& topology, const FoldRegion& region, const std::vector<C>& w,
  std::vector<C>& xi)
{
  const int k = region.K, m1 = region.M1;
  const std::vector<int>& ring = region.Rings; // per region vertex
  xi.assign(region.Size(), 0.0);
  if (m1 == 1)
  {
    xi = w;
    return true;
  }
  if (k < 2)
  {
    return false;
  }
  std::vector<char> done(region.Size(), 0);
  int start = -1;
  for (int i = 0; i < region.Size(); ++i)
  {
    if (ring[i] == k)
    {
      start = i;
      break;
    }
  }
  if (start < 0 || std::abs(w[start]) == 0.0)
  {
    return false;
  }
  xi[start] = std::pow(w[start], 1.0 / m1);
  done[start] = 1;
  std::vector<int> stack{ region.Order[start] };
  for (size_t i = 0; i < stack.size(); ++i)
  {
    const int v = stack[i];
    const int lv = region.Local(v);
    for (int j = 0; j < topology.VertexDegree(v); ++j)
    {
      const auto& ev = topology.EdgeVertices(topology.VertexEdge(v, j));
      const int u = ev[0] == v ? ev[1] : ev[0];
      const int lu = region.Local(u);
      if (lu >= 0 && ring[lu] >= k - 1 && !done[lu])
      {
        if (std::abs(w[lu]) == 0.0)
        {
          return false;
        }
        const C root = std::pow(w[lu], 1.0 / m1);
        C best = root;
        for (int r = 1; r < m1; ++r)
        {
          const C candidate = root * std::polar(1.0, 2.0 * M_PI * r / m1);
          if (std::abs(candidate - xi[lv]) < std::abs(best - xi[lv]))
          {
            best = candidate;
          }
        }
        xi[lu] = best;
        done[lu] = 1;
        stack.push_back(u);
      }
    }
  }
  for (int i = 0; i < region.Size(); ++i)
  {
    if (ring[i] == k && !done[i])
    {
      return false;
    }
  }
  return true;
}

// Mean-value weights: for the corner p of a face with angle θ, tan(θ/2) / |x_p − x_q| towards both q. The
// free vertices are those strictly inside (the centre too unless it is a zero); with `pinRing` the one-ring
// of the zero keeps the ξ values given in `xiOut`.
bool MeanValueEmbedding(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points,
  const FoldRegion& region, bool pinRing, bool uniform, GridMapWorkBudget& budget, std::vector<C>& xiOut)
{
  const FaceList& faces = topology.GetFaces();
  const std::vector<int>& ring = region.Rings; // per region vertex
  std::vector<int> innerOf(region.Size(), -1); // region vertex -> unknown
  std::vector<int> inner;                       // unknown -> region vertex
  for (int i = 0; i < region.Size(); ++i)
  {
    if (ring[i] < region.K && (ring[i] > 0 || region.Zero < 0) && !(pinRing && ring[i] == 1))
    {
      innerOf[i] = static_cast<int>(inner.size());
      inner.push_back(i);
    }
  }
  auto local = [&](int v) { return innerOf[region.Local(v)]; };
  if (inner.empty())
  {
    return true;
  }
  budget.Used += static_cast<long long>(inner.size());
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<int>(inner.size()), 2);
  for (int f : region.Faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int p = faces.Vertex(f, c), q = faces.Vertex(f, (c + 1) % 3), r = faces.Vertex(f, (c + 2) % 3);
      if (local(p) < 0)
      {
        continue;
      }
      const Eigen::Vector3d a = points[q] - points[p], b = points[r] - points[p];
      const double t = std::tan(0.5 * std::atan2(a.cross(b).norm(), a.dot(b)));
      for (const auto& [other, length] : { std::pair<int, double>{ q, a.norm() }, std::pair<int, double>{ r, b.norm() } })
      {
        const double weight = uniform ? 1.0 : t / std::max(length, 1e-300);
        triplets.emplace_back(local(p), local(p), weight);
        if (local(other) >= 0)
        {
          triplets.emplace_back(local(p), local(other), -weight);
        }
        else
        {
          rhs(local(p), 0) += weight * xiOut[region.Local(other)].real();
          rhs(local(p), 1) += weight * xiOut[region.Local(other)].imag();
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
}

// w = w_z + ξ^{m+1} (w_z = 0; w = ξ away from the zeros) on the moved vertices, written into `map` on the region's
// edges, and the check of every face of the region (whose edges are all region edges). Kept when every face is
// positive, else the region's edges get their values back.
bool AcceptEmbedding(const MeshTopology& topology, const FoldRegion& region, const std::vector<C>& w,
  const std::vector<C>& xiIn, Eigen::MatrixXd& map)
{
  std::vector<C> placed = w;
  std::vector<char> moved(region.Size(), 0);
  for (int i = 0; i < region.Size(); ++i)
  {
    if (region.Rings[i] < region.K && (region.Rings[i] > 0 || region.Zero < 0))
    {
      C power = 1.0;
      for (int r = 0; r < region.M1; ++r)
      {
        power *= xiIn[i];
      }
      placed[i] = power;
      moved[i] = 1;
    }
  }
  std::vector<std::pair<int, C>> previous; // edge, its old value
  for (int e : region.Edges)
  {
    const auto& ev = topology.EdgeVertices(e);
    const int a = region.Local(ev[0]), b = region.Local(ev[1]);
    if (moved[a] || moved[b])
    {
      previous.emplace_back(e, C(map(e, 0), map(e, 1)));
      const C d = placed[b] - placed[a];
      map(e, 0) = d.real();
      map(e, 1) = d.imag();
    }
  }
  for (int f : region.Faces)
  {
    if (!ChartPositive(topology, map, f))
    {
      for (const auto& [e, value] : previous)
      {
        map(e, 0) = value.real();
        map(e, 1) = value.imag();
      }
      return false;
    }
  }
  return true;
}

// The corner angles at the zero are multiplied by m + 1: an obtuse corner of a simple zero folds. Spread the
// one-ring evenly in angle around ξ = 0 (order and mean radius of the first embedding `first`), then re-embed the
// rest with the one-ring pinned. Returns whether an embedding was accepted (then it is in `map`).
bool SpreadOneRingAndEmbed(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points,
  const FoldRegion& region, const std::vector<C>& w, const std::vector<C>& xi, const std::vector<C>& first,
  bool uniform, GridMapWorkBudget& budget, Eigen::MatrixXd& map)
{
  std::vector<std::pair<double, int>> around; // per region vertex of ring 1
  double radius = 0.0;
  for (int i = 0; i < region.Size(); ++i)
  {
    if (region.Rings[i] == 1)
    {
      around.push_back({ std::arg(first[i]), i });
      radius += std::abs(first[i]);
    }
  }
  std::sort(around.begin(), around.end());
  const int valence = static_cast<int>(around.size());
  radius /= std::max(valence, 1);
  bool ok = false;
  for (double blend : { 0.5, 1.0 })
  {
    if (ok || valence * (M_PI / region.M1) <= 2.0 * M_PI)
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
    ok = MeanValueEmbedding(topology, points, region, true, uniform, budget, second) &&
      AcceptEmbedding(topology, region, w, second, map);
  }
  return ok;
}

// Re-embeds the k-ring of `center` where the map folds. The region's boundary ring keeps its values; the inner
// vertices are placed by a convex-combination (Tutte) map with Floater's mean-value weights of the surface, which
// are positive on any triangle mesh. At a zero of order m the embedding is done in the uniformizing coordinate
// ξ = (w − w_z)^{1/(m+1)}, w = ∫_z (dU + i dV), in which the zero is a regular point, with the zero pinned at
// ξ = 0; then w = w_z + ξ^{m+1}, so the zero keeps its value and its cone angle 2π(m + 1). The change is d of a
// function supported on the inner vertices: closedness, all periods and every zero value are unchanged.
// Returns true when every face of the region is then positively oriented (and commits the change). `index` is the
// shared vertex index (all -1, and so again on return); `budget` is charged the region's size and every solve.
bool UntangleRegion(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points,
  const std::vector<int>& zeroIndex, const std::vector<Zero>& zeros, int center, int k, std::vector<int>& index,
  GridMapWorkBudget& budget, Eigen::MatrixXd& map)
{
  FoldRegion region;
  region.Index = &index;
  const RegionIndexClear clear{ region };
  const bool grown = GrowFoldRegion(topology, zeroIndex, zeros, center, k, region);
  budget.Used += region.Size();
  if (!grown)
  {
    return false;
  }
  const std::vector<C> w = LocalChart(topology, region, map);
  std::vector<C> xi;
  if (!UniformizingCoordinates(topology, region, w, xi))
  {
    return false;
  }
  for (const bool uniform : { false, true })
  {
    std::vector<C> first = xi;
    if (!MeanValueEmbedding(topology, points, region, false, uniform, budget, first))
    {
      return false;
    }
    if (AcceptEmbedding(topology, region, w, first, map) ||
      (region.Zero >= 0 && SpreadOneRingAndEmbed(topology, points, region, w, xi, first, uniform, budget, map)))
    {
      return true;
    }
  }
  return false;
}

// The nearest zero within 4 rings of face f, else the face's first corner. `depth` is -1 everywhere on entry
// and on return.
int UntangleCenter(const MeshTopology& topology, const std::vector<int>& zeroIndex, int f, std::vector<int>& depth)
{
  const FaceList& faces = topology.GetFaces();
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
  return center;
}

} // namespace

int UntangleFolds(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points,
  const std::vector<int>& zeroIndex, const std::vector<Zero>& zeros, GridMapWorkBudget& budget,
  Eigen::MatrixXd& map, int& regions)
{
  const int n = topology.NumberOfVertices();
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
  std::vector<int> depth(n, -1), index(n, -1);
  // Bounded work: when the budget runs out, what is still folded goes back to the caller (which may try another
  // scale while its budget lasts).
  for (int pass = 0; pass < 10 && !folded.empty() && !budget.Exhausted(); ++pass)
  {
    bool progress = false;
    for (int f : folded)
    {
      if (budget.Exhausted())
      {
        break;
      }
      if (ChartPositive(topology, map, f))
      {
        continue; // untangled with an earlier region
      }
      const int center = UntangleCenter(topology, zeroIndex, f, depth);
      for (int k = zeroIndex[center] >= 0 ? 2 : 1; k <= 8; ++k)
      {
        if (UntangleRegion(topology, points, zeroIndex, zeros, center, k, index, budget, map))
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

} // namespace gridmap
} // namespace cm
