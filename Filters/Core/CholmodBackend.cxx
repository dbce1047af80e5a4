// CHOLMOD supernodal Cholesky through Eigen's CholmodSupport, with OpenBLAS: the module behind
// SparseCholesky::Method::Cholmod (CholmodBackend.h says why it is a module).
#include "CholmodBackend.h"
#include "HugePages.h"

#include <Eigen/CholmodSupport>

#include <cstdlib>

namespace
{

// CHOLMOD allocates through SuiteSparse_config's functions: the same allocation, with the advice for large blocks.
void* AdvisedMalloc(size_t bytes)
{
  void* p = std::malloc(bytes);
  if (p)
  {
    cm::AdviseHugePages(p, bytes);
  }
  return p;
}

void* AdvisedCalloc(size_t count, size_t size)
{
  void* p = std::calloc(count, size);
  if (p)
  {
    cm::AdviseHugePages(p, count * size);
  }
  return p;
}

void* AdvisedRealloc(void* old, size_t bytes)
{
  void* p = std::realloc(old, bytes);
  if (p)
  {
    cm::AdviseHugePages(p, bytes);
  }
  return p;
}

class CholmodFactorization final : public cm::cholmod_backend::Factorization
{
public:
  CholmodFactorization()
  {
    static const bool installed = [] {
      SuiteSparse_config.malloc_func = &AdvisedMalloc;
      SuiteSparse_config.calloc_func = &AdvisedCalloc;
      SuiteSparse_config.realloc_func = &AdvisedRealloc;
      return true;
    }();
    (void)installed;
    cholmod_common& common = this->Solver.cholmod();
    common.print = 0; // failures are reported through Info(), not printed
    // AMD only: CHOLMOD's default also tries METIS when AMD's fill is high, which costs more than it saves on
    // surface Laplacians (measured: analysis 480 ms instead of 75 for 20% less fill on 100k vertices).
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_AMD;
  }

  Eigen::ComputationInfo Compute(const Eigen::SparseMatrix<double>& matrix) override
  {
    // CHOLMOD wants a compressed matrix; Eigen's wrapper views it without copying.
    if (matrix.isCompressed())
    {
      this->Solver.compute(matrix);
    }
    else
    {
      Eigen::SparseMatrix<double> compressed = matrix;
      compressed.makeCompressed();
      this->Solver.compute(compressed);
    }
    return this->Solver.info();
  }

  Eigen::MatrixXd Solve(const Eigen::MatrixXd& rhs) const override { return this->Solver.solve(rhs); }

private:
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> Solver;
};

} // namespace

extern "C" __attribute__((visibility("default"))) cm::cholmod_backend::Factorization* cmCreateCholmodFactorization()
{
  return new CholmodFactorization();
}
