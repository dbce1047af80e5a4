// The integer grid map and the quad extraction (pure C++ core) on analytic tori: a torus of revolution has a
// holomorphic 1-form without zeros, so its Strebel quad mesh is a perfectly regular grid.
#include "MeshValidation.h"
#include "CubeMapQuads.h"
#include "QuadMeshing.h"
#include "QuadSurfaceRelaxation.h"
#include "SurfaceDistance.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

namespace
{

struct Case
{
  double R, r;
  int nu, nv;
  double jitter;
  int targetQuads;
};

cm::QuadMeshingResult Mesh(const cm::SurfaceMesh& mesh, const cm::QuadMeshingOptions& options)
{
  const cm::ValidationReport report = cm::ValidateSurface(mesh);
  EXPECT_FALSE(report.HasErrors()) << report.ErrorMessage();
  cm::QuadMeshingResult result;
  std::string error;
  EXPECT_TRUE(cm::QuadMeshFromSurface(mesh, *report.Topology, options, result, error)) << error;
  return result;
}

// Scaled Jacobian of a quad (the vtkMeshQuality definition: min over corners of the normalised corner
// Jacobian, with the corner normals compared to the quad's mean normal).
double ScaledJacobian(const std::array<Eigen::Vector3d, 4>& x)
{
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i)
  {
    normal += (x[(i + 1) % 4] - x[i]).cross(x[(i + 3) % 4] - x[i]);
  }
  normal.normalize();
  double worst = 1.0;
  for (int i = 0; i < 4; ++i)
  {
    const Eigen::Vector3d a = (x[(i + 1) % 4] - x[i]).normalized(), b = (x[(i + 3) % 4] - x[i]).normalized();
    worst = std::min(worst, a.cross(b).dot(normal));
  }
  return worst;
}

} // namespace

class TorusQuads : public ::testing::TestWithParam<Case>
{
};

TEST_P(TorusQuads, RegularClosedColorableGrid)
{
  const Case c = GetParam();
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(c.R, c.r, c.nu, c.nv, c.jitter);
  cm::QuadMeshingOptions options;
  options.TargetQuadCount = c.targetQuads;
  const cm::QuadMeshingResult result = Mesh(torus, options);
  const cm::QuadMesh& quads = result.Quads;
  const int n = static_cast<int>(quads.Quads.size());
  std::cout << "torus R=" << c.R << " r=" << c.r << " " << c.nu << "x" << c.nv << ": " << n << " quads (target "
            << c.targetQuads << "), scales " << result.Map.ScaleU << " " << result.Map.ScaleV << ", correction "
            << result.Map.RelativeCorrection << ", grid map " << result.GridMapMs << " ms, extraction "
            << result.ExtractionMs << " ms\n";
  EXPECT_TRUE(result.Zeros.empty());
  EXPECT_EQ(result.Map.InvertedFaces, 0);
  // The number of quads is the exact cup product of the integer periods.
  EXPECT_EQ(n, result.Map.GridArea);
  EXPECT_NEAR(n, c.targetQuads, 0.1 * c.targetQuads);
  for (int k : quads.Valence)
  {
    ASSERT_EQ(k, 4);
  }
  EXPECT_TRUE(result.Check.ClosedManifold);
  EXPECT_TRUE(result.Check.Colorable);
  EXPECT_EQ(result.Check.EulerCharacteristic, 0);
  EXPECT_EQ(result.Check.GaussBonnetResidual, 0);
  EXPECT_EQ(quads.Points.size() * 2, quads.Edges.size());
  double minJacobian = 1.0;
  for (const auto& q : quads.Quads)
  {
    minJacobian = std::min(minJacobian,
      ScaledJacobian({ quads.Points[q[0]], quads.Points[q[1]], quads.Points[q[2]], quads.Points[q[3]] }));
  }
  std::cout << "  min scaled Jacobian " << minJacobian << "\n";
  EXPECT_GE(minJacobian, 0.8);
  // Every quad vertex lies on the torus.
  for (const Eigen::Vector3d& x : quads.Points)
  {
    const double rho = std::hypot(x[0], x[1]);
    EXPECT_NEAR(std::hypot(rho - c.R, x[2]), c.r, 0.01 * c.r);
  }
}

INSTANTIATE_TEST_SUITE_P(Tori, TorusQuads,
  ::testing::Values(Case{ 2.0, 1.0, 60, 30, 0.0, 400 }, Case{ 2.0, 1.0, 120, 60, 0.0, 1500 },
    Case{ 2.0, 1.0, 96, 48, 0.3, 800 }, Case{ 3.0, 1.3, 96, 40, 0.0, 600 }, Case{ 3.0, 1.3, 150, 64, 0.25, 3000 }));

TEST(TorusQuads, EvenLeavesAndTargetEdgeLength)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 1.0, 90, 45, 0.2);
  cm::QuadMeshingOptions options;
  options.TargetEdgeLength = 0.27;
  options.EvenLeaves = true;
  const cm::QuadMeshingResult result = Mesh(torus, options);
  for (const auto& p : result.Map.GeneratorPeriods)
  {
    EXPECT_EQ(p[0] % 2, 0);
  }
  // Area of the torus 4π²Rr over the target edge length squared.
  const double target = 4.0 * M_PI * M_PI * 2.0 / (0.27 * 0.27);
  EXPECT_NEAR(static_cast<double>(result.Quads.Quads.size()), target, 0.1 * target);
  EXPECT_TRUE(result.Check.ClosedManifold);
  EXPECT_TRUE(result.Check.Colorable);
}

// Area balancing (IntegerGridMapOptions::AreaBalance) on a torus of revolution. The conformal quads have surface
// size ∝ ρ = R + r cos θ (the distance to the axis) in both directions, so their areas vary by
// ((R + r)/(R − r))². Every grid loop around the axis has the same number M of edges, so along those loops the
// edge length 2πρ/M cannot change; across them the balanced map is free, and the as-rigid-as-possible
// optimum spaces the loops evenly in arc length. The quad areas then vary only by (R + r)/(R − r). Everything
// combinatorial (the lattice, the quad count, the valences) is that of the conformal grid.
TEST(AreaBalance, TorusOfRevolutionAreasVaryLinearlyInRho)
{
  const double R = 2.0, r = 0.7;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(R, r, 120, 60, 0.2);
  cm::QuadMeshingOptions options;
  options.TargetQuadCount = 1500;
  const cm::QuadMeshingResult conformal = Mesh(torus, options);
  options.AreaBalance = 1.0;
  const cm::QuadMeshingResult balanced = Mesh(torus, options);

  auto areaSpread = [](const cm::QuadMesh& quads) {
    double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
    for (const auto& q : quads.Quads)
    {
      const Eigen::Vector3d d1 = quads.Points[q[2]] - quads.Points[q[0]];
      const Eigen::Vector3d d2 = quads.Points[q[3]] - quads.Points[q[1]];
      const double area = 0.5 * d1.cross(d2).norm();
      smallest = std::min(smallest, area);
      largest = std::max(largest, area);
    }
    return largest / smallest;
  };
  const double before = areaSpread(conformal.Quads), after = areaSpread(balanced.Quads);
  std::cout << "area spread conformal " << before << " (analytic " << std::pow((R + r) / (R - r), 2)
            << "), balanced " << after << " (analytic " << (R + r) / (R - r) << "), " << balanced.Map.AreaBalanceIterations
            << " iterations, distortion " << balanced.Map.AreaDistortionBefore << " -> "
            << balanced.Map.AreaDistortionAfter << ", " << balanced.Map.AreaBalanceMs << " ms\n";
  EXPECT_NEAR(before, std::pow((R + r) / (R - r), 2), 0.05 * std::pow((R + r) / (R - r), 2));
  EXPECT_NEAR(after, (R + r) / (R - r), 0.05 * (R + r) / (R - r));
  EXPECT_LT(balanced.Map.AreaDistortionAfter, 0.6 * balanced.Map.AreaDistortionBefore);
  EXPECT_GT(balanced.Map.AreaBalanceIterations, 0);

  // Same lattice, same quad count, still a fold-free regular grid.
  EXPECT_EQ(balanced.Map.GeneratorPeriods, conformal.Map.GeneratorPeriods);
  EXPECT_EQ(balanced.Map.GridArea, conformal.Map.GridArea);
  EXPECT_EQ(static_cast<long long>(balanced.Quads.Quads.size()), balanced.Map.GridArea);
  EXPECT_EQ(balanced.Map.InvertedFaces, 0);
  EXPECT_TRUE(balanced.Check.ClosedManifold);
  EXPECT_TRUE(balanced.Check.Colorable);
  EXPECT_EQ(balanced.Check.GaussBonnetResidual, 0);
  for (int k : balanced.Quads.Valence)
  {
    ASSERT_EQ(k, 4);
  }
}

// Balancing keeps the sweepable rounding: the same edges per leaf, rows and twist.
TEST(AreaBalance, KeepsTheSweepableLattice)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 0.7, 90, 45, 0.2);
  cm::QuadMeshingOptions options;
  options.TargetQuadCount = 900;
  options.Sweepable = true;
  const cm::QuadMeshingResult conformal = Mesh(torus, options);
  options.AreaBalance = 0.5;
  const cm::QuadMeshingResult balanced = Mesh(torus, options);
  EXPECT_EQ(balanced.Map.LeafEdges % 4, 0);
  EXPECT_EQ(balanced.Map.LeafEdges, conformal.Map.LeafEdges);
  EXPECT_EQ(balanced.Map.Rows, conformal.Map.Rows);
  EXPECT_EQ(balanced.Map.Twist, conformal.Map.Twist);
  EXPECT_EQ(balanced.Map.InvertedFaces, 0);
  EXPECT_TRUE(balanced.Check.ClosedManifold);
  // Half-way balancing changes less than full balancing would, but does reduce the spread.
  EXPECT_LT(balanced.Map.AreaDistortionAfter, balanced.Map.AreaDistortionBefore);
}

TEST(IntegerGridMap, ScalesForQuadCount)
{
  const auto s = cm::GridScalesForQuadCount(2.0, 800.0);
  EXPECT_EQ(s[1], 20.0);
  EXPECT_NEAR(s[0] * s[1] * 2.0, 800.0, 1e-9);
}

// The bucket-grid distance used for the Hausdorff check equals the brute-force minimum over all triangles, for
// points near, on and far from the surface (also outside the grid's box).
TEST(SurfaceDistance, GridMatchesBruteForce)
{
  const cm::SurfaceMesh mesh = cmtest::TorusOfRevolution(2.0, 0.7, 40, 20, 0.2);
  std::vector<std::array<int, 3>> triangles;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    triangles.push_back(cm::Triangle(mesh, f));
  }
  const cm::TriangleGrid grid(mesh.Points, triangles);
  std::vector<Eigen::Vector3d> samples;
  unsigned state = 12345u;
  auto uniform = [&state]() {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / static_cast<double>(1u << 24);
  };
  for (int i = 0; i < 400; ++i)
  {
    const double scale = i < 200 ? 3.2 : 8.0;
    samples.emplace_back(scale * (2 * uniform() - 1), scale * (2 * uniform() - 1), scale * (2 * uniform() - 1));
  }
  for (int v = 0; v < mesh.NumberOfPoints(); v += 7)
  {
    samples.push_back(mesh.Points[v]);
  }
  double worst = 0.0;
  for (const Eigen::Vector3d& p : samples)
  {
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& t : triangles)
    {
      brute = std::min(brute, cm::PointTriangleDistance2(p, mesh.Points[t[0]], mesh.Points[t[1]], mesh.Points[t[2]]));
    }
    EXPECT_NEAR(grid.Distance2(p), brute, 1e-12 * (1.0 + brute));
    worst = std::max(worst, brute);
  }
  int where = -1;
  EXPECT_NEAR(cm::MaxDistance(grid, samples, where), std::sqrt(worst), 1e-12);
  ASSERT_GE(where, 0);
  // A point-triangle distance against the closed form: above the interior, beyond an edge, beyond a vertex.
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_DOUBLE_EQ(cm::PointTriangleDistance2({ 0.2, 0.2, 0.5 }, a, b, c), 0.25);
  EXPECT_DOUBLE_EQ(cm::PointTriangleDistance2({ 0.5, -1.0, 0.0 }, a, b, c), 1.0);
  EXPECT_DOUBLE_EQ(cm::PointTriangleDistance2({ 2.0, 2.0, 0.0 }, a, b, c), 4.5);
}

TEST(SurfaceDistance, QuadsAreMeasuredAsTheirBilinearPatches)
{
  // The saddle z = x y over [0, 1]², finely triangulated, and the one quad with its four corners: the quad's
  // bilinear patch is that saddle, so both distances vanish up to the triangulation's own error (a 64-grid: its
  // chords are off the saddle by at most 1/(4·64²)). Split along a diagonal the quad would be 1/4 off at the
  // centre, and which diagonal would depend on the corner listed first; the measure must not.
  const int n = 64;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      const double x = double(i) / n, y = double(j) / n;
      points.emplace_back(x, y, x * y);
    }
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const int k = i * (n + 1) + j;
      triangles.push_back({ k, k + n + 1, k + n + 2 });
      triangles.push_back({ k, k + n + 2, k + 1 });
    }
  }
  const std::vector<Eigen::Vector3d> corners{ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 1 }, { 0, 1, 0 } };
  const double chordError = 1.0 / (4.0 * n * n);
  for (int first = 0; first < 4; ++first)
  {
    const std::array<int, 4> quad{ first, (first + 1) % 4, (first + 2) % 4, (first + 3) % 4 };
    const cm::QuadSurfaceDistances d = cm::MeasureQuadSurfaceDistances(points, triangles, corners, { quad });
    EXPECT_LE(d.QuadToSurface, chordError) << "first corner " << first;
    // The patch as 2·4² triangles is itself off the saddle by at most 1/(4·4²).
    EXPECT_LE(d.SurfaceToQuads, 1.0 / 64.0 + chordError) << "first corner " << first;
  }
  // A flat quad one unit above a flat square: both distances are exactly that unit, reached everywhere.
  const std::vector<Eigen::Vector3d> square{ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  const std::vector<Eigen::Vector3d> lifted{ { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  const cm::QuadSurfaceDistances flat =
    cm::MeasureQuadSurfaceDistances(square, { { 0, 1, 2 }, { 0, 2, 3 } }, lifted, { { 0, 1, 2, 3 } });
  EXPECT_NEAR(flat.QuadToSurface, 1.0, 1e-14);
  EXPECT_NEAR(flat.SurfaceToQuads, 1.0, 1e-14);
}

// Issue 17: scale. The same torus scaled by 1e-6 and 1e6 has the same conformal structure and must give the same
// quads: the same modulus τ, the same quad connectivity, and quad points that are the unit-scale points scaled.
TEST(Scale, TorusFormsAndQuadsAreScaleInvariant)
{
  const cm::SurfaceMesh unit = cmtest::TorusOfRevolution(2.0, 0.7, 64, 28, 0.1);
  cm::QuadMeshingOptions options;
  options.TargetQuadCount = 1500;
  const cm::QuadMeshingResult reference = Mesh(unit, options);
  ASSERT_FALSE(reference.Quads.Quads.empty());
  for (double scale : { 1e-6, 1e6 })
  {
    cm::SurfaceMesh scaled = unit;
    for (Eigen::Vector3d& p : scaled.Points)
    {
      p *= scale;
    }
    const cm::QuadMeshingResult result = Mesh(scaled, options);
    const double tauError = std::abs(result.Forms.Tau - reference.Forms.Tau) / std::abs(reference.Forms.Tau);
    std::cout << "scale " << scale << ": tau " << result.Forms.Tau << " (unit scale " << reference.Forms.Tau
              << ", relative difference " << tauError << "), " << result.Quads.Quads.size() << " quads\n";
    EXPECT_LT(tauError, 1e-9) << "scale " << scale;
    ASSERT_EQ(result.Quads.Quads, reference.Quads.Quads) << "scale " << scale;
    ASSERT_EQ(result.Quads.Points.size(), reference.Quads.Points.size());
    double worst = 0.0;
    for (size_t i = 0; i < result.Quads.Points.size(); ++i)
    {
      worst = std::max(worst, (result.Quads.Points[i] / scale - reference.Quads.Points[i]).norm());
    }
    EXPECT_LT(worst, 1e-9) << "scale " << scale << ": quad points differ from the scaled unit-scale points";
  }
}

// The validation gate (QuadMeshGate.h): what leaves the quad mesher passes it; each condition, broken on purpose,
// is caught with its reason.
TEST(QuadMeshGate, PassedByTheQuadsAndCatchesEachDefect)
{
  const cm::SurfaceMesh surface = cmtest::TorusOfRevolution(2.0, 0.7, 64, 28, 0.1);
  cm::QuadMeshingOptions options;
  options.TargetQuadCount = 1200;
  const cm::QuadMeshingResult result = Mesh(surface, options);
  ASSERT_FALSE(result.Quads.Quads.empty());
  EXPECT_TRUE(result.Gate.Passed) << result.Gate.Reason;
  EXPECT_EQ(result.Gate.FoldedCorners, 0);
  const cm::MeshTopology topology(surface.NumberOfPoints(), surface.Faces);
  const int chi = topology.EulerCharacteristic();
  auto gate = [&](const cm::QuadMesh& quads, const std::vector<cm::Zero>& zeros) {
    return cm::GateQuadMesh(surface, quads, cm::CheckQuadMesh(quads), zeros, chi);
  };
  // A quad turned over: no longer an oriented manifold.
  cm::QuadMesh flipped = result.Quads;
  std::reverse(flipped.Quads[0].begin(), flipped.Quads[0].end());
  const cm::QuadMeshGate notOriented = gate(flipped, result.Zeros);
  EXPECT_FALSE(notOriented.Passed);
  EXPECT_EQ(notOriented.Reason.rfind("the quads are not a closed oriented manifold", 0), 0u) << notOriented.Reason;
  // A zero the quads do not show (a torus form has none): the singularities are not the zeros.
  const cm::QuadMeshGate missing = gate(result.Quads, { cm::Zero{ 0, 1 } });
  EXPECT_FALSE(missing.Passed);
  EXPECT_EQ(missing.Reason, "the singular vertices (0, of total order 0) are not the zeros of the form (1, of total "
                            "order 1)");
  // A quad's first corner moved past the opposite one along the diagonal: the corners beside it turn over (their
  // normals now oppose the surface's), though every point still lies near the surface.
  cm::QuadMesh pushed = result.Quads;
  const std::array<int, 4> q = pushed.Quads[0];
  pushed.Points[q[0]] = pushed.Points[q[2]] + 0.5 * (pushed.Points[q[2]] - pushed.Points[q[0]]);
  const cm::QuadMeshGate folded = gate(pushed, result.Zeros);
  EXPECT_FALSE(folded.Passed);
  EXPECT_TRUE(folded.FoldedQuad[0]);
  EXPECT_GE(folded.FoldedCorners, 2);
  EXPECT_NE(folded.Reason.find("quads have a corner folded against the surface"), std::string::npos) << folded.Reason;
}

// A point of order −1 is an extremum of the discrete primitive, which no holomorphic form has; it is cancelled
// against the nearest positive zeros within the ring bound, and refused, with the vertex named, beyond it.
TEST(SpuriousZeros, OrderMinusOneCancelsAgainstTheNearestZero)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 0.7, 24, 12);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const std::array<int, 2> edge = topology.EdgeVertices(0);
  std::vector<cm::Zero> kept;
  int pairs = -1;
  std::string error;
  // A pair of total index 0 on one edge: nothing is left (a torus form has no zeros).
  ASSERT_TRUE(cm::CancelSpuriousZeros(topology, { { edge[0], -1 }, { edge[1], 1 } }, 2, kept, pairs, error));
  EXPECT_TRUE(kept.empty());
  EXPECT_EQ(pairs, 1);
  // A double zero beside it keeps one order; a zero elsewhere is untouched, and the total is kept.
  const int far = topology.EdgeVertices(topology.NumberOfEdges() / 2)[0];
  ASSERT_TRUE(cm::CancelSpuriousZeros(topology, { { edge[0], -1 }, { edge[1], 2 }, { far, 1 } }, 2, kept, pairs,
    error));
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(pairs, 1);
  for (const cm::Zero& z : kept)
  {
    EXPECT_EQ(z.Order, 1);
    EXPECT_TRUE(z.Vertex == edge[1] || z.Vertex == far);
  }
  // Beyond the ring bound: refused with the vertex.
  EXPECT_FALSE(cm::CancelSpuriousZeros(topology, { { edge[0], -1 }, { far, 1 } }, 2, kept, pairs, error));
  EXPECT_NE(error.find("at vertex " + std::to_string(edge[0])), std::string::npos) << error;
}

TEST(QuadSurfaceRelaxation, RaisesTheWorstQuadAndKeepsThePointsOnTheSurface)
{
  // A 6 × 6 grid of unit quads on the plane z = 0, which is triangulated 60 × 60 under it; one interior point is
  // pushed 0.45 along a diagonal, which leaves a quad with a corner of 11° (scaled Jacobian 0.198). Moving the points towards their
  // neighbours' mean, each move kept only when it raises the worst quad at the point, restores the grid.
  const int n = 60, m = 6;
  std::vector<Eigen::Vector3d> surface;
  std::vector<std::array<int, 3>> triangles;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      surface.emplace_back(double(m) * i / n, double(m) * j / n, 0.0);
    }
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const int k = i * (n + 1) + j;
      triangles.push_back({ k, k + n + 1, k + n + 2 });
      triangles.push_back({ k, k + n + 2, k + 1 });
    }
  }
  // The triangle holding (x, y) and its barycentric coordinates (the plane's own parametrization).
  const auto locate = [&](double x, double y, int& face, Eigen::Vector3d& bary) {
    const double h = double(m) / n;
    const int i = std::min(n - 1, static_cast<int>(x / h)), j = std::min(n - 1, static_cast<int>(y / h));
    const double s = x / h - i, t = y / h - j;
    face = 2 * (i * n + j) + (s >= t ? 0 : 1);
    bary = s >= t ? Eigen::Vector3d(1 - s, s - t, t) : Eigen::Vector3d(1 - t, s, t - s);
  };
  std::vector<Eigen::Vector3d> points;
  std::vector<int> pointFace;
  std::vector<Eigen::Vector3d> pointBarycentric;
  for (int i = 0; i <= m; ++i)
  {
    for (int j = 0; j <= m; ++j)
    {
      const bool pushed = i == 3 && j == 3;
      const double x = i + (pushed ? 0.45 : 0.0), y = j + (pushed ? 0.45 : 0.0);
      points.emplace_back(x, y, 0.0);
      int face = 0;
      Eigen::Vector3d bary;
      locate(x, y, face, bary);
      pointFace.push_back(face);
      pointBarycentric.push_back(bary);
    }
  }
  std::vector<std::array<int, 4>> quads;
  for (int i = 0; i < m; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const int k = i * (m + 1) + j;
      quads.push_back({ k, k + m + 1, k + m + 2, k + 1 }); // counter-clockwise seen from +z
    }
  }
  const auto worst = [&]() {
    double w = 1.0;
    for (const auto& q : quads)
    {
      w = std::min(w, cm::QuadScaledJacobian(points[q[0]], points[q[1]], points[q[2]], points[q[3]]));
    }
    return w;
  };
  ASSERT_LT(worst(), 0.3);
  cm::QuadSurfaceRelaxation moves(surface, triangles, quads, points, pointFace, pointBarycentric);
  EXPECT_EQ(moves.FoldedQuads(), 0);
  const auto objective = [&](int p) {
    return moves.WorstSurfaceCornerAround(p) > 0.0 ? moves.WorstQuadAround(p) : -1.0;
  };
  for (int sweep = 0; sweep < 20 && worst() < 0.95; ++sweep)
  {
    const auto active = moves.PointsAround([&](int q) {
      const auto& quad = quads[q];
      return cm::QuadScaledJacobian(points[quad[0]], points[quad[1]], points[quad[2]], points[quad[3]]) < 0.95;
    });
    moves.Sweep(active, objective, [](double was, double now) { return now > was; });
  }
  EXPECT_GE(worst(), 0.95);
  EXPECT_EQ(moves.FoldedQuads(), 0);
  for (size_t p = 0; p < points.size(); ++p)
  {
    // On the surface, and where its triangle and barycentric coordinates say.
    EXPECT_EQ(points[p].z(), 0.0);
    const auto& t = triangles[pointFace[p]];
    const Eigen::Vector3d& b = pointBarycentric[p];
    EXPECT_LT((b[0] * surface[t[0]] + b[1] * surface[t[1]] + b[2] * surface[t[2]] - points[p]).norm(), 1e-12);
  }
  // The boundary of the grid only moves along itself: its corners stay where they are (their quads are square).
  EXPECT_EQ(points[0], Eigen::Vector3d(0, 0, 0));
}
