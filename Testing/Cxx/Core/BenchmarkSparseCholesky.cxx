// CHOLMOD supernodal against Eigen's SimplicialLDLT on the pinned cotan Laplacian of a ~117k-vertex torus grid:
// factorization, and one solve with 4 right-hand sides (the 2g solves of a genus-2 surface). CPU time is the
// process's (all threads: OpenBLAS may run several); on a loaded machine it is the figure to compare.
#include "CotanOperators.h"
#include "MeshTopology.h"
#include "SparseCholesky.h"
#include "TestSurfaces.h"

#include <benchmark/benchmark.h>

#include <vector>

namespace
{

const Eigen::SparseMatrix<double>& Laplacian()
{
  static const Eigen::SparseMatrix<double> matrix = [] {
    const cm::SurfaceMesh mesh = cmtest::TorusOfRevolution(2.0, 0.7, 486, 241, 0.3); // 117126 vertices
    const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
    const Eigen::VectorXd weights = cm::CotanWeights(topology, mesh.Points);
    std::vector<int> unknown(mesh.NumberOfPoints());
    unknown[0] = -1;
    for (int v = 1; v < mesh.NumberOfPoints(); ++v)
    {
      unknown[v] = v - 1;
    }
    return cm::ReducedCotanLaplacian(topology, weights, unknown, mesh.NumberOfPoints() - 1);
  }();
  return matrix;
}

void Factor(benchmark::State& state, cm::SparseCholesky::Method method)
{
  const Eigen::SparseMatrix<double>& A = Laplacian();
  for (auto _ : state)
  {
    cm::SparseCholesky solver(A, method);
    if (!solver.ok())
    {
      state.SkipWithError("factorization failed");
      break;
    }
    benchmark::DoNotOptimize(solver.Rows());
    state.SetLabel(solver.MethodName());
  }
  state.counters["rows"] = static_cast<double>(A.rows());
}

void Solve(benchmark::State& state, cm::SparseCholesky::Method method)
{
  const Eigen::SparseMatrix<double>& A = Laplacian();
  cm::SparseCholesky solver(A, method);
  const Eigen::MatrixXd b = Eigen::MatrixXd::Ones(A.rows(), 4);
  for (auto _ : state)
  {
    Eigen::MatrixXd x = solver.Solve(b);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetLabel(solver.MethodName());
}

} // namespace

BENCHMARK_CAPTURE(Factor, cholmod, cm::SparseCholesky::Method::Cholmod)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(Factor, simplicial_ldlt, cm::SparseCholesky::Method::SimplicialLDLT)
  ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(Solve, cholmod, cm::SparseCholesky::Method::Cholmod)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(Solve, simplicial_ldlt, cm::SparseCholesky::Method::SimplicialLDLT)
  ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

BENCHMARK_MAIN();
