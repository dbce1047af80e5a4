#include "QuadSurfaces.h"

#include "MeshTopology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace cmtest
{

cm::SurfaceMesh VoxelBoundary(const std::vector<Voxel>& voxels, int subdivision)
{
  const std::set<Voxel> solid(voxels.begin(), voxels.end());
  const int s = subdivision;
  cm::SurfaceMesh mesh;
  std::map<std::array<int, 3>, int> vertexOf;
  auto vertex = [&](const std::array<int, 3>& key) {
    const auto it = vertexOf.find(key);
    if (it != vertexOf.end())
    {
      return it->second;
    }
    const int id = static_cast<int>(mesh.Points.size());
    mesh.Points.emplace_back(double(key[0]) / s, double(key[1]) / s, double(key[2]) / s);
    vertexOf.emplace(key, id);
    return id;
  };
  for (const Voxel& voxel : solid)
  {
    for (int a = 0; a < 3; ++a)
    {
      for (int sign : { -1, 1 })
      {
        Voxel neighbour = voxel;
        neighbour[a] += sign;
        if (solid.count(neighbour))
        {
          continue;
        }
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        std::array<int, 3> origin{ s * voxel[0], s * voxel[1], s * voxel[2] };
        if (sign > 0)
        {
          origin[a] += s;
        }
        auto corner = [&](int u, int v) {
          std::array<int, 3> key = origin;
          key[b] += u;
          key[c] += v;
          return vertex(key);
        };
        for (int u = 0; u < s; ++u)
        {
          for (int v = 0; v < s; ++v)
          {
            if (sign > 0)
            {
              mesh.Faces.Add({ corner(u, v), corner(u + 1, v), corner(u + 1, v + 1), corner(u, v + 1) });
            }
            else
            {
              mesh.Faces.Add({ corner(u, v), corner(u, v + 1), corner(u + 1, v + 1), corner(u + 1, v) });
            }
          }
        }
      }
    }
  }
  return mesh;
}

std::vector<Voxel> BoxVoxels(int nx, int ny, int nz, int x0, int y0, int z0)
{
  std::vector<Voxel> voxels;
  for (int i = 0; i < nx; ++i)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int k = 0; k < nz; ++k)
      {
        voxels.push_back({ x0 + i, y0 + j, z0 + k });
      }
    }
  }
  return voxels;
}

std::vector<Voxel> Without(const std::vector<Voxel>& voxels, const std::vector<Voxel>& removed)
{
  const std::set<Voxel> gone(removed.begin(), removed.end());
  std::vector<Voxel> kept;
  for (const Voxel& v : voxels)
  {
    if (!gone.count(v))
    {
      kept.push_back(v);
    }
  }
  return kept;
}

cm::SurfaceMesh TorusGrid(int m, int n, double R, double r, double phase)
{
  cm::SurfaceMesh mesh;
  for (int i = 0; i < m; ++i)
  {
    const double theta = 2.0 * M_PI * i / m;
    for (int j = 0; j < n; ++j)
    {
      const double phi = 2.0 * M_PI * j / n + phase;
      const double rho = R + r * std::cos(phi);
      mesh.Points.emplace_back(rho * std::cos(theta), rho * std::sin(theta), r * std::sin(phi));
    }
  }
  auto id = [&](int i, int j) { return ((i % m + m) % m) * n + (j % n + n) % n; };
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      mesh.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return mesh;
}

KnotTube TorusKnotTube(int p, int q, int m, int n, double R, double r, double rho, int twists)
{
  KnotTube tube;
  for (int i = 0; i < m; ++i)
  {
    const double t = 2.0 * M_PI * i / m;
    const double c = std::cos(q * t), s = std::sin(q * t);
    const Eigen::Vector3d centre((R + r * c) * std::cos(p * t), (R + r * c) * std::sin(p * t), r * s);
    const Eigen::Vector3d tangent(-q * r * s * std::cos(p * t) - p * (R + r * c) * std::sin(p * t),
      -q * r * s * std::sin(p * t) + p * (R + r * c) * std::cos(p * t), q * r * c);
    const Eigen::Vector3d torusNormal(c * std::cos(p * t), c * std::sin(p * t), s);
    const Eigen::Vector3d normal = (torusNormal - torusNormal.dot(tangent.normalized()) * tangent.normalized()).normalized();
    const Eigen::Vector3d binormal = tangent.normalized().cross(normal);
    tube.Core.push_back(centre);
    for (int j = 0; j < n; ++j)
    {
      const double phi = 2.0 * M_PI * j / n + twists * t;
      tube.Mesh.Points.push_back(centre + rho * (std::cos(phi) * normal + std::sin(phi) * binormal));
    }
    tube.Longitude.push_back(tube.Mesh.Points[i * n]);
  }
  auto id = [&](int i, int j) { return ((i % m + m) % m) * n + (j % n + n) % n; };
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      tube.Mesh.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  double volume = 0.0;
  for (int f = 0; f < tube.Mesh.NumberOfFaces(); ++f)
  {
    const auto& P = tube.Mesh.Points;
    const int* v = tube.Mesh.Faces.Begin(f);
    volume += P[v[0]].dot(P[v[1]].cross(P[v[2]])) + P[v[0]].dot(P[v[2]].cross(P[v[3]]));
  }
  if (volume < 0.0)
  {
    tube.Mesh = Reversed(tube.Mesh);
  }
  return tube;
}

cm::SurfaceMesh Reversed(const cm::SurfaceMesh& mesh)
{
  cm::SurfaceMesh out;
  out.Points = mesh.Points;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    std::vector<int> face(mesh.Faces.Begin(f), mesh.Faces.Begin(f) + mesh.Faces.Degree(f));
    std::reverse(face.begin(), face.end());
    out.Faces.Add(face.begin(), face.end());
  }
  return out;
}

namespace
{

// Drops unused vertices, renumbering the rest in order.
cm::SurfaceMesh Compacted(const cm::SurfaceMesh& mesh)
{
  std::vector<int> newId(mesh.NumberOfPoints(), -1);
  for (int v : mesh.Faces.Indices)
  {
    newId[v] = 0;
  }
  cm::SurfaceMesh out;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (newId[v] == 0)
    {
      newId[v] = static_cast<int>(out.Points.size());
      out.Points.push_back(mesh.Points[v]);
    }
  }
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    std::vector<int> face;
    for (int k = 0; k < mesh.Faces.Degree(f); ++k)
    {
      face.push_back(newId[mesh.Faces.Vertex(f, k)]);
    }
    out.Faces.Add(face.begin(), face.end());
  }
  return out;
}

} // namespace

cm::SurfaceMesh CollapseQuadDiagonal(const cm::SurfaceMesh& mesh, int face)
{
  if (mesh.Faces.Degree(face) != 4)
  {
    throw std::invalid_argument("CollapseQuadDiagonal: face " + std::to_string(face) + " is not a quad");
  }
  const int a = mesh.Faces.Vertex(face, 0), c = mesh.Faces.Vertex(face, 2);
  cm::SurfaceMesh out;
  out.Points = mesh.Points;
  out.Points[a] = 0.5 * (mesh.Points[a] + mesh.Points[c]);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (f == face)
    {
      continue;
    }
    std::vector<int> vertices;
    for (int k = 0; k < mesh.Faces.Degree(f); ++k)
    {
      const int v = mesh.Faces.Vertex(f, k);
      vertices.push_back(v == c ? a : v);
    }
    out.Faces.Add(vertices.begin(), vertices.end());
  }
  return Compacted(out);
}

cm::SurfaceMesh InsertQuadStrip(const cm::SurfaceMesh& mesh, const std::vector<int>& loopIn,
  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& newPosition)
{
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  const int n = static_cast<int>(loopIn.size());
  // Face traversing u -> v (consecutive corners), or -1.
  auto faceTraversing = [&](int u, int v) {
    const int e = topology.FindEdge(u, v);
    if (e < 0)
    {
      throw std::invalid_argument("InsertQuadStrip: vertices " + std::to_string(u) + " and " +
        std::to_string(v) + " are not joined by an edge");
    }
    for (int i = 0; i < topology.NumberOfEdgeSides(e); ++i)
    {
      const cm::EdgeSide& side = topology.GetEdgeSide(e, i);
      if (side.Forward == (u < v))
      {
        return side.Face;
      }
    }
    return -1;
  };
  auto cornerOf = [&](int f, int v) {
    for (int k = 0; k < mesh.Faces.Degree(f); ++k)
    {
      if (mesh.Faces.Vertex(f, k) == v)
      {
        return k;
      }
    }
    throw std::logic_error("vertex not in face");
  };
  // Faces on the right of the path p -> v -> w: from the face traversing w -> v, turning around v until the face
  // traversing v -> p.
  auto rightFaces = [&](const std::vector<int>& loop, int i) {
    const int v = loop[i], p = loop[(i + n - 1) % n], w = loop[(i + 1) % n];
    std::vector<int> faces;
    int f = faceTraversing(w, v);
    for (int guard = 0; guard < 64; ++guard)
    {
      faces.push_back(f);
      const int degree = mesh.Faces.Degree(f);
      const int x = mesh.Faces.Vertex(f, (cornerOf(f, v) + 1) % degree);
      if (x == p)
      {
        return faces;
      }
      f = faceTraversing(x, v);
    }
    throw std::runtime_error("InsertQuadStrip: could not turn around vertex " + std::to_string(v));
  };
  // Choose the loop direction whose right side the new positions move into.
  std::vector<int> loop = loopIn;
  for (int attempt = 0; attempt < 2; ++attempt)
  {
    int agree = 0;
    for (int i = 0; i < n; ++i)
    {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      const std::vector<int> faces = rightFaces(loop, i);
      for (int f : faces)
      {
        for (int k = 0; k < mesh.Faces.Degree(f); ++k)
        {
          centre += mesh.Points[mesh.Faces.Vertex(f, k)] / (faces.size() * mesh.Faces.Degree(f));
        }
      }
      const Eigen::Vector3d& p = mesh.Points[loop[i]];
      agree += (newPosition(p) - p).dot(centre - p) > 0.0 ? 1 : 0;
    }
    if (agree == n)
    {
      break;
    }
    if (agree != 0 || attempt == 1)
    {
      throw std::invalid_argument("InsertQuadStrip: the new positions do not all move to one side of the loop");
    }
    std::reverse(loop.begin(), loop.end());
  }
  cm::SurfaceMesh out;
  out.Points = mesh.Points;
  std::vector<int> copy(n);
  std::map<std::pair<int, int>, int> replace; // (face, vertex) -> new vertex
  for (int i = 0; i < n; ++i)
  {
    copy[i] = static_cast<int>(out.Points.size());
    out.Points.push_back(newPosition(mesh.Points[loop[i]]));
    for (int f : rightFaces(loop, i))
    {
      replace[{ f, loop[i] }] = copy[i];
    }
  }
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    std::vector<int> vertices;
    for (int k = 0; k < mesh.Faces.Degree(f); ++k)
    {
      const int v = mesh.Faces.Vertex(f, k);
      const auto it = replace.find({ f, v });
      vertices.push_back(it == replace.end() ? v : it->second);
    }
    out.Faces.Add(vertices.begin(), vertices.end());
  }
  for (int i = 0; i < n; ++i)
  {
    const int j = (i + 1) % n;
    out.Faces.Add({ loop[j], loop[i], copy[i], copy[j] });
  }
  return out;
}

int FindVertex(const cm::SurfaceMesh& mesh, const Eigen::Vector3d& position)
{
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if ((mesh.Points[v] - position).norm() < 1e-12)
    {
      return v;
    }
  }
  return -1;
}

std::vector<int> FindVertices(const cm::SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& positions)
{
  std::vector<int> ids;
  for (const Eigen::Vector3d& p : positions)
  {
    const int v = FindVertex(mesh, p);
    if (v < 0)
    {
      throw std::invalid_argument("FindVertices: no vertex at the given position");
    }
    ids.push_back(v);
  }
  return ids;
}

int NearestFace(const cm::SurfaceMesh& mesh, const Eigen::Vector3d& point)
{
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int k = 0; k < mesh.Faces.Degree(f); ++k)
    {
      centre += mesh.Points[mesh.Faces.Vertex(f, k)] / mesh.Faces.Degree(f);
    }
    const double d = (centre - point).norm();
    if (d < bestDistance)
    {
      bestDistance = d;
      best = f;
    }
  }
  return best;
}

cm::SurfaceMesh Union(const cm::SurfaceMesh& a, const cm::SurfaceMesh& b)
{
  cm::SurfaceMesh out = a;
  const int offset = a.NumberOfPoints();
  out.Points.insert(out.Points.end(), b.Points.begin(), b.Points.end());
  for (int f = 0; f < b.NumberOfFaces(); ++f)
  {
    std::vector<int> vertices;
    for (int k = 0; k < b.Faces.Degree(f); ++k)
    {
      vertices.push_back(b.Faces.Vertex(f, k) + offset);
    }
    out.Faces.Add(vertices.begin(), vertices.end());
  }
  return out;
}

cm::SurfaceMesh Translated(const cm::SurfaceMesh& mesh, const Eigen::Vector3d& offset)
{
  cm::SurfaceMesh out = mesh;
  for (Eigen::Vector3d& p : out.Points)
  {
    p += offset;
  }
  return out;
}

bool HasFacesSharingTwoEdges(const cm::SurfaceMesh& mesh)
{
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  std::set<std::pair<int, int>> seen;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    if (topology.NumberOfEdgeSides(e) != 2)
    {
      continue;
    }
    const int a = topology.GetEdgeSide(e, 0).Face, b = topology.GetEdgeSide(e, 1).Face;
    if (!seen.insert({ std::min(a, b), std::max(a, b) }).second)
    {
      return true;
    }
  }
  return false;
}

cm::SurfaceMesh Genus3Slab(int targetQuads)
{
  // A 7 × 3 × 1 slab with three 1 × 1 holes has 68 unit squares on its boundary; subdivide each into s × s.
  const std::vector<Voxel> slab = Without(BoxVoxels(7, 3, 1), { { 1, 1, 0 }, { 3, 1, 0 }, { 5, 1, 0 } });
  const int s = std::max(1, static_cast<int>(std::lround(std::sqrt(targetQuads / 68.0))));
  return VoxelBoundary(slab, s);
}

} // namespace cmtest
