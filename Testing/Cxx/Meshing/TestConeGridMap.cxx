// cm::ComputeConeGridMap and the quad extraction on its atlas: quad meshes whose singular vertices are exactly the
// cones. The cube divisor on a sphere, a symmetric 3-3-5-5 divisor and the empty divisor on a torus of revolution;
// a single 3/5 pair on the torus, which no quad mesh has (seed 001), is refused.
#include "ConeGridMap.h"
#include "ConeQuads.h"
#include "MeshTopology.h"
#include "QuadExtraction.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace
{

struct Extracted
{
  cm::ConeGridMap Map;
  cm::QuadMesh Quads;
  cm::QuadMeshCheck Check;
};

// Computes the map and its quads; fails the test on an error.
Extracted QuadsOfCones(
  const cm::SurfaceMesh& mesh, const std::vector<cm::Cone>& cones, double targetQuads, double areaBalance = 0.0)
{
  Extracted out;
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  cm::ConeGridMapOptions options;
  options.TargetQuadCount = targetQuads;
  options.AreaBalance = areaBalance;
  std::string error;
  EXPECT_TRUE(cm::ComputeConeGridMap(mesh, topology, cones, options, out.Map, error)) << error;
  EXPECT_EQ(out.Map.InvertedFaces, 0);
  if (out.Map.InvertedFaces == 0 && error.empty())
  {
    EXPECT_TRUE(cm::ExtractQuads(mesh, topology, out.Map.Atlas, out.Quads, error)) << error;
    out.Check = cm::CheckQuadMesh(out.Quads);
  }
  return out;
}

// The quad mesh is a closed manifold with Gauss–Bonnet exact, and its singular points are exactly the cones, each
// of its valence, at the cone's vertex.
void ExpectSingularitiesAreTheCones(const cm::SurfaceMesh& mesh, const Extracted& x, const std::vector<cm::Cone>& cones)
{
  EXPECT_TRUE(x.Check.ClosedManifold) << x.Check.BoundaryEdges << " boundary, " << x.Check.NonManifoldEdges
                                      << " non-manifold edges, " << x.Check.BadVertexLinks << " bad links";
  EXPECT_EQ(x.Check.GaussBonnetResidual, 0);
  std::map<int, int> valenceAt;
  for (const cm::Cone& c : cones)
  {
    valenceAt[c.Vertex] = c.Valence;
  }
  int singular = 0;
  for (size_t p = 0; p < x.Quads.Points.size(); ++p)
  {
    if (x.Quads.Valence[p] != 4)
    {
      ++singular;
      ASSERT_GE(x.Quads.PointZero[p], 0) << "irregular point " << p << " is not a cone";
      const cm::Cone& cone = x.Map.Cones[x.Quads.PointZero[p]];
      EXPECT_EQ(x.Quads.Valence[p], cone.Valence);
      EXPECT_LT((x.Quads.Points[p] - mesh.Points[cone.Vertex]).norm(), 1e-12);
    }
  }
  EXPECT_EQ(singular, static_cast<int>(cones.size()));
  // The grid area is the quad count: every unit square of the charts is one quad.
  EXPECT_NEAR(x.Map.GridArea, static_cast<double>(x.Quads.Quads.size()), 1e-6);
}

std::vector<cm::Cone> Cones(const std::vector<std::pair<int, int>>& list)
{
  std::vector<cm::Cone> cones;
  for (const auto& [vertex, valence] : list)
  {
    cones.push_back({ vertex, valence });
  }
  return cones;
}

} // namespace

TEST(ConeGridMap, CubeDivisorOnASphereGivesAQuadMeshWithEightValenceThreeCorners)
{
  std::vector<int> corners;
  const cm::SurfaceMesh sphere = cmtest::CubedSphere(16, corners);
  std::vector<cm::Cone> cones;
  for (int c : corners)
  {
    cones.push_back({ c, 3 });
  }
  const Extracted x = QuadsOfCones(sphere, cones, 600.0);
  // The connection's holonomy around every vertex is its cone's curvature (0 elsewhere).
  EXPECT_LE(x.Map.VertexHolonomyError, 1e-9);
  ExpectSingularitiesAreTheCones(sphere, x, cones);
  EXPECT_NEAR(static_cast<double>(x.Quads.Quads.size()), 600.0, 60.0);
}

namespace
{

// Relative least-squares residual of the seamless fit before rounding.
double FitResidual(const cm::SurfaceMesh& mesh, const std::vector<cm::Cone>& cones, double targetQuads)
{
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  cm::ConeGridMapOptions options;
  options.TargetQuadCount = targetQuads;
  cm::ConeGridMap map;
  std::string error;
  EXPECT_TRUE(cm::ComputeConeGridMap(mesh, topology, cones, options, map, error)) << error;
  return map.FitResidual;
}

std::vector<cm::Cone> CubeCones(int n, cm::SurfaceMesh& sphere)
{
  std::vector<int> corners;
  sphere = cmtest::CubedSphere(n, corners);
  std::vector<cm::Cone> cones;
  for (int c : corners)
  {
    cones.push_back({ c, 3 });
  }
  return cones;
}

// Cones on the torus (3, 1) at fixed fractions of the parameter grid, on the 2n × n grid.
std::vector<cm::Cone> TorusCones(int n, const std::vector<std::array<double, 3>>& list, cm::SurfaceMesh& torus)
{
  const int nu = 2 * n, nv = n;
  torus = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  std::vector<cm::Cone> cones;
  for (const auto& [i, j, k] : list)
  {
    const int a = static_cast<int>(std::lround(i * nu)), b = static_cast<int>(std::lround(j * nv));
    cones.push_back({ ((a + nu) % nu) * nv + (b + nv) % nv, static_cast<int>(k) });
  }
  return cones;
}

} // namespace

TEST(ConeGridMap, TheFrameAndScaleOfTheConeMetricAreIntegrable)
{
  // The target ∇(U, V) = s e^u (frame) is the differential of the flat metric's developing map: the seamless
  // least-squares fit matches it up to the discretization, so the residual shrinks under refinement (the
  // conformal factor has a log singularity at each cone: less than first order).
  cm::SurfaceMesh mesh;
  std::vector<cm::Cone> cones = CubeCones(8, mesh);
  const double cubeCoarse = FitResidual(mesh, cones, 600.0);
  cones = CubeCones(32, mesh);
  const double cubeFine = FitResidual(mesh, cones, 600.0);
  EXPECT_LE(cubeFine, 0.03);
  EXPECT_GE(cubeCoarse / cubeFine, 2.2) << cubeCoarse << " then " << cubeFine; // measured 0.065 → 0.025
  const std::vector<std::array<double, 3>> symmetric{ { 0.125, 5.0 / 32, 3 }, { -0.125, -5.0 / 32, 3 },
    { 0.375, 12.0 / 32, 5 }, { -0.375, -12.0 / 32, 5 } };
  cones = TorusCones(32, symmetric, mesh);
  const double torusCoarse = FitResidual(mesh, cones, 2000.0);
  cones = TorusCones(96, symmetric, mesh);
  const double torusFine = FitResidual(mesh, cones, 2000.0);
  EXPECT_LE(torusFine, 0.02);
  EXPECT_GE(torusCoarse / torusFine, 2.0) << torusCoarse << " then " << torusFine; // measured 0.041 → 0.017
}

TEST(ConeGridMap, AThreeFivePairOnATorusHasNoSeamlessMap)
{
  // No quad mesh of a torus has a single valence-3 and a single valence-5 vertex (seed 001): the holonomy of the
  // pair's flat metric is not in quarter turns, so no frame field with these cones is integrable. The fit stays
  // far from its target at every resolution, and the rounded map folds.
  const std::vector<std::array<double, 3>> pair{ { 0.0, 0.0, 3 }, { 0.25, 0.25, 5 } };
  for (int n : { 32, 64 })
  {
    cm::SurfaceMesh torus;
    const std::vector<cm::Cone> cones = TorusCones(n, pair, torus);
    const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
    cm::ConeGridMapOptions options;
    options.TargetQuadCount = 2000.0;
    cm::ConeGridMap map;
    std::string error;
    if (cm::ComputeConeGridMap(torus, topology, cones, options, map, error))
    {
      EXPECT_GE(map.FitResidual, 0.2) << n; // measured 0.28 at both
      EXPECT_GT(map.InvertedFaces, 0) << n;
    }
    else
    {
      EXPECT_NE(error.find("no quad mesh"), std::string::npos) << error;
    }
  }
}

TEST(ConeQuads, ConesWithoutAQuadMeshFailWithinTheWorkBound)
{
  // The lone 3/5 pair folds on every attempt, so every attempt is made that the work bound allows: each grid map
  // charges its vertices times its factorizations, and none starts whose most work (2 + StiffeningIterations
  // factorizations) would exceed the bound.
  cm::SurfaceMesh torus;
  cm::ConeQuadsOptions options;
  options.TargetQuadCount = 2000.0;
  options.Cones = TorusCones(32, { { 0.0, 0.0, 3 }, { 0.25, 0.25, 5 } }, torus);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const double vertices = torus.NumberOfPoints();
  const double mostPerMap = (2 + cm::ConeGridMapOptions().StiffeningIterations) * vertices;
  cm::ConeQuadsResult result;
  std::string error;
  EXPECT_FALSE(cm::QuadMeshFromCones(torus, topology, options, result, error));
  EXPECT_GE(result.Attempts, 2) << error;
  EXPECT_LE(result.WorkUsed, options.WorkPerVertex * vertices + options.WorkFloor);
  // Room for one map's most work only: the first map (folding, so stiffened) leaves too little for a second.
  options.WorkPerVertex = mostPerMap / vertices + 1.0;
  options.WorkFloor = 0.0;
  EXPECT_FALSE(cm::QuadMeshFromCones(torus, topology, options, result, error));
  EXPECT_EQ(result.Attempts, 1);
  EXPECT_TRUE(result.WorkBoundReached);
  EXPECT_NE(error.find("the work bound was reached"), std::string::npos) << error;
  options.WorkPerVertex = 0.0;
  EXPECT_FALSE(cm::QuadMeshFromCones(torus, topology, options, result, error));
  EXPECT_NE(error.find("WorkPerVertex"), std::string::npos) << error;
}

TEST(ConeGridMap, SymmetricThreeFiveDivisorOnATorus)
{
  const int nu = 64, nv = 32;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  const auto cones = Cones({ { id(8, 5), 3 }, { id(-8, -5), 3 }, { id(24, 12), 5 }, { id(-24, -12), 5 } });
  const Extracted x = QuadsOfCones(torus, cones, 2000.0);
  EXPECT_LE(x.Map.VertexHolonomyError, 1e-9);
  ExpectSingularitiesAreTheCones(torus, x, cones);
  EXPECT_NEAR(static_cast<double>(x.Quads.Quads.size()), 2000.0, 200.0);
}

TEST(ConeGridMap, TorusWithoutConesGivesARegularGrid)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, 48, 24);
  const Extracted x = QuadsOfCones(torus, {}, 800.0);
  EXPECT_LE(x.Map.MaxFrameMismatch, 1e-9); // the torus of revolution's flat metric has trivial holonomy
  ExpectSingularitiesAreTheCones(torus, x, {});
  EXPECT_NEAR(static_cast<double>(x.Quads.Quads.size()), 800.0, 80.0);
}

namespace
{

// ln(95th / 5th percentile) of the quads' surface areas (each quad as two triangles).
double QuadAreaSpread(const cm::QuadMesh& quads)
{
  std::vector<double> areas;
  for (const auto& q : quads.Quads)
  {
    const auto& p = quads.Points;
    areas.push_back(0.5 * ((p[q[1]] - p[q[0]]).cross(p[q[2]] - p[q[0]]).norm() +
      (p[q[2]] - p[q[0]]).cross(p[q[3]] - p[q[0]]).norm()));
  }
  std::sort(areas.begin(), areas.end());
  return std::log(areas[areas.size() * 95 / 100] / areas[areas.size() * 5 / 100]);
}

} // namespace

TEST(ConeQuads, PlacedConesEvenTheQuadSizesOfAFatTorus)
{
  // Without cones the flat metric of the torus (3, 1.8) stretches the outer equator 16× against the inner one in
  // area, and so do the quads of its grid. Placed valence-3/5 pairs change the resolution where it spreads: the
  // quads' areas spread less, every irregular vertex is a cone, and the quads pass the gate. The vertices are
  // jittered along the torus: on the exact grid, ties between symmetric vertices decide the placement, and one
  // of its outcomes (at unit scale) gives a map that folds next to a cone (Documentation/ConeMetric.md §6).
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.8, 96, 48, 0.1);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const Extracted plain = QuadsOfCones(torus, {}, 2000.0);
  ASSERT_TRUE(plain.Check.ClosedManifold);
  cm::ConeQuadsOptions options;
  options.TargetQuadCount = 2000.0;
  cm::ConeQuadsResult result;
  std::string error;
  ASSERT_TRUE(cm::QuadMeshFromCones(torus, topology, options, result, error)) << error;
  EXPECT_TRUE(result.Placed);
  EXPECT_TRUE(result.Gate.Passed) << result.Gate.Reason;
  EXPECT_GE(result.Cones.size(), 2u);
  int irregular = 0;
  for (size_t p = 0; p < result.Quads.Valence.size(); ++p)
  {
    if (result.Quads.Valence[p] != 4)
    {
      ++irregular;
      ASSERT_GE(result.Quads.PointZero[p], 0);
      EXPECT_EQ(result.Quads.Valence[p], result.Cones[result.Quads.PointZero[p]].Valence);
    }
  }
  EXPECT_EQ(irregular, static_cast<int>(result.Cones.size()));
  EXPECT_NEAR(static_cast<double>(result.Quads.Quads.size()), 2000.0, 200.0);
  const double spreadPlain = QuadAreaSpread(plain.Quads), spreadCones = QuadAreaSpread(result.Quads);
  EXPECT_LE(spreadCones, 0.7 * spreadPlain) << spreadPlain << " without cones, " << spreadCones << " with";
}

TEST(ConeGridMap, AreaBalanceEvensTheQuadSizesOfAFatTorusWithoutCones)
{
  // The same fat torus with no cone at all. Its flat metric's quads have sides ∝ ρ = R + r cos φ (the distance to
  // the axis) both ways, so their areas ∝ ρ². With the target scale e^{(1 − b) u} = ρ^{b − 1} the map is no longer
  // conformal, but every parallel still carries the same number of quads (no cone can change that): only the
  // spacing along the meridians follows the target, and the areas become ∝ ρ · ρ^{1 − b}. Their log spread is
  // then (2 − b)/2 of the conformal one. The quads stay the torus grid with no singular point, in the count asked
  // for; an area balance outside [0, 1] is refused.
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.8, 96, 48, 0.1);
  const Extracted plain = QuadsOfCones(torus, {}, 2000.0);
  const Extracted balanced = QuadsOfCones(torus, {}, 2000.0, 0.6);
  ExpectSingularitiesAreTheCones(torus, plain, {});
  ExpectSingularitiesAreTheCones(torus, balanced, {});
  EXPECT_NEAR(static_cast<double>(balanced.Quads.Quads.size()), 2000.0, 200.0);
  const double spreadPlain = QuadAreaSpread(plain.Quads), spreadBalanced = QuadAreaSpread(balanced.Quads);
  EXPECT_GE(spreadPlain, 2.0);
  EXPECT_NEAR(spreadBalanced / spreadPlain, (2.0 - 0.6) / 2.0, 0.03) << spreadPlain << " conformal, "
                                                                    << spreadBalanced << " balanced";
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  cm::ConeGridMapOptions options;
  options.AreaBalance = 1.5;
  cm::ConeGridMap map;
  std::string error;
  EXPECT_FALSE(cm::ComputeConeGridMap(torus, topology, {}, options, map, error));
  EXPECT_NE(error.find("area balance"), std::string::npos) << error;
}

TEST(ConeQuads, GivenConesAreUsedAndInvalidDivisorsRefused)
{
  const int nu = 64, nv = 32;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  cm::ConeQuadsOptions options;
  options.TargetQuadCount = 2000.0;
  options.Cones = Cones({ { id(8, 5), 3 }, { id(-8, -5), 3 }, { id(24, 12), 5 }, { id(-24, -12), 5 } });
  cm::ConeQuadsResult result;
  std::string error;
  ASSERT_TRUE(cm::QuadMeshFromCones(torus, topology, options, result, error)) << error;
  EXPECT_FALSE(result.Placed);
  ASSERT_EQ(result.Cones.size(), 4u);
  for (size_t p = 0; p < result.Quads.Valence.size(); ++p)
  {
    if (result.Quads.PointZero[p] >= 0)
    {
      EXPECT_LT((result.Quads.Points[p] - torus.Points[result.Cones[result.Quads.PointZero[p]].Vertex]).norm(), 1e-12);
    }
  }
  options.Cones.pop_back(); // Σ (4 − k) = 1 ≠ 4χ = 0
  EXPECT_FALSE(cm::QuadMeshFromCones(torus, topology, options, result, error));
  EXPECT_NE(error.find("Gauss-Bonnet"), std::string::npos) << error;
}
