// Surfaces and checks shared by the boundary-aligned quad tests (TestBoundaryQuads.cxx, TestBoundarySymmetricQuads.cxx).
#pragma once

#include "MeshTopology.h"
#include "MeshValidation.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace cmtest
{

/// Max distance from the boundary points of the quads (ends of edges in one quad) to the input's boundary edges,
/// brute force; and the number of quad boundary points.
inline double BoundaryDistance(const cm::SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads, int& count)
{
  std::map<std::pair<int, int>, int> edges;
  for (const auto& q : quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      ++edges[{ std::min(q[c], q[(c + 1) % 4]), std::max(q[c], q[(c + 1) % 4]) }];
    }
  }
  std::set<int> boundary;
  for (const auto& [e, n] : edges)
  {
    if (n == 1)
    {
      boundary.insert(e.first);
      boundary.insert(e.second);
    }
  }
  count = static_cast<int>(boundary.size());
  cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  double worst = 0.0;
  for (int p : boundary)
  {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& loop : topology.BoundaryLoops())
    {
      for (size_t k = 0; k < loop.size(); ++k)
      {
        const Eigen::Vector3d a = mesh.Points[loop[k]], b = mesh.Points[loop[(k + 1) % loop.size()]];
        const double t = std::clamp((points[p] - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (points[p] - a - t * (b - a)).norm());
      }
    }
    worst = std::max(worst, best);
  }
  return worst;
}

/// `full` without the faces whose centroid satisfies `drop`, the unused points removed.
template <typename Drop>
inline cm::SurfaceMesh WithoutFaces(const cm::SurfaceMesh& full, Drop drop)
{
  std::vector<int> index(full.NumberOfPoints(), -1);
  cm::SurfaceMesh mesh;
  for (int f = 0; f < full.NumberOfFaces(); ++f)
  {
    const int* v = full.Faces.Begin(f);
    if (drop((full.Points[v[0]] + full.Points[v[1]] + full.Points[v[2]]) / 3.0))
    {
      continue;
    }
    std::array<int, 3> t{};
    for (int c = 0; c < 3; ++c)
    {
      if (index[v[c]] < 0)
      {
        index[v[c]] = mesh.NumberOfPoints();
        mesh.Points.push_back(full.Points[v[c]]);
      }
      t[c] = index[v[c]];
    }
    mesh.Faces.Add({ t[0], t[1], t[2] });
  }
  return mesh;
}

/// The validation of a triangle surface that may be open (the input the boundary quads take).
inline cm::ValidationReport ValidateOpenSurface(const cm::SurfaceMesh& mesh)
{
  cm::ValidationOptions validation;
  validation.RequireClosed = false;
  validation.Faces = cm::RequiredFaces::Triangles;
  return cm::ValidateSurface(mesh, validation);
}

} // namespace cmtest
