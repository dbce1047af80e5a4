// Pure C++ surface-mesh types of the ConformalMeshing math core: no VTK types here.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace cm
{

/// Polygon faces stored compressed: face f has the vertex ids
/// Indices[Offsets[f]] .. Indices[Offsets[f + 1] - 1], in counterclockwise (orientation) order.
struct FaceList
{
  std::vector<int> Offsets{ 0 };
  std::vector<int> Indices;

  int Size() const { return static_cast<int>(Offsets.size()) - 1; }
  int Degree(int f) const { return Offsets[f + 1] - Offsets[f]; }
  const int* Begin(int f) const { return Indices.data() + Offsets[f]; }
  int Vertex(int f, int corner) const { return Indices[Offsets[f] + corner]; }
  void Add(std::initializer_list<int> face)
  {
    Indices.insert(Indices.end(), face.begin(), face.end());
    Offsets.push_back(static_cast<int>(Indices.size()));
  }
  template <typename It>
  void Add(It first, It last)
  {
    Indices.insert(Indices.end(), first, last);
    Offsets.push_back(static_cast<int>(Indices.size()));
  }
};

/// A surface given by points and polygon faces (triangles for the conformal algorithms, quads for the
/// hex-existence check).
struct SurfaceMesh
{
  std::vector<Eigen::Vector3d> Points;
  FaceList Faces;

  int NumberOfPoints() const { return static_cast<int>(Points.size()); }
  int NumberOfFaces() const { return Faces.Size(); }
};

/// Triangle i, j, k of a triangle mesh (all faces must have degree 3).
inline std::array<int, 3> Triangle(const SurfaceMesh& mesh, int f)
{
  const int* v = mesh.Faces.Begin(f);
  return { v[0], v[1], v[2] };
}

} // namespace cm
