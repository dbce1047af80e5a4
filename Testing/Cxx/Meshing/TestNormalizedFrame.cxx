// The filters compute in the input's normalized frame (NormalizedFrame.h): a torus scaled by 1e-150 (whose areas,
// ~1e-300, underflow when squared) or by 1e150 (whose squared areas overflow) gives the same period, the same
// quads and the same hex mesh as at unit size, with points, gradients and volumes in the input's own units.
#include "NormalizedFrame.h"
#include "QuadInvariants.h"
#include "TestSurfaces.h"
#include "VTKTestUtilities.h"
#include "cmMeshConversion.h"
#include "vtkHexSweep.h"
#include "vtkHolomorphicOneForm.h"
#include "vtkQuadFromFoliation.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace
{

using cmtest::Field;

constexpr double Scales[] = { 1e-150, 1e-6, 1e6, 1e150 };

cm::SurfaceMesh Scaled(cm::SurfaceMesh mesh, double scale)
{
  for (Eigen::Vector3d& p : mesh.Points)
  {
    p *= scale;
  }
  return mesh;
}

// Largest |a_i / scale - b_i| over the points, relative to b's size.
double PointDifference(vtkPoints* a, vtkPoints* b, double scale)
{
  double worst = 0.0;
  for (vtkIdType i = 0; i < b->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    a->GetPoint(i, x);
    b->GetPoint(i, y);
    worst = std::max(worst, (Eigen::Vector3d(x) / scale - Eigen::Vector3d(y)).norm());
  }
  return worst;
}

} // namespace

TEST(NormalizedFrame, CentroidAtOriginUnitDiagonal)
{
  std::vector<Eigen::Vector3d> points = { { 1e-200, 0, 0 }, { 3e-200, 0, 0 }, { 2e-200, 4e-200, 0 } };
  cm::NormalizedFrame frame;
  std::string error;
  ASSERT_EQ(cm::FrameOf(points, frame, error), cm::FrameStatus::Ok) << error;
  cm::ToNormalized(frame, points);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), low = points[0], high = points[0];
  for (const Eigen::Vector3d& p : points)
  {
    centroid += p / 3.0;
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  EXPECT_LT(centroid.norm(), 1e-15);
  EXPECT_NEAR((high - low).norm(), 1.0, 1e-15);
  // Boxes too large for a double, and degenerate ones.
  EXPECT_EQ(cm::FrameOf({ { -1.5e308, 0, 0 }, { 1.5e308, 1, 0 } }, frame, error), cm::FrameStatus::TooLarge);
  EXPECT_EQ(error, "the coordinates are too large to normalize (the bounding-box diagonal overflows a double)");
  EXPECT_EQ(cm::FrameOf({ { 1, 2, 3 }, { 1, 2, 3 } }, frame, error), cm::FrameStatus::Coincident);
  EXPECT_EQ(cm::FrameOf({ { NAN, 0, 0 } }, frame, error), cm::FrameStatus::NoFinitePoint);
}

TEST(NormalizedFrame, FormsQuadsAndHexesAtAnyScale)
{
  const cm::SurfaceMesh unit = cmtest::TorusOfRevolution(2.0, 0.7, 48, 20, 0.1);
  auto run = [](const cm::SurfaceMesh& surface, vtkSmartPointer<vtkPolyData>& forms,
               vtkSmartPointer<vtkPolyData>& quads, vtkSmartPointer<vtkUnstructuredGrid>& hexes) {
    vtkNew<vtkHolomorphicOneForm> form;
    cmtest::ErrorCatcher formErrors(form);
    form->SetInputData(cm::ToPolyData(surface));
    form->Update();
    ASSERT_EQ(form->GetGenus(), 1) << formErrors.Messages;
    forms = form->GetOutput();
    vtkNew<vtkQuadFromFoliation> quad;
    cmtest::ErrorCatcher quadErrors(quad);
    quad->SetInputData(cm::ToPolyData(surface));
    quad->SetTargetQuadCount(600);
    quad->SetSweepable(true);
    quad->SetComputeHausdorff(true);
    quad->Update();
    quads = quad->GetOutput();
    ASSERT_GT(quads->GetNumberOfCells(), 0) << quadErrors.Messages;
    vtkNew<vtkHexSweep> sweep;
    cmtest::ErrorCatcher sweepErrors(sweep);
    sweep->SetInputData(quads);
    sweep->Update();
    hexes = sweep->GetOutput();
    ASSERT_GT(hexes->GetNumberOfCells(), 0) << sweepErrors.Messages;
  };
  vtkSmartPointer<vtkPolyData> unitForms, unitQuads;
  vtkSmartPointer<vtkUnstructuredGrid> unitHexes;
  run(unit, unitForms, unitQuads, unitHexes);
  if (HasFatalFailure())
  {
    return;
  }
  const std::complex<double> tau(Field(unitForms, "Tau", 0), Field(unitForms, "Tau", 1));
  const double volume = Field(unitHexes, "Volume");
  for (const double scale : Scales)
  {
    SCOPED_TRACE(scale);
    vtkSmartPointer<vtkPolyData> forms, quads;
    vtkSmartPointer<vtkUnstructuredGrid> hexes;
    run(Scaled(unit, scale), forms, quads, hexes);
    if (HasFatalFailure())
    {
      return;
    }
    EXPECT_LT(std::abs(std::complex<double>(Field(forms, "Tau", 0), Field(forms, "Tau", 1)) - tau), 1e-9);
    // The form's vectors are gradients: 1 / scale of the unit-scale ones.
    vtkDataArray* re = forms->GetCellData()->GetArray("HolomorphicFormReal");
    vtkDataArray* unitRe = unitForms->GetCellData()->GetArray("HolomorphicFormReal");
    ASSERT_TRUE(re && unitRe);
    double worstGradient = 0.0;
    for (vtkIdType f = 0; f < re->GetNumberOfTuples(); ++f)
    {
      worstGradient = std::max(worstGradient,
        (Eigen::Vector3d(re->GetTuple3(f)) * scale - Eigen::Vector3d(unitRe->GetTuple3(f))).norm());
    }
    EXPECT_LT(worstGradient, 1e-9);
    ASSERT_EQ(quads->GetNumberOfPoints(), unitQuads->GetNumberOfPoints());
    ASSERT_EQ(quads->GetNumberOfCells(), unitQuads->GetNumberOfCells());
    EXPECT_LT(PointDifference(quads->GetPoints(), unitQuads->GetPoints(), scale), 1e-9);
    // Quality and relative distances are measured in the frame too: the same at every scale.
    for (const char* name : { "MinScaledJacobian", "MeanScaledJacobian", "HausdorffRelative" })
    {
      EXPECT_NEAR(Field(quads, name), Field(unitQuads, name), 1e-9) << name;
    }
    EXPECT_EQ(Field(quads, "FoldedQuads"), 0.0);
    EXPECT_NEAR(Field(hexes, "MinScaledJacobian"), Field(unitHexes, "MinScaledJacobian"), 1e-9);
    EXPECT_EQ(Field(hexes, "InvertedHexes"), 0.0);
    ASSERT_EQ(hexes->GetNumberOfPoints(), unitHexes->GetNumberOfPoints());
    EXPECT_LT(PointDifference(hexes->GetPoints(), unitHexes->GetPoints(), scale), 1e-9);
    if (std::abs(std::log10(scale)) < 100) // a volume of 1e-450 or 1e450 is no double
    {
      EXPECT_NEAR(Field(hexes, "Volume") / (scale * scale * scale), volume, 1e-9 * volume);
    }
    // The hex mesh's boundary points are the input quads' points, exactly.
    for (vtkIdType v = 0; v < quads->GetNumberOfPoints(); ++v)
    {
      double a[3], b[3];
      quads->GetPoint(v, a);
      hexes->GetPoint(v, b);
      ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << v;
    }
  }
}
