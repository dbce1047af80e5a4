// The element energy of Garanzha et al. 2021 and the L-BFGS minimizer (Filters/Volume/FoldoverFreeEnergy.h).
#include "FoldoverFreeEnergy.h"

#include <gtest/gtest.h>

#include <random>

namespace
{

template <int D>
void CheckGradientAndBounds()
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> entry(-1.5, 1.5);
  for (int trial = 0; trial < 50; ++trial)
  {
    Eigen::Matrix<double, D, D> j;
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c)
        j(r, c) = entry(random);
    const double epsilon = 0.1, lambda = 0.1, h = 1e-6;
    Eigen::Matrix<double, D, D> derivative;
    cm::FoldoverFreeElementEnergy<D>(j, epsilon, lambda, &derivative);
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c)
      {
        Eigen::Matrix<double, D, D> plus = j, minus = j;
        plus(r, c) += h;
        minus(r, c) -= h;
        const double numeric = (cm::FoldoverFreeElementEnergy<D>(plus, epsilon, lambda, nullptr) -
                                 cm::FoldoverFreeElementEnergy<D>(minus, epsilon, lambda, nullptr)) /
          (2.0 * h);
        EXPECT_NEAR(derivative(r, c), numeric, 1e-5 * (1.0 + std::abs(numeric)));
      }
    // With det J > 0 and ε → 0, f ≥ 1 (AM–GM: tr(JᵀJ)/d ≥ det^{2/d}; (det² + 1)/(2 det) ≥ 1), with equality at the
    // rotations; f(J) is the same for J and a rotation of it.
    if (j.determinant() > 0.05)
    {
      EXPECT_GE(cm::FoldoverFreeElementEnergy<D>(j, 1e-12, lambda, nullptr), 1.0 - 1e-9);
    }
  }
  const Eigen::Matrix<double, D, D> identity = Eigen::Matrix<double, D, D>::Identity();
  EXPECT_NEAR(cm::FoldoverFreeElementEnergy<D>(identity, 1e-12, 0.1, nullptr), 1.0, 1e-12);
  // Inverted elements stay finite while ε > 0, and cost more as ε shrinks (the barrier forms).
  Eigen::Matrix<double, D, D> flipped = identity;
  flipped(0, 0) = -1.0;
  const double wide = cm::FoldoverFreeElementEnergy<D>(flipped, 0.1, 0.1, nullptr);
  const double narrow = cm::FoldoverFreeElementEnergy<D>(flipped, 0.01, 0.1, nullptr);
  EXPECT_TRUE(std::isfinite(narrow));
  EXPECT_GT(narrow, wide);
}

TEST(FoldoverFreeEnergy, GradientAndBoundsInTwoDimensions)
{
  CheckGradientAndBounds<2>();
}

TEST(FoldoverFreeEnergy, GradientAndBoundsInThreeDimensions)
{
  CheckGradientAndBounds<3>();
}

TEST(FoldoverFreeEnergy, LbfgsFindsTheRosenbrockMinimum)
{
  const auto rosenbrock = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    const double a = 1.0 - x[0], b = x[1] - x[0] * x[0];
    g.resize(2);
    g[0] = -2.0 * a - 400.0 * x[0] * b;
    g[1] = 200.0 * b;
    return a * a + 100.0 * b * b;
  };
  Eigen::VectorXd x(2);
  x << -1.2, 1.0;
  cm::LbfgsOptions options;
  options.Iterations = 500;
  options.FirstStep = 0.1;
  const int iterations = cm::MinimizeLbfgs(rosenbrock, x, options);
  EXPECT_LT(iterations, 500);
  EXPECT_NEAR(x[0], 1.0, 1e-4);
  EXPECT_NEAR(x[1], 1.0, 1e-4);
}

} // namespace
