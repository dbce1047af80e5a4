// vtkConeMetric: the divisor from point data or AddCone, the output arrays, the refusal of a divisor with no quad
// mesh (the loop named), and the shared models: a flat kitten, the zeros of a holomorphic form on genus 2
// (convergence), a cube divisor on a sphere with 1° triangles.
#include "ConeMetric.h"
#include "ConePlacement.h"
#include "HolomorphicForms.h"
#include "MeshValidation.h"
#include "SharedData.h"
#include "TestSurfaces.h"
#include "VTKTestUtilities.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"
#include "vtkConeMetric.h"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace
{

double Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array ? array->GetComponent(0, 0) : std::nan("");
}

vtkSmartPointer<vtkPolyData> Torus(int nu, int nv)
{
  return cm::ToPolyData(cmtest::TorusOfRevolution(3.0, 1.0, nu, nv));
}

vtkSmartPointer<vtkPolyData> ReadShared(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  EXPECT_TRUE(surface) << error;
  return surface;
}

// Every triangle split into four at its edge midpoints: the same polyhedral surface, a finer mesh.
cm::SurfaceMesh MidpointSubdivision(const cm::SurfaceMesh& mesh)
{
  cm::SurfaceMesh out;
  out.Points = mesh.Points;
  std::map<std::pair<int, int>, int> midpoint;
  const auto at = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto found = midpoint.find(key);
    if (found != midpoint.end())
    {
      return found->second;
    }
    out.Points.push_back(0.5 * (mesh.Points[a] + mesh.Points[b]));
    return midpoint[key] = out.NumberOfPoints() - 1;
  };
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = cm::Triangle(mesh, f);
    const int ab = at(t[0], t[1]), bc = at(t[1], t[2]), ca = at(t[2], t[0]);
    out.Faces.Add({ t[0], ab, ca });
    out.Faces.Add({ ab, t[1], bc });
    out.Faces.Add({ ca, bc, t[2] });
    out.Faces.Add({ ab, bc, ca });
  }
  return out;
}

// The generated surface of this genus and resolution (vtkGenusSurfaceSource), validated; a failed test otherwise.
void GeneratedSurface(int genus, int resolution, cm::SurfaceMesh& mesh, cm::ValidationReport& report)
{
  std::string error;
  ASSERT_TRUE(cm::ToValidSurface(cmtest::GenusSurface(genus, resolution), {}, mesh, report, error)) << error;
}

} // namespace

TEST(ConeMetricFilter, ValenceArrayWithAThreeFivePairIsRefusedNamingTheLoop)
{
  const int nu = 48, nv = 24;
  vtkSmartPointer<vtkPolyData> torus = Torus(nu, nv);
  vtkNew<vtkIntArray> valence;
  valence->SetName("ConeValence");
  valence->SetNumberOfTuples(nu * nv);
  valence->Fill(0);
  valence->SetValue(0, 3);
  valence->SetValue((nu / 4) * nv + nv / 4, 5);
  torus->GetPointData()->AddArray(valence);
  vtkNew<vtkConeMetric> filter;
  filter->SetInputData(torus);
  cmtest::ErrorCatcher errors(filter);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(filter->GetInvalidInput());
  EXPECT_NE(errors.Messages.find("no quad mesh has these cones"), std::string::npos) << errors.Messages;
  EXPECT_NE(errors.Messages.find("canonical loop"), std::string::npos) << errors.Messages;
  EXPECT_NE(errors.Messages.find("Abel-Jacobi residual is 0.7"), std::string::npos) << errors.Messages;

  // Without the requirement the metric comes out, with a warning.
  filter->RequireQuadHolonomyOff();
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), nu * nv);
  EXPECT_LE(Field(out, "CurvatureError"), 1e-10);
  EXPECT_GE(Field(out, "MaxHolonomyDeviation"), 0.05);
  EXPECT_NEAR(Field(out, "AbelJacobiResidual"), 0.7337, 0.01);
  EXPECT_NEAR(Field(out, "HolonomyResidual"), 0.7337, 0.01); // a torus: φ has no zeros, both are exact
  ASSERT_NE(out->GetPointData()->GetArray("ConformalFactor"), nullptr);
  vtkDataArray* target = out->GetPointData()->GetArray("ConeValence");
  ASSERT_NE(target, nullptr);
  EXPECT_EQ(target->GetComponent(0, 0), 3);
  EXPECT_EQ(target->GetComponent(1, 0), 4);
}

TEST(ConeMetricFilter, SymmetricDivisorByAddConePasses)
{
  const int nu = 48, nv = 24;
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  vtkNew<vtkConeMetric> filter;
  filter->SetInputData(Torus(nu, nv));
  filter->AddCone(id(6, 4), 3);
  filter->AddCone(id(-6, -4), 3);
  filter->AddCone(id(18, 9), 5);
  filter->AddCone(id(-18, -9), 5);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), nu * nv);
  EXPECT_LE(Field(out, "MaxHolonomyDeviation"), 1e-8);
  EXPECT_LE(Field(out, "AbelJacobiResidual"), 1e-3);
  EXPECT_EQ(Field(out, "DivisorIndex"), 0);
  vtkStringArray* loops = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("HolonomyLoops"));
  ASSERT_NE(loops, nullptr);
  EXPECT_EQ(loops->GetValue(0), "a1 b1");
  // Output 1: the two loops as closed polylines on the surface, named, with their rotations.
  vtkPolyData* lines = filter->GetOutput(1);
  ASSERT_EQ(lines->GetNumberOfCells(), 2);
  vtkStringArray* names = vtkStringArray::SafeDownCast(lines->GetCellData()->GetAbstractArray("LoopName"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(1), "b1");
  EXPECT_LE(std::abs(lines->GetCellData()->GetArray("HolonomyRotation")->GetComponent(0, 0)), 1e-8);
  double first[3], last[3];
  const vtkIdType n = lines->GetCell(0)->GetNumberOfPoints();
  lines->GetPoint(lines->GetCell(0)->GetPointId(0), first);
  lines->GetPoint(lines->GetCell(0)->GetPointId(n - 1), last);
  EXPECT_EQ(first[0], last[0]); // closed
  EXPECT_EQ(first[2], last[2]);
  // e^{2u} is largest where the torus of revolution is most curved inwards... and is the exponent of u.
  vtkDataArray* u = out->GetPointData()->GetArray("ConformalFactor");
  vtkDataArray* area = out->GetPointData()->GetArray("AreaFactor");
  EXPECT_NEAR(area->GetComponent(7, 0), std::exp(2.0 * u->GetComponent(7, 0)), 1e-12);
}

TEST(ConeMetricFilter, MalformedValenceArraysAreInputErrors)
{
  for (int variant = 0; variant < 3; ++variant)
  {
    vtkSmartPointer<vtkPolyData> torus = Torus(24, 12);
    vtkNew<vtkDoubleArray> valence;
    valence->SetName("ConeValence");
    valence->SetNumberOfComponents(variant == 0 ? 2 : 1);
    valence->SetNumberOfTuples(variant == 1 ? 10 : 24 * 12);
    valence->Fill(4.0);
    if (variant == 2)
    {
      valence->SetValue(7, std::nan(""));
    }
    torus->GetPointData()->AddArray(valence);
    vtkNew<vtkConeMetric> filter;
    filter->SetInputData(torus);
    cmtest::ErrorCatcher errors(filter);
    filter->Update();
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0) << variant;
    EXPECT_TRUE(filter->GetInvalidInput()) << variant;
    EXPECT_NE(errors.Messages.find(variant == 2 ? "at point 7 is nan" : "for each of the 288 points"), std::string::npos)
      << errors.Messages;
  }
}

TEST(ConeMetricFilter, GaussBonnetViolationIsAnInputError)
{
  vtkNew<vtkConeMetric> filter;
  filter->SetInputData(Torus(24, 12));
  filter->AddCone(3, 5);
  cmtest::ErrorCatcher errors(filter);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(filter->GetInvalidInput());
  EXPECT_NE(errors.Messages.find("Gauss–Bonnet"), std::string::npos) << errors.Messages;
}

TEST(ConeMetricFilter, SharedKittenWithoutConesIsAFlatTorus)
{
  CM_REQUIRE_SHARED_FILE(path, "g1_kitten.obj");
  vtkNew<vtkConeMetric> filter;
  filter->SetInputData(ReadShared(path));
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  EXPECT_LE(Field(out, "CurvatureError"), 1e-10);
  EXPECT_LE(Field(out, "MaxHolonomyDeviation"), 1e-8); // a flat torus has translations only
}

TEST(ConeMetricFilter, SharedGenusTwoConesAtTheZerosOfAFormConvergeToTrivialHolonomy)
{
  // D = 4 (ζ_1): valence 4 + 4·order at the zeros of the first normalised form. The flat metric with these cones
  // is |ζ_1|² (unique up to scale), whose holonomy is trivial; on the mesh the zeros sit at vertices, the true
  // zeros of the discrete form between them, so a rotation of the order of the edge length is left and shrinks
  // under refinement (measured: 0.135, 0.063, 0.007 rad on the eight and its two midpoint subdivisions).
  CM_REQUIRE_SHARED_FILE(path, "g2_eight_gu.obj");
  vtkSmartPointer<vtkPolyData> surface = ReadShared(path);
  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  std::string error;
  ASSERT_TRUE(cm::ToValidSurface(surface, {}, mesh, report, error)) << error;
  std::array<double, 2> deviation{}, holonomyResidual{};
  for (int level = 0; level < 2; ++level)
  {
    const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
    cm::HolomorphicFormsOptions options;
    options.IntrinsicDelaunay = true;
    cm::HolomorphicForms forms;
    ASSERT_TRUE(cm::ComputeHolomorphicForms(mesh, topology, options, forms, error)) << error;
    std::vector<cm::Cone> cones;
    for (const cm::Zero& zero : forms.Zeros[0])
    {
      cones.push_back({ zero.Vertex, 4 + 4 * zero.Order });
    }
    cm::ConeMetric metric;
    ASSERT_TRUE(cm::ComputeConeMetric(mesh, topology, cones, {}, metric, error)) << error;
    EXPECT_LE(metric.CurvatureError, 1e-10);
    ASSERT_TRUE(metric.AbelJacobiComputed);
    EXPECT_LE(metric.AbelJacobiResidual, 1e-12); // D − 4(φ) = 0 as divisors
    deviation[level] = metric.MaxHolonomyDeviation;
    holonomyResidual[level] = metric.HolonomyResidual; // sees the zeros' true places, unlike AbelJacobiResidual
    mesh = MidpointSubdivision(mesh);
  }
  EXPECT_LE(deviation[1], 0.1);
  EXPECT_LE(deviation[1], 0.6 * deviation[0]) << deviation[0] << " then " << deviation[1];
  EXPECT_GT(holonomyResidual[0], 0.0);
  EXPECT_LE(holonomyResidual[1], 0.6 * holonomyResidual[0]) << holonomyResidual[0] << " then " << holonomyResidual[1];
}

TEST(ConeMetricFilter, SharedSphereWithOneDegreeTrianglesTakesACubeDivisor)
{
  // Eight valence-3 cones at the vertices extreme in the directions (±1, ±1, ±1); Cheburashka's smallest angle is
  // 1°, which the Ptolemy flips absorb.
  CM_REQUIRE_SHARED_FILE(path, "g0_cheburashka.off");
  vtkSmartPointer<vtkPolyData> surface = ReadShared(path);
  vtkNew<vtkConeMetric> filter;
  filter->SetInputData(surface);
  double centre[3];
  surface->GetCenter(centre);
  for (int corner = 0; corner < 8; ++corner)
  {
    const double d[3] = { corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0, corner & 4 ? 1.0 : -1.0 };
    vtkIdType best = 0;
    double bestValue = -1e300;
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      double p[3];
      surface->GetPoint(i, p);
      const double value = (p[0] - centre[0]) * d[0] + (p[1] - centre[1]) * d[1] + (p[2] - centre[2]) * d[2];
      if (value > bestValue)
      {
        bestValue = value;
        best = i;
      }
    }
    filter->AddCone(best, 3);
  }
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  EXPECT_LE(Field(out, "CurvatureError"), 1e-10);
  EXPECT_EQ(Field(out, "DivisorIndex"), 8);
  EXPECT_GT(Field(out, "PtolemyFlips"), 0);
}

TEST(ConeMetricFilter, SharedKittenPlacesConesThatEvenTheAreaAndNearlySatisfyAbelJacobi)
{
  // Without cones the kitten's flat metric scales area by up to e^9.7; twelve placed cones bring the middle 90%
  // within e^3 and the holonomy to quarter turns up to the vertex spacing.
  CM_REQUIRE_SHARED_FILE(path, "g1_kitten.obj");
  vtkNew<vtkConeMetric> filter;
  filter->SetInputData(ReadShared(path));
  filter->PlaceConesOn();
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  EXPECT_LE(Field(out, "CurvatureError"), 1e-10);
  EXPECT_LE(Field(out, "AreaSpread"), 3.0);
  EXPECT_LE(Field(out, "MaxHolonomyDeviation"), 0.01);
  EXPECT_EQ(Field(out, "DivisorIndex"), 0);
  vtkDataArray* valence = out->GetPointData()->GetArray("ConeValence");
  int cones = 0;
  for (vtkIdType i = 0; i < valence->GetNumberOfTuples(); ++i)
  {
    cones += valence->GetComponent(i, 0) != 4;
  }
  EXPECT_GE(cones, 2);
  EXPECT_LE(cones, 12);
}

TEST(ConeMetricFilter, GeneratedGenusTwoPlacementMovesTowardsAbelJacobi)
{
  // Without shared data: a generated genus-2 surface gets the Gauss–Bonnet cones (index 4χ = −8) and the moves
  // bring the holonomy towards quarter turns (measured 0.22 → 0.11 rad at this resolution, 7k vertices; the
  // remainder is of the order of the vertex spacing).
  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  ASSERT_NO_FATAL_FAILURE(GeneratedSurface(2, 30, mesh, report));
  std::string error;
  // The moves themselves, from the greedy cones (the zeros-of-forms candidates off).
  cm::ConePlacementOptions greedy;
  greedy.ZerosOfForms = false;
  cm::ConePlacement placement;
  ASSERT_TRUE(cm::PlaceCones(mesh, *report.Topology, greedy, placement, error)) << error;
  EXPECT_EQ(placement.Metric.DivisorIndex, -8);
  EXPECT_LE(placement.Metric.CurvatureError, 1e-10);
  ASSERT_GE(placement.HolonomyHistory.size(), 2u);
  EXPECT_LE(placement.Metric.MaxHolonomyDeviation, 0.6 * placement.HolonomyHistory.front());
  EXPECT_LE(placement.Metric.MaxHolonomyDeviation, 0.15);
  // By default the zeros of the sum of the basis forms replace them (a lower spread), and a form's flat metric
  // has trivial holonomy up to the vertex spacing: measured 0.017 rad before any move, which no move improves.
  cm::ConePlacement zeros;
  ASSERT_TRUE(cm::PlaceCones(mesh, *report.Topology, {}, zeros, error)) << error;
  EXPECT_EQ(zeros.Metric.DivisorIndex, -8);
  EXPECT_GE(zeros.GaussBonnetForm, 0);
  EXPECT_LE(zeros.Metric.MaxHolonomyDeviation, 0.03);
}

TEST(ConeMetricFilter, GeneratedGenusThreeGetsTheZerosOfAFormAtItsJunctions)
{
  // The generated genus-3 surface is a tube around a chain of three loops that meet at x = 1 and x = 2. Each
  // junction is a sphere with four holes (χ = −2), the tubes are annuli (χ = 0): a flat metric whose meridians
  // are geodesics has two of the four valence-8 cones (2 · (−2π) = 2π · (−2)) at each junction. Placed one at a
  // time the cones spread the area factor by 2.88 (ln of the 95th over the 5th percentile), swept 1.75, with a
  // holonomy 0.23 rad off a quarter turn; the zeros of the sum of the basis forms (the junctions' tops and
  // bottoms) spread it by 1.38, and a holomorphic form's flat metric has trivial holonomy: 0.003 rad here.
  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  ASSERT_NO_FATAL_FAILURE(GeneratedSurface(3, 20, mesh, report));
  std::string error;
  cm::ConePlacementOptions options;
  options.MinSeparation = 3.0 / std::sqrt(4000.0); // the adaptive quads' first placement at 4000 quads
  cm::ConePlacement placement;
  ASSERT_TRUE(cm::PlaceCones(mesh, *report.Topology, options, placement, error)) << error;
  ASSERT_EQ(placement.GaussBonnetSpreads.size(), 2u);
  EXPECT_LT(placement.GaussBonnetSpreads[1], placement.GaussBonnetSpreads[0] - 0.5);
  EXPECT_GE(placement.GaussBonnetForm, 0);
  EXPECT_LE(placement.Metric.MaxHolonomyDeviation, 0.01);
  int atJunction[2] = { 0, 0 };
  for (const cm::Cone& cone : placement.Cones)
  {
    if (cone.Valence == 8)
    {
      const double x = mesh.Points[cone.Vertex].x();
      for (int j = 0; j < 2; ++j)
      {
        atJunction[j] += std::abs(x - (j + 1)) < 0.2 ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(atJunction[0], 2);
  EXPECT_EQ(atJunction[1], 2);
}

TEST(ConeMetricFilter, PlacedValenceEightConesAvoidVerticesWithWideAngles)
{
  // A valence-8 cone doubles every angle at its vertex in the quads' charts. On the generated genus-3 chain at
  // resolution 45 (35k vertices) the placed cones sat at vertices with 142° and 172° angles, and every grid map
  // of them folded in their stars; moved to the widest-angle minimum within two edge rings, the quads pass.
  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  ASSERT_NO_FATAL_FAILURE(GeneratedSurface(3, 45, mesh, report));
  std::string error;
  cm::ConePlacementOptions options;
  options.MinSeparation = 3.0 / std::sqrt(4000.0);
  cm::ConePlacement placement;
  ASSERT_TRUE(cm::PlaceCones(mesh, *report.Topology, options, placement, error)) << error;
  const cm::FaceList& faces = report.Topology->GetFaces();
  for (const cm::Cone& cone : placement.Cones)
  {
    double widest = 0.0;
    for (int f = 0; f < report.Topology->NumberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (faces.Vertex(f, c) == cone.Vertex)
        {
          const Eigen::Vector3d a = mesh.Points[faces.Vertex(f, (c + 1) % 3)] - mesh.Points[cone.Vertex];
          const Eigen::Vector3d b = mesh.Points[faces.Vertex(f, (c + 2) % 3)] - mesh.Points[cone.Vertex];
          widest = std::max(widest, std::atan2(a.cross(b).norm(), a.dot(b)));
        }
      }
    }
    if (cone.Valence >= 5)
    {
      EXPECT_LE(widest, 1.5 * 4.0 * M_PI / cone.Valence) << "cone at " << cone.Vertex; // measured ≤ 94°
    }
  }
  EXPECT_EQ(placement.Metric.DivisorIndex, -16);
}
