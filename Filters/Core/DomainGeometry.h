// Geometry of the domain Ω bounded by an oriented closed polygon surface: the fixed triangulation of its faces,
// signed solid angles and generalized winding numbers, and the decomposition of Ω into connected components
// (which boundary components bound the same piece of Ω). Pure C++ (no VTK types).
#pragma once

#include "MeshTopology.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace cm
{

/// A problem with the user's input (not an internal failure): invalid surface, self-intersections, an orientation
/// that does not describe a bounded domain. The message says what is wrong and where.
struct HexInputError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// The triangles every geometric computation of the hex-existence check uses for a face: a quad is split along
/// its shorter diagonal (ties: corners 0-2), any other polygon is fanned from corner 0. Orientation is kept.
void AppendFaceTriangles(const SurfaceMesh& mesh, int face, std::vector<std::array<int, 3>>& triangles);

/// All faces' triangles in face order; `triangleFace` (optional) receives each triangle's face.
std::vector<std::array<int, 3>> TriangulateFaces(const SurfaceMesh& mesh, std::vector<int>* triangleFace = nullptr);

/// Signed solid angle of the triangle (a, b, c) seen from the origin (Van Oosterom–Strackee), in (−2π, 2π]:
/// positive when the origin is behind the triangle, i.e. a · ((b − a) × (c − a)) > 0.
double SignedSolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Generalized winding number (1/4π) Σ solid angles of the triangles seen from p: 1 inside and 0 outside a closed
/// outward-oriented surface; one value per label when `labels` (one per triangle, 0..numberOfLabels-1) is given.
double WindingNumber(
  const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 3>>& triangles, const Eigen::Vector3d& p);
std::vector<double> LabelledWindingNumbers(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<int>& labels, int numberOfLabels,
  const Eigen::Vector3d& p);

/// How the boundary components of a closed surface S sit in R³ and bound Ω (the region of winding number 1).
struct DomainDecomposition
{
  int BoundaryComponents = 0;
  /// +1 when the component's normals point away from the region it encloses (an outer boundary), −1 when they
  /// point into it (a void), from its signed volume.
  std::vector<int> ComponentOrientation;
  /// The connected component of Ω each boundary component bounds; Ω has `DomainComponents` components.
  std::vector<int> ComponentDomain;
  int DomainComponents = 0;
  /// A face of each component and the winding numbers of S just behind it (must be 1) and in front (0).
  std::vector<int> ProbeFace;
  std::vector<int> WindingBehind, WindingInFront;
};

/// Decomposes the domain bounded by the closed, manifold, oriented `mesh` (validated before). Throws HexInputError
/// when the orientation does not describe a domain: some component's normals point into Ω (with the components
/// concerned and a fix), or winding numbers are not integers (the surface intersects itself).
DomainDecomposition DecomposeDomain(const SurfaceMesh& mesh, const MeshTopology& topology);

} // namespace cm
