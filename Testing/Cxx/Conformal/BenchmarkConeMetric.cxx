// The cone metric and cone placement on generated surfaces: a 18k-vertex torus of revolution with a symmetric
// 3-3-5-5 divisor (Newton with Ptolemy flips, holonomy and Abel–Jacobi checks) and the placement on a 9k-vertex
// fat torus (several solves, warm-started, and the Abel–Jacobi moves).
#include "ConeMetric.h"
#include "ConePlacement.h"
#include "MeshTopology.h"
#include "TestSurfaces.h"

#include <benchmark/benchmark.h>

namespace
{

void SymmetricDivisor(benchmark::State& state)
{
  const int nu = 192, nv = 96;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  const std::vector<cm::Cone> cones{ { id(24, 15), 3 }, { id(-24, -15), 3 }, { id(72, 36), 5 },
    { id(-72, -36), 5 } };
  for (auto _ : state)
  {
    cm::ConeMetric metric;
    std::string error;
    if (!cm::ComputeConeMetric(torus, topology, cones, {}, metric, error))
    {
      state.SkipWithError(error.c_str());
      break;
    }
    state.counters["iterations"] = metric.Iterations;
    state.counters["solve_ms"] = metric.SolveMs;
  }
  state.counters["vertices"] = torus.NumberOfPoints();
}

void Placement(benchmark::State& state)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.8, 128, 72);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  for (auto _ : state)
  {
    cm::ConePlacement placement;
    std::string error;
    if (!cm::PlaceCones(torus, topology, {}, placement, error))
    {
      state.SkipWithError(error.c_str());
      break;
    }
    state.counters["cones"] = static_cast<double>(placement.Cones.size());
    state.counters["solves"] = placement.Solves;
    state.counters["holonomy"] = placement.Metric.MaxHolonomyDeviation;
  }
  state.counters["vertices"] = torus.NumberOfPoints();
}

} // namespace

BENCHMARK(SymmetricDivisor)->Unit(benchmark::kMillisecond);
BENCHMARK(Placement)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
