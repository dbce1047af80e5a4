#include "SparseCholesky.h"

#include <Eigen/SparseCholesky>
#ifdef CM_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <stdexcept>
#include <string>

namespace cm
{

struct SparseCholesky::Impl
{
  Method Used = Method::SimplicialLDLT;
  Eigen::ComputationInfo Status = Eigen::InvalidInput;
  Eigen::Index Size = 0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> LDLT;
#ifdef CM_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> Cholmod;
  Impl()
  {
    this->Cholmod.cholmod().print = 0; // failures are reported through Info(), not printed
  }
#endif
};

namespace
{

SparseCholesky::Method Resolve(SparseCholesky::Method method)
{
#ifdef CM_HAVE_CHOLMOD
  return method == SparseCholesky::Method::SimplicialLDLT ? SparseCholesky::Method::SimplicialLDLT
                                                          : SparseCholesky::Method::Cholmod;
#else
  (void)method;
  return SparseCholesky::Method::SimplicialLDLT;
#endif
}

} // namespace

SparseCholesky::SparseCholesky(Method method)
  : State(std::make_unique<Impl>())
{
  this->State->Used = Resolve(method);
}

SparseCholesky::SparseCholesky(const Eigen::SparseMatrix<double>& matrix, Method method)
  : SparseCholesky(method)
{
  this->Compute(matrix);
}

SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

bool SparseCholesky::HaveCholmod()
{
#ifdef CM_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

bool SparseCholesky::Compute(const Eigen::SparseMatrix<double>& matrix)
{
  Impl& s = *this->State;
  s.Size = matrix.rows();
  if (matrix.rows() != matrix.cols() || matrix.rows() == 0)
  {
    s.Status = Eigen::InvalidInput;
    return false;
  }
#ifdef CM_HAVE_CHOLMOD
  if (s.Used == Method::Cholmod)
  {
    // CHOLMOD wants a compressed matrix; Eigen's wrapper views it without copying.
    if (matrix.isCompressed())
    {
      s.Cholmod.compute(matrix);
    }
    else
    {
      Eigen::SparseMatrix<double> compressed = matrix;
      compressed.makeCompressed();
      s.Cholmod.compute(compressed);
    }
    s.Status = s.Cholmod.info();
    return s.Status == Eigen::Success;
  }
#endif
  s.LDLT.compute(matrix);
  s.Status = s.LDLT.info();
  if (s.Status == Eigen::Success)
  {
    // SimplicialLDLT also factors indefinite matrices; keep the contract (positive definite) of both methods.
    const auto& d = s.LDLT.vectorD();
    if (!(d.array() > 0.0).all())
    {
      s.Status = Eigen::NumericalIssue;
    }
  }
  return s.Status == Eigen::Success;
}

Eigen::MatrixXd SparseCholesky::Solve(const Eigen::MatrixXd& rhs) const
{
  const Impl& s = *this->State;
  if (s.Status != Eigen::Success)
  {
    throw std::logic_error("SparseCholesky::Solve: the matrix was not factored successfully");
  }
  if (rhs.rows() != s.Size)
  {
    throw std::invalid_argument("SparseCholesky::Solve: the right-hand side has " + std::to_string(rhs.rows()) +
      " rows, the matrix " + std::to_string(s.Size));
  }
  if (rhs.cols() == 0)
  {
    return Eigen::MatrixXd(s.Size, 0);
  }
#ifdef CM_HAVE_CHOLMOD
  if (s.Used == Method::Cholmod)
  {
    return s.Cholmod.solve(rhs);
  }
#endif
  return s.LDLT.solve(rhs);
}

Eigen::ComputationInfo SparseCholesky::Info() const
{
  return this->State->Status;
}

Eigen::Index SparseCholesky::Rows() const
{
  return this->State->Size;
}

SparseCholesky::Method SparseCholesky::UsedMethod() const
{
  return this->State->Used;
}

const char* SparseCholesky::MethodName() const
{
  return this->State->Used == Method::Cholmod ? "cholmod-supernodal" : "simplicial-ldlt";
}

} // namespace cm
