#include "HomologyBasis.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace cm
{

namespace
{

// Tree path from v up to (and including) its root.
std::vector<int> PathToRoot(const HomologyGenerators& g, int v)
{
  std::vector<int> path{ v };
  while (g.TreeParent[path.back()] >= 0)
  {
    path.push_back(g.TreeParent[path.back()]);
  }
  return path;
}

int OtherEnd(const MeshTopology& topology, int e, int v)
{
  const auto& ev = topology.EdgeVertices(e);
  return ev[0] == v ? ev[1] : ev[0];
}

} // namespace

HomologyGenerators TreeCotreeGenerators(const MeshTopology& topology, const std::vector<Eigen::Vector3d>& points)
{
  const int numVertices = topology.NumberOfVertices();
  const int numEdges = topology.NumberOfEdges();
  const int numFaces = topology.NumberOfFaces();
  HomologyGenerators g;
  g.TreeParent.assign(numVertices, -1);
  g.TreeDepth.assign(numVertices, 0);

  std::vector<double> length(numEdges);
  for (int e = 0; e < numEdges; ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    length[e] = (points[ev[1]] - points[ev[0]]).norm();
  }

  // Roots: the lowest vertex id of each face component.
  std::vector<int> componentRoot(topology.NumberOfComponents(), std::numeric_limits<int>::max());
  const FaceList& faces = topology.GetFaces();
  for (int f = 0; f < numFaces; ++f)
  {
    int& root = componentRoot[topology.FaceComponent(f)];
    for (int c = 0; c < faces.Degree(f); ++c)
    {
      root = std::min(root, faces.Vertex(f, c));
    }
  }
  g.Roots = componentRoot;

  // Shortest-path forest (Dijkstra from all roots; components are disjoint so each gets its own tree).
  std::vector<double> distance(numVertices, std::numeric_limits<double>::infinity());
  std::vector<int> parentEdge(numVertices, -1);
  std::vector<char> done(numVertices, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int root : componentRoot)
  {
    distance[root] = 0.0;
    queue.push({ 0.0, root });
  }
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (done[v])
    {
      continue;
    }
    done[v] = 1;
    if (parentEdge[v] >= 0)
    {
      const int p = OtherEnd(topology, parentEdge[v], v);
      g.TreeParent[v] = p;
      g.TreeDepth[v] = g.TreeDepth[p] + 1;
    }
    for (int i = 0; i < topology.VertexDegree(v); ++i)
    {
      const int e = topology.VertexEdge(v, i);
      const int w = OtherEnd(topology, e, v);
      const double dw = d + length[e];
      if (!done[w] && (dw < distance[w] || (dw == distance[w] && e < parentEdge[w])))
      {
        distance[w] = dw;
        parentEdge[w] = e;
        queue.push({ dw, w });
      }
    }
  }
  std::vector<char> inTree(numEdges, 0);
  for (int v = 0; v < numVertices; ++v)
  {
    if (parentEdge[v] >= 0)
    {
      inTree[parentEdge[v]] = 1;
    }
  }

  // Dual cotree: maximum spanning forest of the faces over non-tree edges, weighted by the loop length.
  std::vector<int> candidates;
  std::vector<double> loopLength(numEdges, 0.0);
  for (int e = 0; e < numEdges; ++e)
  {
    if (!inTree[e] && topology.NumberOfEdgeSides(e) == 2)
    {
      const auto& ev = topology.EdgeVertices(e);
      loopLength[e] = distance[ev[0]] + length[e] + distance[ev[1]];
      candidates.push_back(e);
    }
  }
  std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
    return loopLength[a] != loopLength[b] ? loopLength[a] > loopLength[b] : a < b;
  });
  UnionFind dual(numFaces);
  std::vector<char> inCotree(numEdges, 0);
  for (int e : candidates)
  {
    if (dual.Union(topology.GetEdgeSide(e, 0).Face, topology.GetEdgeSide(e, 1).Face))
    {
      inCotree[e] = 1;
    }
  }

  // Generators, ordered by loop length (shortest first) then edge id, each closing a simple loop in the tree.
  for (int e = 0; e < numEdges; ++e)
  {
    if (!inTree[e] && !inCotree[e])
    {
      g.GeneratorEdges.push_back(e);
    }
  }
  std::sort(g.GeneratorEdges.begin(), g.GeneratorEdges.end(), [&](int a, int b) {
    return loopLength[a] != loopLength[b] ? loopLength[a] < loopLength[b] : a < b;
  });
  for (int e : g.GeneratorEdges)
  {
    const int lo = topology.EdgeVertices(e)[0], hi = topology.EdgeVertices(e)[1];
    // Climb both ends to their lowest common ancestor.
    std::vector<int> fromLo{ lo }, fromHi{ hi };
    int a = lo, b = hi;
    while (a != b)
    {
      if (g.TreeDepth[a] >= g.TreeDepth[b])
      {
        a = g.TreeParent[a];
        fromLo.push_back(a);
      }
      else
      {
        b = g.TreeParent[b];
        fromHi.push_back(b);
      }
    }
    // lo → hi → ... → ancestor → ... → (back to lo)
    std::vector<int> loop{ lo };
    loop.insert(loop.end(), fromHi.begin(), fromHi.end());
    loop.insert(loop.end(), fromLo.rbegin() + 1, fromLo.rend());
    loop.pop_back();
    g.Loops.push_back(std::move(loop));
    g.LoopComponent.push_back(topology.FaceComponent(topology.GetEdgeSide(e, 0).Face));
  }
  return g;
}

Eigen::MatrixXd DualCohomologyBasis(const MeshTopology& topology, const HomologyGenerators& generators)
{
  const int numEdges = topology.NumberOfEdges();
  const int numFaces = topology.NumberOfFaces();
  const int n = static_cast<int>(generators.GeneratorEdges.size());
  Eigen::MatrixXd theta = Eigen::MatrixXd::Zero(numEdges, n);
  std::vector<char> known(numEdges, 0);
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (generators.TreeParent[v] >= 0)
    {
      known[topology.FindEdge(v, generators.TreeParent[v])] = 1;
    }
  }
  for (int k = 0; k < n; ++k)
  {
    theta(generators.GeneratorEdges[k], k) = 1.0;
    known[generators.GeneratorEdges[k]] = 1;
  }
  // The unknown edges form the cotree; boundary edges outside the tree are generators (known) already.
  // Peel: a face with exactly one unknown edge determines it from closedness.
  const FaceList& faces = topology.GetFaces();
  std::vector<int> unknownCount(numFaces, 0);
  for (int f = 0; f < numFaces; ++f)
  {
    for (int c = 0; c < faces.Degree(f); ++c)
    {
      unknownCount[f] += known[topology.FaceEdge(f, c)] ? 0 : 1;
    }
  }
  std::vector<int> ready;
  for (int f = 0; f < numFaces; ++f)
  {
    if (unknownCount[f] == 1)
    {
      ready.push_back(f);
    }
  }
  while (!ready.empty())
  {
    const int f = ready.back();
    ready.pop_back();
    if (unknownCount[f] != 1)
    {
      continue;
    }
    int unknownCorner = -1;
    for (int c = 0; c < faces.Degree(f) && unknownCorner < 0; ++c)
    {
      unknownCorner = known[topology.FaceEdge(f, c)] ? -1 : c;
    }
    // Closedness of f: Σ_sides sign · θ(e) = 0 determines θ on the unknown side, for every column.
    const int e = topology.FaceEdge(f, unknownCorner);
    const double sign = topology.FaceEdgeSign(f, unknownCorner);
    for (int k = 0; k < n; ++k)
    {
      double sum = 0.0;
      for (int c = 0; c < faces.Degree(f); ++c)
      {
        if (c != unknownCorner)
        {
          sum += topology.FaceEdgeSign(f, c) * theta(topology.FaceEdge(f, c), k);
        }
      }
      theta(e, k) = -sum / sign;
    }
    known[e] = 1;
    for (int i = 0; i < topology.NumberOfEdgeSides(e); ++i)
    {
      const int other = topology.GetEdgeSide(e, i).Face;
      if (--unknownCount[other] == 1)
      {
        ready.push_back(other);
      }
    }
  }
  for (int e = 0; e < numEdges; ++e)
  {
    if (!known[e])
    {
      throw std::runtime_error("cotree peeling left edge " + std::to_string(e) + " undetermined");
    }
  }
  return theta;
}

Eigen::MatrixXd WedgeMatrix(const MeshTopology& topology, const Eigen::MatrixXd& forms)
{
  const int n = static_cast<int>(forms.cols());
  const FaceList& faces = topology.GetFaces();
  // Face-local potentials u_c (u_0 = 0): closed forms integrate consistently around a face. The Whitney wedge of
  // fan triangle (0, c, c+1) is ½ (u_c u_{c+1}ᵀ − u_{c+1} u_cᵀ); accumulated in place (no per-face or
  // per-triangle matrices: fresh memory is costly).
  Eigen::MatrixXd upper = Eigen::MatrixXd::Zero(n, n);
  std::vector<double> current(n), next(n);
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < n; ++k)
    {
      current[k] = topology.FaceEdgeSign(f, 0) * forms(topology.FaceEdge(f, 0), k);
    }
    for (int c = 1; c + 1 < faces.Degree(f); ++c)
    {
      const int e = topology.FaceEdge(f, c);
      const double sign = topology.FaceEdgeSign(f, c);
      for (int k = 0; k < n; ++k)
      {
        next[k] = current[k] + sign * forms(e, k);
      }
      for (int i = 0; i < n; ++i)
      {
        for (int j = i + 1; j < n; ++j)
        {
          upper(i, j) += current[i] * next[j] - next[i] * current[j];
        }
      }
      std::swap(current, next);
    }
  }
  const Eigen::MatrixXd half = 0.5 * upper;
  return half - half.transpose();
}

Eigen::MatrixXi IntersectionMatrix(const MeshTopology& topology, const Eigen::MatrixXd& cohomologyBasis)
{
  return IntersectionMatrixFromWedge(WedgeMatrix(topology, cohomologyBasis));
}

Eigen::MatrixXi IntersectionMatrixFromWedge(const Eigen::MatrixXd& wedge)
{
  const int n = static_cast<int>(wedge.rows());
  if (n == 0)
  {
    return Eigen::MatrixXi(0, 0); // genus 0: no generators
  }
  Eigen::MatrixXi w = wedge.array().round().cast<int>().matrix();
  if ((wedge - w.cast<double>()).cwiseAbs().maxCoeff() > 1e-6 * std::max(1.0, wedge.cwiseAbs().maxCoeff()))
  {
    throw std::runtime_error("the wedge matrix of the cohomology basis is not integral: the cochains are not "
                             "closed integral forms");
  }
  const Eigen::MatrixXd inverse = w.cast<double>().inverse();
  Eigen::MatrixXi intersection = (-inverse).array().round().cast<int>().matrix();
  if (intersection * w != -Eigen::MatrixXi::Identity(n, n))
  {
    throw std::runtime_error("the wedge matrix of the cohomology basis is not unimodular");
  }
  return intersection;
}

Eigen::MatrixXi SymplecticBasis(const Eigen::MatrixXi& intersection)
{
  const int n = static_cast<int>(intersection.rows());
  if (n % 2 != 0 || intersection.cols() != n || intersection.transpose() != -intersection)
  {
    throw std::runtime_error("intersection matrix is not square, even-sized and antisymmetric");
  }
  using Vec = Eigen::Matrix<long long, Eigen::Dynamic, 1>;
  const Eigen::Matrix<long long, Eigen::Dynamic, Eigen::Dynamic> form = intersection.cast<long long>();
  auto pair = [&](const Vec& x, const Vec& y) { return static_cast<long long>(x.dot(form * y)); };
  std::vector<Vec> remaining;
  for (int i = 0; i < n; ++i)
  {
    remaining.push_back(Vec::Unit(n, i));
  }
  std::vector<Vec> as, bs;
  while (!remaining.empty())
  {
    const Vec x = remaining.front();
    remaining.erase(remaining.begin());
    // Euclid on the pairings ⟨x, r_k⟩ until exactly one is nonzero.
    int pivot = -1;
    for (;;)
    {
      pivot = -1;
      int nonzero = 0;
      for (int k = 0; k < static_cast<int>(remaining.size()); ++k)
      {
        const long long p = pair(x, remaining[k]);
        if (p != 0)
        {
          ++nonzero;
          if (pivot < 0 || std::llabs(p) < std::llabs(pair(x, remaining[pivot])))
          {
            pivot = k;
          }
        }
      }
      if (pivot < 0)
      {
        throw std::runtime_error("intersection matrix is degenerate");
      }
      if (nonzero == 1)
      {
        break;
      }
      const long long p0 = pair(x, remaining[pivot]);
      for (int k = 0; k < static_cast<int>(remaining.size()); ++k)
      {
        if (k != pivot)
        {
          const long long q = pair(x, remaining[k]) / p0;
          remaining[k] -= q * remaining[pivot];
        }
      }
    }
    const long long value = pair(x, remaining[pivot]);
    if (std::llabs(value) != 1)
    {
      throw std::runtime_error("intersection matrix is not unimodular");
    }
    const Vec y = value * remaining[pivot];
    remaining.erase(remaining.begin() + pivot);
    for (Vec& v : remaining)
    {
      const long long vy = pair(v, y), vx = pair(v, x);
      v = v - vy * x + vx * y;
    }
    as.push_back(x);
    bs.push_back(y);
  }
  const int g = n / 2;
  Eigen::MatrixXi basis(n, n);
  for (int i = 0; i < g; ++i)
  {
    basis.row(i) = as[i].cast<int>().transpose();
    basis.row(g + i) = bs[i].cast<int>().transpose();
  }
  Eigen::MatrixXi j = Eigen::MatrixXi::Zero(n, n);
  j.topRightCorner(g, g).setIdentity();
  j.bottomLeftCorner(g, g) = -Eigen::MatrixXi::Identity(g, g);
  if (basis * intersection * basis.transpose() != j)
  {
    throw std::runtime_error("symplectic reduction failed");
  }
  return basis;
}

bool ChainOfClosedWalk(const MeshTopology& topology, const std::vector<int>& walk, Chain& chain, std::string& error)
{
  chain.clear();
  const int n = static_cast<int>(walk.size());
  if (n < 2)
  {
    error = "a closed loop needs at least 2 vertices, got " + std::to_string(n);
    return false;
  }
  for (int i = 0; i < n; ++i)
  {
    const int u = walk[i], v = walk[(i + 1) % n];
    const int e = topology.FindEdge(u, v);
    if (e < 0)
    {
      error = "vertices " + std::to_string(u) + " and " + std::to_string(v) + " (positions " + std::to_string(i) +
        ", " + std::to_string((i + 1) % n) + " of the loop) are not joined by an edge";
      return false;
    }
    int& coefficient = chain[e];
    coefficient += u < v ? 1 : -1;
    if (coefficient == 0)
    {
      chain.erase(e);
    }
  }
  return true;
}

Eigen::VectorXd Periods(const Chain& chain, const Eigen::MatrixXd& forms)
{
  Eigen::VectorXd periods = Eigen::VectorXd::Zero(forms.cols());
  for (const auto& [e, coefficient] : chain)
  {
    periods += coefficient * forms.row(e).transpose();
  }
  return periods;
}

std::vector<int> CombinedClosedWalk(
  const MeshTopology& topology, const HomologyGenerators& generators, const Eigen::VectorXi& coefficients)
{
  (void)topology;
  // Concatenate root-based loops: root → lo (tree), lo → hi, hi → root (tree); reversed for negative counts.
  std::vector<int> walk;
  for (int k = 0; k < coefficients.size(); ++k)
  {
    if (coefficients[k] == 0)
    {
      continue;
    }
    const int e = generators.GeneratorEdges[k];
    const int lo = topology.EdgeVertices(e)[0], hi = topology.EdgeVertices(e)[1];
    std::vector<int> fromLo = PathToRoot(generators, lo), fromHi = PathToRoot(generators, hi);
    std::vector<int> based(fromLo.rbegin(), fromLo.rend()); // root .. lo
    based.insert(based.end(), fromHi.begin(), fromHi.end()); // hi .. root
    if (coefficients[k] < 0)
    {
      std::reverse(based.begin(), based.end());
    }
    for (int r = 0; r < std::abs(coefficients[k]); ++r)
    {
      if (!walk.empty())
      {
        walk.pop_back(); // the shared root
      }
      walk.insert(walk.end(), based.begin(), based.end());
    }
  }
  // Free reduction: cancel every u → w → u backtrack.
  std::vector<int> reduced;
  for (int v : walk)
  {
    if (reduced.size() >= 2 && reduced[reduced.size() - 2] == v)
    {
      reduced.pop_back();
    }
    else if (reduced.empty() || reduced.back() != v)
    {
      reduced.push_back(v);
    }
  }
  // Cyclic reduction: the walk is closed (first == last); drop matching ends root → x ... x → root.
  size_t begin = 0, end = reduced.size(); // [begin, end) with reduced[begin] == reduced[end - 1]
  while (end - begin > 3 && reduced[begin + 1] == reduced[end - 2])
  {
    ++begin;
    --end;
  }
  if (end - begin <= 2)
  {
    return {};
  }
  return std::vector<int>(reduced.begin() + begin, reduced.begin() + end - 1);
}

} // namespace cm
