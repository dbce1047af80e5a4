// vtkStrebelDifferential → vtkQuadFromFoliation: the quad filter builds its grid map from the Strebel output's
// edge cochains FoliationH / FoliationStarH and Zeros instead of recomputing holomorphic forms.
#include "QuadInvariants.h"
#include "QuadMeshing.h"
#include "StrebelDifferential.h"
#include "TestSurfaces.h"
#include "VTKTestUtilities.h"
#include "cmMeshConversion.h"
#include "vtkQuadFromFoliation.h"
#include "vtkStrebelDifferential.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace
{

using cmtest::ErrorCatcher;
using cmtest::Field;

std::string FieldString(vtkPolyData* data, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  EXPECT_NE(array, nullptr) << name;
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string();
}

// Strebel differential of `surface` for the class (MERIDIANS, LONGITUDES), without the picture.
vtkSmartPointer<vtkStrebelDifferential> Strebel(vtkPolyData* surface, int cohomologyClass)
{
  auto strebel = vtkSmartPointer<vtkStrebelDifferential>::New();
  strebel->SetInputData(surface);
  strebel->SetCohomologyClass(cohomologyClass);
  strebel->SetLeavesPerUnit(0);
  strebel->Update();
  EXPECT_NE(strebel->GetResult(), nullptr);
  return strebel;
}

vtkSmartPointer<vtkQuadFromFoliation> Quads(vtkPolyData* input, int targetQuads)
{
  auto quads = vtkSmartPointer<vtkQuadFromFoliation>::New();
  quads->SetInputData(input);
  quads->SetTargetQuadCount(targetQuads);
  quads->Update();
  EXPECT_NE(quads->GetResult(), nullptr);
  return quads;
}

vtkSmartPointer<vtkPolyData> Torus(int nu, int nv)
{
  return cm::ToPolyData(cmtest::TorusOfRevolution(3.0, 1.0, nu, nv));
}

// Angles around the z axis spanned by the quad edges of one colour (0 red, along the leaves; 1 blue, across):
// the smallest and the largest over those edges.
void EdgeAngles(vtkQuadFromFoliation* filter, int wanted, double& smallest, double& largest)
{
  vtkPolyData* edges = filter->GetOutput(1);
  vtkDataArray* color = edges->GetCellData()->GetArray("Color");
  ASSERT_NE(color, nullptr);
  smallest = 1e300;
  largest = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < edges->GetNumberOfCells(); ++c)
  {
    if (static_cast<int>(color->GetComponent(c, 0)) != wanted)
    {
      continue;
    }
    edges->GetCellPoints(c, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 2);
    double a[3], b[3];
    edges->GetPoint(ids->GetId(0), a);
    edges->GetPoint(ids->GetId(1), b);
    const double d = std::abs(std::remainder(std::atan2(a[1], a[0]) - std::atan2(b[1], b[0]), 2.0 * M_PI));
    smallest = std::min(smallest, d);
    largest = std::max(largest, d);
  }
}

} // namespace

// Torus of revolution, class Meridians: the leaf loops (red quad edges) are the tube's small circles, so both
// ends of every red edge sit at the same angle around the z axis; the blue edges cross them.
TEST(StrebelToQuads, TorusMeridiansLeavesAreSmallCircles)
{
  vtkSmartPointer<vtkPolyData> surface = Torus(120, 60);
  auto strebel = Strebel(surface, vtkStrebelDifferential::MERIDIANS);
  ASSERT_NE(strebel->GetResult(), nullptr);
  EXPECT_EQ(strebel->GetResult()->CycleBasis, "solid");
  auto filter = Quads(strebel->GetOutput(0), 400);
  ASSERT_NE(filter->GetResult(), nullptr);
  cmtest::CheckQuadInvariants(filter, 1);
  vtkPolyData* quads = filter->GetOutput(0);
  EXPECT_EQ(FieldString(quads, "FoliationSource"), "strebel");
  EXPECT_EQ(FieldString(quads, "CycleBasis"), "solid");
  EXPECT_EQ(Field(quads, "ClassPeriods", 0), 0.0); // meridians: 0 on a_1, 1 on b_1
  vtkDataArray* classPeriods = quads->GetFieldData()->GetArray("ClassPeriods");
  ASSERT_EQ(classPeriods->GetNumberOfTuples(), 2);
  EXPECT_EQ(classPeriods->GetComponent(1, 0), 1.0);
  double redMin = 0.0, redMax = 0.0, blueMin = 0.0, blueMax = 0.0;
  EdgeAngles(filter, 0, redMin, redMax);
  EdgeAngles(filter, 1, blueMin, blueMax);
  const double rows = filter->GetResult()->Map.ScaleV; // rows of quads around the z axis (∮ dV = N_V)
  std::cout << "torus meridians: " << quads->GetNumberOfCells() << " quads, " << rows
            << " rows; red edges span at most " << redMax << " rad around the axis, blue edges " << blueMin
            << " to " << blueMax << " (one row: " << 2.0 * M_PI / rows << ")\n";
  EXPECT_LT(redMax, 0.02 * 2.0 * M_PI / rows);
  EXPECT_GT(blueMin, 0.5 * 2.0 * M_PI / rows);
}

// Longitudes on the same torus: now the red edges run around the z axis (the big circles) and the blue ones
// keep their angle.
TEST(StrebelToQuads, TorusLongitudesLeavesAreBigCircles)
{
  vtkSmartPointer<vtkPolyData> surface = Torus(120, 60);
  auto strebel = Strebel(surface, vtkStrebelDifferential::LONGITUDES);
  ASSERT_NE(strebel->GetResult(), nullptr);
  auto filter = Quads(strebel->GetOutput(0), 400);
  ASSERT_NE(filter->GetResult(), nullptr);
  cmtest::CheckQuadInvariants(filter, 1);
  EXPECT_EQ(FieldString(filter->GetOutput(0), "FoliationSource"), "strebel");
  double redMin = 0.0, redMax = 0.0, blueMin = 0.0, blueMax = 0.0;
  EdgeAngles(filter, 0, redMin, redMax);
  EdgeAngles(filter, 1, blueMin, blueMax);
  std::cout << "torus longitudes: blue edges span at most " << blueMax << " rad around the axis, red edges "
            << redMin << " to " << redMax << "\n";
  EXPECT_LT(blueMax, 0.02 * redMin);
}

// Generated genus-2 surface: the Strebel-fed quad mesh has its singular vertices exactly at the Strebel zeros
// (same vertices, same orders, at the input vertex), Σ(k − 4) = 8(g − 1) = 8, and every invariant.
TEST(StrebelToQuads, Genus2SingularitiesAtTheStrebelZeros)
{
  vtkSmartPointer<vtkPolyData> surface = cmtest::GenusSurface(2, 40);
  auto strebel = Strebel(surface, vtkStrebelDifferential::MERIDIANS);
  const cm::StrebelResult* foliation = strebel->GetResult();
  ASSERT_NE(foliation, nullptr);
  auto filter = Quads(strebel->GetOutput(0), 2000);
  const cm::QuadMeshingResult* result = filter->GetResult();
  ASSERT_NE(result, nullptr);
  cmtest::CheckQuadInvariants(filter, 2);
  EXPECT_EQ(FieldString(filter->GetOutput(0), "FoliationSource"), "strebel");
  ASSERT_EQ(result->Zeros.size(), foliation->Zeros.size());
  std::map<int, int> strebelZeros;
  int order = 0;
  for (const cm::Zero& z : foliation->Zeros)
  {
    strebelZeros[z.Vertex] = z.Order;
    order += z.Order;
  }
  EXPECT_EQ(order, 2);
  vtkPolyData* quads = filter->GetOutput(0);
  std::set<int> found;
  for (vtkIdType p = 0; p < quads->GetNumberOfPoints(); ++p)
  {
    const int zero = result->Quads.PointZero[p];
    if (zero < 0)
    {
      continue;
    }
    const int vertex = result->Zeros[zero].Vertex;
    ASSERT_EQ(strebelZeros.count(vertex), 1u) << vertex;
    EXPECT_EQ(result->Zeros[zero].Order, strebelZeros[vertex]);
    double x[3], y[3];
    quads->GetPoint(p, x);
    surface->GetPoint(vertex, y);
    EXPECT_LT(std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]), 1e-12);
    found.insert(vertex);
  }
  EXPECT_EQ(found.size(), strebelZeros.size());
  // The quads' CylinderId comes from the Strebel Cylinder array.
  vtkDataArray* cylinder = quads->GetCellData()->GetArray("CylinderId");
  ASSERT_NE(cylinder, nullptr);
  double range[2];
  cylinder->GetRange(range);
  EXPECT_GE(range[0], 0.0);
  EXPECT_LT(range[1], static_cast<double>(foliation->Cylinders.size()));
  EXPECT_GT(range[1], range[0]); // two cylinders, both with quads
}

// The Strebel-fed path computes no holomorphic forms (FoliationSource "strebel", no forms in the result, h taken
// bit for bit from the input); UseInputFoliation off, or an input without the arrays, computes them.
TEST(StrebelToQuads, StrebelPathComputesNoForms)
{
  vtkSmartPointer<vtkPolyData> surface = cmtest::GenusSurface(2, 30);
  auto strebel = Strebel(surface, vtkStrebelDifferential::MERIDIANS);
  ASSERT_NE(strebel->GetResult(), nullptr);
  vtkPolyData* foliation = strebel->GetOutput(0);
  vtkDataArray* h = foliation->GetFieldData()->GetArray("FoliationH");
  vtkDataArray* star = foliation->GetFieldData()->GetArray("FoliationStarH");
  ASSERT_NE(h, nullptr);
  ASSERT_NE(star, nullptr);
  cm::SurfaceMesh mesh;
  std::string error;
  ASSERT_TRUE(cm::FromPolyData(surface, mesh, error)) << error;
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  ASSERT_EQ(h->GetNumberOfTuples(), topology.NumberOfEdges());
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    ASSERT_EQ(h->GetComponent(e, 0), strebel->GetResult()->H[e]);
    ASSERT_EQ(star->GetComponent(e, 0), strebel->GetResult()->StarH[e]);
  }

  auto fed = Quads(foliation, 800);
  ASSERT_NE(fed->GetResult(), nullptr);
  EXPECT_TRUE(fed->GetUsedInputFoliation());
  EXPECT_EQ(FieldString(fed->GetOutput(0), "FoliationSource"), "strebel");
  EXPECT_EQ(fed->GetResult()->Forms.Genus, 0); // no holomorphic forms computed
  EXPECT_EQ(fed->GetResult()->Forms.Harmonic.size(), 0);
  EXPECT_EQ(fed->GetResult()->H, strebel->GetResult()->H);
  EXPECT_EQ(fed->GetResult()->StarH, strebel->GetResult()->StarH);

  auto computed = vtkSmartPointer<vtkQuadFromFoliation>::New();
  computed->SetInputData(foliation);
  computed->SetTargetQuadCount(800);
  computed->UseInputFoliationOff();
  computed->Update();
  ASSERT_NE(computed->GetResult(), nullptr);
  EXPECT_FALSE(computed->GetUsedInputFoliation());
  EXPECT_EQ(FieldString(computed->GetOutput(0), "FoliationSource"), "computed");
  EXPECT_EQ(FieldString(computed->GetOutput(0), "CycleBasis"), "tree-cotree");
  EXPECT_EQ(computed->GetResult()->Forms.Genus, 2);

  auto plain = Quads(surface, 800);
  ASSERT_NE(plain->GetResult(), nullptr);
  EXPECT_EQ(FieldString(plain->GetOutput(0), "FoliationSource"), "computed");
}

// Arrays that do not fit the input (wrong length, or values of another edge order) are not used: a warning, and
// the forms are computed.
TEST(StrebelToQuads, MismatchedFoliationIsRecomputed)
{
  vtkSmartPointer<vtkPolyData> surface = cmtest::GenusSurface(2, 30);
  auto strebel = Strebel(surface, vtkStrebelDifferential::MERIDIANS);
  ASSERT_NE(strebel->GetResult(), nullptr);
  for (int variant = 0; variant < 2; ++variant)
  {
    vtkNew<vtkPolyData> input;
    input->DeepCopy(strebel->GetOutput(0));
    auto* h = vtkDoubleArray::SafeDownCast(input->GetFieldData()->GetArray("FoliationH"));
    ASSERT_NE(h, nullptr);
    if (variant == 0)
    {
      h->SetNumberOfTuples(h->GetNumberOfTuples() - 1);
    }
    else
    {
      std::reverse(h->GetPointer(0), h->GetPointer(0) + h->GetNumberOfTuples()); // another edge order
    }
    vtkNew<vtkQuadFromFoliation> filter;
    ErrorCatcher messages(filter);
    filter->SetInputData(input);
    filter->SetTargetQuadCount(800);
    filter->Update();
    ASSERT_NE(filter->GetResult(), nullptr) << messages.Messages;
    EXPECT_FALSE(filter->GetUsedInputFoliation());
    EXPECT_EQ(FieldString(filter->GetOutput(0), "FoliationSource"), "computed");
    EXPECT_NE(messages.Messages.find(variant == 0 ? "edges" : "not closed"), std::string::npos) << messages.Messages;
    EXPECT_NE(messages.Messages.find("computing the foliation instead"), std::string::npos);
  }
}

// The same class both ways gives the same quad mesh: Strebel with the tree-cotree periods (0, 0, 1, 1) fed to the
// quad filter, and the quad filter computing its default class itself.
TEST(StrebelToQuads, SameMeshAsComputingTheForms)
{
  for (const int genus : { 1, 2 })
  {
    vtkSmartPointer<vtkPolyData> surface = genus == 1 ? Torus(60, 30) : cmtest::GenusSurface(2, 30);
    vtkNew<vtkStrebelDifferential> strebel;
    strebel->SetInputData(surface);
    strebel->SetCohomologyClassToExplicitPeriods();
    strebel->SetNumberOfPeriods(2 * genus);
    for (int i = 0; i < genus; ++i)
    {
      strebel->SetPeriod(genus + i, 1.0);
    }
    strebel->AdaptCyclesToSolidOff();
    strebel->SetLeavesPerUnit(0);
    strebel->Update();
    ASSERT_NE(strebel->GetResult(), nullptr);
    auto fed = Quads(strebel->GetOutput(0), 1000);
    auto computed = Quads(surface, 1000);
    ASSERT_NE(fed->GetResult(), nullptr);
    ASSERT_NE(computed->GetResult(), nullptr);
    EXPECT_EQ(FieldString(fed->GetOutput(0), "FoliationSource"), "strebel");
    EXPECT_EQ(FieldString(computed->GetOutput(0), "FoliationSource"), "computed");
    cmtest::CheckQuadInvariants(fed, genus);
    const cm::QuadMesh& a = fed->GetResult()->Quads;
    const cm::QuadMesh& b = computed->GetResult()->Quads;
    ASSERT_EQ(a.Quads.size(), b.Quads.size()) << "genus " << genus;
    ASSERT_EQ(a.Points.size(), b.Points.size()) << "genus " << genus;
    double worst = 0.0;
    for (size_t p = 0; p < a.Points.size(); ++p)
    {
      worst = std::max(worst, (a.Points[p] - b.Points[p]).norm());
    }
    std::cout << "genus " << genus << ": " << a.Quads.size() << " quads both ways, largest vertex difference "
              << worst << "\n";
    EXPECT_LT(worst, 1e-6);
    if (genus == 1)
    {
      // No Laplacian factored at all: the period correction uses the harmonic basis spanned by h and *h.
      EXPECT_EQ(fed->GetResult()->Map.FactorizationMs, 0.0);
    }
  }
}

// Sweepable on a torus fed by Strebel meridians: 4k edges per leaf loop, a twist of a multiple of k, reported
// in field data.
TEST(StrebelToQuads, SweepableTorus)
{
  vtkSmartPointer<vtkPolyData> surface = Torus(120, 60);
  auto strebel = Strebel(surface, vtkStrebelDifferential::MERIDIANS);
  ASSERT_NE(strebel->GetResult(), nullptr);
  vtkNew<vtkQuadFromFoliation> filter;
  ErrorCatcher messages(filter);
  filter->SetInputData(strebel->GetOutput(0));
  filter->SetTargetQuadCount(600);
  filter->SweepableOn();
  filter->Update();
  ASSERT_NE(filter->GetResult(), nullptr) << messages.Messages;
  cmtest::CheckQuadInvariants(filter, 1);
  vtkPolyData* quads = filter->GetOutput(0);
  const int leafEdges = static_cast<int>(Field(quads, "LeafEdges"));
  const int rows = static_cast<int>(Field(quads, "Rows"));
  const int twist = static_cast<int>(Field(quads, "Twist"));
  std::cout << "sweepable torus: " << quads->GetNumberOfCells() << " quads, " << leafEdges << " edges per leaf, "
            << rows << " rows, twist " << twist << "\n";
  ASSERT_GT(leafEdges, 0);
  EXPECT_EQ(leafEdges % 4, 0);
  EXPECT_EQ(twist % (leafEdges / 4), 0);
  EXPECT_EQ(leafEdges * rows, quads->GetNumberOfCells());
}

// A tube of radius r around the lemniscate of Bernoulli: an immersed torus whose two branches cross at the origin
// (it bounds no solid).
vtkSmartPointer<vtkPolyData> LemniscateTube(double r, int nu, int nv)
{
  cm::SurfaceMesh mesh;
  auto centre = [](double t) {
    const double d = 1.0 + std::sin(t) * std::sin(t);
    return Eigen::Vector3d(std::cos(t) / d, std::sin(t) * std::cos(t) / d, 0.0);
  };
  for (int i = 0; i < nu; ++i)
  {
    const double t = 2.0 * M_PI * i / nu;
    const Eigen::Vector3d tangent = (centre(t + 1e-6) - centre(t - 1e-6)).normalized();
    const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ().cross(tangent);
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2.0 * M_PI * j / nv;
      mesh.Points.push_back(centre(t) + r * (std::cos(v) * normal + std::sin(v) * Eigen::Vector3d::UnitZ()));
    }
  }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      mesh.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      mesh.Faces.Add({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return cm::ToPolyData(mesh);
}

// FallBackToTreeCotree: on an immersed torus the meridians class fails by default and falls back to 0 on a_1,
// 1 on b_1 of the tree-cotree basis when asked, with a warning; the quads are read off that foliation. On a torus
// that bounds a solid the option changes nothing.
TEST(StrebelToQuads, NoSolidFallsBackToTreeCotree)
{
  vtkSmartPointer<vtkPolyData> immersed = LemniscateTube(0.15, 120, 16);
  {
    vtkNew<vtkStrebelDifferential> strict;
    ErrorCatcher messages(strict);
    strict->SetInputData(immersed);
    strict->Update();
    EXPECT_EQ(strict->GetResult(), nullptr);
    EXPECT_TRUE(strict->GetInvalidInput());
    EXPECT_NE(messages.Messages.find("needs the solid"), std::string::npos) << messages.Messages;
  }
  vtkNew<vtkStrebelDifferential> strebel;
  ErrorCatcher messages(strebel);
  strebel->SetInputData(immersed);
  strebel->FallBackToTreeCotreeOn();
  strebel->SetLeavesPerUnit(0);
  strebel->Update();
  const cm::StrebelResult* foliation = strebel->GetResult();
  ASSERT_NE(foliation, nullptr) << messages.Messages;
  EXPECT_TRUE(strebel->GetFellBackToTreeCotree());
  EXPECT_EQ(foliation->CycleBasis, "tree-cotree");
  EXPECT_EQ(foliation->Class, cm::StrebelClass::Explicit);
  EXPECT_EQ(foliation->Periods, Eigen::Vector2i(0, 1));
  EXPECT_FALSE(foliation->SolidError.empty());
  ASSERT_FALSE(foliation->Warnings.empty());
  EXPECT_NE(foliation->Warnings[0].find("fell back"), std::string::npos) << foliation->Warnings[0];
  EXPECT_NE(messages.Messages.find("fell back"), std::string::npos);
  auto filter = Quads(strebel->GetOutput(0), 400);
  ASSERT_NE(filter->GetResult(), nullptr);
  cmtest::CheckQuadInvariants(filter, 1);
  EXPECT_EQ(FieldString(filter->GetOutput(0), "FoliationSource"), "strebel");
  EXPECT_EQ(FieldString(filter->GetOutput(0), "CycleBasis"), "tree-cotree");

  // A torus that bounds a solid: exactly the meridians result.
  vtkSmartPointer<vtkPolyData> torus = Torus(60, 30);
  auto plain = Strebel(torus, vtkStrebelDifferential::MERIDIANS);
  vtkNew<vtkStrebelDifferential> withFallback;
  withFallback->SetInputData(torus);
  withFallback->FallBackToTreeCotreeOn();
  withFallback->SetLeavesPerUnit(0);
  withFallback->Update();
  ASSERT_NE(plain->GetResult(), nullptr);
  ASSERT_NE(withFallback->GetResult(), nullptr);
  EXPECT_FALSE(withFallback->GetFellBackToTreeCotree());
  EXPECT_EQ(withFallback->GetResult()->Class, cm::StrebelClass::Meridians);
  EXPECT_EQ(withFallback->GetResult()->CycleBasis, "solid");
  EXPECT_EQ(withFallback->GetResult()->H, plain->GetResult()->H);
  EXPECT_EQ(withFallback->GetResult()->Warnings.size(), plain->GetResult()->Warnings.size());
}

// The generated genus-2 surface stretched 3× along x, meshed as cmesh quad does (Strebel class, then quads): its
// grid maps fold about 1100 triangles, which the untangling cannot remove. That used to cost 51–90 s (14 grid-scale
// attempts, each untangling up to its own bound); now all attempts share one work budget (GridMapWorkBudget), so
// it fails after the first attempt with the reason, and the same way on every run: the bound counts work, not
// seconds.
TEST(StrebelToQuads, EveryAttemptFoldingFailsWithinTheSharedWorkBound)
{
  vtkSmartPointer<vtkPolyData> surface = cmtest::GenusSurface(2, 30);
  vtkNew<vtkPoints> stretched;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    stretched->InsertNextPoint(3.0 * p[0], p[1], p[2]);
  }
  surface->SetPoints(stretched);
  auto strebel = Strebel(surface, vtkStrebelDifferential::MERIDIANS);
  std::string first;
  for (int run = 0; run < 2; ++run)
  {
    vtkNew<vtkQuadFromFoliation> quads;
    cmtest::ErrorCatcher errors(quads);
    quads->SetInputConnection(strebel->GetOutputPort());
    quads->SetTargetQuadCount(4000);
    quads->Update();
    EXPECT_EQ(quads->GetResult(), nullptr);
    EXPECT_EQ(quads->GetOutput(0)->GetNumberOfCells(), 0);
    EXPECT_NE(errors.Messages.find("then the work bound was reached"), std::string::npos) << errors.Messages;
    EXPECT_NE(errors.Messages.find("the untangling stopped at its work bound"), std::string::npos) << errors.Messages;
    const std::string message = errors.Messages.substr(errors.Messages.find("vtkQuadFromFoliation: no quad"));
    if (run == 0)
    {
      first = message;
    }
    else
    {
      EXPECT_EQ(message, first);
    }
  }
}
