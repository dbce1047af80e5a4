// vtkHolomorphicOneForm in a pipeline: period matrices of genus 2 and 3 surfaces (generated and real), Riemann's
// bilinear relations, conformal invariance under a sphere inversion, and its errors.
#include "HolomorphicForms.h"
#include "SharedData.h"
#include "VTKTestUtilities.h"
#include "vtkGenusSurfaceSource.h"
#include "vtkHolomorphicOneForm.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace
{

using cmtest::ErrorCatcher;
using cmtest::GenusSurface;
using cmtest::ReadObj;

struct Checked
{
  int Genus;
  double SymmetryError;
};

// Runs the filter and checks the invariants every genus ≥ 2 result must satisfy.
Checked CheckForms(vtkPolyData* surface, double symmetryTolerance, const char* label,
  int hodgeStar = vtkHolomorphicOneForm::SYMMETRIZED)
{
  vtkNew<vtkHolomorphicOneForm> filter;
  filter->SetHodgeStar(hodgeStar);
  filter->SetInputData(surface);
  filter->Update();
  const cm::HolomorphicForms* forms = filter->GetResult();
  EXPECT_TRUE(forms) << label;
  if (!forms)
  {
    return { -1, 1.0 };
  }
  const int g = forms->Genus;
  std::cout << label << ": V=" << surface->GetNumberOfPoints() << " genus " << g << " symmetry "
            << forms->SymmetryError << " Im min eig " << forms->ImagMinEigenvalue << " closed "
            << forms->ClosednessError << " coclosed " << forms->CoclosednessError << "\n";
  EXPECT_LE(forms->SymmetryError, symmetryTolerance) << label;
  EXPECT_GT(forms->ImagMinEigenvalue, 0.0) << label;
  EXPECT_LT((forms->PeriodsA - Eigen::MatrixXcd::Identity(g, g)).cwiseAbs().maxCoeff(), 1e-9) << label;
  EXPECT_LT(forms->ClosednessError, 1e-9) << label;
  EXPECT_LT(forms->CoclosednessError, 1e-9) << label;
  for (int k = 0; k < g; ++k)
  {
    int total = 0;
    for (const cm::Zero& z : forms->Zeros[k])
    {
      total += z.Order;
    }
    EXPECT_EQ(total, 2 * g - 2) << label << " form " << k;
  }
  // The output arrays.
  vtkPolyData* out = filter->GetOutput(0);
  EXPECT_EQ(vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("Genus"))->GetValue(0), g);
  vtkDataArray* omega = out->GetFieldData()->GetArray("RiemannMatrix");
  EXPECT_EQ(omega->GetNumberOfTuples(), g * g);
  EXPECT_EQ(omega->GetNumberOfComponents(), 2);
  EXPECT_TRUE(out->GetCellData()->GetArray("HolomorphicFormReal"));
  EXPECT_TRUE(out->GetPointData()->GetArray("ZeroOrder"));
  EXPECT_EQ(filter->GetOutput(1)->GetNumberOfLines(), 2 * g);
  return { g, forms->SymmetryError };
}

} // namespace

TEST(HolomorphicOneForm, GeneratedGenusTwoAndThree)
{
  const Checked two = CheckForms(GenusSurface(2, 60), 1e-5, "generated genus 2");
  EXPECT_EQ(two.Genus, 2);
  const Checked three = CheckForms(GenusSurface(3, 60), 1e-5, "generated genus 3");
  EXPECT_EQ(three.Genus, 3);
}

TEST(HolomorphicOneForm, EightFromSharedData)
{
  CM_REQUIRE_SHARED_FILE(path, "g2_eight_gu.obj");
  EXPECT_EQ(CheckForms(ReadObj(path), 5e-5, "g2_eight_gu").Genus, 2);
  // The plain cotan (Galerkin) star meets the bound here too (about 1.3e-5).
  EXPECT_EQ(CheckForms(ReadObj(path), 5e-5, "g2_eight_gu Galerkin", vtkHolomorphicOneForm::GALERKIN).Genus, 2);
}

TEST(HolomorphicOneForm, ThreeHolesFromSharedData)
{
  CM_REQUIRE_SHARED_FILE(path, "g3_3holes_2k.obj");
  EXPECT_EQ(CheckForms(ReadObj(path), 5e-4, "g3_3holes_2k").Genus, 3);
}

TEST(HolomorphicOneForm, SphereInversionKeepsTheRiemannMatrix)
{
  vtkSmartPointer<vtkPolyData> surface = GenusSurface(2, 60);
  vtkNew<vtkHolomorphicOneForm> original;
  original->SetInputData(surface);
  original->Update();
  ASSERT_TRUE(original->GetResult());

  // x -> c + (x - c)/|x - c|^2 with c outside; faces untouched, so the normals now point inward.
  vtkNew<vtkPolyData> inverted;
  inverted->DeepCopy(surface);
  const double c[3] = { 1.0, 0.3, 2.0 };
  for (vtkIdType i = 0; i < inverted->GetNumberOfPoints(); ++i)
  {
    double p[3];
    inverted->GetPoint(i, p);
    const double d[3] = { p[0] - c[0], p[1] - c[1], p[2] - c[2] };
    const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    inverted->GetPoints()->SetPoint(i, c[0] + d[0] / r2, c[1] + d[1] / r2, c[2] + d[2] / r2);
  }
  vtkNew<vtkHolomorphicOneForm> same;
  same->SetInputData(inverted);
  same->SetCyclesConnection(original->GetOutputPort(1));
  same->Update();
  ASSERT_TRUE(same->GetResult());
  const Eigen::MatrixXcd& a = original->GetResult()->PeriodsB;
  const Eigen::MatrixXcd& b = same->GetResult()->PeriodsB;
  const double change = (a - b).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
  std::cout << "Omega before\n" << a << "\nafter inversion\n" << b << "\nrelative change " << change << "\n";
  EXPECT_LE(change, 1e-3);
  EXPECT_GT(same->GetResult()->ImagMinEigenvalue, 0.0);
  // The input was not reoriented or otherwise modified.
  EXPECT_EQ(same->GetOutput()->GetPolys()->GetNumberOfCells(), inverted->GetNumberOfPolys());
}

TEST(HolomorphicOneForm, GenusZeroIsAClearError)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(16);
  vtkNew<vtkHolomorphicOneForm> filter;
  ErrorCatcher errors(filter);
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->Update();
  EXPECT_NE(errors.Messages.find("genus 0"), std::string::npos) << errors.Messages;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_FALSE(filter->GetResult());
}

TEST(HolomorphicOneForm, BadSharedInputsGiveTheirErrors)
{
  const std::pair<const char*, const char*> cases[] = {
    { "bad_beetle_nonmanifold_edges.obj", "non-manifold edge" },
    { "bad_cow_pinched_vertex.obj", "non-manifold vert" },
    { "bad_moebius_nonorientable.obj", "non-orientable" },
    { "bad_teapot_open_multicomp.obj", "non-manifold" },
    { "bad_two_spheres_2comp.obj", "2 connected components" },
    { "bad_bamboo_pen_quads.obj", "not triangles" },
  };
  int found = 0;
  for (const auto& [name, expected] : cases)
  {
    const std::string path = cmtest::SharedDataFile(name);
    if (path.empty())
    {
      continue;
    }
    ++found;
    vtkNew<vtkHolomorphicOneForm> filter;
    ErrorCatcher errors(filter);
    filter->SetInputData(ReadObj(path));
    filter->Update();
    EXPECT_NE(errors.Messages.find(expected), std::string::npos) << name << ": " << errors.Messages;
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0) << name;
  }
  if (found == 0)
  {
    GTEST_SKIP() << "../shared/data is absent";
  }
}

namespace
{

/// The plane region between circles of radius 1 and 2 (n points per ring, rings at radii 2^{i/k}, i = 0..k), or
/// with `hole` = false the disk of radius 2 around a fan (centre point, then rings from 2^{−...}).
vtkSmartPointer<vtkPolyData> PlanarRings(int n, int k, bool hole)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> triangles;
  auto id = [n](int i, int j) { return static_cast<vtkIdType>(i * n + ((j % n) + n) % n); };
  for (int i = 0; i <= k; ++i)
  {
    const double r = hole ? std::pow(2.0, double(i) / k) : 2.0 * (i + 1) / (k + 1);
    for (int j = 0; j < n; ++j)
    {
      const double t = 2.0 * M_PI * (j + 0.5 * i) / n;
      points->InsertNextPoint(r * std::cos(t), r * std::sin(t), 0.0);
    }
  }
  for (int i = 0; i < k; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const vtkIdType a = id(i, j), b = id(i, j + 1), c = id(i + 1, j), d = id(i + 1, j + 1);
      const vtkIdType t1[3] = { a, b, c }, t2[3] = { b, d, c };
      triangles->InsertNextCell(3, t1);
      triangles->InsertNextCell(3, t2);
    }
  }
  if (!hole)
  {
    const vtkIdType centre = points->InsertNextPoint(0.0, 0.0, 0.0);
    for (int j = 0; j < n; ++j)
    {
      const vtkIdType t[3] = { centre, id(0, j + 1), id(0, j) }; // oriented like the rings (normal −z)
      triangles->InsertNextCell(3, t);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  return mesh;
}

/// τ moved into the fundamental domain of SL(2, Z) (|Re τ| ≤ ½, |τ| ≥ 1).
std::complex<double> Reduced(std::complex<double> tau)
{
  for (int step = 0; step < 100; ++step)
  {
    tau -= std::round(tau.real());
    if (std::abs(tau) >= 1.0 - 1e-12)
    {
      break;
    }
    tau = -1.0 / tau;
  }
  return tau;
}

} // namespace

// Surfaces with boundary get the forms of their Schottky double (DoubleCover.h). The annulus 1 < |z| < 2 doubles
// to a torus: two cylinders of circumference 2π and height log 2 glued along both circles, τ = i π / log 2 = 4.532 i
// in the fundamental domain.
TEST(HolomorphicOneForm, AnnulusDoublesToTheTorusOfItsModulus)
{
  vtkNew<vtkHolomorphicOneForm> filter;
  filter->SetInputData(PlanarRings(256, 24, true));
  filter->Update();
  const cm::HolomorphicForms* forms = filter->GetResult();
  ASSERT_NE(forms, nullptr);
  EXPECT_EQ(forms->Genus, 1);
  vtkFieldData* fd = filter->GetOutput()->GetFieldData();
  EXPECT_EQ(fd->GetArray("DoubleCover")->GetComponent(0, 0), 1.0);
  EXPECT_EQ(fd->GetArray("BoundaryLoops")->GetComponent(0, 0), 2.0);
  const std::complex<double> tau = Reduced(forms->Tau);
  const double exact = M_PI / std::log(2.0);
  EXPECT_NEAR(tau.real(), 0.0, 1e-6);
  EXPECT_NEAR(tau.imag(), exact, 1e-4 * exact) << "tau " << forms->Tau; // measured: 2e-5
  // The form lives on the surface: one vector per input face.
  EXPECT_EQ(filter->GetOutput()->GetCellData()->GetArray("HolomorphicFormReal")->GetNumberOfTuples(),
    filter->GetOutput()->GetNumberOfCells());
  std::cout << "annulus [1, 2]: double's tau " << tau << " (exact " << exact << "i)\n";
}

TEST(HolomorphicOneForm, DiskDoublesToASphere)
{
  vtkNew<vtkHolomorphicOneForm> filter;
  ErrorCatcher errors(filter);
  filter->SetInputData(PlanarRings(64, 8, false));
  filter->Update();
  EXPECT_NE(errors.Messages.find("its double is a sphere"), std::string::npos) << errors.Messages;
  EXPECT_FALSE(filter->GetResult());
}

// A genus-1 surface with one boundary loop doubles to genus 2 · 1 + 1 − 1 = 2; its Riemann matrix satisfies
// Riemann's bilinear relations (symmetric, positive definite imaginary part) like any closed surface's.
TEST(HolomorphicOneForm, ChippedTorusDoublesToGenusTwo)
{
  const std::string path = cmtest::SharedDataFile("b_chipped_torus.obj");
  if (path.empty())
  {
    GTEST_SKIP() << "../shared/data is absent";
  }
  vtkNew<vtkHolomorphicOneForm> filter;
  filter->SetInputData(ReadObj(path));
  filter->Update();
  const cm::HolomorphicForms* forms = filter->GetResult();
  ASSERT_NE(forms, nullptr);
  EXPECT_EQ(forms->Genus, 2);
  EXPECT_LT(forms->SymmetryError, 1e-8);
  EXPECT_GT(forms->ImagMinEigenvalue, 0.0);
  EXPECT_EQ(filter->GetOutput()->GetFieldData()->GetArray("DoubleCover")->GetComponent(0, 0), 1.0);
  std::cout << "b_chipped_torus: double's Riemann matrix\n" << forms->PeriodsB << "\n";
}
