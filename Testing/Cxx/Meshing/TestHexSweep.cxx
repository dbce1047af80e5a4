// The hex sweep of solid tori (pure C++ core): analytic torus grids and the whole chain one-form → Strebel
// (Meridians) → sweepable quads → sweep, with the invariants of DESIGN.md §4.7 and issue 5.
#include "HexSweep.h"
#include "MeshValidation.h"
#include "QuadMeshing.h"
#include "StrebelQuads.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <set>

namespace
{

// Structured quad torus of revolution: M points around the tube (meridians), N around the z axis; after one turn
// around z the meridian index shifts by `twist`, and the quads are outward oriented.
cm::SurfaceMesh TorusGrid(double R, double r, int m, int n, int twist = 0)
{
  cm::SurfaceMesh mesh;
  for (int j = 0; j < n; ++j)
  {
    for (int p = 0; p < m; ++p)
    {
      const double phi = 2.0 * M_PI * j / n;
      const double theta = 2.0 * M_PI * (p + static_cast<double>(twist) * j / n) / m;
      mesh.Points.emplace_back((R + r * std::cos(theta)) * std::cos(phi), (R + r * std::cos(theta)) * std::sin(phi),
        r * std::sin(theta));
    }
  }
  auto id = [&](int j, int p) {
    if (j == n)
    {
      j = 0;
      p += twist;
    }
    return j * m + ((p % m) + m) % m;
  };
  for (int j = 0; j < n; ++j)
  {
    for (int p = 0; p < m; ++p)
    {
      // Outward: (∂/∂φ) × (∂/∂θ) points out of the tube.
      mesh.Faces.Add({ id(j, p), id(j + 1, p), id(j + 1, p + 1), id(j, p + 1) });
    }
  }
  return mesh;
}

cm::HexSweepResult Sweep(const cm::SurfaceMesh& quads, cm::HexSweepStatus expected = cm::HexSweepStatus::Ok,
  std::string* message = nullptr, const cm::HexSweepOptions& options = {})
{
  cm::HexSweepResult result;
  std::string error;
  const cm::HexSweepStatus status = cm::SweepHexMesh(quads, options, result, error);
  EXPECT_EQ(static_cast<int>(status), static_cast<int>(expected)) << error;
  if (message)
  {
    *message = error;
  }
  return result;
}

// Every hex valid (8 distinct vertices), the mesh connected through shared faces.
void ExpectValidConnectedHexes(const cm::HexMesh& mesh)
{
  constexpr int faces[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 },
    { 3, 0, 4, 7 } };
  std::map<std::array<int, 4>, std::vector<int>> faceHexes;
  for (int h = 0; h < static_cast<int>(mesh.Hexes.size()); ++h)
  {
    std::set<int> distinct(mesh.Hexes[h].begin(), mesh.Hexes[h].end());
    ASSERT_EQ(distinct.size(), 8u) << "hex " << h;
    for (const auto& f : faces)
    {
      std::array<int, 4> key{ mesh.Hexes[h][f[0]], mesh.Hexes[h][f[1]], mesh.Hexes[h][f[2]], mesh.Hexes[h][f[3]] };
      std::sort(key.begin(), key.end());
      faceHexes[key].push_back(h);
    }
  }
  std::vector<std::vector<int>> adjacent(mesh.Hexes.size());
  for (const auto& [key, hexes] : faceHexes)
  {
    ASSERT_LE(hexes.size(), 2u);
    if (hexes.size() == 2)
    {
      adjacent[hexes[0]].push_back(hexes[1]);
      adjacent[hexes[1]].push_back(hexes[0]);
    }
  }
  std::vector<char> seen(mesh.Hexes.size(), 0);
  std::vector<int> stack{ 0 };
  seen[0] = 1;
  size_t reached = 1;
  while (!stack.empty())
  {
    const int h = stack.back();
    stack.pop_back();
    for (int g : adjacent[h])
    {
      if (!seen[g])
      {
        seen[g] = 1;
        ++reached;
        stack.push_back(g);
      }
    }
  }
  EXPECT_EQ(reached, mesh.Hexes.size()) << "the hex mesh is not connected";
}

} // namespace

TEST(HexSweep, AnalyticTorusGrid)
{
  const double R = 2.0, r = 0.7;
  const cm::SurfaceMesh quads = TorusGrid(R, r, 24, 64);
  const cm::HexSweepResult result = Sweep(quads);
  EXPECT_EQ(result.Structure.LeafEdges, 24);
  EXPECT_EQ(result.Structure.Rows, 64);
  EXPECT_EQ(result.Structure.Twist, 0);
  EXPECT_TRUE(result.BoundaryMatchesInput);
  EXPECT_TRUE(cm::BoundaryEqualsQuads(result.Mesh, quads));
  EXPECT_EQ(result.Inverted, 0);
  EXPECT_GE(result.MinCornerScaledJacobian, 0.5);
  ExpectValidConnectedHexes(result.Mesh);
  // The quad-mesh points are kept, id for id.
  for (int v = 0; v < quads.NumberOfPoints(); ++v)
  {
    ASSERT_EQ(result.Mesh.Points[v], quads.Points[v]);
  }
  // The trilinear hexes fill exactly the solid bounded by the bilinear quads, which is within 2% of the torus.
  EXPECT_NEAR(result.Volume, result.QuadSurfaceVolume, 1e-10 * result.QuadSurfaceVolume);
  const double torusVolume = 2.0 * M_PI * M_PI * R * r * r;
  EXPECT_NEAR(result.Volume, torusVolume, 0.02 * torusVolume);
  // O-grid: k × k block and rings of 4k quads per layer.
  EXPECT_EQ(result.BlockSize, 6);
  EXPECT_EQ(result.DiskQuads, 36 + result.Rings * 24);
  EXPECT_EQ(static_cast<int>(result.Mesh.Hexes.size()), 64 * result.DiskQuads);
  // The only singular edges are the block's 4 corners swept through the 64 rows (3 hexes around each); the
  // boundary, a torus grid, has none.
  EXPECT_EQ(result.SingularEdges.Interior, (std::map<int, int>{ { 3, 4 * 64 } }));
  EXPECT_TRUE(result.SingularEdges.Boundary.empty());
  EXPECT_EQ(result.SingularEdges.InteriorCount(), 256);
}

// Both placements (TetGen volumetric harmonic map, the default, and the structured grid's own harmonic map) meet
// the invariants on the analytic torus; the volumetric one used a tetrahedralization and located every vertex.
TEST(HexSweep, BothPlacementsOnTorusGrid)
{
  const cm::SurfaceMesh quads = TorusGrid(2.0, 0.7, 24, 64);
  for (const auto placement : { cm::HexSweepPlacement::VolumetricHarmonic, cm::HexSweepPlacement::GridHarmonic })
  {
    cm::HexSweepOptions options;
    options.Placement = placement;
    const cm::HexSweepResult result = Sweep(quads, cm::HexSweepStatus::Ok, nullptr, options);
    const bool volumetric = placement == cm::HexSweepPlacement::VolumetricHarmonic;
    EXPECT_TRUE(result.BoundaryMatchesInput);
    EXPECT_EQ(result.Inverted, 0);
    EXPECT_GE(result.MinCornerScaledJacobian, 0.5) << (volumetric ? "volumetric" : "grid");
    EXPECT_EQ(result.Tetrahedra > 0, volumetric);
    EXPECT_EQ(result.NotLocated, 0);
    EXPECT_NEAR(result.Volume, result.QuadSurfaceVolume, 1e-10 * result.QuadSurfaceVolume);
  }
}

TEST(HexSweep, TwistedTorusGridClosesAfterQuarterTurns)
{
  for (int twist : { 5, 10, 15 })
  {
    const cm::SurfaceMesh quads = TorusGrid(2.0, 0.7, 20, 60, twist);
    const cm::HexSweepResult result = Sweep(quads);
    EXPECT_EQ(result.Structure.Twist % 5, 0);
    EXPECT_TRUE(result.BoundaryMatchesInput) << "twist " << twist;
    EXPECT_EQ(result.Inverted, 0) << "twist " << twist;
    EXPECT_GE(result.MinCornerScaledJacobian, 0.5) << "twist " << twist;
    ExpectValidConnectedHexes(result.Mesh);
  }
}

TEST(HexSweep, RejectsUnsweepableInput)
{
  std::string message;
  // Odd meridians: no hex mesh exists at all (an odd cycle bounds in the solid).
  Sweep(TorusGrid(2.0, 0.7, 7, 30), cm::HexSweepStatus::InvalidInput, &message);
  EXPECT_NE(message.find("7 edges, not a multiple of 4"), std::string::npos) << message;
  EXPECT_NE(message.find("no hex mesh has this boundary"), std::string::npos) << message;
  // Even but not 4k: a hex mesh exists, but not by this sweep.
  Sweep(TorusGrid(2.0, 0.7, 10, 30), cm::HexSweepStatus::InvalidInput, &message);
  EXPECT_NE(message.find("not a multiple of 4"), std::string::npos) << message;
  EXPECT_EQ(message.find("no hex mesh has this boundary"), std::string::npos) << message;
  // A twist that is not a whole number of quarter turns.
  Sweep(TorusGrid(2.0, 0.7, 16, 40, 3), cm::HexSweepStatus::InvalidInput, &message);
  EXPECT_NE(message.find("twist by 3 edges"), std::string::npos) << message;
  // Flipped orientation.
  cm::SurfaceMesh flipped = TorusGrid(2.0, 0.7, 16, 40);
  cm::SurfaceMesh reversed;
  reversed.Points = flipped.Points;
  for (int f = 0; f < flipped.NumberOfFaces(); ++f)
  {
    reversed.Faces.Add({ flipped.Faces.Vertex(f, 3), flipped.Faces.Vertex(f, 2), flipped.Faces.Vertex(f, 1),
      flipped.Faces.Vertex(f, 0) });
  }
  Sweep(reversed, cm::HexSweepStatus::InvalidInput, &message);
  EXPECT_NE(message.find("oriented outward"), std::string::npos) << message;
}

TEST(HexSweep, RejectsOtherGenus)
{
  // A closed quad sphere (the cube's six faces).
  cm::SurfaceMesh cube;
  for (int i = 0; i < 8; ++i)
  {
    cube.Points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  }
  for (const auto& f : std::vector<std::array<int, 4>>{
         { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } })
  {
    cube.Faces.Add(f.begin(), f.end());
  }
  std::string message;
  Sweep(cube, cm::HexSweepStatus::InvalidInput, &message);
  EXPECT_NE(message.find("genus 0"), std::string::npos) << message;
}

TEST(HexSweep, WholeChainOnTorusOfRevolution)
{
  const double R = 2.0, r = 0.7;
  const cm::SurfaceMesh surface = cmtest::TorusOfRevolution(R, r, 120, 48);
  const cm::QuadMeshingResult quads = cmtest::StrebelQuads(surface, 3000, true);
  ASSERT_TRUE(quads.Check.ClosedManifold);
  EXPECT_EQ(quads.Map.LeafEdges % 4, 0);
  EXPECT_EQ(quads.Map.Twist % (quads.Map.LeafEdges / 4), 0);
  const cm::SurfaceMesh quadSurface = cmtest::QuadSurface(quads.Quads);
  const cm::HexSweepResult result = Sweep(quadSurface);
  EXPECT_EQ(result.Structure.LeafEdges, quads.Map.LeafEdges);
  EXPECT_EQ(result.Structure.Rows, quads.Map.Rows);
  EXPECT_TRUE(result.BoundaryMatchesInput);
  EXPECT_EQ(result.Inverted, 0);
  EXPECT_GE(result.MinCornerScaledJacobian, 0.5);
  ExpectValidConnectedHexes(result.Mesh);
  // Issue 5: the hexes fill the solid the input triangle surface encloses, within 2%.
  const double surfaceVolume = cm::EnclosedVolume(surface);
  EXPECT_NEAR(result.Volume, surfaceVolume, 0.02 * surfaceVolume);
  std::cout << "M " << result.Structure.LeafEdges << " rows " << result.Structure.Rows << " twist "
            << result.Structure.Twist << " hexes " << result.Mesh.Hexes.size() << " min SJ "
            << result.MinCornerScaledJacobian << " (before untangling "
            << result.MinCornerScaledJacobianBeforeUntangling << ") volume " << result.Volume << " / "
            << surfaceVolume << "\n";
}
