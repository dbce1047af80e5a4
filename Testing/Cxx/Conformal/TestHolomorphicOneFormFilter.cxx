// vtkHolomorphicOneForm in a pipeline: period matrices of genus 2 and 3 surfaces (generated and real), Riemann's
// bilinear relations, conformal invariance under a sphere inversion, and its errors.
#include "DoubleCover.h"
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
#include <vtkIdList.h>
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

#include <algorithm>
#include <cmath>
#include <map>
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

/// Per symmetric form: 2 × (orders of its interior zeros) + (orders of its boundary zeros), the total order on the
/// double (each interior zero has a mirror image there), and the numbers of interior and boundary zeros.
struct ZeroCount
{
  int Total = 0, Interior = 0, Boundary = 0;
};

std::vector<ZeroCount> SymmetricZeroCounts(vtkHolomorphicOneForm* filter, vtkPolyData* surface)
{
  std::vector<char> boundary(surface->GetNumberOfPoints(), 0);
  const cm::SymmetricForms* symmetric = filter->GetSymmetricForms();
  vtkNew<vtkIdList> ids;
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < 3; ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 3);
      ++edges[{ std::min(a, b), std::max(a, b) }];
    }
  }
  for (const auto& [edge, count] : edges)
  {
    if (count == 1)
    {
      boundary[edge.first] = boundary[edge.second] = 1;
    }
  }
  std::vector<ZeroCount> counts;
  for (const std::vector<cm::Zero>& zeros : symmetric->Zeros)
  {
    ZeroCount count;
    for (const cm::Zero& z : zeros)
    {
      (boundary[z.Vertex] ? count.Boundary : count.Interior) += 1;
      count.Total += boundary[z.Vertex] ? z.Order : 2 * z.Order;
    }
    counts.push_back(count);
  }
  return counts;
}

// The forms of the double that its involution makes symmetric (σ*ζ = conj ζ) have Im ζ = 0 on every boundary edge:
// the boundary is a leaf. On the annulus 1 < |z| < 2 the one symmetric form is dθ + i *dθ, *dθ = −d log r (the
// circles are the leaves); with ORTHOGONAL, i ζ, the real part vanishes on the boundary instead. σ reverses the
// orientation, so it anticommutes with the Hodge star: the conjugate of a symmetric form is antisymmetric.
TEST(HolomorphicOneForm, AnnulusSymmetricFormHasTheBoundaryAsALeaf)
{
  vtkNew<vtkHolomorphicOneForm> filter;
  filter->SetInputData(PlanarRings(128, 12, true));
  filter->Update();
  const cm::SymmetricForms* symmetric = filter->GetSymmetricForms();
  ASSERT_NE(symmetric, nullptr);
  ASSERT_EQ(symmetric->Real.cols(), 1);
  EXPECT_LT(symmetric->InvarianceResidual, 1e-8);
  EXPECT_LT(symmetric->SymmetryResidual, 1e-8);
  EXPECT_LT(symmetric->BoundaryLeafResidual, 1e-8);
  EXPECT_TRUE(symmetric->Zeros[0].empty()); // a torus's form has no zeros
  vtkFieldData* fd = filter->GetOutput()->GetFieldData();
  EXPECT_STREQ(fd->GetAbstractArray("BoundaryAlignment")->GetVariantValue(0).ToString().c_str(), "leaf");
  // Per face the real part is tangent to the circles (dθ), and with ORTHOGONAL radial (−*dθ = d log r).
  auto worstComponent = [&](bool radial) {
    vtkPolyData* out = filter->GetOutput();
    vtkDataArray* real = out->GetCellData()->GetArray("HolomorphicFormReal");
    vtkNew<vtkIdList> ids;
    double worst = 0.0;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      out->GetCellPoints(c, ids);
      double x = 0.0, y = 0.0, p[3];
      for (vtkIdType k = 0; k < 3; ++k)
      {
        out->GetPoint(ids->GetId(k), p);
        x += p[0] / 3.0;
        y += p[1] / 3.0;
      }
      const double* v = real->GetTuple3(c);
      const double along = radial ? v[0] * x + v[1] * y : v[1] * x - v[0] * y;
      worst = std::max(worst, std::abs(along) / (std::hypot(x, y) * std::hypot(v[0], v[1])));
    }
    return worst;
  };
  const double radial = worstComponent(true);
  EXPECT_LT(radial, 1e-4);
  const double invariance = symmetric->InvarianceResidual, symmetry = symmetric->SymmetryResidual,
               leaf = symmetric->BoundaryLeafResidual; // the next update replaces them
  filter->SetBoundaryAlignment(vtkHolomorphicOneForm::ORTHOGONAL);
  filter->Update();
  ASSERT_NE(filter->GetSymmetricForms(), nullptr);
  const double tangential = worstComponent(false);
  EXPECT_LT(tangential, 1e-4);
  std::cout << "annulus symmetric form: invariance " << invariance << ", symmetry " << symmetry
            << ", boundary leaf " << leaf << "; worst radial part of Re (leaf) " << radial
            << ", tangential part (orthogonal) " << tangential
            << "\n";
}

// A disk with k round holes (genus 0, k + 1 loops) doubles to genus k. Each symmetric form has total order 2k − 2
// on the double: its zeros lie on the boundary or in mirror pairs (one on the surface, counted twice). In the basis
// of the harmonic measures (V_j = Im ∫ζ_j is 1 on hole j and 0 on the other loops) every boundary point is an
// extremum of V_j, so ∇V_j ≠ 0 there (Hopf's lemma): all k − 1 zeros are interior saddles of V_j.
TEST(HolomorphicOneForm, PlanarDomainsSymmetricFormsAndTheirZeros)
{
  const std::vector<std::vector<Eigen::Vector3d>> domains = {
    { Eigen::Vector3d(-0.9, 0.0, 0.4), Eigen::Vector3d(0.9, 0.0, 0.4) },
    { Eigen::Vector3d(-1.0, -0.5, 0.35), Eigen::Vector3d(1.0, -0.5, 0.35), Eigen::Vector3d(0.0, 0.9, 0.35) },
  };
  for (const auto& holes : domains)
  {
    const int k = static_cast<int>(holes.size());
    vtkSmartPointer<vtkPolyData> surface = cmtest::DiskWithRoundHoles(2.0, holes, 0.08);
    vtkNew<vtkHolomorphicOneForm> filter;
    filter->SetInputData(surface);
    filter->Update();
    const cm::SymmetricForms* symmetric = filter->GetSymmetricForms();
    ASSERT_NE(symmetric, nullptr) << k << " holes";
    EXPECT_EQ(filter->GetGenus(), k);
    ASSERT_EQ(symmetric->Real.cols(), k);
    EXPECT_TRUE(symmetric->HarmonicMeasureBasis);
    EXPECT_LT(symmetric->InvarianceResidual, 1e-8);
    EXPECT_LT(symmetric->SymmetryResidual, 1e-8);
    EXPECT_LT(symmetric->BoundaryLeafResidual, 1e-8);
    std::cout << k << " holes:";
    const std::vector<ZeroCount> counts = SymmetricZeroCounts(filter, surface);
    for (int f = 0; f < k; ++f)
    {
      EXPECT_EQ(counts[f].Total, 2 * k - 2);
      EXPECT_EQ(2 * symmetric->InteriorZeroOrder[f] + symmetric->BoundaryZeroOrder[f], 2 * k - 2);
      EXPECT_EQ(symmetric->BoundaryZeroOrder[f], 0);
      std::cout << " [" << counts[f].Interior << " interior, " << counts[f].Boundary << " boundary zeros]";
    }
    std::cout << ", boundary leaf residual " << symmetric->BoundaryLeafResidual << "\n";
  }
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
