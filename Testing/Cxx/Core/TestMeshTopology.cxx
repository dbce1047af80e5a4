#include "HomologyBasis.h"
#include "MeshTopology.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

TEST(MeshTopology, TorusCountsAndGenus)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 1.0, 12, 8);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  EXPECT_EQ(topology.NumberOfVertices(), 96);
  EXPECT_EQ(topology.NumberOfFaces(), 192);
  EXPECT_EQ(topology.NumberOfEdges(), 288);
  EXPECT_EQ(topology.EulerCharacteristic(), 0);
  EXPECT_EQ(topology.Genus(), 1);
  EXPECT_EQ(topology.NumberOfComponents(), 1);
  EXPECT_TRUE(topology.BoundaryLoops().empty());
  // Every edge of a closed oriented surface has one face on each side, traversing it in opposite directions.
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    ASSERT_EQ(topology.NumberOfEdgeSides(e), 2);
    EXPECT_GE(topology.LeftFace(e), 0);
    EXPECT_GE(topology.RightFace(e), 0);
    EXPECT_LT(topology.EdgeVertices(e)[0], topology.EdgeVertices(e)[1]);
  }
  // Signed face-edge incidence: the face walks its edges head to tail.
  for (int f = 0; f < topology.NumberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const auto& ev = topology.EdgeVertices(topology.FaceEdge(f, c));
      const int from = topology.FaceEdgeSign(f, c) > 0 ? ev[0] : ev[1];
      EXPECT_EQ(from, torus.Faces.Vertex(f, c));
    }
  }
}

TEST(MeshTopology, BoundaryLoopsOfAnAnnulus)
{
  // A 6 × 2 strip of the torus grid, cut open along two tube circles: an annulus with two boundary loops.
  cm::SurfaceMesh strip;
  const int n = 6;
  for (int ring = 0; ring < 3; ++ring)
  {
    for (int i = 0; i < n; ++i)
    {
      const double a = 2.0 * M_PI * i / n;
      strip.Points.emplace_back((1.0 + ring) * std::cos(a), (1.0 + ring) * std::sin(a), 0.0);
    }
  }
  for (int ring = 0; ring < 2; ++ring)
  {
    for (int i = 0; i < n; ++i)
    {
      const int a = ring * n + i, b = ring * n + (i + 1) % n, c = a + n, d = b + n;
      strip.Faces.Add({ a, b, d });
      strip.Faces.Add({ a, d, c });
    }
  }
  const cm::MeshTopology topology(strip.NumberOfPoints(), strip.Faces);
  EXPECT_EQ(topology.BoundaryLoops().size(), 2u);
  EXPECT_EQ(topology.EulerCharacteristic(), 0);
  EXPECT_EQ(topology.Genus(), 0);
  for (const auto& loop : topology.BoundaryLoops())
  {
    EXPECT_EQ(loop.size(), static_cast<size_t>(n));
  }
}

TEST(HomologyBasis, GenusZeroHasNoGenerators)
{
  // An octahedron: tree-cotree leaves no edge over, and the intersection matrix is empty (no crash).
  cm::SurfaceMesh m;
  m.Points = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  const int faces[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 },
    { 3, 1, 5 }, { 0, 3, 5 } };
  for (const auto& f : faces)
  {
    m.Faces.Add({ f[0], f[1], f[2] });
  }
  const cm::MeshTopology topology(m.NumberOfPoints(), m.Faces);
  const cm::HomologyGenerators generators = cm::TreeCotreeGenerators(topology, m.Points);
  EXPECT_TRUE(generators.GeneratorEdges.empty());
  const Eigen::MatrixXd theta = cm::DualCohomologyBasis(topology, generators);
  EXPECT_EQ(theta.cols(), 0);
  EXPECT_EQ(cm::IntersectionMatrix(topology, theta).size(), 0);
}

TEST(HomologyBasis, TorusGeneratorsFormACanonicalPair)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 1.0, 12, 8);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const cm::HomologyGenerators generators = cm::TreeCotreeGenerators(topology, torus.Points);
  ASSERT_EQ(generators.GeneratorEdges.size(), 2u);
  const Eigen::MatrixXd theta = cm::DualCohomologyBasis(topology, generators);
  // Dual to the loops: the period of θ_k on loop j is δ_jk, and every θ_k is closed.
  for (int j = 0; j < 2; ++j)
  {
    cm::Chain chain;
    std::string error;
    ASSERT_TRUE(cm::ChainOfClosedWalk(topology, generators.Loops[j], chain, error)) << error;
    const Eigen::VectorXd periods = cm::Periods(chain, theta);
    EXPECT_EQ(periods, Eigen::Vector2d::Unit(j));
  }
  const Eigen::MatrixXi intersection = cm::IntersectionMatrix(topology, theta);
  EXPECT_EQ(std::abs(intersection(0, 1)), 1);
  EXPECT_EQ(intersection(0, 1), -intersection(1, 0));
  const Eigen::MatrixXi basis = cm::SymplecticBasis(intersection);
  Eigen::Matrix2i j;
  j << 0, 1, -1, 0;
  EXPECT_EQ(basis * intersection * basis.transpose(), j);
}
