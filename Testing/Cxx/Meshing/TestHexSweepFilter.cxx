// vtkHexSweep on the sweepable quad meshes of a generated torus and of the shared genus-1 meshes (kitten,
// torus_gu): boundary equal to the quads, no inverted hexes, scaled Jacobians (vtkMeshQuality), enclosed volume,
// and vtkHexExistenceCheck accepting the boundary.
#include "HexSweep.h"
#include "MeshValidation.h"
#include "QuadInvariants.h"
#include "QuadMeshing.h"
#include "SharedData.h"
#include "StrebelQuads.h"
#include "TestSurfaces.h"
#include "VTKTestUtilities.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"
#include "vtkHexExistenceCheck.h"
#include "vtkHexSweep.h"
#include "Z2Homology.h"

#include <vtkPoints.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <iostream>

namespace
{

using cmtest::Field;

// Strebel (Meridians) → sweepable quads of `surface`, as a vtkPolyData of quads.
vtkSmartPointer<vtkPolyData> SweepableQuads(
  const cm::SurfaceMesh& surface, double targetQuads, double areaBalance = 0.0)
{
  return cm::ToPolyData(cmtest::QuadSurface(cmtest::StrebelQuads(surface, targetQuads, true, areaBalance).Quads));
}

cm::SurfaceMesh ReadShared(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> data = cm::ReadSurfaceFile(path, error);
  EXPECT_TRUE(data) << error;
  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  EXPECT_TRUE(cm::ToValidSurface(data, {}, mesh, report, error)) << error;
  return mesh;
}

struct Figures
{
  double MinScaledJacobian, MeanScaledJacobian;
  int Inverted;
};

// Runs vtkHexSweep and checks every invariant that does not depend on the surface.
Figures SweepAndCheck(
  vtkPolyData* quads, const cm::SurfaceMesh& surface, const char* name, double volumeTolerance = 0.02)
{
  vtkNew<vtkHexSweep> sweep;
  cmtest::ErrorCatcher errors(sweep);
  sweep->SetInputData(quads);
  sweep->Update();
  EXPECT_NE(sweep->GetResult(), nullptr) << errors.Messages;
  vtkUnstructuredGrid* hexes = sweep->GetOutput();
  EXPECT_GT(hexes->GetNumberOfCells(), 0);
  for (vtkIdType c = 0; c < hexes->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(hexes->GetCellType(c), VTK_HEXAHEDRON);
  }
  EXPECT_EQ(Field(hexes, "BoundaryMatchesInput"), 1.0);
  // The quad-mesh points are the hex mesh's first points, unchanged.
  for (vtkIdType v = 0; v < quads->GetNumberOfPoints(); ++v)
  {
    double a[3], b[3];
    quads->GetPoint(v, a);
    hexes->GetPoint(v, b);
    EXPECT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << v;
  }
  // Volume: exactly the solid bounded by the bilinear quads, within 2% (volumeTolerance) of the input surface's.
  const double volume = Field(hexes, "Volume");
  EXPECT_NEAR(volume, Field(hexes, "QuadSurfaceVolume"), 1e-9 * volume);
  const double surfaceVolume = cm::EnclosedVolume(surface);
  EXPECT_NEAR(volume, surfaceVolume, volumeTolerance * surfaceVolume) << name;

  // The boundary of the hex mesh, extracted by VTK, is a closed quad surface that admits a hex mesh.
  vtkNew<vtkDataSetSurfaceFilter> boundary;
  boundary->SetInputData(hexes);
  boundary->Update();
  EXPECT_EQ(boundary->GetOutput()->GetNumberOfCells(), quads->GetNumberOfCells());
  vtkNew<vtkHexExistenceCheck> check;
  check->SetInputConnection(boundary->GetOutputPort());
  check->Update();
  EXPECT_EQ(check->GetAdmitsHexMesh(), 1);
  EXPECT_EQ(Field(check->GetOutput(), "QuadCount"), static_cast<double>(quads->GetNumberOfCells()));
  EXPECT_EQ(Field(check->GetOutput(), "TotalGenus"), 1.0);

  const Figures figures{ Field(hexes, "MinScaledJacobian"), Field(hexes, "MeanScaledJacobian"),
    static_cast<int>(Field(hexes, "InvertedHexes")) };
  std::cout << name << ": " << quads->GetNumberOfCells() << " quads, " << hexes->GetNumberOfCells()
            << " hexes, meridian " << Field(hexes, "LeafEdges") << " edges, " << Field(hexes, "Rows")
            << " rows, twist " << Field(hexes, "Twist") << "; scaled Jacobian min " << figures.MinScaledJacobian
            << " mean " << figures.MeanScaledJacobian << ", inverted " << figures.Inverted << " (before untangling "
            << Field(hexes, "InvertedBeforeUntangling") << "); volume " << volume << " / " << surfaceVolume
            << "\n";
  return figures;
}

} // namespace

TEST(HexSweepFilter, TorusOfRevolution)
{
  const cm::SurfaceMesh surface = cmtest::TorusOfRevolution(2.0, 0.7, 160, 64);
  vtkSmartPointer<vtkPolyData> quads = SweepableQuads(surface, 4000);
  const Figures f = SweepAndCheck(quads, surface, "torus R=2 r=0.7");
  EXPECT_EQ(f.Inverted, 0);
  EXPECT_GE(f.MinScaledJacobian, 0.5);
}

TEST(HexSweepFilter, Kitten)
{
  CM_REQUIRE_SHARED_FILE(path, "g1_kitten.obj");
  const cm::SurfaceMesh surface = ReadShared(path);
  // About 13000 quads: the quad mesh must resolve enough of the ears for the volume to be within 2% (|ω| at the
  // ear tips is 0.035 of its RMS; at 5000 quads the quads enclose 3.5% less, at 10000 2.1% less).
  vtkSmartPointer<vtkPolyData> quads = SweepableQuads(surface, 13000);
  const Figures f = SweepAndCheck(quads, surface, "kitten");
  EXPECT_EQ(f.Inverted, 0);
  EXPECT_GT(f.MinScaledJacobian, 0.0);
  EXPECT_GE(f.MeanScaledJacobian, 0.7);
}

// Area-balanced quads resolve the ears at 5000 quads (0.45 % less volume, against 3.5 % with the conformal
// quads), and they sweep as well: the balancing keeps the sweepable lattice.
TEST(HexSweepFilter, KittenAreaBalanced)
{
  CM_REQUIRE_SHARED_FILE(path, "g1_kitten.obj");
  const cm::SurfaceMesh surface = ReadShared(path);
  vtkSmartPointer<vtkPolyData> quads = SweepableQuads(surface, 5000, 1.0);
  const Figures f = SweepAndCheck(quads, surface, "kitten, area-balanced quads", 0.01);
  EXPECT_EQ(f.Inverted, 0);
  EXPECT_GT(f.MinScaledJacobian, 0.0);
  EXPECT_GE(f.MeanScaledJacobian, 0.7);
}

TEST(HexSweepFilter, TorusGu)
{
  CM_REQUIRE_SHARED_FILE(path, "g1_torus_gu.obj");
  const cm::SurfaceMesh surface = ReadShared(path);
  vtkSmartPointer<vtkPolyData> quads = SweepableQuads(surface, 4000);
  const Figures f = SweepAndCheck(quads, surface, "torus_gu");
  EXPECT_EQ(f.Inverted, 0);
  EXPECT_GT(f.MinScaledJacobian, 0.0);
  EXPECT_GE(f.MeanScaledJacobian, 0.7);
}

TEST(HexSweepFilter, RejectsOddMeridiansWithVerdict)
{
  // Sweepable off: a torus grid with 7 edges per meridian (no hex mesh at all).
  cm::SurfaceMesh grid;
  const int m = 7, n = 24;
  for (int j = 0; j < n; ++j)
  {
    for (int p = 0; p < m; ++p)
    {
      const double phi = 2 * M_PI * j / n, theta = 2 * M_PI * p / m;
      grid.Points.emplace_back((2 + 0.7 * std::cos(theta)) * std::cos(phi), (2 + 0.7 * std::cos(theta)) * std::sin(phi),
        0.7 * std::sin(theta));
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int p = 0; p < m; ++p)
    {
      const int jn = (j + 1) % n, pn = (p + 1) % m;
      grid.Faces.Add({ j * m + p, jn * m + p, jn * m + pn, j * m + pn });
    }
  }
  vtkNew<vtkHexSweep> sweep;
  cmtest::ErrorCatcher errors(sweep);
  sweep->SetInputData(cm::ToPolyData(grid));
  sweep->Update();
  EXPECT_EQ(sweep->GetResult(), nullptr);
  EXPECT_TRUE(sweep->GetInvalidInput());
  EXPECT_EQ(sweep->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_NE(errors.Messages.find("7 edges, not a multiple of 4"), std::string::npos) << errors.Messages;
  EXPECT_NE(errors.Messages.find("odd cycle"), std::string::npos) << errors.Messages;
}

// A tetrahedral mesh given as input 1 is used instead of TetGen's; one that does not fit the quads is refused.
TEST(HexSweepFilter, GivenTetrahedralMesh)
{
  const cm::SurfaceMesh surface = cmtest::TorusOfRevolution(2.0, 0.7, 120, 48);
  vtkSmartPointer<vtkPolyData> quads = SweepableQuads(surface, 1500);
  cm::SurfaceMesh quadMesh;
  std::string error;
  ASSERT_TRUE(cm::FromPolyData(quads, quadMesh, error)) << error;
  const cm::TetrahedralMesh tets = cm::TetrahedralizeDomain(quadMesh, "pYq1.3Q");
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  for (const auto& p : tets.Points)
  {
    points->InsertNextPoint(p.data());
  }
  grid->SetPoints(points);
  for (const auto& t : tets.Tetrahedra)
  {
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  vtkNew<vtkHexSweep> sweep;
  cmtest::ErrorCatcher errors(sweep);
  sweep->SetInputData(quads);
  sweep->SetTetrahedraData(grid);
  sweep->Update();
  ASSERT_NE(sweep->GetResult(), nullptr) << errors.Messages;
  vtkUnstructuredGrid* hexes = sweep->GetOutput();
  EXPECT_EQ(Field(hexes, "Tetrahedra"), static_cast<double>(tets.Tetrahedra.size()));
  EXPECT_EQ(Field(hexes, "NotLocated"), 0.0);
  EXPECT_EQ(Field(hexes, "BoundaryMatchesInput"), 1.0);
  EXPECT_EQ(Field(hexes, "InvertedHexes"), 0.0);
  EXPECT_GE(Field(hexes, "MinScaledJacobian"), 0.5);

  // Moved points: the tet mesh no longer has the quad vertices.
  vtkNew<vtkPoints> moved;
  for (const auto& p : tets.Points)
  {
    moved->InsertNextPoint(p.x() + 1e-3, p.y(), p.z());
  }
  grid->SetPoints(moved);
  vtkNew<vtkHexSweep> refused;
  cmtest::ErrorCatcher refusal(refused);
  refused->SetInputData(quads);
  refused->SetTetrahedraData(grid);
  refused->Update();
  EXPECT_EQ(refused->GetResult(), nullptr);
  EXPECT_NE(refusal.Messages.find("has no point at quad vertex"), std::string::npos) << refusal.Messages;
}
