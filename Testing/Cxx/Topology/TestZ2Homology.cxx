// Z2 homology of TetGen tetrahedralizations of solids bounded by exact voxel quad surfaces.
#include "DomainGeometry.h"
#include "QuadSurfaces.h"
#include "Z2Homology.h"

#include <gtest/gtest.h>

namespace
{

std::vector<int> Mapped(const cm::TetrahedralMesh& tets, const std::vector<int>& walk)
{
  std::vector<int> out;
  for (int v : walk)
  {
    out.push_back(tets.SurfaceVertex.at(v));
  }
  return out;
}

// The ring of eight voxels around (1, 1, 0) in a 3 × 3 × 1 layer: a solid torus.
std::vector<cmtest::Voxel> Ring()
{
  return cmtest::Without(cmtest::BoxVoxels(3, 3, 1), { { 1, 1, 0 } });
}

} // namespace

TEST(Z2Homology, BallHasNoFirstHomology)
{
  const cm::SurfaceMesh box = cmtest::VoxelBoundary(cmtest::BoxVoxels(2, 2, 3));
  const cm::TetrahedralMesh tets = cm::TetrahedralizeDomain(box);
  EXPECT_GT(tets.Tetrahedra.size(), 0u);
  EXPECT_EQ(tets.DiscardedTetrahedra, 0);
  for (int v = 0; v < box.NumberOfPoints(); ++v)
  {
    EXPECT_EQ(tets.Points[tets.SurfaceVertex[v]], box.Points[v]);
  }
  const cm::Z2DomainHomology homology(tets);
  EXPECT_EQ(homology.FirstBettiNumber(), 0);
  // Every surface loop bounds, e.g. the equator of the box.
  const std::vector<int> equator = cmtest::FindVertices(box,
    { { 0, 0, 1 }, { 1, 0, 1 }, { 2, 0, 1 }, { 2, 1, 1 }, { 2, 2, 1 }, { 1, 2, 1 }, { 0, 2, 1 }, { 0, 1, 1 } });
  EXPECT_TRUE(homology.Bounds({ Mapped(tets, equator) }));
}

TEST(Z2Homology, SolidTorusMeridianBoundsLongitudeDoesNot)
{
  const cm::SurfaceMesh ring = cmtest::VoxelBoundary(Ring());
  const cm::TetrahedralMesh tets = cm::TetrahedralizeDomain(ring);
  const cm::Z2DomainHomology homology(tets);
  EXPECT_EQ(homology.FirstBettiNumber(), 1);
  // Meridian: the boundary of the square section y = 1 of the bar x ∈ [0, 1] (between voxels (0, 0, 0) and
  // (0, 1, 0)), which bounds that section inside.
  const std::vector<int> meridian =
    cmtest::FindVertices(ring, { { 0, 1, 0 }, { 1, 1, 0 }, { 1, 1, 1 }, { 0, 1, 1 } });
  EXPECT_TRUE(homology.Bounds({ Mapped(tets, meridian) }));
  // Longitude: the outer rim at z = 0.
  const std::vector<int> longitude = cmtest::FindVertices(ring,
    { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 }, { 3, 1, 0 }, { 3, 2, 0 }, { 3, 3, 0 }, { 2, 3, 0 },
      { 1, 3, 0 }, { 0, 3, 0 }, { 0, 2, 0 }, { 0, 1, 0 } });
  EXPECT_FALSE(homology.Bounds({ Mapped(tets, longitude) }));
  // Twice the longitude bounds over Z2; longitude + meridian does not.
  EXPECT_TRUE(homology.Bounds({ Mapped(tets, longitude), Mapped(tets, longitude) }));
  EXPECT_FALSE(homology.Bounds({ Mapped(tets, longitude), Mapped(tets, meridian) }));
  const cm::IntegerMatrix combinations = homology.BoundingCombinations(
    { { Mapped(tets, meridian) }, { Mapped(tets, longitude) } });
  ASSERT_EQ(combinations.rows(), 1);
  EXPECT_EQ(combinations(0, 0), 1);
  EXPECT_EQ(combinations(0, 1), 0);
  EXPECT_LT(homology.RemainingTriangles(), homology.NumberOfTriangles());
}

TEST(Z2Homology, CavityIsNotMeshedAndLeavesNoHomology)
{
  const cm::SurfaceMesh shell = cmtest::VoxelBoundary(cmtest::Without(cmtest::BoxVoxels(3, 3, 3), { { 1, 1, 1 } }));
  const cm::TetrahedralMesh tets = cm::TetrahedralizeDomain(shell);
  EXPECT_EQ(tets.Regions, 2);
  EXPECT_GT(tets.DiscardedTetrahedra, 0);
  // Ω = cube minus cube has volume 26; the kept tetrahedra fill exactly that.
  double volume = 0.0;
  for (const auto& t : tets.Tetrahedra)
  {
    const Eigen::Vector3d a = tets.Points[t[1]] - tets.Points[t[0]];
    const Eigen::Vector3d b = tets.Points[t[2]] - tets.Points[t[0]];
    const Eigen::Vector3d c = tets.Points[t[3]] - tets.Points[t[0]];
    volume += std::abs(a.dot(b.cross(c))) / 6.0;
  }
  EXPECT_NEAR(volume, 26.0, 1e-9);
  EXPECT_EQ(cm::Z2DomainHomology(tets).FirstBettiNumber(), 0);
}

TEST(Z2Homology, SolidWithTorusVoidHasOneHandle)
{
  // 7 × 7 × 3 block minus the ring of width 1 around the 3 × 3 centre in the middle layer.
  std::vector<cmtest::Voxel> ring;
  for (int i = 1; i <= 5; ++i)
  {
    for (int j = 1; j <= 5; ++j)
    {
      if (i == 1 || i == 5 || j == 1 || j == 5)
      {
        ring.push_back({ i, j, 1 });
      }
    }
  }
  const cm::SurfaceMesh mesh = cmtest::VoxelBoundary(cmtest::Without(cmtest::BoxVoxels(7, 7, 3), ring));
  const cm::TetrahedralMesh tets = cm::TetrahedralizeDomain(mesh);
  const cm::Z2DomainHomology homology(tets);
  EXPECT_EQ(homology.FirstBettiNumber(), 1);
  // The void's meridian (around its tube) links the void's core: it does not bound in Ω; the void's inner rim
  // (a longitude, around the solid centre) bounds the centre's horizontal section.
  const std::vector<int> meridian =
    cmtest::FindVertices(mesh, { { 3, 1, 1 }, { 3, 2, 1 }, { 3, 2, 2 }, { 3, 1, 2 } });
  EXPECT_FALSE(homology.Bounds({ Mapped(tets, meridian) }));
  const std::vector<int> innerRim = cmtest::FindVertices(mesh,
    { { 2, 2, 1 }, { 3, 2, 1 }, { 4, 2, 1 }, { 5, 2, 1 }, { 5, 3, 1 }, { 5, 4, 1 }, { 5, 5, 1 }, { 4, 5, 1 },
      { 3, 5, 1 }, { 2, 5, 1 }, { 2, 4, 1 }, { 2, 3, 1 } });
  EXPECT_TRUE(homology.Bounds({ Mapped(tets, innerRim) }));
}

TEST(Z2Homology, SelfIntersectionsAreDetected)
{
  const cm::SurfaceMesh box = cmtest::VoxelBoundary(cmtest::BoxVoxels(1, 1, 1));
  EXPECT_TRUE(cm::SelfIntersectingFaces(box).empty());
  const cm::SurfaceMesh overlapping = cmtest::Union(box, cmtest::Translated(box, { 0.5, 0.25, 0.375 }));
  const std::vector<int> faces = cm::SelfIntersectingFaces(overlapping);
  EXPECT_FALSE(faces.empty());
  for (int f : faces)
  {
    EXPECT_GE(f, 0);
    EXPECT_LT(f, overlapping.NumberOfFaces());
  }
  // Disjoint boxes do not intersect.
  EXPECT_TRUE(cm::SelfIntersectingFaces(cmtest::Union(box, cmtest::Translated(box, { 2.0, 0.0, 0.0 }))).empty());
}
