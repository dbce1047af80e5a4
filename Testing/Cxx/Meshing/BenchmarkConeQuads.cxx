// The cone grid map and the adaptive quads on generated surfaces: an 18k-vertex torus of revolution with a
// symmetric 3-3-5-5 divisor (cross field, seamless fit, greedy rounding, extraction) and the whole
// QuadMeshFromCones on a 9k-vertex fat torus (placement included).
#include "ConeGridMap.h"
#include "ConeQuads.h"
#include "MeshTopology.h"
#include "TestSurfaces.h"

#include <benchmark/benchmark.h>

namespace
{

void GridMapOfSymmetricDivisor(benchmark::State& state)
{
  const int nu = 192, nv = 96;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  const std::vector<cm::Cone> cones{ { id(24, 15), 3 }, { id(-24, -15), 3 }, { id(72, 36), 5 },
    { id(-72, -36), 5 } };
  cm::ConeGridMapOptions options;
  options.TargetQuadCount = 4000.0;
  for (auto _ : state)
  {
    cm::ConeGridMap map;
    cm::QuadMesh quads;
    std::string error;
    if (!cm::ComputeConeGridMap(torus, topology, cones, options, map, error) ||
      !cm::ExtractQuads(torus, topology, map.Atlas, quads, error))
    {
      state.SkipWithError(error.c_str());
      break;
    }
    state.counters["solves"] = map.Solves;
    state.counters["map_ms"] = map.Ms;
    state.counters["quads"] = static_cast<double>(quads.Quads.size());
  }
  state.counters["vertices"] = torus.NumberOfPoints();
}

void AdaptiveQuadsOfFatTorus(benchmark::State& state)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.8, 128, 72, 0.1);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  cm::ConeQuadsOptions options;
  options.TargetQuadCount = 4000.0;
  for (auto _ : state)
  {
    cm::ConeQuadsResult result;
    std::string error;
    if (!cm::QuadMeshFromCones(torus, topology, options, result, error))
    {
      state.SkipWithError(error.c_str());
      break;
    }
    state.counters["cones"] = static_cast<double>(result.Cones.size());
    state.counters["attempts"] = result.Attempts;
    state.counters["placement_ms"] = result.PlacementMs;
    state.counters["grid_map_ms"] = result.GridMapMs;
  }
  state.counters["vertices"] = torus.NumberOfPoints();
}

} // namespace

BENCHMARK(GridMapOfSymmetricDivisor)->Unit(benchmark::kMillisecond);
BENCHMARK(AdaptiveQuadsOfFatTorus)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
