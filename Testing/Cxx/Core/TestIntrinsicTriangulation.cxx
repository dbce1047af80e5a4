#include "CotanOperators.h"
#include "HomologyBasis.h"
#include "IntrinsicTriangulation.h"
#include "MeshTopology.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace
{

double TotalArea(const cm::IntrinsicTriangulation& t)
{
  double area = 0.0;
  for (int f = 0; f < t.NumberOfFaces(); ++f)
  {
    area += t.FaceArea(f);
  }
  return area;
}

double MinInteriorWeight(const cm::IntrinsicTriangulation& t, const Eigen::VectorXd& weights)
{
  double worst = std::numeric_limits<double>::infinity();
  for (int e = 0; e < t.NumberOfEdges(); ++e)
  {
    if (!t.IsBoundaryEdge(e))
    {
      worst = std::min(worst, weights[e]);
    }
  }
  return worst;
}

/// d f on the input edges (low → high).
Eigen::MatrixXd InputDifferential(const cm::MeshTopology& topology, const Eigen::MatrixXd& f)
{
  Eigen::MatrixXd out(topology.NumberOfEdges(), f.cols());
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    out.row(e) = f.row(topology.EdgeVertices(e)[1]) - f.row(topology.EdgeVertices(e)[0]);
  }
  return out;
}

/// Closed cochains d f (random f) and the integral harmonic generators θ, transferred, are closed on every
/// intrinsic face; T d f = d̃ f (bit for bit when f is integer-valued: the chain sums telescope exactly).
void ExpectExactTransfer(const cm::SurfaceMesh& mesh, const cm::MeshTopology& topology,
  const cm::IntrinsicTriangulation& t, const char* label)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> real(-1.0, 1.0);
  std::uniform_int_distribution<int> integer(-1000, 1000);
  Eigen::MatrixXd f(topology.NumberOfVertices(), 2);
  for (int v = 0; v < topology.NumberOfVertices(); ++v)
  {
    f(v, 0) = real(random);
    f(v, 1) = integer(random);
  }
  const Eigen::MatrixXd df = InputDifferential(topology, f);
  const Eigen::MatrixXd transferred = t.Transfer(df);
  const Eigen::MatrixXd intrinsicDf = t.Differential(f);
  EXPECT_LE((transferred.col(0) - intrinsicDf.col(0)).cwiseAbs().maxCoeff(), 1e-12) << label;
  EXPECT_EQ(transferred.col(1), intrinsicDf.col(1)) << label;
  // The sparse T gives the same.
  const Eigen::SparseMatrix<double> T = t.TransferMatrix();
  EXPECT_LE((T * df - transferred).cwiseAbs().maxCoeff(), 1e-12) << label;

  const cm::HomologyGenerators generators = cm::TreeCotreeGenerators(topology, mesh.Points);
  const Eigen::MatrixXd theta = cm::DualCohomologyBasis(topology, generators);
  Eigen::MatrixXd omega(topology.NumberOfEdges(), theta.cols() + 1);
  omega << theta, theta.rowwise().sum() + df.col(0);
  const Eigen::VectorXd circulation = t.MaxFaceCirculation(t.Transfer(omega));
  EXPECT_LE(circulation.maxCoeff(), 1e-12) << label;
  // θ is integral: its transfer is exactly closed.
  EXPECT_EQ(t.MaxFaceCirculation(t.Transfer(theta)).maxCoeff(), 0.0) << label;
}

} // namespace

TEST(IntrinsicTriangulation, GoodTorusIsAlreadyDelaunay)
{
  // Every grid cell of a torus of revolution is a planar isosceles trapezoid: cocircular, Delaunay either way.
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 1.0, 40, 20);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  cm::IntrinsicTriangulation t(topology, torus.Points);
  const cm::IntrinsicDelaunayReport report = t.FlipToDelaunay();
  EXPECT_EQ(report.Flips, 0);
  EXPECT_TRUE(report.Converged);
  EXPECT_EQ(report.NonDelaunayEdges, 0);
  // Weights from lengths alone equal the embedded cotan weights.
  const Eigen::VectorXd intrinsic = t.CotanWeights(), embedded = cm::CotanWeights(topology, torus.Points);
  EXPECT_LE((intrinsic - embedded).cwiseAbs().maxCoeff(), 1e-12 * embedded.cwiseAbs().maxCoeff());
  EXPECT_EQ(t.CheckConsistency(), "");
}

TEST(IntrinsicTriangulation, FlipsBadTrianglesToNonNegativeWeights)
{
  const cm::SurfaceMesh good = cmtest::TorusOfRevolution(2.0, 1.0, 60, 30);
  for (const auto& [label, mesh] :
    { std::pair<const char*, cm::SurfaceMesh>{ "flipped", cmtest::FlipRandomEdges(good, 0.3) },
      std::pair<const char*, cm::SurfaceMesh>{ "slivers", cmtest::SplitNearEdges(good, 0.3, 1e-3) },
      std::pair<const char*, cm::SurfaceMesh>{ "anisotropic flipped",
        cmtest::FlipRandomEdges(cmtest::TorusOfRevolution(2.0, 1.0, 200, 10), 0.3) } })
  {
    const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
    const Eigen::VectorXd before = cm::CotanWeights(topology, mesh.Points);
    cm::IntrinsicTriangulation t(topology, mesh.Points);
    const double area = TotalArea(t);
    const cm::IntrinsicDelaunayReport report = t.FlipToDelaunay();
    const Eigen::VectorXd after = t.CotanWeights();
    std::cout << label << ": " << report.Flips << " flips for " << topology.NumberOfEdges()
              << " edges, min weight " << before.minCoeff() << " -> " << MinInteriorWeight(t, after)
              << ", longest chain " << report.LongestChain << "\n";
    EXPECT_LT(before.minCoeff(), -0.1) << label;
    EXPECT_GT(report.Flips, 0) << label;
    EXPECT_TRUE(report.Converged) << label;
    EXPECT_EQ(report.NonDelaunayEdges, 0) << label;
    EXPECT_GE(MinInteriorWeight(t, after), -1e-12) << label;
    EXPECT_EQ(t.CheckConsistency(), "") << label;
    // Flips move no geometry: each unfolded quad keeps its area.
    EXPECT_NEAR(TotalArea(t), area, 1e-12 * area) << label;
    ExpectExactTransfer(mesh, topology, t, label);
  }
}

namespace
{

/// Counts edges whose two ends are one vertex, and edges joining the same two vertices as an earlier edge.
std::pair<int, int> SelfAndParallelEdges(const cm::IntrinsicTriangulation& t)
{
  std::set<std::pair<int, int>> pairs;
  int self = 0, parallel = 0;
  for (int e = 0; e < t.NumberOfEdges(); ++e)
  {
    const auto ev = t.EdgeVertices(e);
    self += ev[0] == ev[1] ? 1 : 0;
    parallel += pairs.insert({ std::min(ev[0], ev[1]), std::max(ev[0], ev[1]) }).second ? 0 : 1;
  }
  return { self, parallel };
}

} // namespace

TEST(IntrinsicTriangulation, RandomFlipsMakeADeltaComplex)
{
  // Any sequence of valid flips of a coarse torus: self-edges and parallel edges appear; the halfedge structure
  // stays consistent and the chains stay exact (both are combinatorial facts, whatever the lengths' rounding).
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 1.0, 7, 4);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  cm::IntrinsicTriangulation t(topology, torus.Points);
  std::mt19937 random(3);
  std::uniform_int_distribution<int> edge(0, t.NumberOfEdges() - 1);
  int flips = 0, selfEdges = 0, parallelEdges = 0;
  for (int attempt = 0; attempt < 3000; ++attempt)
  {
    flips += t.FlipEdge(edge(random)) ? 1 : 0;
    const auto [self, parallel] = SelfAndParallelEdges(t);
    selfEdges += self;
    parallelEdges += parallel;
  }
  std::cout << flips << " random flips; self-edges seen " << selfEdges << ", parallel edges seen " << parallelEdges
            << "\n";
  EXPECT_GT(flips, 1000);
  EXPECT_GT(selfEdges, 0);
  EXPECT_GT(parallelEdges, 0);
  ASSERT_EQ(t.CheckConsistency(), "");
  ExpectExactTransfer(torus, topology, t, "scrambled");
  const cm::IntrinsicDelaunayReport report = t.FlipToDelaunay();
  EXPECT_TRUE(report.Converged);
  ASSERT_EQ(t.CheckConsistency(), "");
  ExpectExactTransfer(torus, topology, t, "scrambled, then Delaunay");
}

TEST(IntrinsicTriangulation, DelaunayLaplacianIsUnique)
{
  // Scrambled by random flips (those that keep every triangle well shaped, so rounding stays small), then flipped
  // to Delaunay: the same cotan Laplacian as from the input. The Delaunay tessellation of a metric is unique and
  // all triangulations of its cocircular cells (here the trapezoids of the grid) have the same Laplacian.
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 1.0, 5, 3);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  cm::IntrinsicTriangulation reference(topology, torus.Points);
  reference.FlipToDelaunay();
  const Eigen::MatrixXd expected = Eigen::MatrixXd(reference.Laplacian(reference.CotanWeights()));

  cm::IntrinsicTriangulation t(topology, torus.Points);
  const double area = TotalArea(t);
  std::mt19937 random(3);
  std::uniform_int_distribution<int> edge(0, t.NumberOfEdges() - 1);
  int flips = 0;
  for (int attempt = 0; attempt < 3000; ++attempt)
  {
    const cm::IntrinsicTriangulation before = t;
    const int e = edge(random);
    if (!t.FlipEdge(e))
    {
      continue;
    }
    bool shapely = true;
    for (int h : { 2 * e, 2 * e + 1 })
    {
      const double longest =
        std::max({ t.Length(e), t.Length(t.Edge(t.Next(h))), t.Length(t.Edge(t.Next(t.Next(h)))) });
      shapely = shapely && t.FaceArea(t.Face(h)) > 0.03 * longest * longest;
    }
    if (!shapely)
    {
      t = before;
      continue;
    }
    ++flips;
  }
  const auto [self, parallel] = SelfAndParallelEdges(t);
  std::cout << flips << " shape-keeping random flips; now " << self << " self-edges, " << parallel
            << " parallel edges\n";
  EXPECT_GT(flips, 300);
  ASSERT_EQ(t.CheckConsistency(), "");
  EXPECT_NEAR(TotalArea(t), area, 1e-12 * area);
  const cm::IntrinsicDelaunayReport report = t.FlipToDelaunay();
  EXPECT_TRUE(report.Converged);
  EXPECT_EQ(report.NonDelaunayEdges, 0);
  EXPECT_GE(MinInteriorWeight(t, t.CotanWeights()), -1e-12);
  const Eigen::MatrixXd laplacian = Eigen::MatrixXd(t.Laplacian(t.CotanWeights()));
  EXPECT_LE((laplacian - expected).cwiseAbs().maxCoeff(), 1e-10 * expected.cwiseAbs().maxCoeff());
  ExpectExactTransfer(torus, topology, t, "Delaunay after shape-keeping flips");
}

TEST(IntrinsicTriangulation, BoundaryEdgesNeverFlipAndLinearFunctionsStayHarmonic)
{
  // A planar square grid with randomly flipped edges: a disk. Its intrinsic Delaunay triangulation keeps the
  // boundary, and the cotan Laplacian of any planar triangulation annihilates linear functions inside.
  cm::SurfaceMesh grid;
  const int n = 12;
  std::mt19937 random(9);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      const bool inside = i > 0 && i < n && j > 0 && j < n;
      grid.Points.emplace_back(i + (inside ? jitter(random) : 0.0), 0.4 * j + (inside ? 0.4 * jitter(random) : 0.0), 0.0);
    }
  }
  auto id = [&](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      grid.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      grid.Faces.Add({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  const cm::SurfaceMesh mesh = cmtest::FlipRandomEdges(grid, 0.4);
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  cm::IntrinsicTriangulation t(topology, mesh.Points);
  const cm::IntrinsicDelaunayReport report = t.FlipToDelaunay();
  EXPECT_GT(report.Flips, 0);
  EXPECT_TRUE(report.Converged);
  EXPECT_EQ(t.CheckConsistency(), "");
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    EXPECT_EQ(t.IsBoundaryEdge(e), topology.IsBoundaryEdge(e));
    if (topology.IsBoundaryEdge(e))
    {
      EXPECT_EQ(t.EdgeChain(e), (std::vector<cm::IntrinsicTriangulation::ChainTerm>{ { e, 1 } }));
      EXPECT_EQ(t.EdgeVertices(e)[0], topology.EdgeVertices(e)[0]);
      EXPECT_EQ(t.EdgeVertices(e)[1], topology.EdgeVertices(e)[1]);
    }
  }
  const Eigen::VectorXd weights = t.CotanWeights();
  EXPECT_GE(MinInteriorWeight(t, weights), -1e-12);
  Eigen::MatrixXd xy(mesh.NumberOfPoints(), 2);
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    xy.row(v) = mesh.Points[v].head<2>().transpose();
  }
  const Eigen::MatrixXd lx = t.Laplacian(weights) * xy;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const int i = v / (n + 1), j = v % (n + 1);
    if (i > 0 && i < n && j > 0 && j < n)
    {
      EXPECT_LE(lx.row(v).cwiseAbs().maxCoeff(), 1e-12) << "vertex " << v;
    }
  }
  // The Laplacian's quadratic form is the Dirichlet energy: ∫|∇x|² = area for f = x.
  EXPECT_NEAR(xy.col(0).dot(t.Laplacian(weights) * xy.col(0)), TotalArea(t), 1e-10 * TotalArea(t));
}

TEST(IntrinsicTriangulation, DegenerateInputsTerminate)
{
  // Points exactly on edges: zero-area triangles with an angle of exactly π. Flipping removes them, except where
  // both triangles of an edge were split on it (two collinear apexes: no flip can help); those are reported.
  const cm::SurfaceMesh good = cmtest::TorusOfRevolution(2.0, 1.0, 20, 10);
  const cm::SurfaceMesh flat = cmtest::SplitNearEdges(good, 0.3, 0.0);
  const cm::MeshTopology topology(flat.NumberOfPoints(), flat.Faces);
  cm::IntrinsicTriangulation t(topology, flat.Points);
  int zeroAreaBefore = 0, zeroAreaAfter = 0;
  for (int f = 0; f < t.NumberOfFaces(); ++f)
  {
    zeroAreaBefore += t.FaceArea(f) <= 1e-14 ? 1 : 0;
  }
  const cm::IntrinsicDelaunayReport report = t.FlipToDelaunay();
  for (int f = 0; f < t.NumberOfFaces(); ++f)
  {
    zeroAreaAfter += t.FaceArea(f) <= 1e-14 ? 1 : 0;
  }
  std::cout << "points on edges: " << report.Flips << " flips, zero-area faces " << zeroAreaBefore << " -> "
            << zeroAreaAfter << ", unflippable non-Delaunay edges " << report.UnflippableEdges << "\n";
  EXPECT_TRUE(report.Converged);
  EXPECT_GT(zeroAreaBefore, 50);
  EXPECT_LE(2 * report.UnflippableEdges, zeroAreaAfter);
  EXPECT_LT(5 * zeroAreaAfter, zeroAreaBefore);
  EXPECT_EQ(report.NonDelaunayEdges, report.UnflippableEdges);
  EXPECT_EQ(t.CheckConsistency(), "");
  ExpectExactTransfer(flat, topology, t, "points on edges");

  // A flip bound stops early and says so.
  cm::IntrinsicTriangulation bounded(topology, flat.Points);
  cm::IntrinsicDelaunayOptions options;
  options.MaxFlips = 5;
  const cm::IntrinsicDelaunayReport stopped = bounded.FlipToDelaunay(options);
  EXPECT_FALSE(stopped.Converged);
  EXPECT_EQ(stopped.Flips, 5);
  EXPECT_GT(stopped.NonDelaunayEdges, 0);

  // Zero-length edges (a repeated point) give NaN angles: nothing to flip there, and no hang.
  cm::SurfaceMesh repeated = good;
  repeated.Points[1] = repeated.Points[0];
  const cm::MeshTopology repeatedTopology(repeated.NumberOfPoints(), repeated.Faces);
  cm::IntrinsicTriangulation degenerate(repeatedTopology, repeated.Points);
  EXPECT_TRUE(degenerate.FlipToDelaunay().Converged);
  EXPECT_EQ(degenerate.CheckConsistency(), "");
}

TEST(IntrinsicTriangulation, RejectsWhatIsNotAnOrientedManifold)
{
  cm::SurfaceMesh quads;
  quads.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  quads.Faces.Add({ 0, 1, 2, 3 });
  const cm::MeshTopology quadTopology(4, quads.Faces);
  EXPECT_THROW(cm::IntrinsicTriangulation(quadTopology, quads.Points), std::invalid_argument);
  cm::SurfaceMesh flipped;
  flipped.Points = quads.Points;
  flipped.Faces.Add({ 0, 1, 2 });
  flipped.Faces.Add({ 0, 2, 3 });
  flipped.Faces.Add({ 0, 1, 3 }); // traverses 0 → 1 like the first face
  const cm::MeshTopology flippedTopology(4, flipped.Faces);
  EXPECT_THROW(cm::IntrinsicTriangulation(flippedTopology, flipped.Points), std::invalid_argument);
}
