#include "CotanOperators.h"
#include "HolomorphicForms.h"
#include "TestSurfaces.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

namespace
{

/// One surface computed with and without intrinsic Delaunay, with both Hodge-star estimates.
struct IntrinsicComparison
{
  cm::HolomorphicForms Without, With, GalerkinWithout, GalerkinWith;
  double ErrorWithout = 0.0, ErrorWith = 0.0, GalerkinErrorWithout = 0.0, GalerkinErrorWith = 0.0;
  /// Smallest eigenvalue of G_without − G_with, relative to |G|: ≥ 0 when every class has less energy on the IDT.
  double EnergyDrop = 0.0;
};

IntrinsicComparison CompareIntrinsicDelaunay(
  const cm::SurfaceMesh& mesh, std::complex<double> exact, const std::string& label)
{
  IntrinsicComparison c;
  cm::HolomorphicFormsOptions options;
  auto run = [&](bool intrinsic, cm::HodgeStarEstimate star, double& error) {
    options.IntrinsicDelaunay = intrinsic;
    options.HodgeStar = star;
    cm::HolomorphicForms forms = Compute(mesh, options);
    error = std::abs(forms.Tau - exact) / std::abs(exact);
    return forms;
  };
  c.Without = run(false, cm::HodgeStarEstimate::Symmetrized, c.ErrorWithout);
  c.With = run(true, cm::HodgeStarEstimate::Symmetrized, c.ErrorWith);
  c.GalerkinWithout = run(false, cm::HodgeStarEstimate::Galerkin, c.GalerkinErrorWithout);
  c.GalerkinWith = run(true, cm::HodgeStarEstimate::Galerkin, c.GalerkinErrorWith);
  const Eigen::MatrixXd drop = c.Without.Gram - c.With.Gram;
  c.EnergyDrop = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(drop).eigenvalues().minCoeff() /
    c.Without.Gram.cwiseAbs().maxCoeff();
  std::cout << label << " (" << mesh.NumberOfPoints() << " vertices, min cotan weight " << c.Without.MinCotanWeight
            << " -> " << c.With.MinCotanWeight << " after " << c.With.IntrinsicFlips
            << " flips): relative tau error " << c.ErrorWithout << " -> " << c.ErrorWith << " (Galerkin estimate "
            << c.GalerkinErrorWithout << " -> " << c.GalerkinErrorWith << "), energy drop " << c.EnergyDrop << "\n";
  EXPECT_TRUE(c.With.UsedIntrinsicDelaunay) << label;
  EXPECT_FALSE(c.Without.UsedIntrinsicDelaunay) << label;
  EXPECT_TRUE(c.With.IntrinsicDelaunayConverged) << label;
  EXPECT_GE(c.With.MinCotanWeight, -1e-12) << label;
  EXPECT_LT(c.With.ClosednessError, 1e-9) << label;
  EXPECT_LT(c.With.CoclosednessError, 1e-9) << label;
  EXPECT_GT(c.With.ImagMinEigenvalue, 0.0) << label;
  EXPECT_LT((c.With.PeriodsA - Eigen::MatrixXcd::Identity(1, 1)).cwiseAbs().maxCoeff(), 1e-9) << label;
  EXPECT_TRUE(c.With.Zeros[0].empty()) << label; // counted on the IDT, where the forms are harmonic
  // Rippa (1990) / Bobenko–Springborn (2007): for fixed vertex values the Delaunay triangulation has the least
  // piecewise-linear Dirichlet energy, so every harmonic class has at most the input's energy: G_without ≥ G_with.
  EXPECT_GE(c.EnergyDrop, -1e-12) << label;
  return c;
}

} // namespace

TEST(HolomorphicForms, IntrinsicDelaunayOnBadlyShapedTori)
{
  const double R = 2.0, r = 1.0;
  const std::complex<double> exact = TorusTau(R, r);
  const int nu = 100, nv = 50;
  const cm::SurfaceMesh good = cmtest::TorusOfRevolution(R, r, nu, nv);
  const IntrinsicComparison reference = CompareIntrinsicDelaunay(good, exact, "good grid");
  EXPECT_EQ(reference.With.IntrinsicFlips, 0); // the grid cells are cocircular trapezoids
  EXPECT_NEAR(reference.ErrorWith, reference.ErrorWithout, 1e-12);

  // The other diagonal of a cocircular cell: the same polyhedron and the same Delaunay Laplacian, flips or not.
  const IntrinsicComparison diagonals =
    CompareIntrinsicDelaunay(cmtest::TorusWithRandomDiagonals(R, r, nu, nv, 0.3), exact, "30% other diagonals");
  EXPECT_EQ(diagonals.With.IntrinsicFlips, 0);
  EXPECT_LT(std::abs(diagonals.Without.Tau - reference.Without.Tau), 1e-10);
  EXPECT_LT(std::abs(diagonals.With.Tau - reference.With.Tau), 1e-10);

  // Edges flipped in R³ to chords across parallelograms: negative weights and a slightly dented polyhedron. The
  // IDT undoes the bad triangles, not the dents (it never moves the geometry), so τ stays above the good grid's.
  const IntrinsicComparison flipped =
    CompareIntrinsicDelaunay(cmtest::FlipRandomEdges(good, 0.3), exact, "randomly flipped edges");
  EXPECT_LT(flipped.Without.MinCotanWeight, -1.0);
  EXPECT_GT(flipped.EnergyDrop, 0.0);
  EXPECT_LT(flipped.ErrorWith, flipped.ErrorWithout);
  EXPECT_LT(flipped.GalerkinErrorWith, flipped.GalerkinErrorWithout);

  // Slivers at points on the good grid's faces: the same polyhedron, refined. Without flips the space of
  // piecewise-linear functions contains the good grid's, so the energies — exact Dirichlet energies whatever the
  // angles — and τ are the good grid's or better: negative weights do not spoil them. The IDT of the same vertices
  // lowers every energy further (Galerkin τ improves), but the symmetrized estimate's error is the difference of
  // two classes' relative energy excesses, which is not monotone: measured 1.13× the good grid's here.
  const IntrinsicComparison slivers =
    CompareIntrinsicDelaunay(cmtest::SplitNearEdges(good, 0.3, 1e-3), exact, "slivers");
  EXPECT_LT(slivers.Without.MinCotanWeight, -100.0);
  EXPECT_GT(slivers.EnergyDrop, 0.0);
  EXPECT_LT(slivers.GalerkinErrorWith, slivers.GalerkinErrorWithout);
  EXPECT_LE(slivers.GalerkinErrorWith, reference.GalerkinErrorWith);
  EXPECT_LE(slivers.ErrorWith, 1.15 * reference.ErrorWith);

  // Anisotropic 400 × 20 sampling: still cocircular cells, so already Delaunay; its error is the coarse direction's
  // (2π/20), which flips cannot change — only refinement could. With slivers: as above.
  const cm::SurfaceMesh anisotropic = cmtest::TorusOfRevolution(R, r, 400, 20);
  const IntrinsicComparison stretched = CompareIntrinsicDelaunay(anisotropic, exact, "anisotropic grid");
  EXPECT_EQ(stretched.With.IntrinsicFlips, 0);
  EXPECT_NEAR(stretched.ErrorWith, stretched.ErrorWithout, 1e-12);
  const IntrinsicComparison stretchedSlivers =
    CompareIntrinsicDelaunay(cmtest::SplitNearEdges(anisotropic, 0.3, 1e-3), exact, "anisotropic with slivers");
  EXPECT_GT(stretchedSlivers.EnergyDrop, 0.0);
  EXPECT_LT(stretchedSlivers.GalerkinErrorWith, stretchedSlivers.GalerkinErrorWithout);
  EXPECT_LE(stretchedSlivers.GalerkinErrorWith, stretched.GalerkinErrorWith);
  EXPECT_LE(stretchedSlivers.ErrorWith, 1.15 * stretched.ErrorWith);
}

TEST(HolomorphicForms, IntrinsicDelaunayIsSkippedForGivenEdgeWeights)
{
  const cm::SurfaceMesh torus = cmtest::FlipRandomEdges(cmtest::TorusOfRevolution(2.0, 1.0, 30, 15), 0.3);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  cm::HolomorphicFormsOptions options;
  options.IntrinsicDelaunay = true;
  options.EdgeWeights = cm::CotanWeights(topology, torus.Points);
  cm::HolomorphicForms given;
  std::string error;
  ASSERT_TRUE(cm::ComputeHolomorphicForms(torus, topology, options, given, error)) << error;
  EXPECT_FALSE(given.UsedIntrinsicDelaunay);
  options = cm::HolomorphicFormsOptions();
  options.IntrinsicDelaunay = false;
  const cm::HolomorphicForms off = Compute(torus, options);
  EXPECT_EQ(given.Tau, off.Tau);
  EXPECT_LT(given.MinCotanWeight, 0.0);
}
