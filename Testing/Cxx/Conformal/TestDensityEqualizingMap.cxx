// Density-equalizing map of the sphere (Documentation/GenusZero.md, "Density-equalizing step"): a zonal density
// on the round sphere has the analytic equalizing map z ↦ z'(z) (equal mass above z and equal area above z'),
// which the diffusion flow must reproduce (it keeps the rotational symmetry); image area fractions follow the
// target fractions; the map stays bijective; a round sphere with its own areas stays put up to a rotation; the
// conformal map's specks on real models (area ratio 1e-12) get their share.
#include "DensityEqualizingMap.h"
#include "MeshValidation.h"
#include "SharedData.h"
#include "SphericalConformalMap.h"
#include "TestSurfaces.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"

#include <vtkPolyData.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>

namespace
{

cm::SphericalMap ConformalMapOf(const cm::SurfaceMesh& mesh)
{
  const cm::ValidationReport report = cm::ValidateSurface(mesh);
  EXPECT_FALSE(report.HasErrors()) << report.ErrorMessage();
  cm::SphericalMap map;
  std::string error;
  EXPECT_TRUE(cm::ComputeSphericalConformalMap(mesh, *report.Topology, {}, map, error)) << error;
  EXPECT_TRUE(map.Bijective);
  return map;
}

std::vector<Eigen::Vector3d> UnitPoints(const cm::SurfaceMesh& mesh)
{
  std::vector<Eigen::Vector3d> x(mesh.Points.size());
  for (size_t i = 0; i < x.size(); ++i)
  {
    x[i] = mesh.Points[i].normalized();
  }
  return x;
}

// ∫_f ρ(axis · y) dA over the chord triangles by the centroid rule.
std::vector<double> FaceMasses(const cm::SurfaceMesh& mesh, const std::vector<Eigen::Vector3d>& x,
  const std::function<double(double)>& rho, const Eigen::Vector3d& axis)
{
  std::vector<double> mass(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = cm::Triangle(mesh, f);
    const Eigen::Vector3d c = ((x[t[0]] + x[t[1]] + x[t[2]]) / 3.0).normalized();
    mass[f] = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm() * rho(axis.dot(c));
  }
  return mass;
}

// max_v |R p_v − x_v| for the best rotation R (Kabsch).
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

// Fraction of the target mass on faces whose image fraction is within a factor `factor` of their target fraction.
double MassWithinFactor(const std::vector<double>& ratio, const std::vector<double>& target, double factor)
{
  double within = 0.0, total = 0.0;
  for (size_t f = 0; f < ratio.size(); ++f)
  {
    total += target[f];
    within += ratio[f] <= factor && ratio[f] >= 1.0 / factor ? target[f] : 0.0;
  }
  return within / total;
}

void PrintSummary(const char* name, const cm::DensityEqualizingMap& map)
{
  std::cout << name << ": " << map.Iterations << " steps (" << map.StepHalvings << " halvings), mean |log ratio| "
            << map.InitialLogDeviation << " -> " << map.LogDeviation << ", min ratio " << map.InitialMinAreaRatio
            << " -> " << map.MinAreaRatio << ", max ratio " << map.MaxAreaRatio << ", flipped " << map.FlippedFaces
            << ", degree " << map.Degree << ", " << map.TotalMs << " ms\n";
}

// Zonal density ρ(z), z = axis · y: the equalizing map keeps the longitude about the axis and sends z to z' with
// area{z > z'} / 4π = mass{z > z0} / mass, i.e. (1 − z')/2 = M(z0) / M(−1), M(z) = ∫_z^1 ρ. The axis is the
// centroid of a face (where the zonal step puts its pole: the most shrunken face).
void CheckZonal(const char* name, const std::function<double(double)>& rho,
  const std::function<double(double)>& zPrime, const cm::DensityEqualizingOptions& options, double zTolerance,
  double ratioFactor)
{
  const cm::SurfaceMesh sphere = cmtest::Icosphere(20); // 4002 vertices
  const std::vector<Eigen::Vector3d> x = UnitPoints(sphere);
  const auto t0 = cm::Triangle(sphere, 0);
  const Eigen::Vector3d axis = (x[t0[0]] + x[t0[1]] + x[t0[2]]).normalized();
  Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  const std::vector<double> target = FaceMasses(sphere, x, rho, axis);
  cm::DensityEqualizingMap map;
  std::string error;
  ASSERT_TRUE(cm::ComputeDensityEqualizingMap(sphere, x, target, options, map, error)) << error;
  PrintSummary(name, map);
  EXPECT_TRUE(map.Bijective);
  EXPECT_EQ(map.FlippedFaces, 0);
  EXPECT_NEAR(map.Degree, 1.0, 1e-9);
  double worstZ = 0.0, worstLongitude = 0.0;
  for (size_t v = 0; v < x.size(); ++v)
  {
    const Eigen::Vector3d& y = x[v];
    const Eigen::Vector3d& w = map.Sphere[v];
    worstZ = std::max(worstZ, std::abs(axis.dot(w) - zPrime(axis.dot(y))));
    if (std::hypot(e1.dot(y), e2.dot(y)) > 0.1 && std::hypot(e1.dot(w), e2.dot(w)) > 0.1)
    {
      // The equalizing map of a zonal density is zonal: no motion along the parallels.
      const double a = std::atan2(e2.dot(y), e1.dot(y)), b = std::atan2(e2.dot(w), e1.dot(w));
      worstLongitude = std::max(worstLongitude, std::abs(std::remainder(a - b, 2.0 * M_PI)));
    }
  }
  std::cout << name << ": max |z' - analytic| " << worstZ << ", max longitude change " << worstLongitude
            << ", target mass within a factor " << ratioFactor << ": "
            << MassWithinFactor(map.AreaRatio, target, ratioFactor) << "\n";
  EXPECT_LT(worstZ, zTolerance);
  EXPECT_LT(worstLongitude, 0.01);
  EXPECT_GE(MassWithinFactor(map.AreaRatio, target, ratioFactor), 0.99);
}

TEST(DensityEqualizingMap, DiffusionFlowGivesTheAnalyticMapOfALinearZonalDensity)
{
  // ρ = 1 + a z: M(z) = (1 − z) + a (1 − z²)/2, M(−1) = 2, so z' = z − a (1 − z²)/2. No speck (min ratio 0.56):
  // the diffusion flow alone.
  const double a = 0.8; // density ratio 9 between the poles
  cm::DensityEqualizingOptions options;
  options.Tolerance = 0.005;
  options.MaxIterations = 200;
  CheckZonal(
    "1 + 0.8 z", [a](double z) { return 1.0 + a * z; }, [a](double z) { return z - a * (1.0 - z * z) / 2.0; },
    options, 0.01, 1.1);
}

TEST(DensityEqualizingMap, ZonalStepGivesTheAnalyticMapOfAnExponentialDensity)
{
  // ρ = e^{kz}, ratio e^{2k} = 1.6e5 between the poles: z' = 1 − 2 (e^k − e^{kz}) / (e^k − e^{−k}). The most
  // shrunken face lies at the north pole, so the zonal step about it is this map up to discretization.
  const double k = 6.0;
  cm::DensityEqualizingOptions options;
  options.SpeckRatio = 0.2; // the start's min ratio is 0.08
  options.MaxZonalSteps = 1;
  options.MaxIterations = 0;
  CheckZonal(
    "exp(6z)", [k](double z) { return std::exp(k * z); },
    [k](double z) { return 1.0 - 2.0 * (std::exp(k) - std::exp(k * z)) / (std::exp(k) - std::exp(-k)); },
    options, 0.02, 1.25);
}

TEST(DensityEqualizingMap, RoundSphereStaysPutUpToARotation)
{
  // The conformal map of a sphere is a rotation up to O(h²); its image areas are the surface's up to the same
  // error, so the equalizing map moves it by no more than that.
  const cm::SurfaceMesh sphere = cmtest::Icosphere(20);
  const cm::SphericalMap conformal = ConformalMapOf(sphere);
  cm::DensityEqualizingOptions options;
  options.Tolerance = 0.0; // run every step: the flow must not drift
  options.MaxIterations = 20;
  cm::DensityEqualizingMap map;
  std::string error;
  ASSERT_TRUE(cm::ComputeAreaEqualizingMap(sphere, conformal.Sphere, options, map, error)) << error;
  PrintSummary("round sphere", map);
  const std::vector<Eigen::Vector3d> x = UnitPoints(sphere);
  const double before = RotationResidual(x, conformal.Sphere), after = RotationResidual(x, map.Sphere);
  std::cout << "round sphere: rotation residual " << before << " (conformal) -> " << after << "\n";
  EXPECT_TRUE(map.Bijective);
  EXPECT_LT(after, 2e-3);
  EXPECT_LT(map.LogDeviation, map.InitialLogDeviation);
  EXPECT_GT(map.MinAreaRatio, 0.95);
  EXPECT_LT(map.MaxAreaRatio, 1.05);
}

TEST(DensityEqualizingMap, EllipsoidImageAreasFollowSurfaceAreas)
{
  const cm::SurfaceMesh ellipsoid = cmtest::Ellipsoid(4.0, 2.0, 1.0, 20);
  const cm::SphericalMap conformal = ConformalMapOf(ellipsoid);
  cm::DensityEqualizingMap map;
  std::string error;
  ASSERT_TRUE(cm::ComputeAreaEqualizingMap(ellipsoid, conformal.Sphere, {}, map, error)) << error;
  PrintSummary("ellipsoid 4:2:1", map);
  EXPECT_TRUE(map.Bijective);
  std::vector<double> area(ellipsoid.NumberOfFaces());
  for (int f = 0; f < ellipsoid.NumberOfFaces(); ++f)
  {
    const auto t = cm::Triangle(ellipsoid, f);
    const auto& P = ellipsoid.Points;
    area[f] = 0.5 * (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).norm();
  }
  std::cout << "ellipsoid 4:2:1: surface area within a factor 1.1: " << MassWithinFactor(map.AreaRatio, area, 1.1)
            << ", conformal min ratio " << conformal.MinAreaRatio << "\n";
  EXPECT_LT(map.LogDeviation, 0.05);
  EXPECT_GE(MassWithinFactor(map.AreaRatio, area, 1.1), 0.95);
  EXPECT_GT(map.MinAreaRatio, 0.5);
}

TEST(DensityEqualizingMap, RefusesAFlippedStartAndBadTargets)
{
  const cm::SurfaceMesh sphere = cmtest::Icosphere(4);
  std::vector<Eigen::Vector3d> x = UnitPoints(sphere);
  cm::DensityEqualizingMap map;
  std::string error;
  EXPECT_FALSE(cm::ComputeDensityEqualizingMap(sphere, x, std::vector<double>(3, 1.0), {}, map, error));
  std::vector<double> target(sphere.NumberOfFaces(), 1.0);
  target[5] = 0.0;
  EXPECT_FALSE(cm::ComputeDensityEqualizingMap(sphere, x, target, {}, map, error));
  for (auto& p : x)
  {
    p = -p; // the antipodal map reverses orientation: every face flips
  }
  EXPECT_FALSE(cm::ComputeAreaEqualizingMap(sphere, x, {}, map, error));
  EXPECT_NE(error.find("bijective"), std::string::npos) << error;
}

class SharedDensityEqualizing : public ::testing::TestWithParam<const char*>
{
};

// The zonal steps on the conformal maps' specks (min area ratio 1.6e-4 .. 5e-12): bijective, and the mean
// |log ratio| goes down (not to the target: the flips of slivers limit the blend, see GenusZero.md).
TEST_P(SharedDensityEqualizing, ProtrusionsGetTheirShare)
{
  CM_REQUIRE_SHARED_FILE(path, GetParam());
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  ASSERT_TRUE(surface) << error;
  cm::SurfaceMesh mesh;
  ASSERT_TRUE(cm::FromPolyData(surface, mesh, error)) << error;
  const cm::SphericalMap conformal = ConformalMapOf(mesh);
  cm::DensityEqualizingOptions options;
  options.MaxIterations = 0; // the zonal steps, as the cube map uses them
  cm::DensityEqualizingMap map;
  ASSERT_TRUE(cm::ComputeAreaEqualizingMap(mesh, conformal.Sphere, options, map, error)) << error;
  PrintSummary(GetParam(), map);
  std::vector<double> area(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = cm::Triangle(mesh, f);
    const auto& P = mesh.Points;
    area[f] = 0.5 * (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).norm();
  }
  std::cout << GetParam() << ": surface area within a factor 2: " << MassWithinFactor(map.AreaRatio, area, 2.0)
            << "\n";
  EXPECT_TRUE(map.Bijective);
  EXPECT_GE(map.ZonalSteps, 1);
  EXPECT_LT(map.LogDeviation, map.InitialLogDeviation);
}

INSTANTIATE_TEST_SUITE_P(Models, SharedDensityEqualizing,
  ::testing::Values("g0_bunny_closed_3k.off", "g0_spot.obj", "g0_cactus.off", "g0_cheburashka.off",
    "g0_knight_1k.off"),
  [](const auto& info) {
    std::string name = info.param;
    return name.substr(3, name.find('.') - 3);
  });

} // namespace
