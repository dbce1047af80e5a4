// Factor a sparse symmetric positive-definite matrix once, solve for many right-hand sides (DESIGN.md §3).
// Eigen's SimplicialLDLT by default; CHOLMOD's supernodal Cholesky (through Eigen's CholmodSupport, with OpenBLAS)
// when asked for and its module loads (CholmodBackend.h). Pure C++: Eigen types only, no VTK and no CHOLMOD types in
// this header.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>

namespace cm
{

class SparseCholesky
{
public:
  enum class Method
  {
    Default,        // the fastest measured here: SimplicialLDLT (see below)
    Cholmod,        // CHOLMOD supernodal; SimplicialLDLT when this build has no CHOLMOD
    SimplicialLDLT, // Eigen's SimplicialLDLT
  };

  explicit SparseCholesky(Method method = Method::Default);
  /// Factors `matrix` (see Compute).
  explicit SparseCholesky(const Eigen::SparseMatrix<double>& matrix, Method method = Method::Default);
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Factors a square symmetric positive-definite matrix (its lower triangle is read). A singular matrix such
  /// as a closed surface's Laplacian must be made definite first (pin a vertex). Returns ok(). Called again with
  /// a compressed matrix of the same sparsity pattern (a Newton iteration's Hessian), the fill-reducing ordering and
  /// symbolic analysis of the last call are reused: the same factor, without the ordering's cost.
  bool Compute(const Eigen::SparseMatrix<double>& matrix);

  /// Solves A X = B for every column of B (B must have Rows() rows; throws std::invalid_argument otherwise,
  /// and std::logic_error when the factorization failed or Compute was not called).
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& rhs) const;

  /// Success, NumericalIssue (not positive definite), InvalidInput (not square, never computed).
  Eigen::ComputationInfo Info() const;
  bool ok() const { return this->Info() == Eigen::Success; }
  Eigen::Index Rows() const;

  /// The method actually used (decided by Compute for Default): Cholmod or SimplicialLDLT.
  Method UsedMethod() const;
  /// "cholmod-supernodal" or "simplicial-ldlt".
  const char* MethodName() const;

  /// Measured on pinned cotan Laplacians on this 2-core machine (analysis + factorization, best of 7, both with
  /// transparent huge pages for the factor): a 9k-vertex kitten 18 ms with SimplicialLDLT, 38 with CHOLMOD
  /// supernodal (OpenBLAS); a 100k-vertex genus-2 surface 346 ms against 358. Without the huge pages
  /// SimplicialLDLT took 489 ms. Hence Default = SimplicialLDLT; CHOLMOD when asked for.
  /// Whether the CHOLMOD module of this build loads.
  static bool HaveCholmod();

private:
  struct Impl;
  std::unique_ptr<Impl> State;
};

} // namespace cm
