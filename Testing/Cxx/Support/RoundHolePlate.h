// A planar test surface with round holes, header-only so that benchmarks can use it without the test support
// library (Testing/Cxx/Support is otherwise compiled into cmTestSupport).
#pragma once

#include "SurfaceMesh.h"

#include <cmath>
#include <map>
#include <utility>

namespace cmtest
{

/// Squares of half-size 1 centred at (2i + 1, 1), i < blocks, each with a round hole of radius a at its centre:
/// rings from the circle to the square (n points, a multiple of 8, so that the square's corners are points), m
/// rings; the blocks share their sides. Genus 0, 1 + blocks loops; the holes have no sharp turn.
inline cm::SurfaceMesh PlateWithRoundHoles(int blocks, double a, int n, int m)
{
  cm::SurfaceMesh mesh;
  std::map<std::pair<long, long>, int> index;
  auto point = [&](const Eigen::Vector3d& p) {
    const std::pair<long, long> key{ std::lround(p.x() * 1e9), std::lround(p.y() * 1e9) };
    const auto [it, inserted] = index.emplace(key, mesh.NumberOfPoints());
    if (inserted)
    {
      mesh.Points.push_back(p);
    }
    return it->second;
  };
  for (int b = 0; b < blocks; ++b)
  {
    const Eigen::Vector3d centre(2.0 * b + 1.0, 1.0, 0.0);
    auto at = [&](int i, int k) {
      const double t = 2.0 * 3.14159265358979323846 * k / n, s = double(i) / m;
      const Eigen::Vector3d ray(std::cos(t), std::sin(t), 0.0);
      return point(centre + ((1.0 - s) * a + s / std::max(std::abs(ray.x()), std::abs(ray.y()))) * ray);
    };
    for (int i = 0; i < m; ++i)
    {
      for (int k = 0; k < n; ++k)
      {
        const int p = at(i, k), q = at(i + 1, k), r = at(i + 1, k + 1), t = at(i, k + 1);
        mesh.Faces.Add({ p, q, r });
        mesh.Faces.Add({ p, r, t });
      }
    }
  }
  return mesh;
}

} // namespace cmtest
