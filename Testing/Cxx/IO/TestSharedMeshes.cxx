// Every mesh of ../shared/data read through cm::ReadSurfaceFile: vertex and face counts, face types and (for
// the valid ones) genus, boundary loops and components as listed in data/README.md; the Gu .m file agrees with
// its .obj twin vertex by vertex and face by face.
#include "IOTestUtilities.h"

#include "MeshValidation.h"
#include "SharedData.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"

#include <vtkIdList.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace
{

struct SharedMesh
{
  const char* File;
  int Vertices;
  int Faces;
  bool AllTriangles;
  // For meshes the README lists as valid manifolds (-1: not checked).
  int Genus;
  int BoundaryLoops;
  int Components;
};

// data/README.md's table.
const SharedMesh SharedMeshes[] = {
  { "g0_bunny_closed_3k.off", 3485, 6966, true, 0, 0, 1 },
  { "g0_spot.obj", 2930, 5856, true, 0, 0, 1 },
  { "g1_bob_small.obj", 250, 500, true, 1, 0, 1 },
  { "g1_kitten.obj", 9275, 18550, true, 1, 0, 1 },
  { "g1_torus_gu.obj", 1798, 3596, true, 1, 0, 1 },
  { "g1_torus_tiny.obj", 768, 1536, true, 1, 0, 1 },
  { "g2_eight_gu.m", 3498, 7000, true, 2, 0, 1 },
  { "g2_eight_gu.obj", 3498, 7000, true, 2, 0, 1 },
  { "g3_3holes_2k.obj", 1987, 3982, true, 3, 0, 1 },
  { "g4_fertility.off", 4494, 9000, true, 4, 0, 1 },
  { "b_chipped_torus.obj", 560, 1102, true, 1, 1, 1 },
  { "b_face1.obj", 2925, 5818, true, 0, 1, 1 },
  { "b_half_torus_annulus.obj", 300, 576, true, 0, 2, 1 },
  { "bad_bamboo_pen_quads.obj", 1146, 1160, false, 8, 0, 1 },
  { "bad_beetle_nonmanifold_edges.obj", 1148, 2053, true, -1, -1, -1 },
  { "bad_cow_pinched_vertex.obj", 2903, 5804, true, -1, -1, -1 },
  { "bad_moebius_nonorientable.obj", 280, 448, true, -1, -1, -1 },
  { "bad_teapot_open_multicomp.obj", 3644, 6320, true, -1, -1, -1 },
  { "bad_two_spheres_2comp.obj", 1060, 2112, true, 0, 0, 2 },
};

// Names the file in gtest's messages (instead of the parameter's bytes).
void PrintTo(const SharedMesh& mesh, std::ostream* out)
{
  *out << mesh.File;
}

class SharedMeshTest : public ::testing::TestWithParam<SharedMesh>
{
};

} // namespace

TEST_P(SharedMeshTest, CountsMatchTheDataReadme)
{
  const SharedMesh& expected = GetParam();
  CM_REQUIRE_SHARED_FILE(path, expected.File);
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  ASSERT_NE(surface, nullptr) << error;
  EXPECT_EQ(error, "");
  EXPECT_EQ(surface->GetNumberOfPoints(), expected.Vertices);
  EXPECT_EQ(surface->GetNumberOfPolys(), expected.Faces);
  EXPECT_EQ(surface->GetNumberOfCells(), expected.Faces); // nothing but polygons

  cm::SurfaceMesh mesh;
  ASSERT_TRUE(cm::FromPolyData(surface, mesh, error)) << error;
  int triangles = 0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    triangles += mesh.Faces.Degree(f) == 3 ? 1 : 0;
  }
  if (expected.AllTriangles)
  {
    EXPECT_EQ(triangles, expected.Faces);
  }
  else
  {
    EXPECT_EQ(triangles, 0); // the bamboo pen is all quads
  }

  if (expected.Genus >= 0)
  {
    cm::ValidationOptions options;
    options.Faces = cm::RequiredFaces::Any;
    options.RequireClosed = false;
    options.RequireSingleComponent = false;
    const cm::ValidationReport report = cm::ValidateSurface(mesh, options);
    EXPECT_FALSE(report.HasErrors()) << report.ErrorMessage();
    EXPECT_EQ(report.Summary.Vertices, expected.Vertices);
    EXPECT_EQ(report.Summary.Genus(), expected.Genus);
    EXPECT_EQ(report.Summary.BoundaryLoops, expected.BoundaryLoops);
    EXPECT_EQ(report.Summary.Components, expected.Components);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, SharedMeshTest, ::testing::ValuesIn(SharedMeshes),
  [](const ::testing::TestParamInfo<SharedMesh>& info) {
    std::string name = info.param.File;
    for (char& c : name)
    {
      if (!std::isalnum(static_cast<unsigned char>(c)))
      {
        c = '_';
      }
    }
    return name;
  });

TEST(SharedMeshes, GuMeshFileAgreesWithItsObjTwin)
{
  CM_REQUIRE_SHARED_FILE(mPath, "g2_eight_gu.m");
  CM_REQUIRE_SHARED_FILE(objPath, "g2_eight_gu.obj");
  std::string error;
  vtkSmartPointer<vtkPolyData> fromM = cm::ReadSurfaceFile(mPath, error);
  ASSERT_NE(fromM, nullptr) << error;
  vtkSmartPointer<vtkPolyData> fromObj = cm::ReadSurfaceFile(objPath, error);
  ASSERT_NE(fromObj, nullptr) << error;
  ASSERT_EQ(fromM->GetNumberOfPoints(), 3498);
  ASSERT_EQ(fromObj->GetNumberOfPoints(), 3498);
  ASSERT_EQ(fromM->GetNumberOfPolys(), 7000);
  ASSERT_EQ(fromObj->GetNumberOfPolys(), 7000);
  double worst = 0.0;
  for (vtkIdType i = 0; i < fromM->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    fromM->GetPoint(i, a);
    fromObj->GetPoint(i, b);
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(a[k] - b[k]));
    }
  }
  EXPECT_LT(worst, 1e-6); // vtkOBJReader stores floats; the .m reader doubles
  int differing = 0;
  vtkNew<vtkIdList> a, b;
  for (vtkIdType c = 0; c < 7000; ++c)
  {
    fromM->GetCellPoints(c, a);
    fromObj->GetCellPoints(c, b);
    bool same = a->GetNumberOfIds() == b->GetNumberOfIds();
    for (vtkIdType k = 0; same && k < a->GetNumberOfIds(); ++k)
    {
      same = a->GetId(k) == b->GetId(k);
    }
    differing += same ? 0 : 1;
  }
  EXPECT_EQ(differing, 0);
}
