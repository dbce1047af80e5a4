// vtkStrebelDifferential in a pipeline: generated genus-2 and genus-3 surfaces and the shared genus-2 "eight"
// (closed leaves, 2g − 2 zeros, cylinder decomposition), its output arrays, and the errors of bad inputs.
#include "LinkingNumbers.h"
#include "SharedData.h"
#include "VTKTestUtilities.h"
#include "StrebelDifferential.h"
#include "cmMeshConversion.h"
#include "vtkGenusSurfaceSource.h"
#include "vtkStrebelDifferential.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace
{

using cmtest::ErrorCatcher;
using cmtest::GenusSurface;
using cmtest::ReadObj;

// Edges of the polygons of `surface` as vertex pairs (lower id first).
std::set<std::pair<vtkIdType, vtkIdType>> SurfaceEdges(vtkPolyData* surface)
{
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % ids->GetNumberOfIds());
      edges.insert({ std::min(a, b), std::max(a, b) });
    }
  }
  return edges;
}

// Runs the filter on a closed surface of genus g ≥ 2 and checks what every result must satisfy; returns the
// filter for further checks.
vtkSmartPointer<vtkStrebelDifferential> CheckSurface(vtkPolyData* surface, int expectedGenus, const char* label)
{
  auto filter = vtkSmartPointer<vtkStrebelDifferential>::New();
  ErrorCatcher errors(filter);
  filter->SetInputData(surface);
  filter->Update();
  const cm::StrebelResult* r = filter->GetResult();
  EXPECT_TRUE(r) << label << ": " << errors.Messages;
  if (!r)
  {
    return filter;
  }
  const int g = r->Genus;
  EXPECT_EQ(g, expectedGenus) << label;
  EXPECT_TRUE(r->BoundsSolid) << label << ": " << r->SolidError;
  EXPECT_EQ(r->Class, cm::StrebelClass::Meridians) << label;
  std::cout << label << ": V=" << surface->GetNumberOfPoints() << " genus " << g << ", class";
  for (int i = 0; i < r->Periods.size(); ++i)
  {
    std::cout << " " << r->Periods[i];
  }
  std::cout << ", " << r->Zeros.size() << " zeros, critical values";
  for (double t : r->CriticalValues)
  {
    std::cout << " " << t;
  }
  std::cout << " (" << r->MergedLevels << " merged, spread " << r->LargestLevelSpread << "), " << r->Cylinders.size()
            << " cylinders:";
  for (const cm::StrebelCylinder& c : r->Cylinders)
  {
    std::cout << " [h " << c.Height << " C " << c.Circumference << " *h " << c.StarPeriod << " A " << c.Area
              << " bands " << c.BandComponents << "]";
  }
  std::cout << " total area " << r->TotalArea << "; " << r->Leaves.size() << " leaves, " << r->Trajectories.size()
            << " trajectories; ms forms " << r->FormsMs << " solid " << r->SolidMs << " class " << r->ClassMs
            << " cylinders " << r->CylindersMs << " picture " << r->PictureMs << "\n";

  // Every leaf closed: the leaf coordinate written to the output is continuous mod 1 across every edge.
  vtkPolyData* out = filter->GetOutput(0);
  vtkDataArray* s = out->GetPointData()->GetArray("LeafCoordinate");
  EXPECT_TRUE(s) << label;
  if (!s)
  {
    return filter;
  }
  double worst = 0.0;
  const auto topologyEdges = SurfaceEdges(out);
  for (int v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    const double value = s->GetComponent(v, 0);
    EXPECT_GE(value, 0.0);
    EXPECT_LT(value, 1.0);
  }
  EXPECT_EQ(static_cast<size_t>(r->H.size()), topologyEdges.size()) << label;
  EXPECT_LT(r->ContinuityError, 1e-9) << label;
  {
    // Recompute the continuity from the output array and the per-face Im ω vectors: along every triangle edge,
    // s(w) − s(v) − OmegaImag · (p_w − p_v) is an integer.
    vtkDataArray* imag = out->GetCellData()->GetArray("OmegaImag");
    EXPECT_TRUE(imag) << label;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; imag && c < out->GetNumberOfCells(); ++c)
    {
      out->GetCellPoints(c, ids);
      double vector[3];
      imag->GetTuple(c, vector);
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 3);
        double pa[3], pb[3];
        out->GetPoint(a, pa);
        out->GetPoint(b, pb);
        const double along = vector[0] * (pb[0] - pa[0]) + vector[1] * (pb[1] - pa[1]) + vector[2] * (pb[2] - pa[2]);
        const double jump = s->GetComponent(b, 0) - s->GetComponent(a, 0) - along;
        worst = std::max(worst, std::abs(jump - std::round(jump)));
      }
    }
  }
  std::cout << "  worst continuity defect from the output arrays " << worst << "\n";
  EXPECT_LT(worst, 1e-9) << label;

  // Zeros of ω: orders sum to 2g − 2 (Φ: 4g − 4).
  int total = 0;
  for (const cm::Zero& z : r->Zeros)
  {
    total += z.Order;
    EXPECT_GT(z.Order, 0) << label;
  }
  EXPECT_EQ(total, 2 * g - 2) << label;
  vtkIntArray* zeroCount = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("ZeroCount"));
  EXPECT_TRUE(zeroCount && zeroCount->GetValue(0) == static_cast<int>(r->Zeros.size())) << label;

  // Cylinders: 1 ≤ n ≤ 3g − 3, positive heights, areas summing to the total |Φ| area.
  const int n = static_cast<int>(r->Cylinders.size());
  EXPECT_GE(n, 1) << label;
  EXPECT_LE(n, 3 * g - 3) << label;
  double areas = 0.0;
  for (const cm::StrebelCylinder& c : r->Cylinders)
  {
    EXPECT_GT(c.Height, 0.0) << label;
    areas += c.Area;
  }
  EXPECT_NEAR(areas, r->TotalArea, 1e-9 * r->TotalArea) << label;
  // The cylinders account for every period: c(x) = Σ_C height_C × (crossings of x through C's core leaf), on
  // each canonical cycle x — heights, cylinders and their core curves are consistent with the class.
  for (int i = 0; i < 2 * g; ++i)
  {
    double sum = 0.0;
    std::cout << "  cycle " << i << ": c = " << r->Periods[i] << ", core crossings";
    for (const cm::StrebelCylinder& c : r->Cylinders)
    {
      sum += c.Height * c.CoreCrossings[i];
      std::cout << " " << c.CoreCrossings[i];
    }
    std::cout << "\n";
    EXPECT_NEAR(sum, r->Periods[i], 1e-9) << label << " cycle " << i;
  }
  EXPECT_EQ(filter->GetNumberOfCylinders(), n);
  vtkDataArray* heights = out->GetFieldData()->GetArray("CylinderHeights");
  EXPECT_TRUE(heights && heights->GetNumberOfTuples() == n) << label;

  // Critical graph: from zero to zero, 2(k + 1) prongs at a zero of order k.
  vtkPolyData* critical = filter->GetOutput(1);
  EXPECT_EQ(critical->GetNumberOfLines(), static_cast<vtkIdType>(r->CriticalGraph.size())) << label;
  std::map<int, int> prongs;
  vtkDataArray* start = critical->GetCellData()->GetArray("StartZero");
  vtkDataArray* end = critical->GetCellData()->GetArray("EndZero");
  for (vtkIdType c = 0; start && end && c < critical->GetNumberOfLines(); ++c)
  {
    ++prongs[static_cast<int>(start->GetComponent(c, 0))];
    ++prongs[static_cast<int>(end->GetComponent(c, 0))];
  }
  for (const cm::Zero& z : r->Zeros)
  {
    EXPECT_EQ(prongs[z.Vertex], 2 * (z.Order + 1)) << label << " zero at " << z.Vertex;
  }
  EXPECT_EQ(prongs.count(-1), 0u) << label;

  // The picture has closed horizontal leaves and vertical trajectories.
  vtkPolyData* picture = filter->GetOutput(2);
  vtkDataArray* kind = picture->GetCellData()->GetArray("Kind");
  EXPECT_TRUE(kind) << label;
  int horizontal = 0, vertical = 0;
  for (vtkIdType c = 0; kind && c < picture->GetNumberOfCells(); ++c)
  {
    (kind->GetComponent(c, 0) == 1 ? horizontal : vertical)++;
  }
  EXPECT_GT(horizontal, 0) << label;
  EXPECT_GT(vertical, 0) << label;
  for (const cm::FoliationPolyline& leaf : r->Leaves)
  {
    EXPECT_TRUE(leaf.Closed) << label;
  }
  // Output 3: 2g cycles, the a's bounding inside the solid, and the class on them.
  vtkPolyData* cycles = filter->GetOutput(3);
  EXPECT_EQ(cycles->GetNumberOfLines(), 2 * g) << label;
  return filter;
}

// Linking numbers of every horizontal leaf (a closed polyline on the surface) with the canonical cycles pushed off
// the surface to the other side: a leaf bounds inside the solid iff it does not link any loop pushed outside
// (Alexander duality), and bounds outside iff it does not link any loop pushed inside. Returns the largest
// |linking number| found; also checks that every Gauss integral is an integer.
int WorstLeafLinking(vtkPolyData* surface, const cm::StrebelResult& r, bool inside)
{
  cm::SurfaceMesh mesh;
  std::string error;
  EXPECT_TRUE(cm::FromPolyData(surface, mesh, error)) << error;
  double volume = 0.0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = cm::Triangle(mesh, f);
    volume += mesh.Points[t[0]].dot(mesh.Points[t[1]].cross(mesh.Points[t[2]])) / 6.0;
  }
  // Side +1 is in front of the faces: outside for an outward oriented surface.
  const int outsideSide = volume > 0.0 ? 1 : -1;
  const cm::SurfacePushOff pushOff(mesh);
  std::vector<cm::Polygon> pushed;
  for (const auto* cycles : { &r.ACycles, &r.BCycles })
  {
    for (const std::vector<int>& walk : *cycles)
    {
      pushed.push_back(pushOff.Push(walk, inside ? outsideSide : -outsideSide));
    }
  }
  int worst = 0;
  for (const cm::FoliationPolyline& leaf : r.Leaves)
  {
    for (const cm::Polygon& loop : pushed)
    {
      const double lk = cm::GaussLinkingIntegral(leaf.Points, loop);
      EXPECT_NEAR(lk, std::round(lk), 1e-6);
      worst = std::max(worst, static_cast<int>(std::abs(std::lround(lk))));
    }
  }
  return worst;
}

} // namespace

TEST(StrebelFilter, MeridianLeavesBoundInsideTheSolid)
{
  // The point of the meridian class: every leaf is a curve that bounds inside the solid (links none of the
  // canonical cycles pushed outside), while it does link some cycle pushed inside (it is not also a longitude).
  vtkSmartPointer<vtkPolyData> surface = GenusSurface(2, 40);
  vtkNew<vtkStrebelDifferential> meridians;
  meridians->SetInputData(surface);
  meridians->Update();
  ASSERT_TRUE(meridians->GetResult());
  ASSERT_FALSE(meridians->GetResult()->Leaves.empty());
  EXPECT_EQ(WorstLeafLinking(surface, *meridians->GetResult(), true), 0);
  EXPECT_GE(WorstLeafLinking(surface, *meridians->GetResult(), false), 1);
  // Longitudes: the other way around.
  vtkNew<vtkStrebelDifferential> longitudes;
  longitudes->SetInputData(surface);
  longitudes->SetCohomologyClassToLongitudes();
  longitudes->Update();
  ASSERT_TRUE(longitudes->GetResult());
  EXPECT_EQ(WorstLeafLinking(surface, *longitudes->GetResult(), false), 0);
  EXPECT_GE(WorstLeafLinking(surface, *longitudes->GetResult(), true), 1);
}

TEST(StrebelFilter, GeneratedGenusTwoAndThree)
{
  // Genus 2, meridian class: the leaves are the meridians of the two handles; the two simple zeros of ω lie on one
  // critical leaf (their values agree to 5e-5, far inside their 1-ring resolution of about 2e-3), which separates
  // two cylinders of height 1, one around each handle, of equal circumference (the surface is symmetric).
  vtkSmartPointer<vtkStrebelDifferential> two = CheckSurface(GenusSurface(2, 40), 2, "generated genus 2");
  ASSERT_TRUE(two->GetResult());
  const cm::StrebelResult& r = *two->GetResult();
  EXPECT_EQ(r.Zeros.size(), 2u);
  EXPECT_EQ(r.CriticalValues.size(), 1u);
  ASSERT_EQ(r.Cylinders.size(), 2u);
  EXPECT_NEAR(r.Cylinders[0].Height, 1.0, 1e-12);
  EXPECT_NEAR(r.Cylinders[1].Height, 1.0, 1e-12);
  EXPECT_NEAR(r.Cylinders[0].Circumference, r.Cylinders[1].Circumference, 1e-3 * r.Cylinders[0].Circumference);
  CheckSurface(GenusSurface(3, 40), 3, "generated genus 3");
}

TEST(StrebelFilter, ExactPiecewiseLinearCylindersShowTheSliver)
{
  // Without merging critical levels, the discretization splits the saddle connection between the two zeros into
  // two critical leaves 5e-5 apart: a third, sliver cylinder — still at most 3g − 3 = 3, and the heights of
  // the three add up so that each handle is crossed by height 1 (the periods of h on b1, b2).
  vtkNew<vtkStrebelDifferential> filter;
  filter->SetInputData(GenusSurface(2, 40));
  filter->SetCriticalLevelTolerance(0.0);
  filter->Update();
  ASSERT_TRUE(filter->GetResult());
  const cm::StrebelResult& r = *filter->GetResult();
  EXPECT_EQ(r.CriticalValues.size(), 2u);
  ASSERT_EQ(r.Cylinders.size(), 3u);
  std::vector<double> heights;
  for (const cm::StrebelCylinder& c : r.Cylinders)
  {
    heights.push_back(c.Height);
  }
  std::sort(heights.begin(), heights.end());
  std::cout << "exact PL cylinders: heights " << heights[0] << " " << heights[1] << " " << heights[2] << "\n";
  EXPECT_GT(heights[0], 0.0);
  EXPECT_LT(heights[0], 1e-3);
  EXPECT_NEAR(heights[0] + heights[1], 1.0, 1e-12);
  EXPECT_NEAR(heights[0] + heights[2], 1.0, 1e-12);
}

TEST(StrebelFilter, EightFromSharedData)
{
  CM_REQUIRE_SHARED_FILE(path, "g2_eight_gu.obj");
  vtkSmartPointer<vtkStrebelDifferential> eight = CheckSurface(ReadObj(path), 2, "g2_eight_gu");
  ASSERT_TRUE(eight->GetResult());
  // Like the generated genus 2: one thick critical level, two cylinders of height 1.
  ASSERT_EQ(eight->GetResult()->Cylinders.size(), 2u);
  EXPECT_NEAR(eight->GetResult()->Cylinders[0].Height, 1.0, 1e-12);
  EXPECT_NEAR(eight->GetResult()->Cylinders[1].Height, 1.0, 1e-12);
}

TEST(StrebelFilter, ThreeHolesFromSharedData)
{
  CM_REQUIRE_SHARED_FILE(path, "g3_3holes_2k.obj");
  vtkSmartPointer<vtkStrebelDifferential> filter = CheckSurface(ReadObj(path), 3, "g3_3holes_2k");
  ASSERT_TRUE(filter->GetResult());
  EXPECT_EQ(filter->GetResult()->Zeros.size(), 4u); // four simple zeros of ω
}

// Σ_C height_C × |∮_core *h| = ∫ h ∧ *h exactly for the piecewise-linear decomposition (coarea formula on each
// cylinder, *h closed, per-face constant vectors), and ∫ h ∧ *h = ⟨h, h⟩ = the |Φ| area exactly for the Galerkin
// star (Λᵀ = W⁻¹G): an integrated Cauchy–Riemann identity for the whole decomposition. Returns the relative
// defect.
double IntegratedCauchyRiemannDefect(vtkPolyData* surface, const char* label)
{
  vtkNew<vtkStrebelDifferential> filter;
  filter->SetInputData(surface);
  filter->SetHodgeStar(vtkStrebelDifferential::GALERKIN);
  filter->SetCriticalLevelTolerance(0.0);
  filter->SetLeavesPerUnit(0);
  filter->Update();
  const cm::StrebelResult* r = filter->GetResult();
  EXPECT_TRUE(r) << label;
  if (!r)
  {
    return 1.0;
  }
  double sum = 0.0, worstLocal = 0.0;
  for (const cm::StrebelCylinder& c : r->Cylinders)
  {
    sum += c.Height * c.StarPeriod;
    worstLocal = std::max(worstLocal, std::abs(c.StarPeriod - c.Circumference) / c.Circumference);
  }
  const double defect = std::abs(sum - r->TotalArea) / r->TotalArea;
  std::cout << label << ": Σ height × star period " << sum << ", area " << r->TotalArea << ", relative defect "
            << defect << "; worst per-cylinder |star period − circumference| / circumference " << worstLocal
            << "\n";
  return defect;
}

TEST(StrebelFilter, IntegratedCauchyRiemannIdentity)
{
  EXPECT_LT(IntegratedCauchyRiemannDefect(GenusSurface(2, 40), "generated genus 2"), 1e-9);
  EXPECT_LT(IntegratedCauchyRiemannDefect(GenusSurface(3, 30), "generated genus 3"), 1e-9);
  const std::string path = cmtest::SharedDataFile("g3_3holes_2k.obj");
  if (!path.empty())
  {
    EXPECT_LT(IntegratedCauchyRiemannDefect(ReadObj(path), "g3_3holes_2k"), 1e-9);
  }
}

TEST(StrebelFilter, StarPeriodsMatchCircumferencesToSecondOrder)
{
  // Per cylinder, |∮_core *h| and area / height agree to the discretization of the Hodge star: O(h²).
  std::vector<double> worst;
  for (int resolution : { 30, 60 })
  {
    vtkNew<vtkStrebelDifferential> filter;
    filter->SetInputData(GenusSurface(2, resolution));
    filter->SetLeavesPerUnit(0);
    filter->Update();
    ASSERT_TRUE(filter->GetResult());
    double w = 0.0;
    for (const cm::StrebelCylinder& c : filter->GetResult()->Cylinders)
    {
      w = std::max(w, std::abs(c.StarPeriod - c.Circumference) / c.Circumference);
    }
    std::cout << "resolution " << resolution << ": worst |star period − circumference| / circumference " << w
              << "\n";
    worst.push_back(w);
  }
  EXPECT_LT(worst[0], 5e-3);
  EXPECT_GT(worst[0] / worst[1], 3.0);
}

TEST(StrebelFilter, GenusZeroIsAClearError)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(16);
  vtkNew<vtkStrebelDifferential> filter;
  ErrorCatcher errors(filter);
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->Update();
  EXPECT_NE(errors.Messages.find("genus 0"), std::string::npos) << errors.Messages;
  EXPECT_TRUE(filter->GetInvalidInput());
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_FALSE(filter->GetResult());
}

TEST(StrebelFilter, BadClassesAreClearErrors)
{
  vtkSmartPointer<vtkPolyData> surface = GenusSurface(2, 30);
  struct Case
  {
    std::vector<double> Periods;
    const char* Expected;
  };
  const Case cases[] = {
    { { 1, 0, 1 }, "needs 4 periods" },
    { { 1, 0, 0.5, 0 }, "must be integral" },
    { { 0, 0, 0, 0 }, "class is zero" },
    { {}, "needs 4 periods" },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkStrebelDifferential> filter;
    ErrorCatcher errors(filter);
    filter->SetInputData(surface);
    filter->SetCohomologyClassToExplicitPeriods();
    filter->SetNumberOfPeriods(static_cast<int>(c.Periods.size()));
    for (size_t i = 0; i < c.Periods.size(); ++i)
    {
      filter->SetPeriod(static_cast<int>(i), c.Periods[i]);
    }
    filter->Update();
    EXPECT_NE(errors.Messages.find(c.Expected), std::string::npos) << errors.Messages;
    EXPECT_TRUE(filter->GetInvalidInput());
    EXPECT_FALSE(filter->GetResult());
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(filter->GetOutput(1)->GetNumberOfPoints(), 0);
  }
}

TEST(StrebelFilter, ExplicitPeriodsOnGenusTwo)
{
  // c = (1, 0, 0, 0): h has period 1 on a1 only; still all leaves closed and 2g − 2 zeros.
  vtkSmartPointer<vtkPolyData> surface = GenusSurface(2, 40);
  vtkNew<vtkStrebelDifferential> filter;
  filter->SetInputData(surface);
  filter->SetCohomologyClassToExplicitPeriods();
  const double periods[4] = { 1, 0, 0, 0 };
  for (int i = 0; i < 4; ++i)
  {
    filter->SetPeriod(i, periods[i]);
  }
  filter->Update();
  const cm::StrebelResult* r = filter->GetResult();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->Periods, Eigen::Vector4i(1, 0, 0, 0));
  EXPECT_LT(r->ContinuityError, 1e-9);
  EXPECT_LT(r->PeriodError, 1e-9);
  int total = 0;
  for (const cm::Zero& z : r->Zeros)
  {
    total += z.Order;
  }
  EXPECT_EQ(total, 2);
  vtkIntArray* period = vtkIntArray::SafeDownCast(filter->GetOutput(3)->GetCellData()->GetArray("Period"));
  ASSERT_TRUE(period);
  EXPECT_EQ(period->GetValue(0), 1);
  EXPECT_EQ(period->GetValue(1), 0);
}
