// vtkQuadMeshAnalysis and the Abel–Jacobi residual on the closed quad meshes vtkQuadFromFoliation produces: from
// generated asymmetric surfaces of genus 2 and 3 (no files needed) and from ../shared/data (skipped when absent).
#include "QuadMeshAnalysis.h"
#include "QuadTestMeshes.h"
#include "SharedData.h"
#include "vtkGenusSurfaceSource.h"
#include "vtkQuadFromFoliation.h"
#include "vtkQuadMeshAnalysis.h"

#include "cmMeshConversion.h"
#include "cmMeshIO.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <map>

namespace
{

vtkSmartPointer<vtkPolyData> FoliationQuads(vtkPolyData* surface, int quads)
{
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

vtkSmartPointer<vtkPolyData> FoliationQuads(const std::string& path, int quads)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  EXPECT_TRUE(surface) << error;
  if (!surface)
  {
    return nullptr;
  }
  return FoliationQuads(surface, quads);
}

// vtkGenusSurfaceSource is symmetric (reflections in the chain's plane and across it, and x ↦ g − x); a smooth
// orientation-preserving diffeomorphism of R³ with a triangular Jacobian (x' from x, y' from x, y, z' from x, y, z,
// positive diagonal) bends the loops by different amounts and breaks all of them.
vtkSmartPointer<vtkPolyData> AsymmetricGenusSurface(int genus, double amount)
{
  vtkNew<vtkGenusSurfaceSource> source;
  source->SetGenus(genus);
  source->SetResolution(40);
  source->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(source->GetOutput());
  vtkPoints* points = surface->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const double x = p[0], y = p[1], z = p[2], a = amount;
    points->SetPoint(i, x + a * 0.12 * x * x, y * (1 + a * 0.35 * x) + a * 0.08 * x * x,
      z * (1 + a * 0.25 * y + a * 0.15 * x) + a * 0.1 * y * y);
  }
  return surface;
}

// The pipeline's quads on the asymmetric surface of the given genus (computed once per genus).
const cm::SurfaceMesh& GeneratedPipelineQuads(int genus)
{
  static std::map<int, cm::SurfaceMesh> cache;
  auto it = cache.find(genus);
  if (it == cache.end())
  {
    cm::SurfaceMesh mesh;
    vtkSmartPointer<vtkPolyData> quads = FoliationQuads(AsymmetricGenusSurface(genus, genus == 2 ? 1.0 : 0.6), 3000);
    std::string error;
    EXPECT_TRUE(quads && cm::FromPolyData(quads, mesh, error)) << error;
    it = cache.emplace(genus, mesh).first;
  }
  return it->second;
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

// The residual with the zeros of φ located must be below 1e-3 and shrink under 2×2 refinement. These two shared
// meshes are symmetric (the eight: the hyperelliptic involution, as every genus-2 mesh of the pipeline; the
// 3-holes model: its own symmetries), so the residual is at rounding level (1e-14..1e-12) and "shrinking" is only
// checked down to rounding. The generated asymmetric genus-3 test below measures the actual accuracy.
void ExpectConvergence(const AbelJacobiCase& c)
{
  const cm::AbelJacobiResult &coarse = c.Coarse.AbelJacobi, &fine = c.Fine.AbelJacobi;
  EXPECT_LT(coarse.Residual, 1e-3);
  EXPECT_LT(fine.Residual, 1e-3);
  EXPECT_TRUE(fine.Residual < coarse.Residual || fine.Residual < 1e-10)
    << "coarse " << coarse.Residual << ", refined " << fine.Residual;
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

// The accuracy test: a generated genus-3 surface without symmetry, its quad mesh from the pipeline (four cones
// of valence 8, quads glued by translations, no automorphism σ with σ*dz ∈ {dz, −dz, ±i dz}), so nothing cancels:
// the residual is the discretization error of the forms, the period matrix and the located zeros.
TEST(QuadMeshAnalysisFilter, AbelJacobiResidualOnAnAsymmetricGeneratedGenusThreeSurface)
{
  const cm::SurfaceMesh& mesh = GeneratedPipelineQuads(3);
  ASSERT_GE(mesh.NumberOfFaces(), 2000);
  const cm::QuadMeshAnalysisResult coarse = Analyze(mesh);
  Report("genus 3, coarse", coarse);
  ASSERT_TRUE(coarse.Closed) << "vtkQuadFromFoliation did not give a closed mesh";
  EXPECT_EQ(coarse.Genus, 3);
  EXPECT_EQ(coarse.GaussBonnetResidual, 0);
  EXPECT_EQ(coarse.ValenceHistogram.at(8), 4);
  ASSERT_TRUE(coarse.AbelJacobi.Computed) << coarse.AbelJacobi.Reason;
  EXPECT_TRUE(coarse.AbelJacobi.TranslationSurface);
  for (std::complex<double> factor : { std::complex<double>(1, 0), std::complex<double>(-1, 0),
         std::complex<double>(0, 1), std::complex<double>(0, -1) })
  {
    EXPECT_EQ(cmtest::CountAutomorphisms(mesh, factor), 0) << factor;
  }
  EXPECT_LT(coarse.AbelJacobi.Residual, 1e-3);
  EXPECT_GT(coarse.AbelJacobi.Residual, 1e-8); // genuine, not a symmetric cancellation
  for (const cm::ZeroLocation& z : coarse.AbelJacobi.Zeros)
  {
    EXPECT_TRUE(z.Refined) << "zero at vertex " << z.Vertex;
  }

  // 2×2 refinement: the same surface M_Q, the same homology basis and the same φ.
  const cm::SurfaceMesh refinedMesh = cm::RefineQuads(mesh);
  cm::QuadAnalysisOptions same;
  same.Form = coarse.AbelJacobi.FormIndex;
  same.CanonicalCycles = cm::RefineWalks(mesh, coarse.AbelJacobi.Cycles);
  const cm::QuadMeshAnalysisResult fine = Analyze(refinedMesh, same);
  Report("genus 3, refined 2x2 (same basis and form)", fine);
  ASSERT_TRUE(fine.AbelJacobi.Computed) << fine.AbelJacobi.Reason;
  EXPECT_EQ(fine.AbelJacobi.FormName, coarse.AbelJacobi.FormName);
  EXPECT_LT(fine.AbelJacobi.Residual, 0.5 * coarse.AbelJacobi.Residual);
  EXPECT_LT((fine.AbelJacobi.Omega - coarse.AbelJacobi.Omega).cwiseAbs().maxCoeff(), 1e-3);
  // The automatic choice on the refined mesh (its own basis and candidate) is accurate too.
  const cm::QuadMeshAnalysisResult automatic = Analyze(refinedMesh);
  EXPECT_LT(automatic.AbelJacobi.Residual, 1e-3);

  // The previous method (the quad graph with unit weights, first order next to the cones) is far less accurate.
  cm::QuadAnalysisOptions plain;
  plain.Subdivision = 1;
  plain.GradeCones = false;
  const cm::QuadMeshAnalysisResult old = Analyze(mesh, plain);
  Report("genus 3, plain quad graph", old);
  EXPECT_GT(old.AbelJacobi.CandidateResiduals[coarse.AbelJacobi.FormIndex], 3.0 * coarse.AbelJacobi.Residual);

  // The same through the VTK filter.
  vtkNew<vtkQuadMeshAnalysis> filter;
  filter->SetInputData(cm::ToPolyData(mesh));
  filter->Update();
  EXPECT_NEAR(filter->GetAbelJacobiResidual(), coarse.AbelJacobi.Residual, 1e-12);
  vtkFieldData* fd = filter->GetOutput()->GetFieldData();
  ASSERT_NE(fd->GetArray("AbelJacobiTranslationSurface"), nullptr);
  EXPECT_EQ(fd->GetArray("AbelJacobiTranslationSurface")->GetTuple1(0), 1);
  EXPECT_EQ(fd->GetArray("AbelJacobiSolverVertices")->GetTuple1(0), coarse.AbelJacobi.SolverVertices);
}

// Negative controls on the same pipeline mesh: a divisor that is not the mesh's. One unit of multiplicity moved
// from a cone c to a neighbour w adds μ(w) − μ(c), never a lattice vector (w − c principal would be a degree-1
// meromorphic function, impossible in genus ≥ 1); the whole cone moved by one edge adds 4(μ(w) − μ(c)).
TEST(QuadMeshAnalysisFilter, AbelJacobiResidualOfAMovedSingularityIsLarge)
{
  const cm::SurfaceMesh& mesh = GeneratedPipelineQuads(3);
  const cm::QuadMeshAnalysisResult r = Analyze(mesh);
  ASSERT_TRUE(r.AbelJacobi.Computed) << r.AbelJacobi.Reason;
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  std::vector<std::pair<int, int>> divisor;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (r.Valence[v] != 4)
    {
      divisor.push_back({ v, r.Valence[v] - 4 });
    }
  }
  ASSERT_FALSE(divisor.empty());
  const int cone = divisor[0].first;
  const auto& ends = topology.EdgeVertices(topology.VertexEdge(cone, 0));
  const int neighbour = ends[0] == cone ? ends[1] : ends[0];
  cm::QuadAnalysisOptions options;
  options.Form = r.AbelJacobi.FormIndex;
  options.Divisor = divisor;
  options.Divisor[0].second -= 1;
  options.Divisor.push_back({ neighbour, 1 });
  const cm::QuadMeshAnalysisResult oneUnit = Analyze(mesh, options);
  std::cout << "one unit moved by one edge: residual " << oneUnit.AbelJacobi.Residual << "\n";
  EXPECT_GT(oneUnit.AbelJacobi.Residual, 0.05);
  options.Divisor = divisor;
  options.Divisor[0].first = neighbour;
  const cm::QuadMeshAnalysisResult wholeCone = Analyze(mesh, options);
  std::cout << "cone moved by one edge: residual " << wholeCone.AbelJacobi.Residual << "\n";
  EXPECT_GT(wholeCone.AbelJacobi.Residual, 0.05);
}

// Genus 2: every pipeline mesh is a translation surface whose hyperelliptic involution (z ↦ −z + c, σ*dz = −dz)
// is an automorphism of the quad mesh, however asymmetric the input surface: the residual vanishes to rounding
// for any computation that respects it. This is why genus-2 meshes cannot measure the accuracy.
TEST(QuadMeshAnalysisFilter, AbelJacobiResidualOnAnAsymmetricGeneratedGenusTwoSurfaceVanishesBySymmetry)
{
  const cm::SurfaceMesh& mesh = GeneratedPipelineQuads(2);
  ASSERT_GE(mesh.NumberOfFaces(), 2000);
  const cm::QuadMeshAnalysisResult r = Analyze(mesh);
  Report("genus 2", r);
  ASSERT_TRUE(r.AbelJacobi.Computed) << r.AbelJacobi.Reason;
  EXPECT_TRUE(r.AbelJacobi.TranslationSurface);
  EXPECT_EQ(cmtest::CountAutomorphisms(mesh, -1.0), 1);
  EXPECT_LT(r.AbelJacobi.Residual, 1e-10);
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
