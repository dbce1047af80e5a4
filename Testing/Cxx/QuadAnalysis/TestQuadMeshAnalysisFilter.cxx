// vtkQuadMeshAnalysis and the Abel–Jacobi residual on the closed quad meshes vtkQuadFromFoliation produces.
#include "QuadMeshAnalysis.h"
#include "SharedData.h"
#include "vtkQuadFromFoliation.h"
#include "vtkQuadMeshAnalysis.h"

#include "cmMeshConversion.h"
#include "cmMeshIO.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{

vtkSmartPointer<vtkPolyData> FoliationQuads(const std::string& path, int quads)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  EXPECT_TRUE(surface) << error;
  if (!surface)
  {
    return nullptr;
  }
  vtkNew<vtkQuadFromFoliation> filter;
  filter->SetInputData(surface);
  filter->SetTargetQuadCount(quads);
  filter->SetComputeHausdorff(false);
  filter->Update();
  EXPECT_NE(filter->GetResult(), nullptr);
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(filter->GetOutput(0));
  return output;
}

cm::QuadMeshAnalysisResult Analyze(const cm::SurfaceMesh& mesh, const cm::QuadAnalysisOptions& options = {})
{
  cm::QuadMeshAnalysisResult result;
  std::string error;
  EXPECT_TRUE(cm::AnalyzeQuadMesh(mesh, options, result, error)) << error;
  return result;
}

void Report(const char* label, const cm::QuadMeshAnalysisResult& r)
{
  const cm::AbelJacobiResult& aj = r.AbelJacobi;
  std::cout << label << ": " << r.Faces << " quads, form " << aj.FormName << ", residual " << aj.Residual
            << " (zeros at vertices " << aj.VertexResidual << "), shortest lattice vector "
            << aj.ShortestLatticeVector << ", zeros:";
  for (const cm::ZeroLocation& z : aj.Zeros)
  {
    std::cout << " v" << z.Vertex << (z.Refined ? "+" : "") << "(" << z.Offset.real() << "," << z.Offset.imag()
              << ") d=" << z.GraphDistanceToSingular;
  }
  std::cout << "\n  candidates:";
  for (size_t i = 0; i < aj.CandidateResiduals.size(); ++i)
  {
    std::cout << " " << aj.CandidateNames[i] << "=" << aj.CandidateResiduals[i];
  }
  std::cout << "\n";
}

struct AbelJacobiCase
{
  cm::QuadMeshAnalysisResult Coarse, Fine;
  bool Ok = false;
};

AbelJacobiCase RunAbelJacobi(const std::string& path, int genus)
{
  AbelJacobiCase c;
  vtkSmartPointer<vtkPolyData> quads = FoliationQuads(path, 3000);
  if (!quads)
  {
    return c;
  }
  cm::SurfaceMesh mesh;
  std::string error;
  EXPECT_TRUE(cm::FromPolyData(quads, mesh, error)) << error;
  EXPECT_GE(mesh.NumberOfFaces(), 2000);
  c.Coarse = Analyze(mesh);
  Report("coarse", c.Coarse);
  EXPECT_EQ(c.Coarse.Genus, genus);
  EXPECT_EQ(c.Coarse.GaussBonnetResidual, 0);
  // The foliation's quads have their singularities at the zeros of ω: deg D_Q = 4(2g − 2).
  int degree = 0;
  for (const auto& [valence, count] : c.Coarse.ValenceHistogram)
  {
    degree += (valence - 4) * count;
  }
  EXPECT_EQ(degree, 4 * (2 * genus - 2));
  c.Fine = Analyze(cm::RefineQuads(mesh));
  Report("refined 2x2", c.Fine);
  c.Ok = c.Coarse.AbelJacobi.Computed && c.Fine.AbelJacobi.Computed;
  return c;
}

} // namespace

// The residual with the zeros of φ located in flat charts must be below 1e-3 and shrink under 2×2 refinement.
// On the pipeline's meshes it is already at rounding level (1e-14..1e-13): the foliation quads carry exact
// combinatorial symmetries (in genus 2 the hyperelliptic involution ι, ω → −ω, maps the integer grid of ω's
// natural coordinate onto itself), so the zeros of φ come in symmetric pairs whose μ add up exactly. "Shrinking"
// is then only checked down to rounding (1e-10). The residual with the zeros at their vertices is a genuine
// discretization error (0.1–0.17) and must shrink under refinement.
void ExpectConvergence(const AbelJacobiCase& c)
{
  const cm::AbelJacobiResult &coarse = c.Coarse.AbelJacobi, &fine = c.Fine.AbelJacobi;
  EXPECT_LT(coarse.Residual, 1e-3);
  EXPECT_LT(fine.Residual, 1e-3);
  EXPECT_TRUE(fine.Residual < coarse.Residual || fine.Residual < 1e-10)
    << "coarse " << coarse.Residual << ", refined " << fine.Residual;
  EXPECT_LT(fine.VertexResidual, coarse.VertexResidual);
  for (const cm::ZeroLocation& z : coarse.Zeros)
  {
    EXPECT_TRUE(z.Refined) << "zero at vertex " << z.Vertex;
  }
}

TEST(QuadMeshAnalysisFilter, AbelJacobiResidualOnFoliationQuadsOfGenusTwo)
{
  CM_REQUIRE_SHARED_FILE(path, "g2_eight_gu.obj");
  const AbelJacobiCase c = RunAbelJacobi(path, 2);
  ASSERT_TRUE(c.Ok);
  ExpectConvergence(c);
}

TEST(QuadMeshAnalysisFilter, AbelJacobiResidualOnFoliationQuadsOfGenusThree)
{
  CM_REQUIRE_SHARED_FILE(path, "g3_3holes_2k.obj");
  const AbelJacobiCase c = RunAbelJacobi(path, 3);
  ASSERT_TRUE(c.Ok);
  ExpectConvergence(c);
}

TEST(QuadMeshAnalysisFilter, FilterWritesArrays)
{
  // A 2 × 3 planar grid: corners q = 1, sides q = 2, two interior vertices of valence 4.
  cm::SurfaceMesh mesh;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 2; ++i)
      mesh.Points.emplace_back(i, j, 0.0);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 2; ++i)
      mesh.Faces.Add({ j * 3 + i, j * 3 + i + 1, (j + 1) * 3 + i + 1, (j + 1) * 3 + i });
  vtkNew<vtkQuadMeshAnalysis> filter;
  filter->SetInputData(cm::ToPolyData(mesh));
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 12);
  vtkDataArray* valence = out->GetPointData()->GetArray("Valence");
  vtkDataArray* curvature = out->GetPointData()->GetArray("Curvature");
  vtkDataArray* singular = out->GetPointData()->GetArray("Singular");
  ASSERT_TRUE(valence && curvature && singular);
  EXPECT_EQ(valence->GetTuple1(0), 2);
  EXPECT_EQ(valence->GetTuple1(4), 4);
  EXPECT_NEAR(curvature->GetTuple1(0), M_PI / 2, 1e-15);
  EXPECT_NEAR(curvature->GetTuple1(1), 0.0, 1e-15);
  EXPECT_EQ(singular->GetRange()[0], 0);
  EXPECT_EQ(singular->GetRange()[1], 0);
  vtkFieldData* fd = out->GetFieldData();
  EXPECT_EQ(fd->GetArray("GaussBonnetResidual")->GetTuple1(0), 0);
  EXPECT_EQ(fd->GetArray("Colorable")->GetTuple1(0), 1);
  EXPECT_EQ(fd->GetArray("Bipartite")->GetTuple1(0), 1);
  vtkDataArray* histogram = fd->GetArray("ValenceHistogram");
  ASSERT_TRUE(histogram);
  ASSERT_EQ(histogram->GetNumberOfTuples(), 3); // valences 2, 3, 4
  EXPECT_EQ(histogram->GetComponent(0, 0), 2);
  EXPECT_EQ(histogram->GetComponent(0, 1), 4);
  vtkDataArray* formula = fd->GetArray("BoundaryFormula");
  ASSERT_TRUE(formula);
  ASSERT_EQ(formula->GetNumberOfTuples(), 1);
  EXPECT_EQ(formula->GetComponent(0, 3), 0); // predicted
  EXPECT_EQ(formula->GetComponent(0, 4), 0); // found
  EXPECT_EQ(formula->GetComponent(0, 6), 1); // holds
  EXPECT_EQ(fd->GetArray("AbelJacobiResidual"), nullptr);
  auto* status = vtkStringArray::SafeDownCast(fd->GetAbstractArray("AbelJacobiStatus"));
  ASSERT_TRUE(status);
  EXPECT_EQ(status->GetValue(0), "the mesh has boundary");
  EXPECT_EQ(filter->GetAbelJacobiResidual(), -1.0);
}

TEST(QuadMeshAnalysisFilter, RejectsTrianglesWithAClearMessage)
{
  cm::SurfaceMesh triangles;
  triangles.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  triangles.Faces.Add({ 0, 1, 2 });
  vtkNew<vtkQuadMeshAnalysis> filter;
  filter->SetInputData(cm::ToPolyData(triangles));
  filter->GlobalWarningDisplayOff();
  vtkObject::GlobalWarningDisplayOff();
  filter->Update();
  vtkObject::GlobalWarningDisplayOn();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetInputWasInvalid(), 1);
  EXPECT_EQ(filter->GetResult(), nullptr);
}
