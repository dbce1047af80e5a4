// Reduction of Euclidean lattices given by a real basis (the columns of a matrix): LLL reduction (Lenstra,
// Lenstra, Lovász) and the exact closest- and shortest-vector problems by Schnorr–Euchner enumeration on the
// reduced basis (Babai's nearest plane gives the first closest-vector bound). Generic: the caller embeds its own
// lattice (e.g. the Jacobian lattice Z^g + Ω Z^g of a period matrix) in R^n and replays the reduction's column
// operations on any other coordinates of the same basis. Pure C++ (Eigen).
#pragma once

#include <Eigen/Core>

#include <complex>
#include <vector>

namespace cm
{

/// An elementary unimodular column operation of the reduction: column Target −= Multiple · column Source, or,
/// when Swap is set, exchange of columns Target and Source.
struct LatticeColumnOperation
{
  int Target = 0;
  int Source = 0;
  double Multiple = 0.0;
  bool Swap = false;
};

/// An LLL-reduced basis (columns of Basis) with its QR factorization Basis = Q R (R upper triangular with a
/// positive diagonal, QT = Qᵀ) and the column operations that took the input basis to it, in order.
struct ReducedLatticeBasis
{
  Eigen::MatrixXd Basis;
  Eigen::MatrixXd R;
  Eigen::MatrixXd QT;
  std::vector<LatticeColumnOperation> Operations;
};

/// LLL reduction of the lattice spanned by the columns of `basis` (n × n, invertible) with Lovász parameter
/// `delta`; each size reduction and swap recomputes the Gram–Schmidt data from scratch (n is small). At most
/// `maximumIterations` steps.
ReducedLatticeBasis ReduceLatticeBasis(const Eigen::MatrixXd& basis, double delta = 0.99,
  int maximumIterations = 100000);

/// Applies the reduction's column operations, in order, to `columns` (any matrix whose columns are the input
/// basis vectors in other coordinates, real or complex): it then holds the reduced basis in those coordinates.
template <class Matrix>
void ApplyColumnOperations(const std::vector<LatticeColumnOperation>& operations, Matrix& columns)
{
  for (const LatticeColumnOperation& op : operations)
  {
    if (op.Swap)
    {
      columns.col(op.Target).swap(columns.col(op.Source));
    }
    else
    {
      columns.col(op.Target) -= op.Multiple * columns.col(op.Source);
    }
  }
}

/// Integer coefficients c minimising ‖y − R c‖ (R upper triangular, y = Qᵀ x) by depth-first enumeration of the
/// coordinates from the last one, each level visited outward from its centre (Schnorr–Euchner), pruned by the
/// best squared distance found so far (`bound`, which must be finite; updated with `best`). With `excludeZero`
/// c = 0 is not a solution.
void EnumerateLatticePoints(const Eigen::MatrixXd& R, const Eigen::VectorXd& y, bool excludeZero, double& bound,
  Eigen::VectorXd& best);

/// Coefficients (in the reduced basis) of the lattice point closest to `x` (exact).
Eigen::VectorXd ClosestLatticeCoefficients(const ReducedLatticeBasis& lattice, const Eigen::VectorXd& x);

/// Length of the shortest non-zero lattice vector (exact).
double ShortestLatticeVectorLength(const ReducedLatticeBasis& lattice);

/// The Jacobian lattice Z^g + Ω Z^g of a g × g Riemann matrix Ω (the b-periods of forms normalised on the
/// a-cycles): μ reduced modulo it. Returns the distance to the nearest lattice point in the flat metric
/// ‖z‖² = z* (Im Ω)⁻¹ z and writes the reduced vector.
double LatticeDistance(const Eigen::MatrixXcd& omega, const Eigen::VectorXcd& mu, Eigen::VectorXcd* reduced);
/// Length of the shortest non-zero vector of Z^g + Ω Z^g in the same metric (exact: LLL reduction and
/// Fincke–Pohst enumeration).
double ShortestLatticeVector(const Eigen::MatrixXcd& omega);

} // namespace cm
