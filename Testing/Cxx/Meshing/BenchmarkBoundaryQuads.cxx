// The boundary-aligned quads of 80k-vertex surfaces with boundary (issue 15's speed target: an 80k-vertex face
// within 1 s): a bumpy disk with a smooth boundary (the rectangle map, corners by the shape rule), a bumpy L (the
// polygon map through the flat metric of its 6 corners) and a bumpy elliptic plate with two round holes (no sharp
// turn at all: 4 chosen convex corners on the outer loop, 4 chosen reflex ones on each hole, turned), at 4000 quads;
// and two 80k-vertex tori with a hole (the general topology: quads of the double).
#include "BoundaryQuads.h"
#include "MeshTopology.h"
#include "RoundHolePlate.h"

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

namespace
{

/// The n × n grid of [−1, 1]² without the cells `drop` says, each split along one diagonal, mapped by `place`.
template <typename Drop, typename Place>
cm::SurfaceMesh Grid(int n, Drop drop, Place place)
{
  cm::SurfaceMesh mesh;
  std::vector<int> id((n + 1) * (n + 1), -1);
  auto point = [&](int i, int j) {
    int& p = id[j * (n + 1) + i];
    if (p < 0)
    {
      p = mesh.NumberOfPoints();
      mesh.Points.push_back(place(-1.0 + 2.0 * i / n, -1.0 + 2.0 * j / n));
    }
    return p;
  };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      if (drop(-1.0 + (2.0 * i + 1.0) / n, -1.0 + (2.0 * j + 1.0) / n))
      {
        continue;
      }
      const int a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
      mesh.Faces.Add({ a, b, c });
      mesh.Faces.Add({ a, c, d });
    }
  }
  return mesh;
}

void Run(benchmark::State& state, const cm::SurfaceMesh& mesh, double areaBalance = 0.0)
{
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  cm::BoundaryQuadOptions options;
  options.TargetQuadCount = 4000;
  options.AreaBalance = areaBalance;
  for (auto _ : state)
  {
    cm::BoundaryQuadMesh result;
    std::string error;
    if (!cm::ComputeBoundaryQuads(mesh, topology, options, result, error))
    {
      state.SkipWithError(error.c_str());
      break;
    }
    state.counters["quads"] = static_cast<double>(result.Quads.size());
    state.counters["corners"] = static_cast<double>(result.Corners.size());
    state.counters["polygon"] = result.PolygonMap ? 1.0 : 0.0;
    state.counters["corner_cones"] = result.CornerCones ? 1.0 : 0.0;
    state.counters["folded"] = result.FoldedQuads;
    state.counters["balance_steps"] = result.AreaBalanceIterations;
  }
  state.counters["vertices"] = mesh.NumberOfPoints();
}

// The square mapped onto the unit disk by (x √(1 − y²/2), y √(1 − x²/2)) (smooth boundary), with bumps.
void BumpyDisk(benchmark::State& state)
{
  static const cm::SurfaceMesh disk = Grid(
    282, [](double, double) { return false; },
    [](double x, double y) {
      const double u = x * std::sqrt(1.0 - 0.5 * y * y), v = y * std::sqrt(1.0 - 0.5 * x * x);
      return Eigen::Vector3d(u, v, 0.2 * std::sin(3.0 * u) * std::sin(3.0 * v));
    });
  Run(state, disk);
}

// The same disk with a tall Gaussian bump (0.8 exp(−r²/0.08)), area-balanced (β = 1): the density-equalizing flow's
// cost on 80k vertices (what `cmesh quad` adds when it retries a disk whose conformal quads miss the bump).
void BumpyDiskBalanced(benchmark::State& state)
{
  static const cm::SurfaceMesh disk = Grid(
    282, [](double, double) { return false; },
    [](double x, double y) {
      const double u = x * std::sqrt(1.0 - 0.5 * y * y), v = y * std::sqrt(1.0 - 0.5 * x * x);
      return Eigen::Vector3d(u, v, 0.8 * std::exp(-(u * u + v * v) / 0.08));
    });
  Run(state, disk, 1.0);
}

// The L = [−1, 1]² without its upper right quarter, with bumps.
void BumpyLShape(benchmark::State& state)
{
  static const cm::SurfaceMesh shape = Grid(
    326, [](double x, double y) { return x > 0.0 && y > 0.0; },
    [](double x, double y) { return Eigen::Vector3d(x, y, 0.2 * std::sin(2.0 * x) * std::sin(2.0 * y)); });
  Run(state, shape);
}

// The plate [0, 4] × [0, 2] with two round holes (cmtest::PlateWithRoundHoles: 384 points per hole, 100 rings),
// stretched along each ray from its centre so that its rectangle becomes the ellipse through the rectangle's
// side midpoints (a smooth outer loop; the holes stay smooth), with bumps: 77k vertices.
void BumpyEllipticPlateWithRoundHoles(benchmark::State& state)
{
  static const cm::SurfaceMesh plate = [] {
    cm::SurfaceMesh mesh = cmtest::PlateWithRoundHoles(2, 0.45, 384, 100);
    for (Eigen::Vector3d& p : mesh.Points)
    {
      const double x = p.x() - 2.0, y = p.y() - 1.0, t = std::atan2(y, x);
      const double rectangle = 1.0 / std::max(std::abs(std::cos(t)) / 2.0, std::abs(std::sin(t)));
      const double ellipse = 1.0 / std::hypot(std::cos(t) / 2.0, std::sin(t));
      const double s = ellipse / rectangle;
      p = Eigen::Vector3d(2.0 + s * x, 1.0 + s * y, 0.0);
      p.z() = 0.1 * std::sin(3.0 * p.x()) * std::sin(3.0 * p.y());
    }
    return mesh;
  }();
  Run(state, plate);
}

// The torus of revolution (R = 2, r = 0.8) on a 400 × 200 grid with a hole (80k vertices): `square` removes the
// cells of |u| < 0.2, |v| < 0.5 (4 reflex corners: the corner cones of the double), else those within 0.35 of
// (2.8, 0, 0) (a jagged round hole whose steps are finer than a grid step: the symmetric forms of the double).
cm::SurfaceMesh TorusWithHole(bool square)
{
  const int nu = 400, nv = 200;
  auto at = [&](int i, int j) {
    const double u = 2.0 * M_PI * (i % nu) / nu, v = 2.0 * M_PI * (j % nv) / nv;
    return Eigen::Vector3d((2.0 + 0.8 * std::cos(v)) * std::cos(u), (2.0 + 0.8 * std::cos(v)) * std::sin(u),
      0.8 * std::sin(v));
  };
  cm::SurfaceMesh mesh;
  std::vector<int> id(nu * nv, -1);
  auto point = [&](const std::array<int, 2>& q) {
    int& p = id[(q[0] % nu) * nv + q[1] % nv];
    if (p < 0)
    {
      p = mesh.NumberOfPoints();
      mesh.Points.push_back(at(q[0], q[1]));
    }
    return p;
  };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const std::array<std::array<int, 2>, 4> q{ { { i, j }, { i + 1, j }, { i + 1, j + 1 }, { i, j + 1 } } };
      for (const auto& t : { std::array<int, 3>{ 0, 1, 2 }, std::array<int, 3>{ 0, 2, 3 } })
      {
        const Eigen::Vector3d c =
          (at(q[t[0]][0], q[t[0]][1]) + at(q[t[1]][0], q[t[1]][1]) + at(q[t[2]][0], q[t[2]][1])) / 3.0;
        const double u = std::atan2(c.y(), c.x()), v = std::atan2(c.z(), std::hypot(c.x(), c.y()) - 2.0);
        if (square ? std::abs(u) < 0.2 && std::abs(v) < 0.5 : (c - Eigen::Vector3d(2.8, 0.0, 0.0)).norm() < 0.35)
        {
          continue;
        }
        mesh.Faces.Add({ point(q[t[0]]), point(q[t[1]]), point(q[t[2]]) });
      }
    }
  }
  return mesh;
}

void TorusWithSquareHole(benchmark::State& state)
{
  static const cm::SurfaceMesh torus = TorusWithHole(true);
  Run(state, torus);
}

void TorusWithRoundHole(benchmark::State& state)
{
  static const cm::SurfaceMesh torus = TorusWithHole(false);
  Run(state, torus);
}

} // namespace

BENCHMARK(BumpyEllipticPlateWithRoundHoles)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BumpyDisk)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BumpyDiskBalanced)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BumpyLShape)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(TorusWithSquareHole)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(TorusWithRoundHole)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
