#include "HolomorphicForms.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

cm::HolomorphicForms Compute(const cm::SurfaceMesh& mesh, const cm::HolomorphicFormsOptions& options = {})
{
  cm::HolomorphicForms forms;
  std::string error;
  EXPECT_TRUE(cm::ComputeHolomorphicForms(mesh, options, forms, error)) << error;
  return forms;
}

std::complex<double> TorusTau(double R, double r)
{
  return { 0.0, std::sqrt(R * R - r * r) / r };
}

} // namespace

TEST(HolomorphicForms, TorusModulusConvergesQuadratically)
{
  const std::complex<double> exact = TorusTau(2.0, 1.0);
  const cm::HolomorphicForms coarse = Compute(cmtest::TorusOfRevolution(2.0, 1.0, 80, 40));
  const cm::HolomorphicForms fine = Compute(cmtest::TorusOfRevolution(2.0, 1.0, 160, 80));
  const double coarseError = std::abs(coarse.Tau - exact);
  const double fineError = std::abs(fine.Tau - exact);
  std::cout << "tau 80x40 = " << coarse.Tau << " error " << coarseError << "; 160x80 = " << fine.Tau
            << " error " << fineError << "\n";
  EXPECT_LE(coarseError, 0.005);
  EXPECT_GE(coarseError / fineError, 3.0);
  EXPECT_EQ(coarse.Genus, 1);
  EXPECT_LT((coarse.PeriodsA - Eigen::MatrixXcd::Identity(1, 1)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(coarse.ImagMinEigenvalue, 0.0);
  EXPECT_LT(coarse.ClosednessError, 1e-9);
  EXPECT_LT(coarse.CoclosednessError, 1e-9);
  // A holomorphic form on a torus has no zeros.
  EXPECT_TRUE(coarse.Zeros[0].empty());
}

TEST(HolomorphicForms, SecondTorusOfRevolution)
{
  const std::complex<double> exact = TorusTau(3.0, 1.3);
  const cm::HolomorphicForms coarse = Compute(cmtest::TorusOfRevolution(3.0, 1.3, 96, 40));
  const cm::HolomorphicForms fine = Compute(cmtest::TorusOfRevolution(3.0, 1.3, 192, 80));
  const double coarseError = std::abs(coarse.Tau - exact), fineError = std::abs(fine.Tau - exact);
  std::cout << "R=3 r=1.3: tau " << coarse.Tau << " vs " << exact << " error " << coarseError << " -> "
            << fineError << "\n";
  EXPECT_LE(coarseError / std::abs(exact), 0.005);
  EXPECT_GE(coarseError / fineError, 3.0);
}

TEST(HolomorphicForms, JitteredTorus)
{
  const std::complex<double> exact = TorusTau(2.0, 1.0);
  const cm::HolomorphicForms forms = Compute(cmtest::TorusOfRevolution(2.0, 1.0, 120, 60, 0.3));
  std::cout << "jittered tau " << forms.Tau << " error " << std::abs(forms.Tau - exact) << "\n";
  EXPECT_LE(std::abs(forms.Tau - exact), 0.005);
  EXPECT_LT(forms.CoclosednessError, 1e-9);
}

TEST(HolomorphicForms, SphereInversionKeepsTheModulus)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 1.0, 120, 60);
  const cm::HolomorphicForms original = Compute(torus);
  cm::HolomorphicFormsOptions sameCycles;
  sameCycles.CanonicalCycles = original.ACycles;
  sameCycles.CanonicalCycles.insert(
    sameCycles.CanonicalCycles.end(), original.BCycles.begin(), original.BCycles.end());
  const cm::HolomorphicForms inverted = Compute(cmtest::Inverted(torus, Eigen::Vector3d(0.3, 0.2, 2.5)), sameCycles);
  const double change = std::abs(inverted.PeriodsB(0, 0) - original.PeriodsB(0, 0)) / std::abs(original.PeriodsB(0, 0));
  std::cout << "inversion: " << original.PeriodsB(0, 0) << " -> " << inverted.PeriodsB(0, 0) << " relative change "
            << change << "\n";
  EXPECT_LE(change, 1e-3);
  EXPECT_GT(inverted.ImagMinEigenvalue, 0.0);
}

TEST(HolomorphicForms, RejectsCyclesThatAreNotCanonical)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 1.0, 20, 10);
  const cm::HolomorphicForms forms = Compute(torus);
  cm::HolomorphicFormsOptions swapped;
  swapped.CanonicalCycles = { forms.BCycles[0], forms.ACycles[0] }; // b·a = −1
  cm::HolomorphicForms out;
  std::string error;
  EXPECT_FALSE(cm::ComputeHolomorphicForms(torus, swapped, out, error));
  EXPECT_NE(error.find("not a canonical homology basis"), std::string::npos) << error;
  cm::HolomorphicFormsOptions broken;
  broken.CanonicalCycles = { { 0, 5 }, forms.BCycles[0] };
  EXPECT_FALSE(cm::ComputeHolomorphicForms(torus, broken, out, error));
  EXPECT_NE(error.find("not joined by an edge"), std::string::npos) << error;
}

TEST(HolomorphicForms, FundamentalDomainReduction)
{
  const std::complex<double> tau = cm::ReduceToFundamentalDomain({ 3.3, 0.2 });
  EXPECT_LE(std::abs(tau.real()), 0.5 + 1e-12);
  EXPECT_GE(std::abs(tau), 1.0 - 1e-12);
  const std::complex<double> already(0.1, 1.7);
  EXPECT_EQ(cm::ReduceToFundamentalDomain(already), already);
}

TEST(HolomorphicForms, QuadMeshMetricOfATorusGridIsExactlyFlat)
{
  // An nu × nv quad grid on a torus, each quad a unit square (weight 1 on every edge): the flat torus
  // C / (nu Z + i nv Z), whose modulus is exactly i nv / nu (reduced), whatever the embedding.
  const int nu = 12, nv = 7;
  const cm::SurfaceMesh triangles = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  cm::SurfaceMesh quads;
  quads.Points = triangles.Points;
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      quads.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  const cm::MeshTopology topology(quads.NumberOfPoints(), quads.Faces);
  cm::HolomorphicFormsOptions options;
  options.EdgeWeights = Eigen::VectorXd::Ones(topology.NumberOfEdges());
  cm::HolomorphicForms forms;
  std::string error;
  ASSERT_TRUE(cm::ComputeHolomorphicForms(quads, topology, options, forms, error)) << error;
  const std::complex<double> exact = cm::ReduceToFundamentalDomain({ 0.0, static_cast<double>(nv) / nu });
  std::cout << "quad torus tau " << forms.Tau << " exact " << exact << "\n";
  EXPECT_LT(std::abs(forms.Tau - exact), 1e-10);
  EXPECT_TRUE(forms.Zeros[0].empty());
}
