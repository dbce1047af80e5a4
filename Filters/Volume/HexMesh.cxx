#include "HexMesh.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <unordered_set>

namespace cm
{

double HexVolume(const HexMesh& mesh, int hex)
{
  // det of the trilinear map's Jacobian has degree ≤ 2 in each parameter: 2-point Gauss is exact.
  const auto& h = mesh.Hexes[hex];
  const double g = 0.5 / std::sqrt(3.0);
  const double nodes[2] = { 0.5 - g, 0.5 + g };
  // Parameter corners (ξ, η, ζ) of the VTK vertex order.
  constexpr int corner[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 },
    { 1, 1, 1 }, { 0, 1, 1 } };
  double volume = 0.0;
  for (double xi : nodes)
  {
    for (double eta : nodes)
    {
      for (double zeta : nodes)
      {
        const double t[3] = { xi, eta, zeta };
        Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
        for (int c = 0; c < 8; ++c)
        {
          double w[3], dw[3];
          for (int a = 0; a < 3; ++a)
          {
            w[a] = corner[c][a] ? t[a] : 1.0 - t[a];
            dw[a] = corner[c][a] ? 1.0 : -1.0;
          }
          const Eigen::Vector3d& p = mesh.Points[h[c]];
          jacobian.col(0) += dw[0] * w[1] * w[2] * p;
          jacobian.col(1) += w[0] * dw[1] * w[2] * p;
          jacobian.col(2) += w[0] * w[1] * dw[2] * p;
        }
        volume += jacobian.determinant() / 8.0;
      }
    }
  }
  return volume;
}

double HexMeshVolume(const HexMesh& mesh)
{
  double volume = 0.0;
  for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
  {
    volume += HexVolume(mesh, h);
  }
  return volume;
}

void HexQualityCensus(const HexMesh& mesh, int& inverted, double& smallest)
{
  inverted = 0;
  smallest = 1.0;
  for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
  {
    const double q = HexMinCornerScaledJacobian(mesh, h);
    smallest = std::min(smallest, q);
    inverted += q <= 0.0;
  }
}

bool OrientHexesPositively(HexMesh& mesh)
{
  // The same cells with the other orientation: mirror each hex through its 0–2–6–4 diagonal plane.
  if (HexMeshVolume(mesh) >= 0.0)
  {
    return false;
  }
  for (auto& h : mesh.Hexes)
  {
    std::swap(h[1], h[3]);
    std::swap(h[5], h[7]);
  }
  return true;
}

std::vector<std::vector<int>> HexEdgeNeighbours(const HexMesh& mesh)
{
  constexpr int edges[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 }, { 6, 7 }, { 7, 4 },
    { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
  std::vector<std::vector<int>> neighbours(mesh.Points.size());
  for (const auto& h : mesh.Hexes)
  {
    for (const auto& e : edges)
    {
      neighbours[h[e[0]]].push_back(h[e[1]]);
      neighbours[h[e[1]]].push_back(h[e[0]]);
    }
  }
  for (auto& list : neighbours)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return neighbours;
}

double EnclosedVolume(const SurfaceMesh& mesh)
{
  double volume = 0.0;
  const double g = 0.5 / std::sqrt(3.0);
  const double nodes[2] = { 0.5 - g, 0.5 + g };
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (mesh.Faces.Degree(f) == 4)
    {
      // Bilinear patch x(u, v): the flux of x/3 through it, ∫∫ x · (x_u × x_v) / 3, has degree ≤ 2 in u and in v
      // (2-point Gauss is exact), so hexes sharing these faces have exactly this total volume.
      const Eigen::Vector3d& a = mesh.Points[mesh.Faces.Vertex(f, 0)];
      const Eigen::Vector3d& b = mesh.Points[mesh.Faces.Vertex(f, 1)];
      const Eigen::Vector3d& c = mesh.Points[mesh.Faces.Vertex(f, 2)];
      const Eigen::Vector3d& d = mesh.Points[mesh.Faces.Vertex(f, 3)];
      for (double u : nodes)
      {
        for (double v : nodes)
        {
          const Eigen::Vector3d x = (1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d;
          const Eigen::Vector3d xu = (1 - v) * (b - a) + v * (c - d);
          const Eigen::Vector3d xv = (1 - u) * (d - a) + u * (c - b);
          volume += 2.0 * x.dot(xu.cross(xv)) / 4.0; // × 2 for the 1/6 below
        }
      }
      continue;
    }
    const Eigen::Vector3d& p0 = mesh.Points[mesh.Faces.Vertex(f, 0)];
    for (int c = 1; c + 1 < mesh.Faces.Degree(f); ++c)
    {
      volume += p0.dot(mesh.Points[mesh.Faces.Vertex(f, c)].cross(mesh.Points[mesh.Faces.Vertex(f, c + 1)]));
    }
  }
  return volume / 6.0;
}

int HexSingularEdges::InteriorCount() const
{
  int n = 0;
  for (const auto& [valence, count] : Interior)
  {
    n += count;
  }
  return n;
}

int HexSingularEdges::BoundaryCount() const
{
  int n = 0;
  for (const auto& [valence, count] : Boundary)
  {
    n += count;
  }
  return n;
}

std::vector<double> HexSingularEdges::Pairs(const std::map<int, int>& counts)
{
  std::vector<double> pairs;
  for (const auto& [valence, count] : counts)
  {
    pairs.insert(pairs.end(), { double(valence), double(count) });
  }
  return pairs;
}

HexSingularEdges CountSingularEdges(const HexMesh& mesh)
{
  constexpr int edges[12][2] = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 }, { 6, 7 }, { 7, 4 },
    { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
  constexpr int faces[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 },
    { 3, 0, 4, 7 } };
  const auto edgeKey = [](int a, int b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
  };
  std::unordered_map<std::uint64_t, int> valence;
  std::map<std::array<int, 4>, int> faceUses;
  for (const auto& h : mesh.Hexes)
  {
    for (const auto& e : edges)
    {
      ++valence[edgeKey(h[e[0]], h[e[1]])];
    }
    for (const auto& face : faces)
    {
      std::array<int, 4> key{ h[face[0]], h[face[1]], h[face[2]], h[face[3]] };
      std::sort(key.begin(), key.end());
      ++faceUses[key];
    }
  }
  // Boundary edges: the sides of the faces used by one hex.
  std::unordered_set<std::uint64_t> onBoundary;
  for (const auto& h : mesh.Hexes)
  {
    for (const auto& face : faces)
    {
      std::array<int, 4> key{ h[face[0]], h[face[1]], h[face[2]], h[face[3]] };
      std::sort(key.begin(), key.end());
      if (faceUses[key] == 1)
      {
        for (int i = 0; i < 4; ++i)
        {
          onBoundary.insert(edgeKey(h[face[i]], h[face[(i + 1) % 4]]));
        }
      }
    }
  }
  HexSingularEdges result;
  for (const auto& [key, n] : valence)
  {
    if (onBoundary.count(key))
    {
      if (n != 2)
      {
        ++result.Boundary[n];
      }
    }
    else if (n != 4)
    {
      ++result.Interior[n];
    }
  }
  return result;
}

bool BoundaryEqualsQuads(const HexMesh& mesh, const SurfaceMesh& quads)
{
  constexpr int faces[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 },
    { 3, 0, 4, 7 } };
  std::map<std::array<int, 4>, int> count;
  for (const auto& h : mesh.Hexes)
  {
    for (const auto& face : faces)
    {
      std::array<int, 4> key{ h[face[0]], h[face[1]], h[face[2]], h[face[3]] };
      std::sort(key.begin(), key.end());
      ++count[key];
    }
  }
  std::map<std::array<int, 4>, int> boundary;
  for (const auto& [key, n] : count)
  {
    if (n > 2)
    {
      return false;
    }
    if (n == 1)
    {
      boundary[key] = 0;
    }
  }
  if (static_cast<int>(boundary.size()) != quads.NumberOfFaces())
  {
    return false;
  }
  for (int f = 0; f < quads.NumberOfFaces(); ++f)
  {
    std::array<int, 4> key{ quads.Faces.Vertex(f, 0), quads.Faces.Vertex(f, 1), quads.Faces.Vertex(f, 2),
      quads.Faces.Vertex(f, 3) };
    std::sort(key.begin(), key.end());
    auto it = boundary.find(key);
    if (it == boundary.end() || it->second++ != 0)
    {
      return false;
    }
  }
  return true;
}

} // namespace cm
