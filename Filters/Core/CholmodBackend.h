// The CHOLMOD factorization behind cm::SparseCholesky (Method::Cholmod), built as a module of its own
// (libcmCholmodBackend.so) that SparseCholesky loads on first use. Linking CHOLMOD pulls in OpenBLAS, whose
// thread pool starts when the library is loaded and spins on a core for a while: measured, 60–130 ms of CPU
// taken from every cmesh run on this 2-core machine, although the default factorization (SimplicialLDLT) never
// calls it. Loaded on request, only the runs that ask for CHOLMOD pay for it. Internal header.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace cm
{
namespace cholmod_backend
{

class Factorization
{
public:
  virtual ~Factorization() = default;
  /// Analysis and supernodal Cholesky factorization of a symmetric positive-definite matrix (lower triangle read).
  virtual Eigen::ComputationInfo Compute(const Eigen::SparseMatrix<double>& matrix) = 0;
  virtual Eigen::MatrixXd Solve(const Eigen::MatrixXd& rhs) const = 0;
};

/// The module's one exported symbol (extern "C"): a new factorization, owned by the caller.
using Factory = Factorization* (*)();
constexpr const char* FactoryName = "cmCreateCholmodFactorization";
constexpr const char* ModuleFileName = "libcmCholmodBackend.so";

} // namespace cholmod_backend
} // namespace cm
