// Steps of cm::ComputeCubeMapQuads shared by its source files (CubeMapQuads.cxx: the layout, location and checks;
// CubeMapRelaxation.cxx: the relaxation of the quad points on the surface). Internal header.
#pragma once

#include "CubeMapQuads.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace cm
{
namespace cubemap
{

// The surface's triangles with their areas, their images' areas on the sphere, and its area centroid.
struct SurfaceFrame
{
  std::vector<std::array<int, 3>> Triangles;
  std::vector<double> Area, ImageArea;
  Eigen::Vector3d Centroid = Eigen::Vector3d::Zero();
};

/// Post-layout relaxation of the quad points on the input surface (CubeMapOptions::SurfaceRelaxation): the points
/// of folded quads and their neighbours move in the tangent plane and are projected back to the surface; a move is
/// kept only when it improves the worst corner it changes. PointFace, PointBarycentric and SpherePoints follow.
void RelaxOnSurface(const SurfaceMesh& mesh, const SurfaceFrame& s, const CubeMapOptions& options,
  CubeMapQuadMesh& result);

} // namespace cubemap
} // namespace cm
