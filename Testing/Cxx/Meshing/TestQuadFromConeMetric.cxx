// vtkQuadFromConeMetric: quads whose irregular vertices are exactly the cones (placed, or given as ConeValence),
// in the input's units at any scale; malformed cone arrays and open surfaces refused; and the shared models the
// adaptive quads pass on today, held to issue 13's counts (irregular vertices, quad count, scaled Jacobian).
#include "ConeQuads.h"
#include "SharedData.h"
#include "TestSurfaces.h"
#include "VTKTestUtilities.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"
#include "vtkQuadFromConeMetric.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <tuple>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace
{

double Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array ? array->GetComponent(0, 0) : std::nan("");
}

// Every irregular point of output 0 is a cone of output 1 with its valence, and every cone is one.
void ExpectIrregularExactlyAtTheCones(vtkQuadFromConeMetric* filter)
{
  vtkPolyData* quads = filter->GetOutput(0);
  vtkPolyData* cones = filter->GetOutput(1);
  vtkDataArray* valence = quads->GetPointData()->GetArray("Valence");
  vtkDataArray* cone = quads->GetPointData()->GetArray("Cone");
  vtkDataArray* coneValence = cones->GetPointData()->GetArray("Valence");
  ASSERT_NE(valence, nullptr);
  ASSERT_NE(cone, nullptr);
  ASSERT_NE(coneValence, nullptr);
  int irregular = 0;
  for (vtkIdType p = 0; p < quads->GetNumberOfPoints(); ++p)
  {
    const int k = static_cast<int>(valence->GetComponent(p, 0)), c = static_cast<int>(cone->GetComponent(p, 0));
    if (c >= 0)
    {
      EXPECT_EQ(k, static_cast<int>(coneValence->GetComponent(c, 0)));
      double a[3], b[3];
      quads->GetPoint(p, a);
      cones->GetPoint(c, b);
      EXPECT_LT(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), 1e-9 * (1.0 + std::abs(b[0])));
    }
    else
    {
      EXPECT_EQ(k, 4) << "irregular point " << p << " is not a cone";
    }
    irregular += k != 4;
  }
  EXPECT_EQ(irregular, cones->GetNumberOfPoints());
  EXPECT_EQ(Field(quads, "IrregularVertices"), irregular);
  EXPECT_EQ(Field(quads, "ClosedManifold"), 1.0);
  EXPECT_EQ(Field(quads, "GaussBonnetResidual"), 0.0);
  EXPECT_EQ(Field(quads, "FoldedQuads"), 0.0);
}

} // namespace

TEST(QuadFromConeMetric, PlacedConesAtAnyScale)
{
  for (const double scale : { 1e-3, 1.0, 1e4 })
  {
    cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.8, 96, 48, 0.1);
    for (auto& p : torus.Points)
    {
      p *= scale;
    }
    vtkNew<vtkQuadFromConeMetric> filter;
    filter->SetInputData(cm::ToPolyData(torus));
    filter->SetTargetQuadCount(2000);
    filter->Update();
    ASSERT_NE(filter->GetResult(), nullptr) << scale;
    vtkPolyData* quads = filter->GetOutput(0);
    EXPECT_NEAR(quads->GetNumberOfCells(), 2000, 200);
    EXPECT_EQ(Field(quads, "ConesPlaced"), 1.0);
    EXPECT_GE(Field(quads, "Cones"), 2.0);
    ExpectIrregularExactlyAtTheCones(filter);
    // In the input's units: the quads span the torus, whose outer radius is 4.8 × scale.
    double bounds[6];
    quads->GetBounds(bounds);
    EXPECT_NEAR(bounds[1], 4.8 * scale, 0.05 * scale);
    EXPECT_LE(Field(quads, "HausdorffRelative"), 0.01);
  }
}

TEST(QuadFromConeMetric, GeneratedGenusThreeChainGetsItsFourValenceEightCones)
{
  // Without shared data: the generated chain of three loops (ConeMetricFilter test of the same surface). Its four
  // Gauss–Bonnet cones placed one at a time gave a grid map that folds a quarter of the faces at every resolution
  // (20, 30, 45); with the zeros of a holomorphic form as the cones the first grid map passes.
  vtkNew<vtkQuadFromConeMetric> filter;
  filter->SetInputData(cmtest::GenusSurface(3, 20));
  filter->SetTargetQuadCount(4000);
  filter->Update();
  ASSERT_NE(filter->GetResult(), nullptr);
  vtkPolyData* quads = filter->GetOutput(0);
  EXPECT_NEAR(quads->GetNumberOfCells(), 4000, 400);
  ExpectIrregularExactlyAtTheCones(filter);
  vtkDataArray* valence = filter->GetOutput(1)->GetPointData()->GetArray("Valence");
  ASSERT_NE(valence, nullptr);
  int eights = 0;
  for (vtkIdType c = 0; c < valence->GetNumberOfTuples(); ++c)
  {
    eights += valence->GetComponent(c, 0) == 8 ? 1 : 0;
  }
  EXPECT_EQ(eights, 4); // 2g − 2 simple zeros
  EXPECT_EQ(Field(quads, "GridMapAttempts"), 1.0);
  EXPECT_LE(Field(quads, "HausdorffRelative"), 0.01); // issue 13's bound; measured 0.73%
}

TEST(QuadFromConeMetric, ConeValenceArrayIsUsed)
{
  const int nu = 64, nv = 32;
  vtkSmartPointer<vtkPolyData> torus = cm::ToPolyData(cmtest::TorusOfRevolution(3.0, 1.0, nu, nv));
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  vtkNew<vtkIntArray> valence;
  valence->SetName("ConeValence");
  valence->SetNumberOfTuples(torus->GetNumberOfPoints());
  valence->Fill(4);
  valence->SetValue(id(8, 5), 3);
  valence->SetValue(id(-8, -5), 3);
  valence->SetValue(id(24, 12), 5);
  valence->SetValue(id(-24, -12), 5);
  torus->GetPointData()->AddArray(valence);
  vtkNew<vtkQuadFromConeMetric> filter;
  filter->SetInputData(torus);
  filter->SetTargetQuadCount(2000);
  filter->Update();
  ASSERT_NE(filter->GetResult(), nullptr);
  EXPECT_EQ(Field(filter->GetOutput(0), "ConesPlaced"), 0.0);
  EXPECT_EQ(filter->GetOutput(1)->GetNumberOfPoints(), 4);
  ExpectIrregularExactlyAtTheCones(filter);

  // Off: the cones are placed instead.
  filter->UseInputConesOff();
  filter->Update();
  ASSERT_NE(filter->GetResult(), nullptr);
  EXPECT_EQ(Field(filter->GetOutput(0), "ConesPlaced"), 1.0);
}

// Output 2, the T-mesh patch layout, on the cubed sphere with its 8 corners as valence-3 cones: 3 traces per cone
// meeting head-on along the cube's edges, no T-junction, and the 6 faces as equal rectangular patches: the box, with
// 6n² quads. It is the box only because the field is turned onto the cones' offsets (ConeGridMapSteps.h,
// AlignmentAngle): with the field's arbitrary start direction the grid map was a twisted cube (the "volleyball":
// 18 patches, 24 T-junctions, 616 quads at 600, at every count from 384 to 1536).
TEST(QuadFromConeMetric, CubeDivisorLayoutIsTheBox)
{
  std::vector<int> corners;
  vtkSmartPointer<vtkPolyData> sphere = cm::ToPolyData(cmtest::CubedSphere(16, corners));
  vtkNew<vtkIntArray> valence;
  valence->SetName("ConeValence");
  valence->SetNumberOfTuples(sphere->GetNumberOfPoints());
  valence->Fill(4);
  for (int c : corners)
  {
    valence->SetValue(c, 3);
  }
  sphere->GetPointData()->AddArray(valence);
  vtkNew<vtkQuadFromConeMetric> filter;
  filter->SetInputData(sphere);
  for (const int n : { 8, 10, 16 })
  {
    filter->SetTargetQuadCount(6 * n * n);
    filter->Update();
    ASSERT_NE(filter->GetResult(), nullptr);
    vtkPolyData* quads = filter->GetOutput(0);
    EXPECT_EQ(quads->GetNumberOfCells(), 6 * n * n);
    EXPECT_EQ(Field(quads, "Patches"), 6.0);
    EXPECT_EQ(Field(quads, "RectangularPatches"), 6.0);
    EXPECT_EQ(Field(quads, "TJunctions"), 0.0);
    vtkPolyData* layout = filter->GetOutput(2);
    EXPECT_EQ(layout->GetNumberOfCells(), 24);
    EXPECT_EQ(layout->GetNumberOfPoints(), quads->GetNumberOfPoints());
    vtkDataArray* patch = quads->GetCellData()->GetArray("PatchId");
    ASSERT_NE(patch, nullptr);
    std::map<int, int> sizes;
    for (vtkIdType c = 0; c < quads->GetNumberOfCells(); ++c)
    {
      ++sizes[static_cast<int>(patch->GetComponent(c, 0))];
    }
    for (const auto& [p, count] : sizes)
    {
      EXPECT_EQ(count, n * n) << "patch " << p;
    }
  }
}

TEST(QuadFromConeMetric, BadConesAndOpenSurfacesAreRefused)
{
  vtkSmartPointer<vtkPolyData> torus = cm::ToPolyData(cmtest::TorusOfRevolution(3.0, 1.0, 32, 16));
  vtkNew<vtkIntArray> valence;
  valence->SetName("ConeValence");
  valence->SetNumberOfTuples(torus->GetNumberOfPoints());
  valence->Fill(4);
  valence->SetValue(7, 3); // Σ (4 − k) = 1 ≠ 4χ = 0
  torus->GetPointData()->AddArray(valence);
  vtkNew<vtkQuadFromConeMetric> filter;
  filter->SetInputData(torus);
  // Observed rather than silenced globally (GlobalWarningDisplayOff would silence every later test's filters).
  cmtest::ErrorCatcher errors(filter);
  filter->Update();
  EXPECT_EQ(filter->GetResult(), nullptr);
  EXPECT_TRUE(filter->GetInvalidInput());
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfCells(), 0);
  EXPECT_NE(errors.Messages.find("Gauss-Bonnet"), std::string::npos) << errors.Messages;

  vtkNew<vtkIntArray> shortArray; // one value too few
  shortArray->SetName("ConeValence");
  shortArray->SetNumberOfTuples(torus->GetNumberOfPoints() - 1);
  shortArray->Fill(4);
  torus->GetPointData()->RemoveArray("ConeValence");
  torus->GetPointData()->AddArray(shortArray);
  filter->Modified();
  filter->Update();
  EXPECT_EQ(filter->GetResult(), nullptr);
  EXPECT_TRUE(filter->GetInvalidInput());

  // A disk: no closed surface.
  cm::SurfaceMesh square;
  square.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  square.Faces.Add({ 0, 1, 2 });
  square.Faces.Add({ 0, 2, 3 });
  filter->SetInputData(cm::ToPolyData(square));
  filter->Update();
  EXPECT_EQ(filter->GetResult(), nullptr);
  EXPECT_TRUE(filter->GetInvalidInput());
}

namespace
{

struct SharedCase
{
  const char* File;
  int Genus;
};

class SharedAdaptive : public ::testing::TestWithParam<SharedCase>
{
};

// vtkQuadFromConeMetric at its defaults and 4000 quads on a shared model (GetResult() null when it failed).
vtkSmartPointer<vtkQuadFromConeMetric> AdaptiveQuadsAtFourThousand(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  EXPECT_NE(surface, nullptr) << error;
  auto filter = vtkSmartPointer<vtkQuadFromConeMetric>::New();
  filter->SetInputData(surface);
  filter->SetTargetQuadCount(4000);
  filter->Update();
  return filter;
}

} // namespace

TEST_P(SharedAdaptive, IssueCountsAtFourThousandQuads)
{
  // Issue 13's counts on the shared models the adaptive quads pass on: irregular vertices ≤ 12 + (2g − 2) (all
  // of them cones), quad count within ±10%, min scaled Jacobian ≥ 0.3 (fertility and thingi1146164 through the
  // quality sweeps: 0.14 and 0.21 before), no folds. The Hausdorff distance is reported
  // (Documentation/ConeMetric.md §6): 0.4–7.5% here, the issue's 1% is not met on all of them yet. Cup's
  // two valence-8 cones pass only when kept apart in the flat metric (ConePlacementOptions::SeparationInFlatMetric).
  CM_REQUIRE_SHARED_FILE(path, GetParam().File);
  const vtkSmartPointer<vtkQuadFromConeMetric> filter = AdaptiveQuadsAtFourThousand(path);
  ASSERT_NE(filter->GetResult(), nullptr);
  vtkPolyData* quads = filter->GetOutput(0);
  ExpectIrregularExactlyAtTheCones(filter);
  EXPECT_LE(Field(quads, "IrregularVertices"), 12 + std::max(0, 2 * GetParam().Genus - 2));
  EXPECT_NEAR(quads->GetNumberOfCells(), 4000, 400);
  EXPECT_GE(Field(quads, "MinScaledJacobian"), 0.3);
  EXPECT_EQ(Field(quads, "RectangularPatches"), Field(quads, "Patches")); // the T-mesh layout
  std::cout << GetParam().File << ": Hausdorff " << 100.0 * Field(quads, "HausdorffRelative") << "% of the diagonal, "
            << Field(quads, "Cones") << " cones, " << Field(quads, "ConeSeparation") << " sqrt(area) apart\n";
}

// The kitten's cones 3 target quad edges apart (ConeQuadsOptions::SeparationInTargetEdges) follow its ears and
// tail: issue 13's 1% Hausdorff distance at 4000 quads is met (1.62% with the cones 0.08 sqrt(area) apart). The
// tiny Bob (250 vertices) folds with its cones that close and passes with them 0.08 apart: the fallback.
TEST(SharedAdaptive, KittenWithinOnePercentAndBobFallsBackToTheWiderSeparation)
{
  for (const auto& [file, separation, hausdorff] :
    { std::tuple{ "g1_kitten.obj", 3.0 / std::sqrt(4000.0), 0.01 }, std::tuple{ "g1_bob_small.obj", 0.08, 0.01 } })
  {
    CM_REQUIRE_SHARED_FILE(path, file);
    const vtkSmartPointer<vtkQuadFromConeMetric> filter = AdaptiveQuadsAtFourThousand(path);
    ASSERT_NE(filter->GetResult(), nullptr) << file;
    vtkPolyData* quads = filter->GetOutput(0);
    EXPECT_NEAR(Field(quads, "ConeSeparation"), separation, 1e-12) << file;
    EXPECT_LE(Field(quads, "HausdorffRelative"), hausdorff) << file;
    EXPECT_LE(Field(quads, "IrregularVertices"), 12) << file;
    EXPECT_GE(Field(quads, "MinScaledJacobian"), 0.3) << file;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, SharedAdaptive,
  ::testing::Values(SharedCase{ "g1_kitten.obj", 1 }, SharedCase{ "g2_eight_gu.obj", 2 },
    SharedCase{ "g3_3holes_2k.obj", 3 }, SharedCase{ "g0_spot.obj", 0 }, SharedCase{ "g2_cup.off", 2 },
    SharedCase{ "g1_bob_small.obj", 1 }, SharedCase{ "g4_fertility.off", 4 },
    SharedCase{ "g4_thingi1146164.off", 4 }),
  [](const ::testing::TestParamInfo<SharedCase>& info) {
    std::string name = info.param.File;
    return name.substr(0, name.find('.'));
  });

// ParaView's progress bar and abort button: progress rises to 1; AbortExecute set at the second progress event
// (after the placement) stops the filter before its grid maps, with no quads and the error "aborted".
TEST(QuadFromConeMetric, ReportsProgressAndHonoursAbortExecute)
{
  vtkSmartPointer<vtkPolyData> torus = cm::ToPolyData(cmtest::TorusOfRevolution(3.0, 1.0, 48, 24, 0.1));
  for (const bool abort : { false, true })
  {
    SCOPED_TRACE(abort);
    vtkNew<vtkQuadFromConeMetric> filter;
    cmtest::ErrorCatcher errors(filter);
    cmtest::ProgressWatch watch(filter, abort ? 2 : 0);
    filter->SetInputData(torus);
    filter->SetTargetQuadCount(500);
    filter->Update();
    ASSERT_GE(watch.Progress.size(), 2u);
    EXPECT_TRUE(std::is_sorted(watch.Progress.begin(), watch.Progress.end()));
    if (abort)
    {
      EXPECT_EQ(filter->GetResult(), nullptr);
      EXPECT_EQ(filter->GetOutput(0)->GetNumberOfCells(), 0);
      EXPECT_NE(errors.Messages.find("vtkQuadFromConeMetric: aborted"), std::string::npos) << errors.Messages;
    }
    else
    {
      ASSERT_NE(filter->GetResult(), nullptr) << errors.Messages;
      EXPECT_EQ(watch.Progress.back(), 1.0);
    }
  }
}
