// The grid-based self-intersection detection, checked against TetGen's (-d) on the same surfaces.
#include "QuadSurfaces.h"
#include "SelfIntersections.h"
#include "Z2Homology.h"

#include <gtest/gtest.h>

namespace
{

cm::SurfaceMesh Cube()
{
  return cmtest::VoxelBoundary(cmtest::BoxVoxels(1, 1, 1));
}

void ExpectSameAsTetGen(const cm::SurfaceMesh& mesh, bool intersecting, const char* what)
{
  const auto pairs = cm::FindSelfIntersections(mesh);
  EXPECT_EQ(!pairs.empty(), intersecting) << what;
  EXPECT_EQ(!cm::SelfIntersectingFaces(mesh).empty(), intersecting) << what << " (TetGen)";
  for (const auto& pair : pairs)
  {
    EXPECT_LE(pair[0], pair[1]);
    EXPECT_LT(pair[1], mesh.NumberOfFaces());
  }
}

} // namespace

TEST(SelfIntersections, EmbeddedTestSurfacesHaveNone)
{
  ExpectSameAsTetGen(cmtest::VoxelBoundary(cmtest::BoxVoxels(3, 2, 2), 2), false, "box");
  ExpectSameAsTetGen(
    cmtest::VoxelBoundary(cmtest::Without(cmtest::BoxVoxels(3, 3, 3), { { 1, 1, 1 } })), false, "cube with void");
  ExpectSameAsTetGen(cmtest::TorusGrid(4, 3, 3.0, 1.0, M_PI / 2), false, "triangular tube");
  ExpectSameAsTetGen(cmtest::TorusGrid(3, 4, 3.0, 1.0, M_PI / 4), false, "ring of cubes");
  ExpectSameAsTetGen(cmtest::TorusGrid(5, 6, 4.0, 1.0, 0.3), false, "5 x 6 torus");
  const cm::SurfaceMesh cube = cmtest::VoxelBoundary(cmtest::BoxVoxels(1, 1, 1), 3);
  ExpectSameAsTetGen(cmtest::CollapseQuadDiagonal(cube, cmtest::NearestFace(cube, { 0.5, 0.5, 1.0 })), false,
    "collapsed cube");
  ExpectSameAsTetGen(cmtest::Union(Cube(), cmtest::Translated(Cube(), { 1.5, 0.0, 0.0 })), false, "apart");
}

TEST(SelfIntersections, OverlapsFoldsAndCoplanarContactsAreFound)
{
  for (const Eigen::Vector3d offset : { Eigen::Vector3d(0.5, 0.25, 0.375), Eigen::Vector3d(0.3, 0.3, 0.3),
         Eigen::Vector3d(0.9, 0.1, -0.2), Eigen::Vector3d(0.25, 0.25, 0.25) })
  {
    ExpectSameAsTetGen(cmtest::Union(Cube(), cmtest::Translated(Cube(), offset)), true, "overlapping cubes");
  }
  // A cube inside another one, both outward: nested, not intersecting.
  const cm::SurfaceMesh big = cmtest::VoxelBoundary(cmtest::BoxVoxels(3, 3, 3, -1, -1, -1));
  ExpectSameAsTetGen(cmtest::Union(big, cmtest::Translated(Cube(), { 0.1, 0.2, 0.3 })), false, "nested");
  // Faces overlapping in a common plane (x = 1), not sharing vertices.
  ExpectSameAsTetGen(cmtest::Union(Cube(), cmtest::Translated(Cube(), { 1.0, 0.5, 0.25 })), true, "coplanar");
  // A corner pulled through the opposite face.
  cm::SurfaceMesh folded = Cube();
  folded.Points[cmtest::FindVertex(folded, { 1, 1, 1 })] = { 0.3, 0.4, -0.5 };
  ExpectSameAsTetGen(folded, true, "folded");
}
