#include "TestSurfaces.h"
#include "MeshTopology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>

namespace cmtest
{

cm::SurfaceMesh TorusOfRevolution(double R, double r, int nu, int nv, double jitter)
{
  cm::SurfaceMesh mesh;
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  const double du = 2.0 * M_PI / nu, dv = 2.0 * M_PI / nv;
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = (i + (jitter > 0 ? offset(random) : 0.0)) * du;
      const double v = (j + (jitter > 0 ? offset(random) : 0.0)) * dv;
      mesh.Points.emplace_back(
        (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      // (u, v) is a positively oriented chart for the outward normal.
      mesh.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      mesh.Faces.Add({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return mesh;
}

cm::SurfaceMesh Inverted(const cm::SurfaceMesh& mesh, const Eigen::Vector3d& centre)
{
  cm::SurfaceMesh out = mesh;
  for (auto& p : out.Points)
  {
    const Eigen::Vector3d d = p - centre;
    p = centre + d / d.squaredNorm();
  }
  return out;
}

} // namespace cmtest

namespace cmtest
{

cm::SurfaceMesh Icosphere(int n)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::vector<Eigen::Vector3d> corners{ { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t },
    { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  const int faces[20][3] = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 },
    { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 },
    { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  // Points shared along edges and corners are merged through a map from their exact barycentric key.
  cm::SurfaceMesh mesh;
  std::map<std::array<int, 6>, int> index;
  auto point = [&](int f, int i, int j) {
    // Barycentric (n − i − j, i, j) on face f; key: sorted (corner, weight) pairs.
    std::array<std::pair<int, int>, 3> w{ { { faces[f][0], n - i - j }, { faces[f][1], i }, { faces[f][2], j } } };
    for (auto& [corner, weight] : w)
    {
      corner = weight == 0 ? -1 : corner; // a point on an edge or corner is shared by the neighbouring faces
    }
    std::sort(w.begin(), w.end());
    std::array<int, 6> key{};
    int k = 0;
    for (const auto& [corner, weight] : w)
    {
      key[k++] = corner;
      key[k++] = weight;
    }
    const auto it = index.find(key);
    if (it != index.end())
    {
      return it->second;
    }
    const Eigen::Vector3d x =
      (n - i - j) * corners[faces[f][0]] + i * corners[faces[f][1]] + j * corners[faces[f][2]];
    mesh.Points.push_back(x.normalized());
    index.emplace(key, static_cast<int>(mesh.Points.size()) - 1);
    return static_cast<int>(mesh.Points.size()) - 1;
  };
  for (int f = 0; f < 20; ++f)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i + j < n; ++i)
      {
        mesh.Faces.Add({ point(f, i, j), point(f, i + 1, j), point(f, i, j + 1) });
        if (i + j + 1 < n)
        {
          mesh.Faces.Add({ point(f, i + 1, j), point(f, i + 1, j + 1), point(f, i, j + 1) });
        }
      }
    }
  }
  return mesh;
}

cm::SurfaceMesh Ellipsoid(double a, double b, double c, int n)
{
  cm::SurfaceMesh mesh = Icosphere(n);
  for (auto& p : mesh.Points)
  {
    p = Eigen::Vector3d(a * p.x(), b * p.y(), c * p.z());
  }
  return mesh;
}

} // namespace cmtest

namespace cmtest
{

cm::SurfaceMesh TorusWithRandomDiagonals(double R, double r, int nu, int nv, double fraction, unsigned seed)
{
  cm::SurfaceMesh mesh = TorusOfRevolution(R, r, nu, nv);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  mesh.Faces = cm::FaceList();
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      if (unit(random) < fraction)
      {
        mesh.Faces.Add({ id(i, j), id(i + 1, j), id(i, j + 1) });
        mesh.Faces.Add({ id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
      }
      else
      {
        mesh.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
        mesh.Faces.Add({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
      }
    }
  }
  return mesh;
}

cm::SurfaceMesh FlipRandomEdges(const cm::SurfaceMesh& mesh, double fraction, unsigned seed)
{
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  std::vector<int> order(topology.NumberOfEdges());
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    order[e] = e;
  }
  std::mt19937 random(seed);
  std::shuffle(order.begin(), order.end(), random);
  order.resize(static_cast<size_t>(fraction * order.size()));
  std::vector<std::array<int, 3>> faces(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    faces[f] = cm::Triangle(mesh, f);
  }
  std::vector<char> touched(faces.size(), 0);
  std::map<std::pair<int, int>, int> created;
  auto normal = [&](int a, int b, int c) {
    return (mesh.Points[b] - mesh.Points[a]).cross(mesh.Points[c] - mesh.Points[a]);
  };
  for (int e : order)
  {
    const int left = topology.LeftFace(e), right = topology.RightFace(e);
    if (left < 0 || right < 0 || touched[left] || touched[right])
    {
      continue;
    }
    // left traverses i → j, right j → i.
    const int i = topology.EdgeVertices(e)[0], j = topology.EdgeVertices(e)[1];
    int k = -1, l = -1;
    for (int c = 0; c < 3; ++c)
    {
      if (faces[left][c] != i && faces[left][c] != j)
      {
        k = faces[left][c];
      }
      if (faces[right][c] != i && faces[right][c] != j)
      {
        l = faces[right][c];
      }
    }
    const std::pair<int, int> key(std::min(k, l), std::max(k, l));
    if (topology.FindEdge(k, l) >= 0 || created.count(key))
    {
      continue;
    }
    const Eigen::Vector3d before = normal(i, j, k) + normal(j, i, l);
    if (normal(k, i, l).dot(before) <= 0.0 || normal(l, j, k).dot(before) <= 0.0)
    {
      continue;
    }
    faces[left] = { k, i, l };
    faces[right] = { l, j, k };
    touched[left] = touched[right] = 1;
    created.emplace(key, e);
  }
  cm::SurfaceMesh out;
  out.Points = mesh.Points;
  for (const auto& t : faces)
  {
    out.Faces.Add({ t[0], t[1], t[2] });
  }
  return out;
}

cm::SurfaceMesh SplitNearEdges(const cm::SurfaceMesh& mesh, double fraction, double closeness, unsigned seed)
{
  cm::SurfaceMesh out;
  out.Points = mesh.Points;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const std::array<int, 3> t = cm::Triangle(mesh, f);
    if (!(unit(random) < fraction))
    {
      out.Faces.Add({ t[0], t[1], t[2] });
      continue;
    }
    const int side = static_cast<int>(unit(random) * 3.0) % 3;
    const double along = 0.25 + 0.5 * unit(random);
    const int a = t[side], b = t[(side + 1) % 3], c = t[(side + 2) % 3];
    const Eigen::Vector3d onEdge = (1.0 - along) * mesh.Points[a] + along * mesh.Points[b];
    const int p = out.NumberOfPoints();
    out.Points.push_back((1.0 - closeness) * onEdge + closeness * mesh.Points[c]);
    out.Faces.Add({ a, b, p }); // the sliver: angle near π at p
    out.Faces.Add({ b, c, p });
    out.Faces.Add({ c, a, p });
  }
  return out;
}

cm::SurfaceMesh CubedSphere(int n, std::vector<int>& corners)
{
  cm::SurfaceMesh mesh;
  std::map<std::array<long, 3>, int> ids;
  const auto point = [&](const Eigen::Vector3d& p) {
    const std::array<long, 3> key{ std::lround(p.x() * n), std::lround(p.y() * n), std::lround(p.z() * n) };
    const auto found = ids.find(key);
    if (found != ids.end())
    {
      return found->second;
    }
    const int id = mesh.NumberOfPoints();
    ids[key] = id;
    mesh.Points.push_back(p.normalized());
    if (std::abs(std::abs(key[0]) - n) + std::abs(std::abs(key[1]) - n) + std::abs(std::abs(key[2]) - n) == 0)
    {
      corners.push_back(id);
    }
    return id;
  };
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  // (normal, t1, t2) with t1 × t2 = normal: counterclockwise cells seen from outside.
  const std::array<std::array<Eigen::Vector3d, 3>, 6> faces{ { { x, y, z }, { -x, z, y }, { y, z, x }, { -y, x, z },
    { z, x, y }, { -z, y, x } } };
  for (const auto& [normal, t1, t2] : faces)
  {
    const auto at = [&](int i, int j) { return point(normal + (-1.0 + 2.0 * i / n) * t1 + (-1.0 + 2.0 * j / n) * t2); };
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        mesh.Faces.Add({ at(i, j), at(i + 1, j), at(i + 1, j + 1) });
        mesh.Faces.Add({ at(i, j), at(i + 1, j + 1), at(i, j + 1) });
      }
    }
  }
  return mesh;
}

} // namespace cmtest
