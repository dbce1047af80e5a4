#include "QuadFormZeros.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <queue>

namespace cm
{

bool BuildChart(const MeshTopology& topology, const std::vector<int>& incidentQuads,
  const std::vector<char>& onBoundary, const std::vector<std::vector<int>>& vertexFaces, int centre, int rings,
  Chart& chart)
{
  // Inner vertices: within rings − 1 edges; each must be a regular interior vertex (the chart is then flat).
  std::map<int, int> depth{ { centre, 0 } };
  std::vector<int> frontier{ centre };
  for (int r = 1; r < rings; ++r)
  {
    std::vector<int> next;
    for (int u : frontier)
    {
      for (int i = 0; i < topology.VertexDegree(u); ++i)
      {
        const auto& ends = topology.EdgeVertices(topology.VertexEdge(u, i));
        const int w = ends[0] == u ? ends[1] : ends[0];
        if (depth.emplace(w, r).second)
        {
          next.push_back(w);
        }
      }
    }
    frontier = next;
  }
  std::vector<int> faces;
  for (const auto& [v, d] : depth)
  {
    if (onBoundary[v] || topology.VertexDegree(v) != 4 || incidentQuads[v] != 4)
    {
      return false;
    }
    faces.insert(faces.end(), vertexFaces[v].begin(), vertexFaces[v].end());
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  const FaceList& list = topology.GetFaces();
  std::map<int, bool> placed;
  for (int f : faces)
  {
    placed[f] = false;
  }
  // Seed: a face of the centre, its corner at the centre placed at 0 with the next edge along +x.
  const int seed = vertexFaces[centre].front();
  int c0 = 0;
  while (list.Vertex(seed, c0) != centre)
  {
    ++c0;
  }
  const std::complex<double> square[4] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  for (int i = 0; i < 4; ++i)
  {
    chart.Z[list.Vertex(seed, (c0 + i) % 4)] = square[i];
  }
  placed[seed] = true;
  std::queue<int> queue;
  queue.push(seed);
  const std::complex<double> I(0.0, 1.0);
  while (!queue.empty())
  {
    const int f = queue.front();
    queue.pop();
    for (int c = 0; c < 4; ++c)
    {
      const int e = topology.FaceEdge(f, c);
      for (int s = 0; s < topology.NumberOfEdgeSides(e); ++s)
      {
        const EdgeSide& side = topology.GetEdgeSide(e, s);
        auto it = placed.find(side.Face);
        if (side.Face == f || it == placed.end() || it->second)
        {
          continue;
        }
        // Face g traverses the edge from p to q (its corners k, k+1); the square continues to the left of p→q.
        const int g = side.Face, k = side.Corner;
        const int p = list.Vertex(g, k), q = list.Vertex(g, (k + 1) % 4);
        const std::complex<double> zp = chart.Z.at(p), zq = chart.Z.at(q);
        const std::complex<double> step = I * (zq - zp);
        const int r = list.Vertex(g, (k + 2) % 4), t = list.Vertex(g, (k + 3) % 4);
        const std::complex<double> zr = zq + step, zt = zp + step;
        for (auto [v, z] : { std::make_pair(r, zr), std::make_pair(t, zt) })
        {
          auto known = chart.Z.find(v);
          if (known == chart.Z.end())
          {
            chart.Z[v] = z;
          }
          else if (std::abs(known->second - z) > 1e-9)
          {
            return false; // not a flat simply connected patch
          }
        }
        it->second = true;
        queue.push(g);
      }
    }
  }
  for (int f : faces)
  {
    if (!placed[f])
    {
      return false;
    }
    for (int c = 0; c < 4; ++c)
    {
      chart.Edges.push_back(topology.FaceEdge(f, c));
    }
  }
  std::sort(chart.Edges.begin(), chart.Edges.end());
  chart.Edges.erase(std::unique(chart.Edges.begin(), chart.Edges.end()), chart.Edges.end());
  return true;
}

Eigen::MatrixXcd FitPolynomials(
  const MeshTopology& topology, const Chart& chart, const Eigen::MatrixXcd& cochains, int degree)
{
  const int rows = static_cast<int>(chart.Edges.size());
  Eigen::MatrixXcd M(rows, degree + 1);
  Eigen::MatrixXcd rhs(rows, cochains.cols());
  for (int r = 0; r < rows; ++r)
  {
    const int e = chart.Edges[r];
    const auto& ends = topology.EdgeVertices(e);
    const std::complex<double> za = chart.Z.at(ends[0]), zb = chart.Z.at(ends[1]);
    std::complex<double> pa = za, pb = zb;
    for (int j = 0; j <= degree; ++j)
    {
      M(r, j) = (pb - pa) / static_cast<double>(j + 1);
      pa *= za;
      pb *= zb;
    }
    rhs.row(r) = cochains.row(e);
  }
  return M.colPivHouseholderQr().solve(rhs);
}

std::vector<std::complex<double>> PolynomialRoots(const Eigen::VectorXcd& c)
{
  int degree = static_cast<int>(c.size()) - 1;
  const double scale = c.cwiseAbs().maxCoeff();
  while (degree > 0 && std::abs(c(degree)) <= 1e-12 * scale)
  {
    --degree;
  }
  std::vector<std::complex<double>> roots;
  if (degree < 1)
  {
    return roots;
  }
  Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(degree, degree);
  for (int i = 1; i < degree; ++i)
  {
    companion(i, i - 1) = 1.0;
  }
  for (int i = 0; i < degree; ++i)
  {
    companion(i, degree - 1) = -c(i) / c(degree);
  }
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(companion, false);
  for (int i = 0; i < degree; ++i)
  {
    roots.push_back(solver.eigenvalues()(i));
  }
  return roots;
}

bool ZerosByArgumentPrinciple(const MeshTopology& topology, const FaceList& faces,
  const std::vector<std::vector<int>>& vertexFaces, const std::vector<int>& valence, const Eigen::VectorXcd& phi,
  std::vector<Zero>& zeros)
{
  constexpr double TwoPi = 6.28318530717958647692;
  const std::complex<double> I(0.0, 1.0);
  // φ along side c of quad f, in the quad's counterclockwise direction.
  auto side = [&](int f, int c) { return double(topology.FaceEdgeSign(f, c)) * phi(topology.FaceEdge(f, c)); };
  zeros.clear();
  int total = 0;
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    if (!topology.IsVertexUsed(v))
    {
      continue;
    }
    double turning = 0.0;
    for (int f : vertexFaces[v])
    {
      int c = 0;
      while (faces.Vertex(f, c) != v)
      {
        ++c;
      }
      // From side c (v → corner c+1) to the reversed side c−1 (v → corner c−1), a quarter turn counterclockwise.
      const std::complex<double> out = side(f, c), next = -side(f, (c + 3) % 4);
      turning += std::arg(next / (I * out));
    }
    const double order = turning / TwoPi + valence[v] / 4.0 - 1.0;
    const int rounded = static_cast<int>(std::lround(order));
    if (rounded < 0)
    {
      return false;
    }
    if (rounded > 0)
    {
      zeros.push_back({ v, rounded });
      total += rounded;
    }
  }
  for (int f = 0; f < faces.Size(); ++f)
  {
    double turning = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      turning += std::arg(side(f, (c + 1) % 4) / (I * side(f, c)));
    }
    const int rounded = static_cast<int>(std::lround(turning / TwoPi));
    if (rounded < 0)
    {
      return false;
    }
    if (rounded > 0)
    {
      zeros.push_back({ faces.Vertex(f, 0), rounded });
      total += rounded;
    }
  }
  return total == -topology.EulerCharacteristic();
}

} // namespace cm
