// The global untangling of hex meshes with a fixed boundary (Filters/Volume/HexUntangling.h) on structured grids of
// the unit cube whose interior is scrambled: the boundary is a valid cube, so a fold-free placement exists (the
// grid itself); the untangling must find one and never move a boundary point.
#include "HexMeshImprovement.h"
#include "HexUntangling.h"

#include <gtest/gtest.h>

#include <random>

namespace
{

// The n × n × n grid of [0, 1]³ with its boundary points first (ids below the returned count), VTK hex order.
int CubeGrid(int n, cm::HexMesh& mesh)
{
  std::vector<int> id((n + 1) * (n + 1) * (n + 1), -1);
  auto index = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  auto onBoundary = [n](int i, int j, int k) { return i == 0 || j == 0 || k == 0 || i == n || j == n || k == n; };
  mesh = cm::HexMesh();
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int k = 0; k <= n; ++k)
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
          if (onBoundary(i, j, k) == (pass == 0))
          {
            id[index(i, j, k)] = static_cast<int>(mesh.Points.size());
            mesh.Points.emplace_back(double(i) / n, double(j) / n, double(k) / n);
          }
  }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        mesh.Hexes.push_back({ id[index(i, j, k)], id[index(i + 1, j, k)], id[index(i + 1, j + 1, k)],
          id[index(i, j + 1, k)], id[index(i, j, k + 1)], id[index(i + 1, j, k + 1)], id[index(i + 1, j + 1, k + 1)],
          id[index(i, j + 1, k + 1)] });
      }
  int boundary = 0;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        boundary += onBoundary(i, j, k) ? 1 : 0;
  return boundary;
}

int Inverted(const cm::HexMesh& mesh)
{
  int inverted = 0;
  double smallest = 0.0;
  cm::HexQualityCensus(mesh, inverted, smallest);
  return inverted;
}

// Every interior point displaced at random by up to `amplitude` grid steps in each coordinate.
void Scramble(cm::HexMesh& mesh, int numFixed, int n, double amplitude, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-amplitude / n, amplitude / n);
  for (size_t v = numFixed; v < mesh.Points.size(); ++v)
  {
    mesh.Points[v] += Eigen::Vector3d(offset(random), offset(random), offset(random));
  }
}

TEST(HexUntangling, ScrambledGridIsUntangledWithItsBoundaryFixed)
{
  cm::HexMesh mesh;
  const int n = 8, numFixed = CubeGrid(n, mesh);
  Scramble(mesh, numFixed, n, 1.2, 7);
  const cm::HexMesh before = mesh;
  ASSERT_GT(Inverted(mesh), 50);
  cm::HexUntanglingStatistics statistics;
  EXPECT_TRUE(cm::UntangleHexMeshGlobally(mesh, numFixed, cm::HexUntanglingOptions(), statistics));
  EXPECT_EQ(statistics.InvertedBefore, Inverted(before));
  EXPECT_EQ(statistics.InvertedAfter, 0);
  EXPECT_EQ(Inverted(mesh), 0);
  for (int v = 0; v < numFixed; ++v)
  {
    ASSERT_EQ(mesh.Points[v], before.Points[v]) << "boundary point " << v << " moved";
  }
  // Fold-free cells of a fixed boundary fill exactly the cube.
  EXPECT_NEAR(cm::HexMeshVolume(mesh), 1.0, 1e-12);
}

// Every interior point collapsed onto the cube's centre: no interior corner has a positive determinant to start
// from, and the interior edges have length 0 (the local untangling measures its steps against the placement's
// edge lengths and barely moves here). The global descent moves all the points at once.
TEST(HexUntangling, CollapsedInteriorIsRebuilt)
{
  cm::HexMesh mesh;
  const int n = 6, numFixed = CubeGrid(n, mesh);
  for (size_t v = numFixed; v < mesh.Points.size(); ++v)
  {
    mesh.Points[v] = Eigen::Vector3d(0.5, 0.5, 0.5);
  }
  cm::HexUntanglingStatistics statistics;
  EXPECT_TRUE(cm::UntangleHexMeshGlobally(mesh, numFixed, cm::HexUntanglingOptions(), statistics));
  EXPECT_EQ(Inverted(mesh), 0);
  EXPECT_NEAR(cm::HexMeshVolume(mesh), 1.0, 1e-12);
}

// ImproveHexMesh runs it when its local untangling leaves inverted hexes: on a grid scrambled by up to 3 steps the
// local untangling leaves 229 of the 512 hexes inverted and the whole improvement without the global untangling 96;
// with it none.
TEST(HexUntangling, ImprovementFallsBackToTheGlobalUntangling)
{
  cm::HexMesh local, global;
  const int n = 8, numFixed = CubeGrid(n, local);
  Scramble(local, numFixed, n, 3.0, 11);
  global = local;
  const auto neighbours = cm::HexEdgeNeighbours(local);
  cm::HexImprovementOptions options;
  options.GlobalUntangling = 0;
  cm::HexImprovementStatistics localStatistics, globalStatistics;
  cm::ImproveHexMesh(local, numFixed, neighbours, options, localStatistics);
  options.GlobalUntangling = 1;
  cm::ImproveHexMesh(global, numFixed, neighbours, options, globalStatistics);
  std::cout << "local untangling leaves " << Inverted(local) << " inverted hexes; with the global one "
            << Inverted(global) << " (" << globalStatistics.Global.OuterIterations << " rounds, "
            << globalStatistics.Global.Ms << " ms)\n";
  EXPECT_GT(Inverted(local), 0);
  EXPECT_GT(globalStatistics.Global.InvertedBefore, 0); // what the local untangling left (229)
  EXPECT_EQ(Inverted(global), 0);
  EXPECT_NEAR(cm::HexMeshVolume(global), 1.0, 1e-12);
}

// A boundary that no interior placement can make valid: one boundary point pushed through the cube so that a
// corner made of boundary points only is inverted. The untangling reports failure, and the points it returns never
// have more inverted hexes than it was given; the boundary is untouched.
TEST(HexUntangling, ImpossibleBoundaryIsReportedAndNothingGetsWorse)
{
  cm::HexMesh mesh;
  const int n = 4, numFixed = CubeGrid(n, mesh);
  // The cube's corner (0, 0, 0) is boundary point 0; its hex's corner 0 is made of boundary points only.
  ASSERT_EQ(mesh.Points[0], Eigen::Vector3d(0.0, 0.0, 0.0));
  mesh.Points[0] = Eigen::Vector3d(0.4, 0.4, 0.4);
  Scramble(mesh, numFixed, n, 1.0, 3);
  const cm::HexMesh before = mesh;
  cm::HexUntanglingStatistics statistics;
  EXPECT_FALSE(cm::UntangleHexMeshGlobally(mesh, numFixed, cm::HexUntanglingOptions(), statistics));
  EXPECT_GT(statistics.InvertedAfter, 0);
  EXPECT_LE(Inverted(mesh), Inverted(before));
  EXPECT_EQ(Inverted(mesh), statistics.InvertedAfter);
  for (int v = 0; v < numFixed; ++v)
  {
    ASSERT_EQ(mesh.Points[v], before.Points[v]);
  }
}

} // namespace

namespace
{

// The whole improvement on a collapsed interior: every interior edge has length 0 in the placement, which gave the
// quality descent a step size of 0 whose halving never ended (a hang). Now the local phases skip those vertices and
// return; the global untangling rebuilds the interior.
TEST(HexUntangling, ImprovementOfACollapsedInteriorEnds)
{
  for (int global : { 0, 1 })
  {
    cm::HexMesh mesh;
    const int n = 6, numFixed = CubeGrid(n, mesh);
    for (size_t v = numFixed; v < mesh.Points.size(); ++v)
    {
      mesh.Points[v] = Eigen::Vector3d(0.5, 0.5, 0.5);
    }
    cm::HexImprovementOptions options;
    options.GlobalUntangling = global;
    cm::HexImprovementStatistics statistics;
    cm::ImproveHexMesh(mesh, numFixed, cm::HexEdgeNeighbours(mesh), options, statistics);
    EXPECT_LE(statistics.QualitySweeps, options.Sweeps);
    if (global == 1)
    {
      EXPECT_EQ(Inverted(mesh), 0);
      EXPECT_NEAR(cm::HexMeshVolume(mesh), 1.0, 1e-12);
    }
  }
}

} // namespace
