#include "VolumetricHarmonicMap.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <cstdlib>
#include <numeric>

namespace cm
{

bool ExtendIntegerJumps(
  const TetComplex& complex, const std::vector<char>& seed, std::vector<int>& jump, std::string& error)
{
  const int numEdges = complex.NumberOfEdges();
  const int numPoints = static_cast<int>(complex.PointEdges.size());
  // A tree of zero jumps reaching every point from the seeds.
  std::vector<char> reached(numPoints, 0);
  std::vector<int> queue;
  for (int q = 0; q < numPoints; ++q)
  {
    if (seed[q])
    {
      reached[q] = 1;
      queue.push_back(q);
    }
  }
  for (size_t head = 0; head < queue.size(); ++head)
  {
    const int q = queue[head];
    for (int e : complex.PointEdges[q])
    {
      const int other = complex.Edges[e][0] == q ? complex.Edges[e][1] : complex.Edges[e][0];
      if (!reached[other])
      {
        reached[other] = 1;
        jump[e] = 0;
        queue.push_back(other);
      }
    }
  }
  // Closure: a triangle with two known jumps determines the third.
  std::vector<std::vector<int>> edgeTriangles(numEdges);
  for (int t = 0; t < static_cast<int>(complex.TriangleEdges.size()); ++t)
  {
    for (int e : complex.TriangleEdges[t])
    {
      edgeTriangles[e].push_back(t);
    }
  }
  std::vector<int> triangles(complex.TriangleEdges.size());
  std::iota(triangles.begin(), triangles.end(), 0);
  for (size_t head = 0; head < triangles.size(); ++head)
  {
    const auto& te = complex.TriangleEdges[triangles[head]];
    int unknown = -1, known = 0;
    for (int i = 0; i < 3; ++i)
    {
      if (jump[te[i]] == UnknownJump)
      {
        unknown = i;
      }
      else
      {
        ++known;
      }
    }
    if (known != 2)
    {
      continue;
    }
    // n_ab + n_bc − n_ac = 0.
    const int e = te[unknown];
    jump[e] = unknown == 2 ? jump[te[0]] + jump[te[1]]
      : unknown == 0       ? jump[te[2]] - jump[te[1]]
                           : jump[te[2]] - jump[te[0]];
    for (int t : edgeTriangles[e])
    {
      triangles.push_back(t);
    }
  }
  for (int e = 0; e < numEdges; ++e)
  {
    if (jump[e] == UnknownJump)
    {
      error = "the angle's jumps could not be extended into the solid (edge " + std::to_string(e) + ")";
      return false;
    }
  }
  for (const auto& te : complex.TriangleEdges)
  {
    if (jump[te[0]] + jump[te[1]] - jump[te[2]] != 0)
    {
      error = "the boundary angle does not extend into the solid: its leaves are not meridians of this solid";
      return false;
    }
  }
  return true;
}

int NumberFreePoints(const std::vector<char>& fixed, std::vector<int>& freeIndex)
{
  freeIndex.assign(fixed.size(), -1);
  int n = 0;
  for (size_t q = 0; q < fixed.size(); ++q)
  {
    if (!fixed[q])
    {
      freeIndex[q] = n++;
    }
  }
  return n;
}

std::complex<double> HolonomyPower(std::complex<double> rho, int n)
{
  std::complex<double> r(1.0, 0.0);
  const std::complex<double> base = n >= 0 ? rho : std::conj(rho);
  for (int k = 0; k < std::abs(n); ++k)
  {
    r *= base;
  }
  return r;
}

namespace
{

// The system Σ_j w_ij (x_i − t_ij x_j) = 0 at the free points with the transport t_ij of the edge from i to j and
// the fixed values moved to the right-hand side (plus w_ij c_ij for a constant offset c_ij across the edge), solved
// by conjugate gradients. Scalar is double or std::complex<double>.
template <typename Scalar, typename Transport, typename Offset>
bool SolveHarmonicSystem(const TetComplex& complex, const std::vector<double>& weight, const std::vector<char>& fixed,
  const Transport& transport, const Offset& offset, std::vector<Scalar>& x, std::string& error)
{
  std::vector<int> freeIndex;
  const int numFree = NumberFreePoints(fixed, freeIndex);
  if (numFree == 0)
  {
    return true;
  }
  std::vector<Eigen::Triplet<Scalar>> triplets;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> rhs = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>::Zero(numFree);
  for (int e = 0; e < complex.NumberOfEdges(); ++e)
  {
    const int a = complex.Edges[e][0], b = complex.Edges[e][1];
    const double w = weight[e];
    for (int side = 0; side < 2; ++side)
    {
      const int i = side == 0 ? a : b, j = side == 0 ? b : a;
      if (freeIndex[i] < 0)
      {
        continue;
      }
      const int row = freeIndex[i];
      triplets.emplace_back(row, row, w);
      rhs[row] += w * offset(e, side);
      if (freeIndex[j] >= 0)
      {
        triplets.emplace_back(row, freeIndex[j], -w * transport(e, side));
      }
      else
      {
        rhs[row] += w * transport(e, side) * x[j];
      }
    }
  }
  Eigen::SparseMatrix<Scalar> A(numFree, numFree);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<Scalar>, Eigen::Lower | Eigen::Upper> solver;
  solver.setTolerance(1e-10);
  solver.compute(A);
  const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> interior = solver.solve(rhs);
  if (solver.info() != Eigen::Success)
  {
    error = "the volumetric harmonic map did not converge";
    return false;
  }
  for (size_t q = 0; q < x.size(); ++q)
  {
    if (freeIndex[q] >= 0)
    {
      x[q] = interior[freeIndex[q]];
    }
  }
  return true;
}

} // namespace

bool SolveCircleValuedHarmonic(const TetComplex& complex, const std::vector<double>& weight,
  const std::vector<char>& fixed, const std::vector<int>& jump, std::vector<double>& theta, std::string& error)
{
  // From a to b the jump is n, from b to a −n: θ_j seen from i is θ_j + n_ij.
  auto transport = [](int, int) { return 1.0; };
  auto offset = [&](int e, int side) {
    return jump.empty() ? 0.0 : static_cast<double>(side == 0 ? jump[e] : -jump[e]);
  };
  return SolveHarmonicSystem<double>(complex, weight, fixed, transport, offset, theta, error);
}

bool SolveFlatBundleHarmonic(const TetComplex& complex, const std::vector<double>& weight,
  const std::vector<char>& fixed, const std::vector<int>& jump, std::complex<double> rho,
  std::vector<std::complex<double>>& z, std::string& error)
{
  auto transport = [&](int e, int side) { return HolonomyPower(rho, side == 0 ? jump[e] : -jump[e]); };
  auto offset = [](int, int) { return std::complex<double>(0.0, 0.0); };
  return SolveHarmonicSystem<std::complex<double>>(complex, weight, fixed, transport, offset, z, error);
}

} // namespace cm
