#include "SparseCholesky.h"

#include "HugePages.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>
#ifdef CM_CHOLMOD_MODULE_DIR
#include "CholmodBackend.h"

#include <dlfcn.h>
#endif

namespace cm
{

namespace
{

#ifdef CM_CHOLMOD_MODULE_DIR
// The CHOLMOD module's factory, looked up once (CholmodBackend.h: why it is a module): next to the library or
// executable this code is linked into (an installed tree, or build/lib), in ../lib from there (build/bin), in
// the build tree's library directory, then by the loader's search path. Null when none loads.
cholmod_backend::Factory CholmodFactory()
{
  static const cholmod_backend::Factory factory = []() -> cholmod_backend::Factory {
    std::vector<std::string> candidates;
    Dl_info info;
    if (dladdr(reinterpret_cast<void*>(&CholmodFactory), &info) != 0 && info.dli_fname)
    {
      const std::string self = info.dli_fname;
      const std::string dir = self.substr(0, self.find_last_of('/') + 1);
      candidates.push_back(dir + cholmod_backend::ModuleFileName);
      candidates.push_back(dir + "../lib/" + cholmod_backend::ModuleFileName);
    }
    candidates.push_back(std::string(CM_CHOLMOD_MODULE_DIR) + "/" + cholmod_backend::ModuleFileName);
    candidates.push_back(cholmod_backend::ModuleFileName);
    for (const std::string& path : candidates)
    {
      if (void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL))
      {
        if (void* symbol = dlsym(module, cholmod_backend::FactoryName))
        {
          return reinterpret_cast<cholmod_backend::Factory>(symbol);
        }
        dlclose(module);
      }
    }
    return nullptr;
  }();
  return factory;
}
#endif

} // namespace

struct SparseCholesky::Impl
{
  Method Used = Method::SimplicialLDLT;
  Eigen::ComputationInfo Status = Eigen::InvalidInput;
  Eigen::Index Size = 0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> LDLT;
  /// The pattern LDLT was analysed for (compressed: outer and inner indices), to reuse its analysis.
  std::vector<int> Outer, Inner;
  bool Analyzed = false;
#ifdef CM_CHOLMOD_MODULE_DIR
  std::unique_ptr<cholmod_backend::Factorization> Cholmod;
#endif
};

SparseCholesky::SparseCholesky(Method method)
  : State(std::make_unique<Impl>())
{
#ifdef CM_CHOLMOD_MODULE_DIR
  if (method == Method::Cholmod)
  {
    if (const cholmod_backend::Factory factory = CholmodFactory())
    {
      this->State->Cholmod.reset(factory());
      this->State->Used = Method::Cholmod;
    }
  }
#else
  (void)method;
#endif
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
#ifdef CM_CHOLMOD_MODULE_DIR
  return CholmodFactory() != nullptr;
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
#ifdef CM_CHOLMOD_MODULE_DIR
  if (s.Cholmod)
  {
    s.Status = s.Cholmod->Compute(matrix);
    return s.Status == Eigen::Success;
  }
#endif
  const bool samePattern = s.Analyzed && matrix.isCompressed() &&
    static_cast<size_t>(matrix.outerSize() + 1) == s.Outer.size() &&
    static_cast<size_t>(matrix.nonZeros()) == s.Inner.size() &&
    std::equal(s.Outer.begin(), s.Outer.end(), matrix.outerIndexPtr()) &&
    std::equal(s.Inner.begin(), s.Inner.end(), matrix.innerIndexPtr());
  if (!samePattern)
  {
    s.LDLT.analyzePattern(matrix);
    s.Analyzed = s.LDLT.info() == Eigen::Success && matrix.isCompressed();
    s.Outer.clear();
    s.Inner.clear();
    if (s.Analyzed)
    {
      s.Outer.assign(matrix.outerIndexPtr(), matrix.outerIndexPtr() + matrix.outerSize() + 1);
      s.Inner.assign(matrix.innerIndexPtr(), matrix.innerIndexPtr() + matrix.nonZeros());
    }
  }
  if (samePattern || s.LDLT.info() == Eigen::Success)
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
#ifdef CM_CHOLMOD_MODULE_DIR
  if (s.Cholmod)
  {
    return s.Cholmod->Solve(rhs);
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
