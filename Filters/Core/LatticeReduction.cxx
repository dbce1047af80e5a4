#include "LatticeReduction.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace cm
{

ReducedLatticeBasis ReduceLatticeBasis(const Eigen::MatrixXd& basis, double delta, int maximumIterations)
{
  const int n = static_cast<int>(basis.cols());
  ReducedLatticeBasis lattice;
  lattice.Basis = basis;
  Eigen::MatrixXd& B = lattice.Basis;
  Eigen::MatrixXd mu(n, n);
  Eigen::VectorXd normStar(n);
  auto gramSchmidt = [&]()
  {
    Eigen::MatrixXd star = B;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < i; ++j)
      {
        mu(i, j) = B.col(i).dot(star.col(j)) / normStar(j);
        star.col(i) -= mu(i, j) * star.col(j);
      }
      normStar(i) = star.col(i).squaredNorm();
    }
  };
  gramSchmidt();
  int k = 1;
  for (int iteration = 0; k < n && iteration < maximumIterations; ++iteration)
  {
    for (int j = k - 1; j >= 0; --j)
    {
      const double q = std::round(mu(k, j));
      if (q != 0.0)
      {
        B.col(k) -= q * B.col(j);
        lattice.Operations.push_back({ k, j, q, false });
        gramSchmidt();
      }
    }
    if (normStar(k) >= (delta - mu(k, k - 1) * mu(k, k - 1)) * normStar(k - 1))
    {
      ++k;
    }
    else
    {
      B.col(k).swap(B.col(k - 1));
      lattice.Operations.push_back({ k, k - 1, 0.0, true });
      gramSchmidt();
      k = std::max(k - 1, 1);
    }
  }
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(B);
  lattice.R = qr.matrixQR().triangularView<Eigen::Upper>();
  lattice.QT = qr.householderQ().transpose();
  // Make the diagonal of R positive (flip rows of R and Qᵀ together).
  for (int i = 0; i < n; ++i)
  {
    if (lattice.R(i, i) < 0.0)
    {
      lattice.R.row(i) *= -1.0;
      lattice.QT.row(i) *= -1.0;
    }
  }
  return lattice;
}

void EnumerateLatticePoints(const Eigen::MatrixXd& R, const Eigen::VectorXd& y, bool excludeZero, double& bound,
  Eigen::VectorXd& best)
{
  const int n = static_cast<int>(R.rows());
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  std::vector<double> partial(n + 1, 0.0);
  std::function<void(int)> level = [&](int k)
  {
    if (k < 0)
    {
      if (excludeZero && c.cwiseAbs().maxCoeff() == 0.0)
      {
        return;
      }
      if (partial[0] < bound)
      {
        bound = partial[0];
        best = c;
      }
      return;
    }
    double rest = y(k);
    for (int j = k + 1; j < n; ++j)
    {
      rest -= R(k, j) * c(j);
    }
    const double centre = rest / R(k, k);
    const double nearest = std::round(centre);
    const double sign = centre >= nearest ? 1.0 : -1.0;
    // nearest, nearest ± 1, nearest ∓ 1, nearest ± 2, ...: non-decreasing distance to the centre, so the first
    // value beyond the bound ends this level (the bound only shrinks).
    for (int i = 0;; ++i)
    {
      const double value = nearest + sign * ((i % 2 == 1) ? (i + 1) / 2 : -(i / 2));
      const double d = R(k, k) * (value - centre);
      const double total = partial[k + 1] + d * d;
      if (!(total < bound))
      {
        break;
      }
      c(k) = value;
      partial[k] = total;
      level(k - 1);
    }
    c(k) = 0.0;
  };
  level(n - 1);
}

Eigen::VectorXd ClosestLatticeCoefficients(const ReducedLatticeBasis& lattice, const Eigen::VectorXd& x)
{
  const Eigen::VectorXd y = lattice.QT * x;
  const int n = static_cast<int>(y.size());
  // Babai's nearest plane gives a first candidate and a finite bound; the enumeration then finds the closest.
  Eigen::VectorXd c(n);
  for (int k = n - 1; k >= 0; --k)
  {
    double rest = y(k);
    for (int j = k + 1; j < n; ++j)
    {
      rest -= lattice.R(k, j) * c(j);
    }
    c(k) = std::round(rest / lattice.R(k, k));
  }
  double bound = (y - lattice.R * c).squaredNorm() * (1.0 + 1e-12) + 1e-300;
  Eigen::VectorXd best = c;
  EnumerateLatticePoints(lattice.R, y, false, bound, best);
  return best;
}

double ShortestLatticeVectorLength(const ReducedLatticeBasis& lattice)
{
  const int n = static_cast<int>(lattice.R.rows());
  double bound = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i)
  {
    bound = std::min(bound, lattice.Basis.col(i).squaredNorm());
  }
  bound *= 1.0 + 1e-9;
  Eigen::VectorXd best = Eigen::VectorXd::Zero(n);
  EnumerateLatticePoints(lattice.R, Eigen::VectorXd::Zero(n), true, bound, best);
  return std::sqrt(bound);
}

namespace
{

// The lattice Z^g + Ω Z^g ⊂ C^g with the flat metric ‖z‖² = Re zᵀ Y⁻¹ Re z + Im zᵀ Y⁻¹ Im z (Y = Im Ω), as a
// Euclidean lattice in R^2g: a basis LLL-reduced (δ = 0.99), kept both as Euclidean vectors (Reduced.Basis,
// columns) and as the corresponding complex lattice vectors (Complex, columns), plus the map z ↦ R^2g.
struct JacobianLattice
{
  ReducedLatticeBasis Reduced;
  Eigen::MatrixXcd Complex;
  Eigen::MatrixXd Embed; // 2g × 2g: x = Embed · (Re z, Im z)

  Eigen::VectorXd ToEuclid(const Eigen::VectorXcd& z) const
  {
    Eigen::VectorXd x(2 * z.size());
    x << z.real(), z.imag();
    return this->Embed * x;
  }
};

JacobianLattice ReduceJacobianLattice(const Eigen::MatrixXcd& omega)
{
  const int g = static_cast<int>(omega.rows());
  const int n = 2 * g;
  const Eigen::MatrixXd Y = 0.5 * (omega.imag() + omega.imag().transpose());
  // ‖z‖² = xᵀ diag(Y⁻¹, Y⁻¹) x; with Y⁻¹ = L Lᵀ (Cholesky of Y⁻¹) the Euclidean image is Lᵀ applied blockwise.
  const Eigen::MatrixXd Yinv = Y.inverse();
  const Eigen::MatrixXd Lt = Eigen::LLT<Eigen::MatrixXd>(0.5 * (Yinv + Yinv.transpose())).matrixU();
  JacobianLattice lattice;
  lattice.Embed = Eigen::MatrixXd::Zero(n, n);
  lattice.Embed.topLeftCorner(g, g) = Lt;
  lattice.Embed.bottomRightCorner(g, g) = Lt;
  lattice.Complex.resize(g, n);
  lattice.Complex.leftCols(g) = Eigen::MatrixXcd::Identity(g, g);
  lattice.Complex.rightCols(g) = omega;
  Eigen::MatrixXd euclid(n, n);
  for (int i = 0; i < n; ++i)
  {
    euclid.col(i) = lattice.ToEuclid(lattice.Complex.col(i));
  }
  lattice.Reduced = ReduceLatticeBasis(euclid, 0.99);
  ApplyColumnOperations(lattice.Reduced.Operations, lattice.Complex);
  return lattice;
}

} // namespace

double LatticeDistance(const Eigen::MatrixXcd& omega, const Eigen::VectorXcd& mu, Eigen::VectorXcd* reduced)
{
  const JacobianLattice lattice = ReduceJacobianLattice(omega);
  const Eigen::VectorXd best = ClosestLatticeCoefficients(lattice.Reduced, lattice.ToEuclid(mu));
  const Eigen::VectorXcd r = mu - lattice.Complex * best.cast<std::complex<double>>();
  if (reduced)
  {
    *reduced = r;
  }
  return lattice.ToEuclid(r).norm();
}

double ShortestLatticeVector(const Eigen::MatrixXcd& omega)
{
  return ShortestLatticeVectorLength(ReduceJacobianLattice(omega).Reduced);
}


} // namespace cm
