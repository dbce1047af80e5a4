// Spherical conformal map (DESIGN.md §4.12): the map of a sphere is a rotation within discretization error;
// real genus-0 meshes (1° angles, negative cotan weights) map bijectively with the centroid at the origin; a
// torus is refused naming the filters for genus ≥ 1.
#include "MeshValidation.h"
#include "SharedData.h"
#include "SphericalConformalMap.h"
#include "TestSurfaces.h"
#include "VTKTestUtilities.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"
#include "vtkSphericalConformalMap.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <iostream>

namespace
{

cm::SphericalMap MapOf(const cm::SurfaceMesh& mesh)
{
  const cm::ValidationReport report = cm::ValidateSurface(mesh);
  EXPECT_FALSE(report.HasErrors()) << report.ErrorMessage();
  cm::SphericalMap map;
  std::string error;
  EXPECT_TRUE(cm::ComputeSphericalConformalMap(mesh, *report.Topology, {}, map, error)) << error;
  return map;
}

// max_v |R p_v − x_v| for the best rotation R (Kabsch) of the points onto their images.
double RotationResidual(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& x)
{
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < p.size(); ++i)
  {
    H += p[i] * x[i].transpose();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() > 0 ? 1.0 : -1.0;
  const Eigen::Matrix3d R = svd.matrixV() * D * svd.matrixU().transpose();
  double worst = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
  {
    worst = std::max(worst, (R * p[i] - x[i]).norm());
  }
  return worst;
}

TEST(SphericalConformalMap, SphereMapsToItselfByARotation)
{
  // Subdivided icosahedra with 642, 2562 and 10242 vertices: the residual after the best rotation is a
  // discretization error, O(h²) (h the edge length; measured 3.8e-3, 3.4e-4, 9.7e-5), and so is the angle
  // distortion (max σ₁/σ₂ 1.050, 1.006, 1.0015).
  double previous = 0.0;
  for (int n : { 8, 16, 32 })
  {
    const cm::SurfaceMesh sphere = cmtest::Icosphere(n);
    const cm::SphericalMap map = MapOf(sphere);
    EXPECT_TRUE(map.Bijective);
    EXPECT_EQ(map.FlippedFaces, 0);
    EXPECT_EQ(map.WeightFloor, 0.0);
    EXPECT_LT(map.CentroidNorm, 1e-12);
    const double residual = RotationResidual(sphere.Points, map.Sphere);
    std::cout << "icosphere n=" << n << " V=" << sphere.NumberOfPoints() << " rotation residual " << residual
              << " mean distortion " << map.MeanDistortion << " max " << map.MaxDistortion << " centring steps "
              << map.CentringIterations << " " << map.TotalMs << " ms\n";
    const double h = 1.1 / n; // icosahedron edge 1.05 on the unit sphere, split n times
    EXPECT_LT(residual, 0.25 * h * h);
    if (previous > 0.0)
    {
      EXPECT_LT(residual, 0.35 * previous); // second order: about 1/4 per halving
    }
    previous = residual;
    EXPECT_LT(map.MaxDistortion, 1.0 + 4.0 * h * h);
  }
}

TEST(SphericalConformalMap, CentringMobiusMovesCToTheOriginAndKeepsTheSphere)
{
  const Eigen::Vector3d c(0.3, -0.2, 0.5);
  const Eigen::Vector3d x = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  EXPECT_NEAR(cm::CentringMobius(c, x).norm(), 1.0, 1e-15);
  // Along the axis through c: the point c/|c| stays, the antipode stays.
  EXPECT_LT((cm::CentringMobius(c, c.normalized()) - c.normalized()).norm(), 1e-15);
  EXPECT_LT((cm::CentringMobius(c, -c.normalized()) + c.normalized()).norm(), 1e-15);
}

TEST(SphericalConformalMap, EllipsoidMapsBijectivelyAndCentred)
{
  const cm::SurfaceMesh ellipsoid = cmtest::Ellipsoid(3.0, 2.0, 1.0, 16);
  const cm::SphericalMap map = MapOf(ellipsoid);
  EXPECT_TRUE(map.Bijective);
  EXPECT_LT(map.CentroidNorm, 1e-12);
  // By symmetry the three axis directions are the image's centroid-free frame: the tips of the x axis map to
  // antipodal points.
  std::cout << "ellipsoid 3:2:1 mean distortion " << map.MeanDistortion << " max " << map.MaxDistortion
            << " area ratio " << map.MinAreaRatio << " .. " << map.MaxAreaRatio << "\n";
}

class SharedGenusZero : public ::testing::TestWithParam<const char*>
{
};

TEST_P(SharedGenusZero, MapsBijectivelyWithCentroidAtTheOrigin)
{
  CM_REQUIRE_SHARED_FILE(path, GetParam());
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  ASSERT_TRUE(surface) << error;
  vtkNew<vtkSphericalConformalMap> filter;
  filter->SetInputData(surface);
  filter->Update();
  const cm::SphericalMap* map = filter->GetResult();
  ASSERT_NE(map, nullptr);
  vtkPolyData* out = filter->GetOutput();
  std::cout << GetParam() << ": V=" << surface->GetNumberOfPoints() << " negative cotan weights "
            << map->NegativeWeights << " weight floor " << map->WeightFloor << " flipped " << map->FlippedFaces
            << " degree " << map->Degree << " centroid " << map->CentroidNorm << " (" << map->CentringIterations
            << " steps) distortion mean " << map->MeanDistortion << " max " << map->MaxDistortion
            << " area ratio " << map->MinAreaRatio << " .. " << map->MaxAreaRatio << " " << map->TotalMs
            << " ms " << map->Method << " untangled " << map->UntangledFaces << "\n";
  EXPECT_TRUE(map->Bijective);
  EXPECT_EQ(map->FlippedFaces, 0);
  EXPECT_NEAR(map->Degree, 1.0, 1e-9);
  EXPECT_LT(map->CentroidNorm, 1e-12);
  // The area-weighted centroid recomputed from the output arrays.
  vtkDataArray* sphere = out->GetPointData()->GetArray("SphereCoordinates");
  ASSERT_NE(sphere, nullptr);
  ASSERT_NE(out->GetCellData()->GetArray("ConformalDistortion"), nullptr);
  cm::SurfaceMesh mesh;
  ASSERT_TRUE(cm::FromPolyData(surface, mesh, error)) << error;
  const std::vector<double> area = cm::VertexAreas(mesh);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    const Eigen::Vector3d x(sphere->GetTuple3(i));
    EXPECT_NEAR(x.norm(), 1.0, 1e-12);
    centroid += area[i] * x;
    total += area[i];
  }
  EXPECT_LT((centroid / total).norm(), 1e-11);
  EXPECT_EQ(out->GetFieldData()->GetArray("Bijective")->GetComponent(0, 0), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Models, SharedGenusZero,
  ::testing::Values("g0_bunny_closed_3k.off", "g0_spot.obj", "g0_cactus.off", "g0_cheburashka.off",
    "g0_knight_1k.off"),
  [](const auto& info) {
    std::string name = info.param;
    return name.substr(3, name.find('.') - 3);
  });

TEST(SphericalConformalMapFilter, RefusesGenusOneNamingTheFiltersForIt)
{
  vtkSmartPointer<vtkPolyData> torus = cm::ToPolyData(cmtest::TorusOfRevolution(2.0, 1.0, 40, 20));
  vtkNew<vtkSphericalConformalMap> filter;
  cmtest::ErrorCatcher errors(filter);
  filter->SetInputData(torus);
  filter->Update();
  EXPECT_EQ(filter->GetResult(), nullptr);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(errors.Messages.find("genus 1"), std::string::npos) << errors.Messages;
  EXPECT_NE(errors.Messages.find("vtkHolomorphicOneForm"), std::string::npos) << errors.Messages;
  EXPECT_NE(errors.Messages.find("vtkQuadFromFoliation"), std::string::npos) << errors.Messages;
  EXPECT_TRUE(filter->GetInvalidInput());
}

TEST(SphericalConformalMapFilter, RefusesAnOpenSurface)
{
  cm::SurfaceMesh sphere = cmtest::Icosphere(4);
  sphere.Faces.Indices.resize(sphere.Faces.Indices.size() - 3);
  sphere.Faces.Offsets.pop_back();
  vtkNew<vtkSphericalConformalMap> filter;
  cmtest::ErrorCatcher errors(filter);
  filter->SetInputData(cm::ToPolyData(sphere));
  filter->Update();
  EXPECT_EQ(filter->GetResult(), nullptr);
  EXPECT_NE(errors.Messages.find("boundary"), std::string::npos) << errors.Messages;
}

} // namespace
