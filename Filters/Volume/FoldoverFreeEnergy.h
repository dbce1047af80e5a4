// The regularized distortion energy of Garanzha, Kaporin, Kudryavtseva, Protais, Ray and Sokolov 2021
// ("Foldover-free maps in 50 lines of code"), for the untangling of hex meshes (HexUntangling.h); written for
// elements of dimension 2 or 3 (the tests use both): for the Jacobian J of one element (d × d, relative to the
// element's ideal shape),
//
//   f_ε(J) = (1 − λ) tr(JᵀJ) / (d χ(det J, ε)^{2/d}) + λ (det² J + 1) / (2 χ(det J, ε)),
//   χ(D, ε) = (D + √(ε² + D²)) / 2,
//
// the shape term (the inverse mean ratio, scale-free) and the volume term, finite for every J while ε > 0; as ε → 0
// minimizers of Σ f_ε must have every det J > 0. ε follows the paper's rule from the smallest determinant and the
// energy's decrease; the sum is minimized by L-BFGS. Pure C++ (Eigen).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry> // cross
#include <Eigen/LU>

#include <cmath>
#include <functional>

namespace cm
{

inline double FoldoverFreeChi(double d, double epsilon)
{
  return 0.5 * (d + std::sqrt(epsilon * epsilon + d * d));
}

/// f_ε(J) and, when `derivative` is given, ∂f/∂J.
template <int D>
double FoldoverFreeElementEnergy(const Eigen::Matrix<double, D, D>& j, double epsilon, double volumeWeight,
  Eigen::Matrix<double, D, D>* derivative)
{
  static_assert(D == 2 || D == 3, "elements of dimension 2 or 3");
  const double det = j.determinant(), trace = j.squaredNorm();
  const double root = std::sqrt(epsilon * epsilon + det * det);
  const double chi = 0.5 * (det + root), chiPrime = 0.5 * (1.0 + det / root);
  const double chiPower = D == 2 ? chi : std::cbrt(chi * chi); // χ^{2/d}
  const double shape = 1.0 - volumeWeight;
  const double value = shape * trace / (D * chiPower) + volumeWeight * (det * det + 1.0) / (2.0 * chi);
  if (derivative)
  {
    // ∂f/∂J = a J + b cof(J), cof(J) = ∂ det J / ∂J.
    Eigen::Matrix<double, D, D> cofactor;
    if constexpr (D == 2)
    {
      cofactor << j(1, 1), -j(1, 0), -j(0, 1), j(0, 0);
    }
    else
    {
      for (int i = 0; i < 3; ++i)
      {
        cofactor.col(i) = j.col((i + 1) % 3).cross(j.col((i + 2) % 3));
      }
    }
    const double a = 2.0 * shape / (D * chiPower);
    const double b = -2.0 * shape * trace * chiPrime / (D * D * chiPower * chi) +
      volumeWeight * (det / chi - (det * det + 1.0) * chiPrime / (2.0 * chi * chi));
    *derivative = a * j + b * cofactor;
  }
  return value;
}

/// The paper's next ε: with σ the relative decrease of the energy over the last minimization (floored by the
/// caller) and μ = (1 − σ) χ(D_min, ε), ε' = 2 √(μ (μ − D_min)) while D_min < μ, else a tiny 1e-8.
inline double FoldoverFreeNextEpsilon(double epsilon, double minDeterminant, double sigma)
{
  const double mu = (1.0 - sigma) * FoldoverFreeChi(minDeterminant, epsilon);
  return minDeterminant < mu ? 2.0 * std::sqrt(mu * (mu - minDeterminant)) : 1e-8;
}

/// The ε the paper starts from: √(10⁻¹² + 0.04 D_min²).
inline double FoldoverFreeFirstEpsilon(double minDeterminant)
{
  return std::sqrt(1e-12 + 0.04 * minDeterminant * minDeterminant);
}

struct LbfgsOptions
{
  int Iterations = 40;
  int Memory = 7;
  /// The first step (no curvature pairs yet) moves no coordinate by more than this.
  double FirstStep = 1.0;
};

/// Minimizes `energy(x, gradient)` (returns the value, fills the gradient) from x by L-BFGS with a backtracking
/// (Armijo) line search; x becomes the last accepted point. Returns the iterations made.
int MinimizeLbfgs(const std::function<double(const Eigen::VectorXd&, Eigen::VectorXd&)>& energy,
  Eigen::VectorXd& x, const LbfgsOptions& options);

} // namespace cm
