// cmTopologyBenchmark: the hex-existence check with the default (linking-number) method on a genus-3 quad surface
// of about 100k quads (a voxel slab with three holes, subdivided), and on smaller ones; with the homology method
// for comparison. Not a ctest test: run it by hand (DESIGN.md §3: benchmarks are never timed assertions).
#include "HexExistence.h"
#include "QuadSurfaces.h"

#include <benchmark/benchmark.h>

namespace
{

void CheckSlab(benchmark::State& state, cm::HexCheckMethod method, bool detectSelfIntersections)
{
  const cm::SurfaceMesh mesh = cmtest::Genus3Slab(static_cast<int>(state.range(0)));
  cm::HexCheckOptions options;
  options.Method = method;
  options.DetectSelfIntersections = detectSelfIntersections;
  cm::HexCheckResult result;
  for (auto _ : state)
  {
    result = cm::CheckHexExistence(mesh, options);
    benchmark::DoNotOptimize(result.AdmitsHexMesh);
  }
  if (!result.AdmitsHexMesh || result.HandleCycles.size() != 3)
  {
    state.SkipWithError("unexpected verdict on the genus-3 slab");
  }
  state.counters["quads"] = result.Quads;
  int loopEdges = 0;
  for (const auto& loop : result.Generators.Loops)
  {
    loopEdges += static_cast<int>(loop.size());
  }
  state.counters["generator_edges"] = loopEdges;
  for (const auto& [name, ms] : result.TimingsMs)
  {
    state.counters[name + "_ms"] = ms;
  }
}

void DefaultMethod(benchmark::State& state)
{
  CheckSlab(state, cm::HexCheckMethod::Linking, true);
}

void LinkingWithoutSelfIntersectionCheck(benchmark::State& state)
{
  CheckSlab(state, cm::HexCheckMethod::Linking, false);
}

void HomologyMethod(benchmark::State& state)
{
  CheckSlab(state, cm::HexCheckMethod::Homology, true);
}

} // namespace

BENCHMARK(DefaultMethod)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(LinkingWithoutSelfIntersectionCheck)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(HomologyMethod)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
