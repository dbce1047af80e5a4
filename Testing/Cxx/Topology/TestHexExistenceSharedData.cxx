// The hex-existence check on the shared real meshes (../shared/data; skipped when absent): the bad_* triangle
// meshes are rejected as non-quad input, the all-quad bamboo pen holder (genus 8) gets a verdict on which both
// algorithms agree.
#include "HexExistence.h"
#include "LinkingNumbers.h"
#include "MeshTopology.h"
#include "SharedData.h"
#include "Z2Homology.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

namespace
{

cm::SurfaceMesh ReadShared(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  EXPECT_TRUE(surface) << error;
  cm::SurfaceMesh mesh;
  if (surface)
  {
    EXPECT_TRUE(cm::FromPolyData(surface, mesh, error)) << error;
  }
  return mesh;
}

} // namespace

class HexExistenceBadShared : public ::testing::TestWithParam<const char*>
{
};

TEST_P(HexExistenceBadShared, TriangleMeshesAreRejectedAsNonQuad)
{
  CM_REQUIRE_SHARED_FILE(path, GetParam());
  const cm::SurfaceMesh mesh = ReadShared(path);
  try
  {
    cm::CheckHexExistence(mesh);
    FAIL() << GetParam() << " was accepted";
  }
  catch (const cm::HexInputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("faces are not quads"), std::string::npos) << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, HexExistenceBadShared,
  ::testing::Values("bad_beetle_nonmanifold_edges.obj", "bad_cow_pinched_vertex.obj", "bad_moebius_nonorientable.obj",
    "bad_teapot_open_multicomp.obj", "bad_two_spheres_2comp.obj"));

TEST(HexExistenceSharedData, BambooPenQuadsGetAVerdictBothMethodsAgreeOn)
{
  CM_REQUIRE_SHARED_FILE(path, "bad_bamboo_pen_quads.obj");
  const cm::SurfaceMesh mesh = ReadShared(path);
  cm::HexCheckOptions options;
  options.Method = cm::HexCheckMethod::Both;
  const cm::HexCheckResult r = cm::CheckHexExistence(mesh, options);
  EXPECT_EQ(r.Quads, 1160);
  EXPECT_EQ(r.BoundaryComponents, 1);
  EXPECT_EQ(r.ComponentGenus, std::vector<int>{ 8 });
  EXPECT_EQ(r.HandleCycles.size(), 8u);
  EXPECT_TRUE(r.EvenQuadCount);
  options.Method = cm::HexCheckMethod::Linking;
  const cm::HexCheckResult linking = cm::CheckHexExistence(mesh, options);
  options.Method = cm::HexCheckMethod::Homology;
  const cm::HexCheckResult homology = cm::CheckHexExistence(mesh, options);
  EXPECT_EQ(linking.AdmitsHexMesh, r.AdmitsHexMesh);
  EXPECT_EQ(homology.AdmitsHexMesh, r.AdmitsHexMesh);
  EXPECT_EQ(homology.Reason, linking.Reason);
  // Every handle cycle of the linking method bounds in the tetrahedralization, and is odd only as the witness.
  const cm::TetrahedralMesh tets = cm::TetrahedralizeDomain(mesh);
  const cm::Z2DomainHomology z2(tets);
  EXPECT_EQ(z2.FirstBettiNumber(), 8);
  for (int i = 0; i < static_cast<int>(linking.HandleCycles.size()); ++i)
  {
    std::vector<std::vector<int>> walks;
    for (const auto& walk : linking.HandleCycles[i].Walks)
    {
      walks.emplace_back();
      for (int v : walk)
      {
        walks.back().push_back(tets.SurfaceVertex.at(v));
      }
    }
    EXPECT_TRUE(z2.Bounds(walks)) << "handle cycle " << i;
    EXPECT_EQ(linking.HandleCycles[i].Odd, i == linking.Witness);
  }
  std::cout << "bamboo pen: " << (r.AdmitsHexMesh ? "admits" : r.Reason) << ", bipartite " << r.Bipartite
            << ", colorable " << r.Colorable << std::endl;
}
