#include "SparseCholesky.h"

#include <Eigen/SparseCholesky>
#ifdef CM_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace cm
{

namespace
{

// A factor of a 100k-vertex Laplacian is tens of MB written once, page by page: a page fault every 4 kB, costly in
// virtual machines (measured: a third of the factorization). Where the system gives transparent huge pages only on
// request (Debian's default, "madvise"), ask for them on the factor's arrays before they are first written:
// 346 ms instead of 489 for SimplicialLDLT on a 100k-vertex genus-2 surface (analysis + factorization).
constexpr size_t HugePageMinimumBytes = size_t(4) << 20;

void AdviseHugePages(const void* data, size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::uintptr_t page = 4096;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
  if (bytes >= HugePageMinimumBytes && end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // advice only: failure changes nothing
  }
#else
  (void)data;
  (void)bytes;
#endif
}

#ifdef CM_HAVE_CHOLMOD
// CHOLMOD allocates through SuiteSparse_config's functions: the same allocation, with the advice for large blocks.
void* AdvisedMalloc(size_t bytes)
{
  void* p = std::malloc(bytes);
  if (p)
  {
    AdviseHugePages(p, bytes);
  }
  return p;
}

void* AdvisedCalloc(size_t count, size_t size)
{
  void* p = std::calloc(count, size);
  if (p)
  {
    AdviseHugePages(p, count * size);
  }
  return p;
}

void* AdvisedRealloc(void* old, size_t bytes)
{
  void* p = std::realloc(old, bytes);
  if (p)
  {
    AdviseHugePages(p, bytes);
  }
  return p;
}

void UseAdvisedAllocation()
{
  static const bool installed = [] {
    SuiteSparse_config.malloc_func = &AdvisedMalloc;
    SuiteSparse_config.calloc_func = &AdvisedCalloc;
    SuiteSparse_config.realloc_func = &AdvisedRealloc;
    return true;
  }();
  (void)installed;
}
#endif

} // namespace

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
    UseAdvisedAllocation();
    cholmod_common& common = this->Cholmod.cholmod();
    common.print = 0; // failures are reported through Info(), not printed
    // AMD only: CHOLMOD's default also tries METIS when AMD's fill is high, which costs more than it saves on
    // surface Laplacians (measured: analysis 480 ms instead of 75 for 20% less fill on 100k vertices).
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_AMD;
  }
#endif
};

namespace
{

SparseCholesky::Method Resolve(SparseCholesky::Method method)
{
#ifdef CM_HAVE_CHOLMOD
  return method == SparseCholesky::Method::Cholmod ? SparseCholesky::Method::Cholmod
                                                   : SparseCholesky::Method::SimplicialLDLT;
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
  s.LDLT.analyzePattern(matrix);
  if (s.LDLT.info() == Eigen::Success)
  {
    // L's arrays are allocated, not yet written: advise before the factorization touches them.
    const auto& factor = s.LDLT.matrixL().nestedExpression();
    AdviseHugePages(factor.valuePtr(), sizeof(double) * static_cast<size_t>(factor.nonZeros()));
    AdviseHugePages(factor.innerIndexPtr(), sizeof(int) * static_cast<size_t>(factor.nonZeros()));
    s.LDLT.factorize(matrix);
  }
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
