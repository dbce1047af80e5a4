#include "TetComplex.h"

#include "EdgeKey.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>

namespace cm
{

int TetComplex::Edge(int a, int b) const
{
  const auto it = this->EdgeIndex.find(EdgeKey(a, b));
  return it == this->EdgeIndex.end() ? -1 : it->second;
}

TetComplex BuildTetComplex(const TetrahedralMesh& tets)
{
  TetComplex complex;
  auto edgeOf = [&](int a, int b) {
    const auto [it, inserted] = complex.EdgeIndex.emplace(EdgeKey(a, b), static_cast<int>(complex.Edges.size()));
    if (inserted)
    {
      complex.Edges.push_back({ std::min(a, b), std::max(a, b) });
    }
    return it->second;
  };
  std::map<std::array<int, 3>, int> triangleId;
  for (const auto& t : tets.Tetrahedra)
  {
    for (int i = 0; i < 4; ++i)
    {
      std::array<int, 3> tri{ t[(i + 1) % 4], t[(i + 2) % 4], t[(i + 3) % 4] };
      std::sort(tri.begin(), tri.end());
      const auto [it, inserted] = triangleId.emplace(tri, static_cast<int>(complex.Triangles.size()));
      if (inserted)
      {
        complex.Triangles.push_back(tri);
        complex.TriangleEdges.push_back({ edgeOf(tri[0], tri[1]), edgeOf(tri[1], tri[2]), edgeOf(tri[0], tri[2]) });
        complex.TriangleTetrahedra.push_back(0);
      }
      ++complex.TriangleTetrahedra[it->second];
    }
  }
  complex.PointEdges.resize(tets.Points.size());
  for (int e = 0; e < complex.NumberOfEdges(); ++e)
  {
    complex.PointEdges[complex.Edges[e][0]].push_back(e);
    complex.PointEdges[complex.Edges[e][1]].push_back(e);
  }
  return complex;
}

std::vector<double> TetCotanWeights(const TetrahedralMesh& tets, const TetComplex& complex, double floorFraction)
{
  const int numEdges = complex.NumberOfEdges();
  std::vector<double> weight(numEdges, 0.0);
  for (const auto& t : tets.Tetrahedra)
  {
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        int others[2], o = 0;
        for (int k = 0; k < 4; ++k)
        {
          if (k != i && k != j)
          {
            others[o++] = t[k];
          }
        }
        // |cd| cot θ_cd = |cd| (a⊥ · b⊥) / |a⊥ × b⊥| with a⊥, b⊥ the components of a − c, b − c across cd.
        const Eigen::Vector3d c = tets.Points[others[0]], d = tets.Points[others[1]];
        const Eigen::Vector3d u = (d - c).normalized();
        Eigen::Vector3d pa = tets.Points[t[i]] - c, pb = tets.Points[t[j]] - c;
        pa -= pa.dot(u) * u;
        pb -= pb.dot(u) * u;
        const double sine = pa.cross(pb).norm();
        if (sine > 0.0)
        {
          weight[complex.Edge(t[i], t[j])] += (d - c).norm() * pa.dot(pb) / sine / 6.0;
        }
      }
    }
  }
  double meanWeight = 0.0;
  for (double w : weight)
  {
    meanWeight += std::abs(w);
  }
  meanWeight /= std::max(1, numEdges);
  for (double& w : weight)
  {
    w = std::max(w, floorFraction * meanWeight);
  }
  return weight;
}

} // namespace cm
