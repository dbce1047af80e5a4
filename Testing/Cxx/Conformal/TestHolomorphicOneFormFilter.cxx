// vtkHolomorphicOneForm in a pipeline: period matrices of genus 2 and 3 surfaces (generated and real), Riemann's
// bilinear relations, conformal invariance under a sphere inversion, and its errors.
#include "HolomorphicForms.h"
#include "SharedData.h"
#include "VTKTestUtilities.h"
#include "vtkGenusSurfaceSource.h"
#include "vtkHolomorphicOneForm.h"

#include <vtkCallbackCommand.h>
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
