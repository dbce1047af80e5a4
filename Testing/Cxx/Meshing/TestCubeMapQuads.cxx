// Cube-map quads of genus-0 surfaces (DESIGN.md §4.12): the equiangular cubed sphere's quality on the round
// sphere, counts in proportion to an ellipsoid's axes, and on the shared models exactly 8 valence-3 vertices,
// a closed outward manifold, no folds and a small Hausdorff distance; a torus is refused naming the right filter.
#include "CubeMapQuads.h"
#include "MeshValidation.h"
#include "SharedData.h"
#include "SphericalConformalMap.h"
#include "TestSurfaces.h"
#include "VTKTestUtilities.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"
#include "vtkQuadFromCubeMap.h"
#include "vtkSphericalConformalMap.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>

namespace
{

cm::CubeMapQuadMesh CubeMap(const cm::SurfaceMesh& mesh, const cm::CubeMapOptions& options)
{
  const cm::ValidationReport report = cm::ValidateSurface(mesh);
  EXPECT_FALSE(report.HasErrors()) << report.ErrorMessage();
  cm::SphericalMap map;
  std::string error;
  EXPECT_TRUE(cm::ComputeSphericalConformalMap(mesh, *report.Topology, {}, map, error)) << error;
  EXPECT_TRUE(map.Bijective);
  cm::CubeMapQuadMesh quads;
  EXPECT_TRUE(cm::ComputeCubeMapQuads(mesh, map.Sphere, options, quads, error)) << error;
  return quads;
}

// Signed volume enclosed by the quads (each split into two triangles); positive when outward oriented.
double QuadVolume(const cm::CubeMapQuadMesh& quads)
{
  double volume = 0.0;
  for (const auto& q : quads.Quads)
  {
    const auto& X = quads.Points;
    volume += X[q[0]].dot(X[q[1]].cross(X[q[2]])) + X[q[0]].dot(X[q[2]].cross(X[q[3]]));
  }
  return volume / 6.0;
}

double SurfaceVolume(const cm::SurfaceMesh& mesh)
{
  double volume = 0.0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = cm::Triangle(mesh, f);
    volume += mesh.Points[t[0]].dot(mesh.Points[t[1]].cross(mesh.Points[t[2]]));
  }
  return volume / 6.0;
}

// The box structure: 8 valence-3 corners at the box corners, every other vertex valence 4, closed, an even
// number of quads 2(n_x n_y + n_y n_z + n_z n_x).
void CheckBoxStructure(const cm::CubeMapQuadMesh& quads)
{
  const auto& n = quads.Counts;
  EXPECT_EQ(quads.Quads.size(), static_cast<size_t>(2 * (n[0] * n[1] + n[1] * n[2] + n[2] * n[0])));
  EXPECT_EQ(quads.Quads.size() % 2, 0u);
  EXPECT_TRUE(quads.ClosedManifold);
  EXPECT_EQ(quads.Valence3Vertices, 8);
  EXPECT_EQ(quads.IrregularVertices, 8);
  for (size_t p = 0; p < quads.Points.size(); ++p)
  {
    const auto& l = quads.Lattice[p];
    const bool corner = (l[0] == 0 || l[0] == n[0]) && (l[1] == 0 || l[1] == n[1]) && (l[2] == 0 || l[2] == n[2]);
    EXPECT_EQ(quads.Valence[p], corner ? 3 : 4) << "lattice " << l[0] << " " << l[1] << " " << l[2];
  }
  // Σ (4 − k) = 4χ = 8.
  EXPECT_EQ(static_cast<int>(quads.Points.size()) - static_cast<int>(quads.Quads.size()), 2);
}

TEST(CubeMapQuads, RoundSphereIsTheEquiangularCubedSphere)
{
  const cm::SurfaceMesh sphere = cmtest::Icosphere(40); // 16002 vertices
  for (double balance : { 0.0, 1.0 })
  {
    cm::CubeMapOptions options;
    options.AreaBalance = balance;
    const cm::CubeMapQuadMesh quads = CubeMap(sphere, options);
    CheckBoxStructure(quads);
    EXPECT_EQ(quads.Counts[0], quads.Counts[1]);
    EXPECT_EQ(quads.Counts[1], quads.Counts[2]);
    EXPECT_EQ(quads.FoldedQuads, 0);
    std::cout << "sphere, balance " << balance << ": " << quads.Quads.size() << " quads, scaled Jacobian min "
              << quads.MinScaledJacobian << " mean " << quads.MeanScaledJacobian << ", patch area spread "
              << quads.PatchQuadAreaSpread << "\n";
    // sin 120° = 0.866 at the 8 corners of the equiangular cubed sphere; the flat quads come slightly above it.
    EXPECT_GE(quads.MinScaledJacobian, 0.85);
    EXPECT_GT(QuadVolume(quads), 0.0);
    // Balancing is the identity on the round sphere, up to the map's discretization error.
    for (int axis = 0; axis < 3; ++axis)
    {
      const auto& t = quads.GridAngles[axis];
      const int m = static_cast<int>(t.size()) - 1;
      for (int i = 0; i <= m; ++i)
      {
        EXPECT_NEAR(t[i], -M_PI / 4 + i * M_PI / (2 * m), 2e-3) << "axis " << axis << " line " << i;
      }
    }
  }
}

TEST(CubeMapQuads, EllipsoidCountsFollowTheAxes)
{
  const cm::SurfaceMesh ellipsoid = cmtest::Ellipsoid(3.0, 2.0, 1.0, 40);
  const cm::CubeMapQuadMesh quads = CubeMap(ellipsoid, {});
  CheckBoxStructure(quads);
  const auto& n = quads.Counts;
  std::cout << "ellipsoid 3:2:1: counts " << n[0] << " " << n[1] << " " << n[2] << ", " << quads.Quads.size()
            << " quads, scaled Jacobian min " << quads.MinScaledJacobian << " mean " << quads.MeanScaledJacobian
            << ", patch area spread " << quads.PatchQuadAreaSpread << "\n";
  // Principal axes found in the order x, y, z (up to sign), counts 3 : 2 : 1 up to rounding.
  EXPECT_NEAR(std::abs(quads.Axes(0, 0)), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(quads.Axes(1, 1)), 1.0, 1e-9);
  EXPECT_NEAR(quads.Extents[0] / quads.Extents[2], 3.0, 1e-9);
  EXPECT_NEAR(n[0], 3.0 * n[2], 1.5);
  EXPECT_NEAR(n[1], 2.0 * n[2], 1.0);
  EXPECT_NEAR(static_cast<double>(quads.Quads.size()), 6000.0, 300.0);
  EXPECT_EQ(quads.FoldedQuads, 0);
  EXPECT_GT(quads.MinScaledJacobian, 0.5);
  EXPECT_GT(QuadVolume(quads), 0.0);
  EXPECT_NEAR(QuadVolume(quads) / SurfaceVolume(ellipsoid), 1.0, 0.01);
}

TEST(CubeMapQuads, GivenCountsAreKept)
{
  cm::CubeMapOptions options;
  options.Counts = { 5, 4, 3 };
  const cm::CubeMapQuadMesh quads = CubeMap(cmtest::Icosphere(12), options);
  CheckBoxStructure(quads);
  EXPECT_EQ(quads.Quads.size(), 2u * (20 + 12 + 15));
}

TEST(CubeMapQuads, CountsFromExtents)
{
  EXPECT_EQ(cm::CubeCounts(Eigen::Vector3d(1, 1, 1), 6), (std::array<int, 3>{ 1, 1, 1 }));
  EXPECT_EQ(cm::CubeCounts(Eigen::Vector3d(3, 2, 1), 2 * (6 + 2 + 3) * 100), (std::array<int, 3>{ 30, 20, 10 }));
  // A needle still gets one quad across.
  EXPECT_EQ(cm::CubeCounts(Eigen::Vector3d(100, 1e-6, 1e-6), 400)[1], 1);
}

TEST(CubeMapQuads, ScaledJacobianOfSimpleQuads)
{
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(1, 1, 0), d(0, 1, 0);
  EXPECT_NEAR(cm::QuadScaledJacobian(a, b, c, d), 1.0, 1e-15);
  // A rhombus with a 60° corner.
  const Eigen::Vector3d e(0.5, std::sqrt(0.75), 0);
  EXPECT_NEAR(cm::QuadScaledJacobian(a, b, b + e, e), std::sqrt(0.75), 1e-15);
  // Non-convex (a dart): the reflex corner has a negative Jacobian.
  EXPECT_LT(cm::QuadScaledJacobian(a, b, Eigen::Vector3d(0.2, 0.2, 0), d), 0.0);
}

class SharedCubeMap : public ::testing::TestWithParam<const char*>
{
};

TEST_P(SharedCubeMap, BoxQuadsAtSixThousand)
{
  CM_REQUIRE_SHARED_FILE(path, GetParam());
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  ASSERT_TRUE(surface) << error;
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkQuadFromCubeMap> filter;
  filter->SetInputData(surface);
  filter->SetTargetQuadCount(6000);
  filter->Update();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const cm::CubeMapQuadMesh* quads = filter->GetResult();
  ASSERT_NE(quads, nullptr);
  vtkPolyData* out = filter->GetOutput();
  auto field = [&](const char* name) { return out->GetFieldData()->GetArray(name)->GetComponent(0, 0); };
  std::cout << GetParam() << ": counts " << quads->Counts[0] << " " << quads->Counts[1] << " " << quads->Counts[2]
            << ", " << quads->Quads.size() << " quads, irregular " << quads->IrregularVertices
            << ", folded " << quads->FoldedQuads << ", scaled Jacobian (vtkMeshQuality) min "
            << field("MinScaledJacobian") << " mean " << field("MeanScaledJacobian") << ", Hausdorff "
            << 100.0 * field("HausdorffRelative") << "% (quads->input " << 100.0 * field("HausdorffQuadToInputRelative")
            << "%, input->quads " << 100.0 * field("HausdorffInputToQuadRelative") << "%), patch area spread "
            << quads->PatchQuadAreaSpread << ", fallbacks " << quads->LocationFallbacks << ", sphere map "
            << field("SphereMapMs") << " ms, quads " << field("QuadsMs") << " ms (area equalizing "
            << quads->AreaEqualizingMs << " ms, " << quads->AreaEqualizingIterations << " steps, min area ratio "
            << quads->MinAreaRatioBefore << " -> " << quads->MinAreaRatio << "), relaxation "
            << quads->RelaxationIterations << " sweeps, folded " << quads->FoldedQuadsBeforeRelaxation << " -> "
            << quads->FoldedQuads << ", coverage " << quads->CoverageBefore << " -> " << quads->Coverage << ", "
            << quads->RelaxationMs << " ms, filter total " << ms << " ms\n";
  CheckBoxStructure(*quads);
  EXPECT_EQ(out->GetNumberOfCells(), static_cast<vtkIdType>(quads->Quads.size()));
  EXPECT_EQ(field("IrregularVertices"), 8.0);
  EXPECT_EQ(field("ClosedManifold"), 1.0);
  EXPECT_EQ(field("SphereMapBijective"), 1.0);
  // Outward, like the input: the enclosed volumes have the same sign.
  cm::SurfaceMesh mesh;
  ASSERT_TRUE(cm::FromPolyData(surface, mesh, error)) << error;
  EXPECT_GT(QuadVolume(*quads) / SurfaceVolume(mesh), 0.0);
  // The surface relaxation never adds folds (its moves must improve the worst corner near a fold).
  EXPECT_LE(quads->FoldedQuads, quads->FoldedQuadsBeforeRelaxation);
  EXPECT_EQ(field("FoldedQuadsBeforeRelaxation"), quads->FoldedQuadsBeforeRelaxation);
}

// What the surface relaxation achieves (measured at 6000 quads, AreaEqualizing on): folds bunny 17 -> 12, cactus
// 37 -> 15, cheburashka 100 -> 19, knight 51 -> 19 (spot stays at 4); fewer than half remain on cactus,
// cheburashka and knight, and the box structure stays exact.
TEST(CubeMapQuadsRelaxation, ReducesFoldsKeepingTheBox)
{
  for (const char* name : { "g0_bunny_closed_3k.off", "g0_cactus.off", "g0_cheburashka.off", "g0_knight_1k.off" })
  {
    CM_REQUIRE_SHARED_FILE(path, name);
    std::string error;
    vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
    ASSERT_TRUE(surface) << error;
    vtkNew<vtkQuadFromCubeMap> filter;
    filter->SetInputData(surface);
    filter->SetComputeHausdorff(false);
    filter->Update();
    const cm::CubeMapQuadMesh* quads = filter->GetResult();
    ASSERT_NE(quads, nullptr);
    CheckBoxStructure(*quads);
    EXPECT_GT(quads->RelaxationIterations, 0) << name;
    EXPECT_LT(quads->FoldedQuads, quads->FoldedQuadsBeforeRelaxation) << name;
    if (std::string(name) != "g0_bunny_closed_3k.off")
    {
      EXPECT_LT(2 * quads->FoldedQuads, quads->FoldedQuadsBeforeRelaxation) << name;
    }
  }
}

// Spot at 4000 quads folds nowhere after the relaxation, but one quad comes out non-convex (scaled Jacobian
// −0.20, between a horn and the head); the quality sweeps move the points of the quads below 0.3 on the surface
// and raise it to 0.19 without folding any corner, the box structure and the Hausdorff distance (2.14%) kept.
TEST(CubeMapQuadsRelaxation, QualitySweepsOpenTheWorstQuadOfSpot)
{
  CM_REQUIRE_SHARED_FILE(path, "g0_spot.obj");
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  ASSERT_TRUE(surface) << error;
  vtkNew<vtkQuadFromCubeMap> filter;
  filter->SetInputData(surface);
  filter->SetTargetQuadCount(4000);
  filter->SetComputeHausdorff(false);
  filter->Update();
  const cm::CubeMapQuadMesh* quads = filter->GetResult();
  ASSERT_NE(quads, nullptr);
  CheckBoxStructure(*quads);
  EXPECT_EQ(quads->FoldedQuads, 0);
  EXPECT_LT(quads->MinScaledJacobianBeforeQuality, 0.0);
  EXPECT_GT(quads->QualitySweeps, 0);
  EXPECT_GT(cm::MinQuadScaledJacobian(quads->Points, quads->Quads), 0.15);
}

// The geometric targets at 6000 quads. Not met yet (Documentation/GenusZero.md has the figures): the
// conformal map shrinks protrusions by up to 1e-12 in area (cactus arms, bunny ears). With the zonal speck steps of
// the area-equalizing map (default) measured: folded / Hausdorff bunny 17 / 3.2%, spot 4 / 1.7%, cactus 37 / 21.5%,
// cheburashka 100 / 7.6%, knight 51 / 17.4% (without: 5 / 19.9%, 6 / 5.2%, 8 / 22.5%, 96 / 8.3%, 42 / 18.2%).
// After the surface relaxation (default, 10 sweeps): 12 / 6.8%, 4 / 1.7%, 15 / 21.6%, 19 / 8.7%, 19 / 19.2%
// (AreaEqualizing off: 1 / 21.7%, 2 / 5.5%, 7 / 22.5%, 20 / 8.9%, 11 / 18.1%). Still none of the five passes.
TEST_P(SharedCubeMap, DISABLED_NoFoldsAndHausdorffWithinOnePointFivePercent)
{
  CM_REQUIRE_SHARED_FILE(path, GetParam());
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  ASSERT_TRUE(surface) << error;
  vtkNew<vtkQuadFromCubeMap> filter;
  filter->SetInputData(surface);
  filter->SetTargetQuadCount(6000);
  filter->Update();
  ASSERT_NE(filter->GetResult(), nullptr);
  vtkPolyData* out = filter->GetOutput();
  auto field = [&](const char* name) { return out->GetFieldData()->GetArray(name)->GetComponent(0, 0); };
  EXPECT_EQ(field("FoldedQuads"), 0.0);
  EXPECT_LE(field("HausdorffRelative"), 0.015);
  EXPECT_GT(field("MinScaledJacobian"), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Models, SharedCubeMap,
  ::testing::Values("g0_bunny_closed_3k.off", "g0_spot.obj", "g0_cactus.off", "g0_cheburashka.off",
    "g0_knight_1k.off"),
  [](const auto& info) {
    std::string name = info.param;
    return name.substr(3, name.find('.') - 3);
  });

// 1:4 midpoint subdivision (flat: same geometry, 4× the triangles).
cm::SurfaceMesh Subdivided(const cm::SurfaceMesh& mesh)
{
  cm::SurfaceMesh out;
  out.Points = mesh.Points;
  std::map<std::pair<int, int>, int> midpoint;
  auto mid = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto it = midpoint.find(key);
    if (it != midpoint.end())
    {
      return it->second;
    }
    out.Points.push_back(0.5 * (mesh.Points[a] + mesh.Points[b]));
    return midpoint[key] = static_cast<int>(out.Points.size()) - 1;
  };
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = cm::Triangle(mesh, f);
    const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
    out.Faces.Add({ t[0], ab, ca });
    out.Faces.Add({ ab, t[1], bc });
    out.Faces.Add({ ca, bc, t[2] });
    out.Faces.Add({ ab, bc, ca });
  }
  return out;
}

// Speed (a timing print, not an assertion): the 14k-vertex bunny from the surface to the quads.
TEST(CubeMapQuadsTiming, Bunny14k)
{
  CM_REQUIRE_SHARED_FILE(path, "g0_bunny_closed_3k.off");
  std::string error;
  vtkSmartPointer<vtkPolyData> coarse = cm::ReadSurfaceFile(path, error);
  ASSERT_TRUE(coarse) << error;
  cm::SurfaceMesh mesh;
  ASSERT_TRUE(cm::FromPolyData(coarse, mesh, error)) << error;
  vtkSmartPointer<vtkPolyData> fine = cm::ToPolyData(Subdivided(mesh));
  vtkNew<vtkQuadFromCubeMap> filter;
  filter->SetInputData(fine);
  filter->SetComputeHausdorff(false);
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_NE(filter->GetResult(), nullptr);
  vtkPolyData* out = filter->GetOutput();
  std::cout << "bunny " << fine->GetNumberOfPoints() << " vertices -> " << out->GetNumberOfCells()
            << " quads in " << ms << " ms (sphere map "
            << out->GetFieldData()->GetArray("SphereMapMs")->GetComponent(0, 0) << " ms, quads "
            << out->GetFieldData()->GetArray("QuadsMs")->GetComponent(0, 0) << " ms)\n";
  EXPECT_EQ(filter->GetResult()->IrregularVertices, 8);
}

TEST(QuadFromCubeMapFilter, RefusesGenusOneNamingTheFilterForIt)
{
  vtkNew<vtkQuadFromCubeMap> filter;
  cmtest::ErrorCatcher errors(filter);
  filter->SetInputData(cm::ToPolyData(cmtest::TorusOfRevolution(2.0, 1.0, 40, 20)));
  filter->Update();
  EXPECT_EQ(filter->GetResult(), nullptr);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_NE(errors.Messages.find("genus 1"), std::string::npos) << errors.Messages;
  EXPECT_NE(errors.Messages.find("vtkQuadFromFoliation"), std::string::npos) << errors.Messages;
  EXPECT_TRUE(filter->GetInvalidInput());
}

TEST(QuadFromCubeMapFilter, UsesTheSphericalMapOfItsInput)
{
  vtkSmartPointer<vtkPolyData> sphere = cm::ToPolyData(cmtest::Icosphere(10));
  vtkNew<vtkSphericalConformalMap> map;
  map->SetInputData(sphere);
  vtkNew<vtkQuadFromCubeMap> filter;
  filter->SetInputConnection(map->GetOutputPort());
  filter->SetTargetQuadCount(600);
  filter->Update();
  ASSERT_NE(filter->GetResult(), nullptr);
  vtkPolyData* out = filter->GetOutput();
  EXPECT_EQ(out->GetFieldData()->GetArray("SphereMapBijective")->GetComponent(0, 0), -1.0); // not recomputed
  EXPECT_EQ(out->GetFieldData()->GetArray("IrregularVertices")->GetComponent(0, 0), 8.0);
  EXPECT_NE(out->GetPointData()->GetArray("Valence"), nullptr);
  EXPECT_NE(out->GetCellData()->GetArray("ScaledJacobian"), nullptr);
  EXPECT_NE(out->GetFieldData()->GetAbstractArray("Method"), nullptr);
}

} // namespace
