// cm::SparseCholesky: CHOLMOD supernodal (when built with it) gives SimplicialLDLT's solution on a pinned cotan
// Laplacian; failures (not positive definite, not square, wrong right-hand side) are reported, not crashed on.
#include "CotanOperators.h"
#include "MeshTopology.h"
#include "SparseCholesky.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

namespace
{

// The cotan Laplacian of a jittered torus (obtuse triangles, some negative weights) with vertex 0 pinned.
Eigen::SparseMatrix<double> PinnedLaplacian(int nu, int nv)
{
  const cm::SurfaceMesh mesh = cmtest::TorusOfRevolution(2.0, 0.7, nu, nv, 0.3);
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  const Eigen::VectorXd weights = cm::CotanWeights(topology, mesh.Points);
  std::vector<int> unknown(mesh.NumberOfPoints());
  unknown[0] = -1;
  for (int v = 1; v < mesh.NumberOfPoints(); ++v)
  {
    unknown[v] = v - 1;
  }
  return cm::ReducedCotanLaplacian(topology, weights, unknown, mesh.NumberOfPoints() - 1);
}

Eigen::MatrixXd RandomRightHandSides(Eigen::Index rows, int columns)
{
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Eigen::MatrixXd b(rows, columns);
  for (Eigen::Index j = 0; j < b.cols(); ++j)
  {
    for (Eigen::Index i = 0; i < b.rows(); ++i)
    {
      b(i, j) = value(random);
    }
  }
  return b;
}

} // namespace

TEST(SparseCholesky, CholmodMatchesSimplicialLDLTOnAPinnedCotanLaplacian)
{
  const Eigen::SparseMatrix<double> A = PinnedLaplacian(80, 40);
  ASSERT_EQ(A.rows(), 80 * 40 - 1);
  const Eigen::MatrixXd b = RandomRightHandSides(A.rows(), 4);

  cm::SparseCholesky reference(A, cm::SparseCholesky::Method::SimplicialLDLT);
  ASSERT_TRUE(reference.ok());
  EXPECT_EQ(reference.UsedMethod(), cm::SparseCholesky::Method::SimplicialLDLT);
  const Eigen::MatrixXd expected = reference.Solve(b);

  // Default is SimplicialLDLT (the faster here, SparseCholesky.h); CHOLMOD is asked for explicitly.
  EXPECT_EQ(cm::SparseCholesky(A).UsedMethod(), cm::SparseCholesky::Method::SimplicialLDLT);
  cm::SparseCholesky solver(A, cm::SparseCholesky::Method::Cholmod);
  ASSERT_TRUE(solver.ok());
  EXPECT_EQ(solver.UsedMethod(),
    cm::SparseCholesky::HaveCholmod() ? cm::SparseCholesky::Method::Cholmod
                                      : cm::SparseCholesky::Method::SimplicialLDLT);
  const Eigen::MatrixXd x = solver.Solve(b);
  ASSERT_EQ(x.rows(), b.rows());
  ASSERT_EQ(x.cols(), b.cols());
  for (Eigen::Index j = 0; j < b.cols(); ++j)
  {
    SCOPED_TRACE(j);
    EXPECT_LE((x.col(j) - expected.col(j)).norm(), 1e-11 * expected.col(j).norm());
    // Both are solutions: the residual is at rounding level.
    EXPECT_LE((A * x.col(j) - b.col(j)).norm(), 1e-10 * b.col(j).norm());
  }

  // The factorization is reused: a second solve with other right-hand sides gives the same as solving anew.
  const Eigen::MatrixXd b2 = RandomRightHandSides(A.rows(), 1) * 3.0;
  const Eigen::MatrixXd x2 = solver.Solve(b2);
  EXPECT_LE((x2 - reference.Solve(b2)).norm(), 1e-11 * x2.norm());
}

#ifdef CM_EXPECT_CHOLMOD_MODULE
// CHOLMOD lives in a module loaded on first use (CholmodBackend.h); a build that made it must also load it.
TEST(SparseCholesky, LoadsTheCholmodModuleOfThisBuild)
{
  EXPECT_TRUE(cm::SparseCholesky::HaveCholmod());
  EXPECT_STREQ(cm::SparseCholesky(cm::SparseCholesky::Method::Cholmod).MethodName(), "cholmod-supernodal");
}
#endif

TEST(SparseCholesky, ReportsMatricesThatAreNotPositiveDefinite)
{
  Eigen::SparseMatrix<double> indefinite(3, 3);
  indefinite.insert(0, 0) = 2.0;
  indefinite.insert(1, 1) = -1.0;
  indefinite.insert(2, 2) = 1.0;
  indefinite.makeCompressed();
  for (const auto method : { cm::SparseCholesky::Method::Cholmod, cm::SparseCholesky::Method::SimplicialLDLT })
  {
    cm::SparseCholesky solver(indefinite, method);
    EXPECT_FALSE(solver.ok()) << solver.MethodName();
    EXPECT_EQ(solver.Info(), Eigen::NumericalIssue) << solver.MethodName();
    EXPECT_THROW(solver.Solve(Eigen::MatrixXd::Ones(3, 1)), std::logic_error);
  }
}

TEST(SparseCholesky, RejectsBadShapes)
{
  cm::SparseCholesky never;
  EXPECT_EQ(never.Info(), Eigen::InvalidInput);
  EXPECT_THROW(never.Solve(Eigen::MatrixXd::Ones(2, 1)), std::logic_error);

  Eigen::SparseMatrix<double> rectangular(2, 3);
  rectangular.insert(0, 0) = 1.0;
  cm::SparseCholesky solver(rectangular);
  EXPECT_EQ(solver.Info(), Eigen::InvalidInput);

  Eigen::SparseMatrix<double> identity(4, 4);
  identity.setIdentity();
  cm::SparseCholesky ok(identity);
  ASSERT_TRUE(ok.ok());
  EXPECT_THROW(ok.Solve(Eigen::MatrixXd::Ones(3, 1)), std::invalid_argument);
  EXPECT_EQ(ok.Solve(Eigen::MatrixXd::Ones(4, 2)), Eigen::MatrixXd::Ones(4, 2));
  EXPECT_EQ(ok.Solve(Eigen::MatrixXd(4, 0)).cols(), 0);
}

TEST(SparseCholesky, UncompressedInputGivesTheSameFactorization)
{
  Eigen::SparseMatrix<double> A = PinnedLaplacian(20, 10);
  const Eigen::MatrixXd b = RandomRightHandSides(A.rows(), 2);
  const Eigen::MatrixXd x = cm::SparseCholesky(A).Solve(b);
  A.uncompress();
  ASSERT_FALSE(A.isCompressed());
  const Eigen::MatrixXd y = cm::SparseCholesky(A).Solve(b);
  EXPECT_LE((x - y).norm(), 1e-14 * x.norm());
}
