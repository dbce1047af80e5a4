// The harmonic correction of the integer grid map (IntegerGridMap.h): the smallest (cotan Dirichlet energy)
// correction d φ that realises the rounded periods and zero offsets and vanishes on a rigid disk around every
// zero, so that the cone structure of ω at its zeros is kept exactly.
#include "IntegerGridMapSteps.h"

#include "CotanOperators.h"
#include "Timing.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace cm
{
namespace gridmap
{

bool FindZeroDisks(const MeshTopology& topology, const Eigen::MatrixXd& alpha, const std::vector<Zero>& zeros,
  double zeroDiskRadius, IntegerGridMap& result, ZeroDisks& disks, std::string& error)
{
  const int n = topology.NumberOfVertices();
  const int numEdges = topology.NumberOfEdges();
  // Rigid disks around the zeros: multi-source Dijkstra in the grid metric |(dU, dV)|.
  std::vector<double>& dist = disks.Distance;
  dist.assign(n, std::numeric_limits<double>::infinity());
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
  const double radius = std::min(zeroDiskRadius, 0.35 * closest);
  result.DiskRadius = zeros.empty() ? 0.0 : radius;
  std::vector<int>& disk = disks.Disk;
  disk.assign(n, -1);
  for (int v = 0; v < n; ++v)
  {
    if (owner[v] >= 0 && dist[v] < radius)
    {
      disk[v] = owner[v];
    }
  }
  // Every zero's one-ring is rigid with it. The one-rings must be disjoint (QuadMeshFromForms separates zeros
  // whose one-rings touch); a one-ring vertex that only lies in another zero's grid-metric disk (zeros close in
  // grid units on a coarse mesh) is taken out of that disk: a smaller rigid disk changes nothing exact.
  std::vector<int> ringOwner(n, -1);
  for (size_t k = 0; k < zeros.size(); ++k)
  {
    const int z = zeros[k].Vertex;
    for (int i = 0; i < topology.VertexDegree(z); ++i)
    {
      const auto& ev = topology.EdgeVertices(topology.VertexEdge(z, i));
      const int w = ev[0] == z ? ev[1] : ev[0];
      const int other = ringOwner[w] >= 0 ? ringOwner[w] : (owner[w] >= 0 && dist[w] == 0.0 ? owner[w] : -1);
      if (other >= 0 && other != static_cast<int>(k))
      {
        error = "zeros at vertices " + std::to_string(z) + " and " + std::to_string(zeros[other].Vertex) +
          " are adjacent: refine the mesh";
        return false;
      }
      ringOwner[w] = static_cast<int>(k);
    }
  }
  for (int v = 0; v < n; ++v)
  {
    if (ringOwner[v] >= 0)
    {
      disk[v] = ringOwner[v];
    }
  }
  return true;
}

bool PinRigidDisks(const MeshTopology& topology, const std::vector<Zero>& zeros, const ZeroDisks& disks,
  const Eigen::MatrixXd& periodFix, int root, IntegerGridMap& result, HarmonicCorrection& correction,
  std::string& error)
{
  const int n = topology.NumberOfVertices();
  const std::vector<int>& disk = disks.Disk;
  // Dirichlet data on the disks: φ = −χ_k + δ_k with dχ_k = θ-correction on the disk (so the total correction
  // vanishes there) and δ_k the zero's rounding offset. Without zeros: pin the root.
  Eigen::MatrixXd& fixedValue = correction.FixedValue;
  fixedValue = Eigen::MatrixXd::Zero(n, 2);
  std::vector<int>& unknown = correction.Unknown;
  unknown.assign(n, -1);
  int& numUnknowns = correction.NumUnknowns;
  numUnknowns = 0;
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
  return true;
}

bool SolveHarmonicCorrection(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::MatrixXd& periodFix,
  bool factor, bool solve, std::chrono::steady_clock::time_point start, IntegerGridMap& result,
  HarmonicCorrection& correction, std::string& error)
{
  const int n = topology.NumberOfVertices();
  const int numEdges = topology.NumberOfEdges();
  const std::vector<int>& unknown = correction.Unknown;
  const int numUnknowns = correction.NumUnknowns;
  correction.Weights = CotanWeights(topology, mesh.Points);
  const Eigen::VectorXd& weights = correction.Weights;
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
        rhs.row(unknown[a]) += weights[e] * correction.FixedValue.row(b);
      }
    }
  }
  correction.Phi = correction.FixedValue;
  SparseCholesky& solver = correction.Solver;
  if (numUnknowns > 0 && factor)
  {
    const Eigen::SparseMatrix<double> laplacian = ReducedCotanLaplacian(topology, weights, unknown, numUnknowns);
    if (!solver.Compute(laplacian))
    {
      error = "the cotan Laplacian of the grid-map correction could not be factored";
      return false;
    }
    result.FactorizationMs = MillisecondsSince(start);
  }
  if (numUnknowns > 0 && solve)
  {
    const Eigen::MatrixXd x = solver.Solve(rhs);
    if (!x.allFinite())
    {
      error = "the grid-map correction solve failed";
      return false;
    }
    for (int v = 0; v < n; ++v)
    {
      if (unknown[v] >= 0)
      {
        correction.Phi.row(v) = x.row(unknown[v]);
      }
    }
  }
  return true;
}

} // namespace gridmap
} // namespace cm
