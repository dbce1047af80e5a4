// The cross field of a cone divisor (ConeGridMap.h step 1) and the affine elimination of the seamless map's
// constraints.
#include "ConeGridMapSteps.h"

#include "CotanOperators.h"
#include "SparseCholesky.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <map>
#include <numeric>

namespace cm
{
namespace conegrid
{

std::vector<FaceFrame> FaceFrames(const SurfaceMesh& mesh, const MeshTopology& topology)
{
  const FaceList& faces = topology.GetFaces();
  std::vector<FaceFrame> frames(topology.NumberOfFaces());
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    const Eigen::Vector3d& p0 = mesh.Points[faces.Vertex(f, 0)];
    const Eigen::Vector3d e1 = mesh.Points[faces.Vertex(f, 1)] - p0;
    const Eigen::Vector3d e2 = mesh.Points[faces.Vertex(f, 2)] - p0;
    const Eigen::Vector3d n = e1.cross(e2);
    FaceFrame& frame = frames[f];
    frame.Area = 0.5 * n.norm();
    frame.X = e1.normalized();
    frame.Y = n.normalized().cross(frame.X);
    frame.Q[0] = Eigen::Vector2d::Zero();
    frame.Q[1] = Eigen::Vector2d(e1.norm(), 0.0);
    frame.Q[2] = Eigen::Vector2d(e2.dot(frame.X), e2.dot(frame.Y));
  }
  return frames;
}

double AngleInFrame(const FaceFrame& frame, const Eigen::Vector3d& v)
{
  return std::atan2(v.dot(frame.Y), v.dot(frame.X));
}

namespace
{

constexpr double Pi = 3.14159265358979323846;
constexpr double QuarterTurn = Pi / 2.0;

// Angle in (−π, π].
double Wrap(double a)
{
  a = std::fmod(a + Pi, 2.0 * Pi);
  if (a < 0.0)
  {
    a += 2.0 * Pi;
  }
  return a - Pi;
}


// The matchings r_e of the edges off the dual tree, so that around every vertex they add up to the holonomy H_v
// of the transport in quarter turns (≡ 4 − k_v: the vertex is a cone exactly when it has a cone). The mismatch
// m_e of an edge is the holonomy around its dual cycle; it is a multiple of π/2 plus a combination of the
// homology loops' residuals, which rounding m_e edge by edge could carry into a vertex (a singularity where there
// is no cone) when the residuals are large. So only the 2g edges that close a spanning tree of the other edges
// are rounded; the tree's edges then follow from the vertex sums, from the leaves to the root.
bool RoundMatchings(const MeshTopology& topology, const std::vector<double>& transport, const Eigen::VectorXd& kappa,
  CrossField& field, std::string& error)
{
  const int numVertices = topology.NumberOfVertices(), numEdges = topology.NumberOfEdges();
  // s(v, e) = −1 at the low vertex, +1 at the high one: Σ_e s(v, e) transport_e is the holonomy around v.
  std::vector<double> holonomy(numVertices, 0.0);
  for (int e = 0; e < numEdges; ++e)
  {
    holonomy[topology.EdgeVertices(e)[0]] -= transport[e];
    holonomy[topology.EdgeVertices(e)[1]] += transport[e];
  }
  std::vector<int> parentEdge(numVertices, -1), order;
  std::vector<char> reached(numVertices, 0), treeEdge(numEdges, 0);
  for (int root = 0; root < numVertices; ++root)
  {
    if (reached[root] || !topology.IsVertexUsed(root))
    {
      continue;
    }
    reached[root] = 1;
    order.push_back(root);
    for (size_t i = order.size() - 1; i < order.size(); ++i)
    {
      const int v = order[i];
      for (int j = 0; j < topology.VertexDegree(v); ++j)
      {
        const int e = topology.VertexEdge(v, j);
        const int w = topology.EdgeVertices(e)[0] == v ? topology.EdgeVertices(e)[1] : topology.EdgeVertices(e)[0];
        if (field.TreeEdge[e] || reached[w])
        {
          continue;
        }
        reached[w] = 1;
        parentEdge[w] = e;
        treeEdge[e] = 1;
        order.push_back(w);
      }
    }
  }
  for (int e = 0; e < numEdges; ++e)
  {
    if (!field.TreeEdge[e] && !treeEdge[e])
    {
      const double m = field.Theta[topology.LeftFace(e)] + transport[e] - field.Theta[topology.RightFace(e)];
      field.Matching[e] = static_cast<int>(std::lround(m / QuarterTurn));
    }
  }
  auto side = [&](int v, int e) { return topology.EdgeVertices(e)[0] == v ? -1 : 1; };
  for (size_t i = order.size(); i-- > 0;)
  {
    const int v = order[i];
    long sum = 0;
    for (int j = 0; j < topology.VertexDegree(v); ++j)
    {
      const int e = topology.VertexEdge(v, j);
      if (e != parentEdge[v] && !field.TreeEdge[e])
      {
        sum += side(v, e) * field.Matching[e];
      }
    }
    const long target = std::lround(holonomy[v] / QuarterTurn);
    if (std::abs(holonomy[v] / QuarterTurn - static_cast<double>(target)) > 1e-6 ||
      ((target - std::lround(kappa[v] / QuarterTurn)) % 4 + 4) % 4 != 0)
    {
      error = "the transport around vertex " + std::to_string(v) + " is not its cone angle";
      return false;
    }
    if (parentEdge[v] >= 0)
    {
      field.Matching[parentEdge[v]] = static_cast<int>(side(v, parentEdge[v]) * (target - sum));
    }
    else if (((target - sum) % 4 + 4) % 4 != 0)
    {
      error = "the matchings around vertex " + std::to_string(v) + " do not add up to its cone angle";
      return false;
    }
  }
  return true;
}

} // namespace

Eigen::VectorXd AngleDefects(const SurfaceMesh& mesh, const MeshTopology& topology)
{
  const FaceList& faces = topology.GetFaces();
  Eigen::VectorXd defect = Eigen::VectorXd::Constant(topology.NumberOfVertices(), 2.0 * Pi);
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector3d& p = mesh.Points[faces.Vertex(f, c)];
      const Eigen::Vector3d a = mesh.Points[faces.Vertex(f, (c + 1) % 3)] - p;
      const Eigen::Vector3d b = mesh.Points[faces.Vertex(f, (c + 2) % 3)] - p;
      defect[faces.Vertex(f, c)] -= std::atan2(a.cross(b).norm(), a.dot(b));
    }
  }
  return defect;
}

namespace
{

/// The developed offset from cone `from` to the nearest other cone (in the field's charts, as a complex number in
/// the chart of a face at `from`): a shortest dual path by face centroids in the metric e^{2u} (Dijkstra), developed
/// face by face with the matchings' quarter turns. 0 when no other cone is reached.
std::complex<double> NearestConeOffset(const SurfaceMesh& mesh, const MeshTopology& topology,
  const std::vector<FaceFrame>& frames, const CrossField& field, const std::vector<Eigen::Vector3d>& centroids,
  const std::vector<double>& scales, const std::vector<char>& cone, int from)
{
  const FaceList& faces = topology.GetFaces();
  const int nf = topology.NumberOfFaces();
  auto centroid = [&](int f) { return centroids[f]; };
  auto scale = [&](int f) { return scales[f]; };
  auto chart = [&](int f, const Eigen::Vector3d& w) { // w in face f's plane, in f's chart
    return std::polar(w.norm() * scale(f), AngleInFrame(frames[f], w) - field.Theta[f]);
  };
  auto coneOf = [&](int f) {
    for (int c = 0; c < 3; ++c)
    {
      const int v = faces.Vertex(f, c);
      if (cone[v] && v != from)
      {
        return v;
      }
    }
    return -1;
  };
  std::vector<double> distance(nf, std::numeric_limits<double>::infinity());
  std::vector<int> previous(nf, -1), via(nf, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (int f = 0; f < nf; ++f)
  {
    if (faces.Vertex(f, 0) == from || faces.Vertex(f, 1) == from || faces.Vertex(f, 2) == from)
    {
      distance[f] = 0.0;
      queue.push({ 0.0, f });
    }
  }
  int last = -1;
  while (!queue.empty() && last < 0)
  {
    const auto [d, f] = queue.top();
    queue.pop();
    if (d > distance[f])
    {
      continue;
    }
    if (coneOf(f) >= 0)
    {
      last = f;
      break;
    }
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      const int g = topology.LeftFace(e) == f ? topology.RightFace(e) : topology.LeftFace(e);
      const double step = 0.5 * (scale(f) + scale(g)) * (centroid(g) - centroid(f)).norm();
      if (g >= 0 && d + step < distance[g])
      {
        distance[g] = d + step;
        previous[g] = f;
        via[g] = e;
        queue.push({ distance[g], g });
      }
    }
  }
  if (last < 0)
  {
    return 0.0;
  }
  std::vector<int> path{ last };
  while (previous[path.back()] >= 0)
  {
    path.push_back(previous[path.back()]);
  }
  std::reverse(path.begin(), path.end());
  // z_start = i^turns z_current: crossing e from its left face multiplies by i^{-r}, from its right face by i^{r}.
  static const std::complex<double> I(0.0, 1.0);
  int turns = 0;
  std::complex<double> offset = chart(path[0], centroid(path[0]) - mesh.Points[from]);
  for (size_t k = 1; k < path.size(); ++k)
  {
    const int f = path[k - 1], g = path[k], e = via[g];
    const Eigen::Vector3d mid =
      0.5 * (mesh.Points[topology.EdgeVertices(e)[0]] + mesh.Points[topology.EdgeVertices(e)[1]]);
    offset += std::pow(I, turns) * chart(f, mid - centroid(f));
    turns += topology.LeftFace(e) == f ? -field.Matching[e] : field.Matching[e];
    offset += std::pow(I, turns) * chart(g, centroid(g) - mid);
  }
  offset += std::pow(I, turns) * chart(last, mesh.Points[coneOf(last)] - centroid(last));
  return offset;
}

/// Turns the whole field (every Theta by one angle φ: the matchings and the holonomies do not change) so that the
/// offsets from each cone to its nearest cone lie along the grid's axes on average (the 4-fold mean of their
/// directions, weighted by length), when there are at least 3 cones and those offsets do share two perpendicular
/// directions (concentration ≥ 0.9: a symmetric divisor such as the cube's). The field's rotation is free; the
/// integer grid map is not: with a generic rotation the cube divisor's offsets round to a twisted layout (the
/// "volleyball", each corner one quad beside the next corner's grid line) instead of the cube.
void AlignFieldWithCones(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<FaceFrame>& frames,
  const Eigen::VectorXd& kappa, CrossField& field)
{
  std::vector<char> cone(topology.NumberOfVertices(), 0);
  int cones = 0;
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    cone[v] = std::abs(kappa[v]) > 1e-9 ? 1 : 0;
    cones += cone[v];
  }
  if (cones < 3)
  {
    return; // two cones' offsets are trivially along one line: any rotation is as arbitrary as the start's
  }
  // Per face its centroid and conformal scale e^{mean u}, for the cones' shortest paths.
  const FaceList& faces = topology.GetFaces();
  std::vector<Eigen::Vector3d> centroids(topology.NumberOfFaces());
  std::vector<double> scales(topology.NumberOfFaces());
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    const int a = faces.Vertex(f, 0), b = faces.Vertex(f, 1), c = faces.Vertex(f, 2);
    centroids[f] = (mesh.Points[a] + mesh.Points[b] + mesh.Points[c]) / 3.0;
    scales[f] = std::exp((field.LogScale[a] + field.LogScale[b] + field.LogScale[c]) / 3.0);
  }
  std::complex<double> sum(0.0, 0.0);
  double total = 0.0;
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (cone[v])
    {
      const std::complex<double> offset =
        NearestConeOffset(mesh, topology, frames, field, centroids, scales, cone, v);
      sum += std::abs(offset) * std::polar(1.0, 4.0 * std::arg(offset));
      total += std::abs(offset);
    }
  }
  field.AlignmentConcentration = total > 0.0 ? std::abs(sum) / total : 0.0;
  if (field.AlignmentConcentration < 0.9)
  {
    return; // offsets in no common pair of directions: any rotation is as arbitrary as the start's
  }
  const double phi = std::arg(sum) / 4.0;
  for (double& theta : field.Theta)
  {
    theta += phi;
  }
  field.AlignmentAngle = phi;
}

} // namespace

bool ComputeCrossField(const SurfaceMesh& mesh, const MeshTopology& topology, const std::vector<FaceFrame>& frames,
  const Eigen::VectorXd& kappa, CrossField& field, std::string& error)
{
  const int numVertices = topology.NumberOfVertices();
  const int numEdges = topology.NumberOfEdges();
  const int numFaces = topology.NumberOfFaces();
  const FaceList& faces = topology.GetFaces();

  // L x = K − κ with x(0) = 0; u = −x is the log conformal factor, α_e = w_e (x_hi − x_lo) the change of the
  // connection across e from its right face to its left face (Σ around a vertex, counter-clockwise: −(L x)_v).
  const Eigen::VectorXd weights = CotanWeights(topology, mesh.Points);
  const Eigen::VectorXd rhs = AngleDefects(mesh, topology) - kappa;
  std::vector<int> unknown(numVertices);
  for (int v = 0; v < numVertices; ++v)
  {
    unknown[v] = v - 1;
  }
  SparseCholesky laplacian(ReducedCotanLaplacian(topology, weights, unknown, numVertices - 1));
  if (!laplacian.ok())
  {
    error = "the cotan Laplacian is not positive definite (degenerate triangles?)";
    return false;
  }
  const Eigen::VectorXd solved = laplacian.Solve(rhs.tail(numVertices - 1));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(numVertices);
  x.tail(numVertices - 1) = solved;
  field.LogScale = -x;

  // Transport across every edge from its left face to its right face: Levi-Civita (the angle to the shared edge
  // is kept) plus −α_e.
  std::vector<double> transport(numEdges, 0.0);
  for (int e = 0; e < numEdges; ++e)
  {
    const int left = topology.LeftFace(e), right = topology.RightFace(e);
    if (left < 0 || right < 0)
    {
      error = "the surface has a boundary edge (" + std::to_string(topology.EdgeVertices(e)[0]) + ", " +
        std::to_string(topology.EdgeVertices(e)[1]) + ")";
      return false;
    }
    const int lo = topology.EdgeVertices(e)[0], hi = topology.EdgeVertices(e)[1];
    const Eigen::Vector3d edge = mesh.Points[hi] - mesh.Points[lo];
    transport[e] =
      AngleInFrame(frames[right], edge) - AngleInFrame(frames[left], edge) - weights[e] * (x[hi] - x[lo]);
  }

  // Breadth-first dual spanning tree from face 0: exact transport along the tree, quarter-turn matchings on the
  // other edges.
  field.Theta.assign(numFaces, 0.0);
  field.TreeEdge.assign(numEdges, 0);
  field.Matching.assign(numEdges, 0);
  std::vector<char> reached(numFaces, 0);
  std::deque<int> queue{ 0 };
  reached[0] = 1;
  while (!queue.empty())
  {
    const int f = queue.front();
    queue.pop_front();
    for (int c = 0; c < 3; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      const bool fIsLeft = topology.LeftFace(e) == f;
      const int g = fIsLeft ? topology.RightFace(e) : topology.LeftFace(e);
      if (reached[g])
      {
        continue;
      }
      reached[g] = 1;
      field.TreeEdge[e] = 1;
      field.Theta[g] = field.Theta[f] + (fIsLeft ? transport[e] : -transport[e]);
      queue.push_back(g);
    }
  }
  if (!RoundMatchings(topology, transport, kappa, field, error))
  {
    return false;
  }

  // Spread the mismatch the matchings leave (the Abel–Jacobi residual on the homology loops) by least squares:
  // min Σ_e (θ_R − θ_L − transport_e + r_e π/2)², θ_0 = 0, on the dual graph.
  {
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(numFaces - 1);
    for (int e = 0; e < numEdges; ++e)
    {
      const int l = topology.LeftFace(e) - 1, r = topology.RightFace(e) - 1;
      const double target = transport[e] - field.Matching[e] * QuarterTurn;
      if (l >= 0)
      {
        entries.emplace_back(l, l, 1.0);
        b[l] -= target;
      }
      if (r >= 0)
      {
        entries.emplace_back(r, r, 1.0);
        b[r] += target;
      }
      if (l >= 0 && r >= 0)
      {
        entries.emplace_back(l, r, -1.0);
        entries.emplace_back(r, l, -1.0);
      }
    }
    Eigen::SparseMatrix<double> dual(numFaces - 1, numFaces - 1);
    dual.setFromTriplets(entries.begin(), entries.end());
    SparseCholesky cholesky(dual);
    if (!cholesky.ok())
    {
      error = "the frame smoothing failed (dual graph not connected?)";
      return false;
    }
    const Eigen::VectorXd theta = cholesky.Solve(b);
    for (int f = 1; f < numFaces; ++f)
    {
      field.Theta[f] = theta[f - 1];
    }
  }
  field.MaxFrameMismatch = 0.0;
  for (int e = 0; e < numEdges; ++e)
  {
    const double m = field.Theta[topology.LeftFace(e)] + transport[e] - field.Matching[e] * QuarterTurn -
      field.Theta[topology.RightFace(e)];
    field.MaxFrameMismatch = std::max(field.MaxFrameMismatch, std::abs(m));
  }

  // Holonomy of the connection around every vertex, counter-clockwise (crossing each edge v → w from its right
  // face to its left face): κ_v modulo 2π.
  std::vector<double> holonomy(numVertices, 0.0);
  for (int e = 0; e < numEdges; ++e)
  {
    // Around lo the edge is crossed right → left (−transport), around hi left → right (+transport).
    holonomy[topology.EdgeVertices(e)[0]] -= transport[e];
    holonomy[topology.EdgeVertices(e)[1]] += transport[e];
  }
  field.VertexHolonomyError = 0.0;
  for (int v = 0; v < numVertices; ++v)
  {
    if (topology.IsVertexUsed(v))
    {
      field.VertexHolonomyError = std::max(field.VertexHolonomyError, std::abs(Wrap(holonomy[v] - kappa[v])));
    }
  }
  (void)faces;
  AlignFieldWithCones(mesh, topology, frames, kappa, field);
  return true;
}

AffineElimination::AffineElimination(std::vector<int> priority)
  : Priority(std::move(priority))
  , Definition(this->Priority.size(), -1)
{
}

AffineElimination::Expression AffineElimination::Expand(int var)
{
  if (this->Definition[var] < 0)
  {
    return { { { var, 1.0 } }, 0.0 };
  }
  Expression& stored = this->Definitions[this->Definition[var]];
  bool allFree = true;
  for (const Term& t : stored.Terms)
  {
    allFree = allFree && this->Definition[t.Var] < 0;
  }
  if (allFree)
  {
    return stored;
  }
  std::map<int, double> sum;
  double constant = stored.Constant;
  const std::vector<Term> terms = stored.Terms;
  for (const Term& t : terms)
  {
    const Expression sub = this->Expand(t.Var);
    constant += t.Coef * sub.Constant;
    for (const Term& s : sub.Terms)
    {
      sum[s.Var] += t.Coef * s.Coef;
    }
  }
  Expression expanded;
  expanded.Constant = constant;
  for (const auto& [v, c] : sum)
  {
    if (std::abs(c) > 1e-12)
    {
      expanded.Terms.push_back({ v, c });
    }
  }
  this->Definitions[this->Definition[var]] = expanded; // path compression
  return expanded;
}

bool AffineElimination::Add(const std::vector<Term>& terms, double rhs)
{
  std::map<int, double> sum;
  double constant = 0.0;
  for (const Term& t : terms)
  {
    const Expression sub = this->Expand(t.Var);
    constant += t.Coef * sub.Constant;
    for (const Term& s : sub.Terms)
    {
      sum[s.Var] += t.Coef * s.Coef;
    }
  }
  double largest = 0.0;
  for (const auto& [v, c] : sum)
  {
    largest = std::max(largest, std::abs(c));
  }
  double value = rhs - constant;
  if (largest < 1e-9)
  {
    return std::abs(value) < 1e-6 * std::max(1.0, std::abs(rhs));
  }
  // A row of integer coefficients with a common factor (a cut path that leaves and returns to the same node
  // counts its translation twice) is divided by it.
  {
    long long common = 0;
    bool integral = true;
    for (const auto& [v, c] : sum)
    {
      const double r = std::round(c);
      integral = integral && std::abs(c - r) < 1e-12;
      common = std::gcd(common, std::llabs(static_cast<long long>(r)));
    }
    if (integral && common > 1)
    {
      for (auto& [v, c] : sum)
      {
        c /= static_cast<double>(common);
      }
      value /= static_cast<double>(common);
      largest /= static_cast<double>(common);
    }
  }
  // The pivot: the lowest priority first. Real variables (priority 0) take any coefficient; integer ones only ±1,
  // so that every expansion of an integer quantity stays an integer combination of free integer variables (the
  // transitions' rotations have integer entries): rounding those variables then makes every quantity an integer.
  int pivot = -1;
  for (int level = 0; pivot < 0 && level <= 2; ++level)
  {
    for (const auto& [v, c] : sum)
    {
      if (this->Priority[v] != level || std::abs(c) < 1e-6 * largest)
      {
        continue;
      }
      if (level > 0 && std::abs(std::abs(c) - 1.0) > 1e-12)
      {
        continue;
      }
      if (pivot < 0 || std::abs(c) > std::abs(sum[pivot]))
      {
        pivot = v;
      }
    }
  }
  if (pivot < 0)
  {
    for (const auto& [v, c] : sum)
    {
      if (pivot < 0 || std::abs(c) > std::abs(sum[pivot]))
      {
        pivot = v;
      }
    }
  }
  const double a = sum[pivot];
  Expression definition;
  definition.Constant = value / a;
  for (const auto& [v, c] : sum)
  {
    if (v != pivot && std::abs(c) > 1e-12 * largest)
    {
      definition.Terms.push_back({ v, -c / a });
    }
  }
  this->Definition[pivot] = static_cast<int>(this->Definitions.size());
  this->Definitions.push_back(std::move(definition));
  return true;
}

} // namespace conegrid
} // namespace cm
