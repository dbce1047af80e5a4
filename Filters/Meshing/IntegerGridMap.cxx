#include "IntegerGridMap.h"

#include "CotanOperators.h"
#include "HomologyBasis.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <complex>
#include <map>
#include <chrono>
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


// Whether the chart triangle of face f under the vertex values `w` (complex) is positively oriented.
bool Positive(const MeshTopology& topology, const std::vector<std::complex<double>>& w, int f)
{
  const FaceList& faces = topology.GetFaces();
  const std::complex<double> a = w[faces.Vertex(f, 0)], b = w[faces.Vertex(f, 1)], c = w[faces.Vertex(f, 2)];
  return std::imag(std::conj(b - a) * (c - a)) > 0.0;
}

void RepairZeroNeighbourhood(const MeshTopology& topology, const Eigen::MatrixXd& alpha, const Zero& zero, int k,
  const std::vector<int>& disk, const Eigen::MatrixXd& local, Eigen::MatrixXd& fixedValue)
{
  (void)alpha;
  const int n = topology.NumberOfVertices();
  const int z = zero.Vertex;
  const int m1 = zero.Order + 1;
  const FaceList& faces = topology.GetFaces();
  // Graph rings around z inside the disk.
  std::vector<int> ring(n, -1);
  std::vector<int> order{ z };
  ring[z] = 0;
  for (size_t i = 0; i < order.size(); ++i)
  {
    const int v = order[i];
    for (int j = 0; j < topology.VertexDegree(v); ++j)
    {
      const auto& ev = topology.EdgeVertices(topology.VertexEdge(v, j));
      const int w = ev[0] == v ? ev[1] : ev[0];
      if (ring[w] < 0 && disk[w] == k)
      {
        ring[w] = ring[v] + 1;
        order.push_back(w);
      }
    }
  }
  std::vector<std::complex<double>> w(n, 0.0);
  for (int v : order)
  {
    w[v] = { local(v, 0), local(v, 1) };
  }
  // Faces of the disk (all corners in it) and the depth of the deepest folded one.
  int depth = 1;
  std::vector<int> diskFaces;
  std::vector<std::vector<int>> vertexFaces;
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    const int a = faces.Vertex(f, 0), b = faces.Vertex(f, 1), c = faces.Vertex(f, 2);
    if (ring[a] < 0 || ring[b] < 0 || ring[c] < 0)
    {
      continue;
    }
    diskFaces.push_back(f);
    if (!Positive(topology, w, f))
    {
      depth = std::max(depth, std::max({ ring[a], ring[b], ring[c] }));
    }
  }
  const int maxRing = ring[order.back()];
  if (depth == 1)
  {
    bool folded = false;
    for (int f : diskFaces)
    {
      folded = folded || !Positive(topology, w, f);
    }
    if (!folded)
    {
      return; // nothing to repair
    }
  }
  // Star of the one-ring: the faces whose chart changes when ring-1 vertices move.
  std::vector<int> star;
  for (int f : diskFaces)
  {
    if (ring[faces.Vertex(f, 0)] <= 1 || ring[faces.Vertex(f, 1)] <= 1 || ring[faces.Vertex(f, 2)] <= 1)
    {
      star.push_back(f);
    }
  }
  (void)maxRing;
  // The one-ring in counter-clockwise order around z.
  std::map<int, int> next;
  for (int f : diskFaces)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (faces.Vertex(f, c) == z)
      {
        next[faces.Vertex(f, (c + 1) % 3)] = faces.Vertex(f, (c + 2) % 3);
      }
    }
  }
  std::vector<int> cycle;
  if (next.empty())
  {
    return;
  }
  for (int v = next.begin()->first; cycle.size() <= next.size();)
  {
    cycle.push_back(v);
    const auto it = next.find(v);
    if (it == next.end())
    {
      return;
    }
    v = it->second;
    if (v == cycle[0])
    {
      break;
    }
  }
  const int numRing = static_cast<int>(cycle.size());
  // Angular increments (in (−π, π]) and their total, which must be the cone angle 2π(m + 1).
  std::vector<double> increment(numRing);
  double total = 0.0;
  for (int i = 0; i < numRing; ++i)
  {
    const std::complex<double> a = w[cycle[i]] - w[z], b = w[cycle[(i + 1) % numRing]] - w[z];
    increment[i] = std::arg(b / a);
    total += increment[i];
  }
  // A corner angle ≥ π at the zero cannot be a positively oriented chart triangle: those appear with a
  // principal increment wrapped by −2π. Unwrap the most negative increments until the total is the cone angle.
  const double cone = 2.0 * M_PI * m1;
  const int wraps = static_cast<int>(std::lround((cone - total) / (2.0 * M_PI)));
  if (wraps < 0 || wraps > numRing)
  {
    return;
  }
  for (int j = 0; j < wraps; ++j)
  {
    int worst = 0;
    for (int i = 1; i < numRing; ++i)
    {
      if (increment[i] < increment[worst])
      {
        worst = i;
      }
    }
    increment[worst] += 2.0 * M_PI;
  }
  // Monotone increments in [mean/5, 0.85π], summing to the cone angle (possible when the zero has more than
  // 4(m + 1)/1.7 neighbours).
  const double mean = cone / numRing, lo = 0.2 * mean, hi = 0.85 * M_PI;
  if (numRing * hi <= cone)
  {
    return;
  }
  for (int iteration = 0; iteration < 100; ++iteration)
  {
    double sum = 0.0;
    for (double& a : increment)
    {
      a = std::clamp(a, lo, hi);
      sum += a;
    }
    for (double& a : increment)
    {
      a *= cone / sum;
    }
  }
  const std::vector<std::complex<double>> original = w;
  for (double t : { 1.0, 0.7, 0.5, 0.35, 0.25, 0.15 })
  {
    double theta = std::arg(original[cycle[0]] - original[z]);
    for (int i = 0; i < numRing; ++i)
    {
      const int v = cycle[i];
      w[v] = original[z] + std::polar(t * std::abs(original[v] - original[z]), theta);
      theta += increment[i];
    }
    int folded = 0;
    for (int f : star)
    {
      folded += !Positive(topology, w, f);
    }
    if (std::getenv("CM_DEBUG_REPAIR"))
    {
      fprintf(stderr, "zero %d valence %d depth %d t %g: folded %d\n", z, numRing, depth, t, folded);
    }
    if (folded == 0)
    {
      for (int v : cycle)
      {
        fixedValue(v, 0) += w[v].real() - original[v].real();
        fixedValue(v, 1) += w[v].imag() - original[v].imag();
      }
      return;
    }
  }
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
  const HomologyGenerators generators = TreeCotreeGenerators(topology, mesh.Points);
  const Eigen::MatrixXd theta = DualCohomologyBasis(topology, generators);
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
      rounded[c] = (c == 0 && options.EvenLeaves) ? 2 * std::llround(p[c] / 2.0) : std::llround(p[c]);
      rounding(k, c) = static_cast<double>(rounded[c]) - p[c];
    }
    result.RawPeriods.push_back({ p[0], p[1] });
    result.GeneratorPeriods.push_back(rounded);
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
  result.ZeroShift.assign(zeros.size(), { 0.0, 0.0 });
  for (size_t k = 1; k < zeros.size(); ++k)
  {
    for (int c = 0; c < 2; ++c)
    {
      const double p = tree(zeros[k].Vertex, c);
      result.ZeroShift[k][c] = std::round(p) - p;
    }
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
  Eigen::MatrixXd local = Eigen::MatrixXd::Zero(n, 2); // ∫_z^v α inside the disk of zero z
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
            local.row(w) = local.row(v) + sign * alpha.row(e);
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
  // The discrete conjugate is least accurate right at the zeros, where |ω| → 0: a few triangles of the
  // uncorrected map may fold there. Re-embed each zero's neighbourhood (rigid anyway) in the uniformizing
  // coordinate ξ = w^{1/(m+1)}, w = ∫_z α, by a Tutte (uniform convex-combination) map with the zero at 0 and the
  // surrounding ring fixed, then map back by w = ξ^{m+1}: the zero keeps its cone angle 2π(m+1).
  for (size_t k = 0; k < zeros.size(); ++k)
  {
    RepairZeroNeighbourhood(topology, alpha, zeros[k], static_cast<int>(k), disk, local, fixedValue);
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
  if (numUnknowns > 0)
  {
    const Eigen::SparseMatrix<double> laplacian = ReducedCotanLaplacian(topology, weights, unknown, numUnknowns);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    solver.compute(laplacian);
    if (solver.info() != Eigen::Success)
    {
      error = "the cotan Laplacian of the grid-map correction could not be factored";
      return false;
    }
    result.FactorizationMs = MillisecondsSince(start);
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
  const Eigen::MatrixXd final = alpha + correction;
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
      const FaceList& faces = topology.GetFaces();
      const int v0 = faces.Vertex(f, 0);
      const int e01 = topology.FaceEdge(f, 0), e20 = topology.FaceEdge(f, 2);
      const double s01 = topology.FaceEdgeSign(f, 0), s20 = topology.FaceEdgeSign(f, 2);
      const double u1 = s01 * alpha(e01, 0), v1 = s01 * alpha(e01, 1);
      const double u2 = -s20 * alpha(e20, 0), v2 = -s20 * alpha(e20, 1);
      raw = u1 * v2 - v1 * u2;
      (void)v0;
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
