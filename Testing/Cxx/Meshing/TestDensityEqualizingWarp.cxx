// The density-equalizing warp of a disk's rectangle (BoundaryQuadsDensity.cxx, the area balancing of
// vtkQuadFromBoundaryMap): a flow that carries each face's mass to where the density is even. Checked on maps whose
// equalized warp is known in closed form, and for what the lattice needs: points on a side stay on it, the corners
// stay, and the pulled-back lattice is injective.
#include "BoundaryQuadsSteps.h"
#include "MeshTopology.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>

namespace
{

constexpr double Pi = 3.14159265358979323846;

struct GridMap
{
  cm::MeshTopology Topology;
  std::vector<Eigen::Vector2d> Map;
  std::array<std::vector<char>, 2> Fixed; // x held on the vertical sides, y on the horizontal ones
};

/// The rectangle [0, w] × [0, h] as an nx × ny grid of split squares, mapped onto itself.
GridMap RectangleGrid(double w, double h, int nx, int ny)
{
  cm::FaceList faces;
  std::vector<Eigen::Vector2d> map;
  std::array<std::vector<char>, 2> fixed;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      map.emplace_back(w * i / nx, h * j / ny);
      fixed[0].push_back(i == 0 || i == nx);
      fixed[1].push_back(j == 0 || j == ny);
    }
  }
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const int a = j * (nx + 1) + i;
      faces.Add({ a, a + 1, a + nx + 2 });
      faces.Add({ a, a + nx + 2, a + nx + 1 });
    }
  }
  return { cm::MeshTopology(static_cast<int>(map.size()), faces), map, fixed };
}

/// The surface: the grid's points moved by `surface` (the map stays the identity of the rectangle).
std::vector<Eigen::Vector3d> Surface(const GridMap& grid, const std::function<Eigen::Vector3d(double, double)>& surface)
{
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector2d& x : grid.Map)
  {
    points.push_back(surface(x.x(), x.y()));
  }
  return points;
}

/// The lattice (i / n) w × (j / m) h with the coordinates held on the sides.
void Lattice(double w, double h, int n, int m, std::vector<Eigen::Vector2d>& x, std::vector<std::array<bool, 2>>& held)
{
  for (int j = 0; j <= m; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      x.emplace_back(w * i / n, h * j / m);
      held.push_back({ i == 0 || i == n, j == 0 || j == m });
    }
  }
}

} // namespace

// Surface area = map area everywhere: the density is even from the start, and the warp is the identity.
TEST(DensityEqualizingWarp, EvenDensityIsTheIdentity)
{
  const GridMap grid = RectangleGrid(2.0, 1.0, 40, 20);
  const auto points = Surface(grid, [](double x, double y) { return Eigen::Vector3d(x, y, 0.0); });
  cm::boundaryquads::DensityEqualizingWarp warp;
  std::string error;
  ASSERT_TRUE(warp.Build(grid.Topology.GetFaces(), points, grid.Map, grid.Fixed, 1.0, {}, error)) << error;
  std::vector<Eigen::Vector2d> x;
  std::vector<std::array<bool, 2>> held;
  Lattice(2.0, 1.0, 17, 9, x, held);
  const std::vector<Eigen::Vector2d> before = x;
  warp.Pullback(x, held);
  for (size_t i = 0; i < x.size(); ++i)
  {
    EXPECT_LT((x[i] - before[i]).norm(), 1e-10);
  }
}

// A surface stretched along x by X(x) = x + a (w / π) sin(π x / w): its density over the map is ρ(x) = X'(x) =
// 1 + a cos(π x / w), between 1 − a and 1 + a. Equalizing it is the 1-D cartogram: the mass left of x, X(x), becomes
// the map length left of Φ(x), so Φ = X, and the pulled-back lattice satisfies X(Φ⁻¹(q)) = q; y does not move.
TEST(DensityEqualizingWarp, EqualizesTheCumulativeMassOfAStretch)
{
  const double w = 2.0, a = 0.6;
  auto stretch = [&](double x) { return x + a * w / Pi * std::sin(Pi * x / w); };
  const GridMap grid = RectangleGrid(w, 1.0, 80, 40);
  const auto points = Surface(grid, [&](double x, double y) { return Eigen::Vector3d(stretch(x), y, 0.0); });
  for (const double balance : { 1.0, 0.5 })
  {
    cm::boundaryquads::DensityEqualizingWarp warp;
    std::string error;
    ASSERT_TRUE(warp.Build(grid.Topology.GetFaces(), points, grid.Map, grid.Fixed, balance, {}, error)) << error;
    std::vector<Eigen::Vector2d> x;
    std::vector<std::array<bool, 2>> held;
    Lattice(w, 1.0, 20, 10, x, held);
    const std::vector<Eigen::Vector2d> q = x;
    warp.Pullback(x, held);
    // Balance β equalizes the mass ρ^β: Φ is the cumulative of ρ^β, normalized to w (midpoint rule, fine enough).
    std::vector<double> cumulative(2001, 0.0);
    for (int k = 1; k <= 2000; ++k)
    {
      const double s = w * (k - 0.5) / 2000;
      cumulative[k] = cumulative[k - 1] + std::pow(1.0 + a * std::cos(Pi * s / w), balance) * w / 2000;
    }
    auto phi = [&](double s) {
      const double at = std::clamp(s / w * 2000, 0.0, 1999.999);
      const int k = static_cast<int>(at);
      return (cumulative[k] + (at - k) * (cumulative[k + 1] - cumulative[k])) * w / cumulative.back();
    };
    double worstX = 0.0, worstY = 0.0;
    for (size_t i = 0; i < x.size(); ++i)
    {
      worstX = std::max(worstX, std::abs(phi(x[i].x()) - q[i].x()));
      worstY = std::max(worstY, std::abs(x[i].y() - q[i].y()));
    }
    std::cout << "balance " << balance << ": |Phi(pullback(q)) - q| <= " << worstX << " in x (of " << w
              << "), " << worstY << " in y, " << warp.NumberOfSteps() << " steps\n";
    EXPECT_LT(worstX, 1e-3 * w); // measured 1.6e-4 w (β = 1), 0.7e-4 w (β = 0.5)
    EXPECT_LT(worstY, 1e-9);
  }
}

// A tall narrow spike of density (a protrusion 400 times denser than the rest): points on a side stay on it, the
// corners stay, every lattice cell keeps its orientation, and the lattice gathers at the spike.
TEST(DensityEqualizingWarp, KeepsSidesCornersAndOrientation)
{
  const double w = 1.5;
  const GridMap grid = RectangleGrid(w, 1.0, 90, 60);
  const Eigen::Vector2d centre(0.6, 0.4);
  // Scaling the surface's xy by s(r) about the centre multiplies areas by about s²; s = 20 inside r < 0.02.
  const auto points = Surface(grid, [&](double x, double y) {
    const Eigen::Vector2d d = Eigen::Vector2d(x, y) - centre;
    const double s = 1.0 + 19.0 * std::exp(-d.squaredNorm() / (2 * 0.02 * 0.02));
    const Eigen::Vector2d p = centre + s * d;
    return Eigen::Vector3d(p.x(), p.y(), 0.0);
  });
  cm::boundaryquads::DensityEqualizingWarp warp;
  std::string error;
  ASSERT_TRUE(warp.Build(grid.Topology.GetFaces(), points, grid.Map, grid.Fixed, 1.0, {}, error)) << error;
  const int n = 45, m = 30;
  std::vector<Eigen::Vector2d> x;
  std::vector<std::array<bool, 2>> held;
  Lattice(w, 1.0, n, m, x, held);
  const std::vector<Eigen::Vector2d> q = x;
  warp.Pullback(x, held);
  int near = 0, inverted = 0;
  for (size_t i = 0; i < x.size(); ++i)
  {
    for (int c = 0; c < 2; ++c)
    {
      if (held[i][c])
      {
        EXPECT_EQ(x[i][c], q[i][c]);
      }
    }
    EXPECT_TRUE(x[i].x() >= 0.0 && x[i].x() <= w && x[i].y() >= 0.0 && x[i].y() <= 1.0);
    near += (x[i] - centre).norm() < 0.05 ? 1 : 0;
  }
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const Eigen::Vector2d& p = x[j * (n + 1) + i];
      const Eigen::Vector2d& r = x[j * (n + 1) + i + 1];
      const Eigen::Vector2d& s = x[(j + 1) * (n + 1) + i + 1];
      const Eigen::Vector2d& t = x[(j + 1) * (n + 1) + i];
      inverted += cm::boundaryquads::Cross2(r - p, s - p) > 0.0 && cm::boundaryquads::Cross2(s - p, t - p) > 0.0 ? 0 : 1;
    }
  }
  // Without the warp, the disk r < 0.05 holds π 0.05² / 1.5 ≈ 0.5% of the lattice points (≈ 7); its mass is
  // about a third of the total, so the equalized lattice puts a comparable share there.
  std::cout << near << " of " << x.size() << " lattice points within 0.05 of the spike, " << inverted
            << " inverted cells, " << warp.NumberOfSteps() << " steps\n";
  EXPECT_EQ(inverted, 0);
  EXPECT_GT(near, 100);
}

// The annulus's flat cylinder is periodic in y: a surface stretched along y by Y(y) = y + a sin(2π y) / (2π) has
// the density ρ(y) = 1 + a cos(2π y), with its maximum at y = 0 ≡ 1, across the seam. The periodic flow is the 1-D
// cartogram around the circle, Φ = Y (symmetric about y = 0, so not turned): Y(Φ⁻¹(q)) = q mod 1; x does not move.
TEST(DensityEqualizingWarp, EqualizesAroundAPeriodicDirection)
{
  const double a = 0.6;
  auto stretch = [&](double y) { return y + a / (2.0 * Pi) * std::sin(2.0 * Pi * y); };
  const GridMap grid = RectangleGrid(0.5, 1.0, 20, 80);
  const auto points = Surface(grid, [&](double x, double y) { return Eigen::Vector3d(x, stretch(y), 0.0); });
  std::array<std::vector<char>, 2> fixed{ grid.Fixed[0], std::vector<char>(grid.Map.size(), 0) };
  cm::boundaryquads::DensityFlowOptions options;
  options.PeriodY = 1.0;
  cm::boundaryquads::DensityEqualizingWarp warp;
  std::string error;
  ASSERT_TRUE(warp.Build(grid.Topology.GetFaces(), points, grid.Map, fixed, 1.0, options, error)) << error;
  std::vector<Eigen::Vector2d> x;
  std::vector<std::array<bool, 2>> held;
  for (int j = 0; j < 20; ++j)
  {
    for (int i = 0; i <= 5; ++i)
    {
      x.emplace_back(0.5 * i / 5, j / 20.0);
      held.push_back({ i == 0 || i == 5, false });
    }
  }
  const std::vector<Eigen::Vector2d> q = x;
  warp.Pullback(x, held);
  double worstY = 0.0, worstX = 0.0;
  for (size_t i = 0; i < x.size(); ++i)
  {
    EXPECT_TRUE(x[i].y() >= 0.0 && x[i].y() < 1.0);
    const double d = stretch(x[i].y()) - q[i].y();
    worstY = std::max(worstY, std::abs(d - std::round(d)));
    worstX = std::max(worstX, std::abs(x[i].x() - q[i].x()));
  }
  std::cout << "periodic: |Y(pullback(q)) - q| <= " << worstY << " mod 1, x moved " << worstX << ", "
            << warp.NumberOfSteps() << " steps\n";
  EXPECT_LT(worstY, 1e-3);
  EXPECT_LT(worstX, 1e-9);
}
