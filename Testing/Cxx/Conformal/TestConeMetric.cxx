// cm::ComputeConeMetric and cm::PlaceCones: the cube metric on a sphere with 8 valence-3 cones, a torus of revolution with a
// symmetric valence 3-3-5-5 divisor (Abel–Jacobi holds: holonomy in quarter turns, zero residual) and with a
// single 3/5 pair (no quad mesh exists: the residual matches the analytic μ(p5) − μ(p3)), and invalid divisors.
#include "ConeMetric.h"
#include "ConeMetricSteps.h"
#include "ConePlacement.h"
#include "LatticeReduction.h"
#include "MeshTopology.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace
{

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

namespace
{

// Solves the cube divisor on cmtest::CubedSphere(n) and returns the largest |cube edge length − s| / s.
double CubeEdgeError(int n)
{
  double worst = 0.0;
  std::vector<int> corners;
  const cm::SurfaceMesh sphere = cmtest::CubedSphere(n, corners);
  EXPECT_EQ(corners.size(), 8u);
  const cm::MeshTopology topology(sphere.NumberOfPoints(), sphere.Faces);
  std::vector<cm::Cone> cones;
  for (int c : corners)
  {
    cones.push_back({ c, 3 });
  }
  cm::ConeMetric metric;
  std::string error;
  EXPECT_TRUE(cm::ComputeConeMetric(sphere, topology, cones, {}, metric, error)) << error;
  if (!metric.Converged)
  {
    return 1.0;
  }
  EXPECT_TRUE(metric.Converged);
  EXPECT_LE(metric.CurvatureError, 1e-10);
  EXPECT_EQ(metric.DivisorIndex, 8);
  EXPECT_EQ(metric.FourChi, 8);
  EXPECT_FALSE(metric.AbelJacobiComputed);

  // A cube of area A (the flat metric keeps the input's area) has edge s = √(A/6). Each cube edge of the mesh is
  // (up to the diagonals' direction) fixed by a reflection that maps the divisor to itself, so it is a geodesic
  // of the flat metric: its grid edges, measured in the flat metric, add up to the distance of the two cones.
  double area = 0.0, inputArea = 0.0;
  for (int f = 0; f < metric.Triangulation->NumberOfFaces(); ++f)
  {
    const int h0 = metric.Triangulation->FaceHalfedge(f), h1 = metric.Triangulation->Next(h0);
    const int h2 = metric.Triangulation->Next(h1);
    const double a = metric.FlatLengths[h0 / 2], b = metric.FlatLengths[h1 / 2], c = metric.FlatLengths[h2 / 2];
    area += 0.25 * std::sqrt((a + b + c) * (-a + b + c) * (a - b + c) * (a + b - c));
  }
  for (int f = 0; f < sphere.NumberOfFaces(); ++f)
  {
    const auto t = cm::Triangle(sphere, f);
    inputArea += 0.5 * (sphere.Points[t[1]] - sphere.Points[t[0]]).cross(sphere.Points[t[2]] - sphere.Points[t[0]]).norm();
  }
  EXPECT_NEAR(area, inputArea, 1e-12 * inputArea);
  const double s = std::sqrt(area / 6.0);
  int measured = 0;
  for (size_t i = 0; i < corners.size(); ++i)
  {
    for (size_t j = i + 1; j < corners.size(); ++j)
    {
      const Eigen::Vector3d p = sphere.Points[corners[i]] * std::sqrt(3.0), q = sphere.Points[corners[j]] * std::sqrt(3.0);
      if ((p - q).norm() > 2.0 + 1e-9)
      {
        continue; // not joined by a cube edge
      }
      double length = 0.0;
      int previous = corners[i];
      for (int k = 1; k <= n; ++k)
      {
        const Eigen::Vector3d onEdge = p + (q - p) * (static_cast<double>(k) / n);
        int next = -1;
        for (int v = 0; v < sphere.NumberOfPoints(); ++v)
        {
          if ((sphere.Points[v] - onEdge.normalized()).norm() < 1e-9)
          {
            next = v;
          }
        }
        EXPECT_GE(next, 0);
        const int e = topology.FindEdge(previous, next);
        const auto chain = metric.Triangulation->EdgeChain(e);
        if (e < 0 || chain.size() != 1 || chain[0].first != e)
        {
          ADD_FAILURE() << "a grid edge on a cube edge was flipped";
          return 1.0;
        }
        length += metric.FlatLengths[e];
        previous = next;
      }
      worst = std::max(worst, std::abs(length - s) / s);
      ++measured;
    }
  }
  EXPECT_EQ(measured, 12);
  return worst;
}

} // namespace

TEST(ConeMetric, EightValenceThreeConesOnASphereGiveTheCube)
{
  // The twelve cone-to-cone distances along the cube edges are those of a cube, to second order in the mesh size.
  const double coarse = CubeEdgeError(12), fine = CubeEdgeError(24);
  EXPECT_LE(coarse, 1e-4);
  EXPECT_GE(coarse / fine, 3.5) << coarse << " then " << fine;
}

TEST(ConeMetric, SymmetricThreeFiveDivisorOnATorusSatisfiesAbelJacobi)
{
  // (θ, φ) ↦ (−θ, −φ) is a rotation of the torus of revolution that maps the grid to itself and acts by −1 on
  // homology. A divisor invariant under it (p, −p of valence 3; q, −q of valence 5) has μ(D) = 0, and its flat
  // metric is invariant, so the holonomy h of every loop equals that of its image, −h: quarter turns exactly.
  const int nu = 64, nv = 32;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  const auto cones = Cones({ { id(8, 5), 3 }, { id(-8, -5), 3 }, { id(24, 12), 5 }, { id(-24, -12), 5 } });
  cm::ConeMetric metric;
  std::string error;
  ASSERT_TRUE(cm::ComputeConeMetric(torus, topology, cones, {}, metric, error)) << error;
  EXPECT_LE(metric.CurvatureError, 1e-10);
  ASSERT_EQ(metric.Holonomy.size(), 2u);
  EXPECT_LE(metric.MaxHolonomyDeviation, 1e-8);
  ASSERT_TRUE(metric.AbelJacobiComputed) << metric.AbelJacobiReason;
  EXPECT_LE(metric.AbelJacobiResidual, 1e-3);
}

TEST(ConeMetric, ThreeFivePairOnATorusIsRefusedWithTheAnalyticResidual)
{
  // No quad mesh of a torus has exactly one valence-3 and one valence-5 vertex (seed 001). In the conformal
  // coordinate θ + i s(φ), s(φ) = ∫₀^φ r / (R + r cos t) dt, of the torus (R, r) = (3, 1), the lattice is
  // 2π Z + i S Z with S = 2π r / √(R² − r²), and p3 = (0, 0), p5 = (π/2, π/2) give μ = π/2 + i s(π/2).
  const int nu = 96, nv = 48;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  cm::ConeMetric metric;
  std::string error;
  ASSERT_TRUE(cm::ComputeConeMetric(torus, topology, Cones({ { id(0, 0), 3 }, { id(nu / 4, nv / 4), 5 } }), {},
    metric, error))
    << error;
  EXPECT_LE(metric.CurvatureError, 1e-10);
  EXPECT_GE(metric.MaxHolonomyDeviation, 0.05) << "the holonomy of a 3/5 pair is not in quarter turns";
  const double sHalf = (2.0 / std::sqrt(8.0)) * std::atan(std::sqrt(2.0 / 4.0) * std::tan(M_PI / 4.0));
  const double S = 2.0 * M_PI / std::sqrt(8.0);
  const double expected = std::hypot(M_PI / 2.0, sHalf) / std::min(2.0 * M_PI, S);
  ASSERT_TRUE(metric.AbelJacobiComputed) << metric.AbelJacobiReason;
  EXPECT_NEAR(metric.AbelJacobiResidual, expected, 2e-3 * expected); // measured: 6.5e-4
}

TEST(ConeMetric, HolonomyIsReportedOnTheRightLoops)
{
  // Cones on the outer equator φ = 0: the reflection φ ↦ −φ maps the divisor to itself and reverses orientation,
  // so it turns the holonomy h of the inner equator (which it fixes) into −h: the longitude class has quarter-turn
  // holonomy, the meridian class does not. A canonical loop's class is (winding in θ, winding in φ); loops with
  // no φ-winding must have no rotation, loops with the same φ-winding the same rotation.
  const int nu = 64, nv = 32;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  cm::ConeMetric metric;
  std::string error;
  ASSERT_TRUE(cm::ComputeConeMetric(torus, topology, Cones({ { 0, 3 }, { (nu / 4) * nv, 5 } }), {}, metric, error))
    << error;
  ASSERT_EQ(metric.Holonomy.size(), 2u);
  std::array<int, 2> phiWinding{};
  for (int i = 0; i < 2; ++i)
  {
    const std::vector<int>& walk = metric.Holonomy[i].Walk;
    ASSERT_GE(walk.size(), 2u);
    int steps = 0;
    for (size_t k = 0; k < walk.size(); ++k) // closed: the last vertex steps back to the first
    {
      const int dj = (walk[(k + 1) % walk.size()] % nv) - (walk[k] % nv);
      steps += dj > nv / 2 ? dj - nv : (dj < -nv / 2 ? dj + nv : dj);
    }
    ASSERT_EQ(steps % nv, 0);
    phiWinding[i] = steps / nv;
  }
  ASSERT_TRUE(phiWinding[0] != 0 || phiWinding[1] != 0);
  double meridian = 0.0;
  for (int i = 0; i < 2; ++i)
  {
    if (phiWinding[i] == 0)
    {
      EXPECT_LE(std::abs(metric.Holonomy[i].Rotation), 1e-8) << metric.Holonomy[i].Name;
    }
    else if (std::abs(phiWinding[i]) == 1)
    {
      EXPECT_GE(std::abs(metric.Holonomy[i].Rotation), 0.01) << metric.Holonomy[i].Name;
      const double rotation = phiWinding[i] * metric.Holonomy[i].Rotation;
      if (meridian != 0.0)
      {
        EXPECT_NEAR(rotation, meridian, 1e-8);
      }
      meridian = rotation;
    }
  }
}

TEST(ConeMetric, TorusWithoutConesIsFlatWithTrivialHolonomy)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, 48, 24, 0.2);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  cm::ConeMetric metric;
  std::string error;
  ASSERT_TRUE(cm::ComputeConeMetric(torus, topology, {}, {}, metric, error)) << error;
  EXPECT_LE(metric.CurvatureError, 1e-10);
  EXPECT_LE(metric.MaxHolonomyDeviation, 1e-8);
  // The flat metric is |dθ + i ds|² = e^{2u} g with e^{2u} = 1 / (R + r cos φ)²: the area factors spread by
  // ((R + r) / (R − r))².
  EXPECT_NEAR(metric.LogAreaFactorSpread, 2.0 * std::log(4.0 / 2.0), 0.02);
  EXPECT_LE(metric.AbelJacobiResidual, 1e-12);
}

TEST(ConeMetric, InvalidDivisorsAreRefusedWithTheReason)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, 24, 12);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  cm::ConeMetric metric;
  std::string error;
  EXPECT_FALSE(cm::ComputeConeMetric(torus, topology, Cones({ { 5, 3 } }), {}, metric, error));
  EXPECT_NE(error.find("Gauss–Bonnet"), std::string::npos) << error;
  EXPECT_NE(error.find("is 1"), std::string::npos) << error;
  EXPECT_FALSE(cm::ComputeConeMetric(torus, topology, Cones({ { 5, 3 }, { 5, 5 } }), {}, metric, error));
  EXPECT_NE(error.find("listed twice"), std::string::npos) << error;
  EXPECT_FALSE(cm::ComputeConeMetric(torus, topology, Cones({ { 100000, 3 } }), {}, metric, error));
  EXPECT_NE(error.find("not a vertex"), std::string::npos) << error;
  EXPECT_FALSE(cm::ComputeConeMetric(torus, topology, Cones({ { 5, 0 }, { 6, 8 } }), {}, metric, error));
  EXPECT_NE(error.find("k ≥ 1"), std::string::npos) << error;
}

TEST(ConeMetric, HolonomyMeasuresTheAbelJacobiResidual)
{
  // Seed 001's two conditions agree: with r = X + Ω Y the Abel–Jacobi value of the divisor, the holonomy is
  // hol(a_i) ≡ −(π/2) Y_i and hol(b_i) ≡ (π/2) X_i modulo π/2. On a torus (no zeros of φ to place) the r read
  // back from the holonomy equals the Abel–Jacobi value modulo the lattice, to discretization accuracy.
  const int nu = 96, nv = 48;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (const auto& divisor : { Cones({ { id(0, 0), 3 }, { id(nu / 4, nv / 4), 5 } }),
         Cones({ { id(3, 40), 3 }, { id(50, 7), 5 }, { id(70, 20), 3 }, { id(20, 30), 5 } }) })
  {
    cm::ConeMetric metric;
    std::string error;
    ASSERT_TRUE(cm::ComputeConeMetric(torus, topology, divisor, {}, metric, error)) << error;
    cm::HolomorphicFormsOptions options;
    options.IntrinsicDelaunay = true;
    cm::HolomorphicForms forms;
    ASSERT_TRUE(cm::ComputeHolomorphicForms(torus, topology, options, forms, error)) << error;
    const Eigen::VectorXcd fromHolonomy = cm::AbelJacobiFromHolonomy(forms, metric);
    EXPECT_GE(metric.AbelJacobiResidual, 0.05);
    EXPECT_LE(cm::LatticeDistance(forms.PeriodsB, fromHolonomy - metric.AbelJacobiValue, nullptr) /
        cm::ShortestLatticeVector(forms.PeriodsB),
      2e-3);
  }
}

TEST(ConePlacement, SphereGetsEightSeparatedValenceThreeCones)
{
  const cm::SurfaceMesh sphere = cmtest::Icosphere(12);
  const cm::MeshTopology topology(sphere.NumberOfPoints(), sphere.Faces);
  cm::ConePlacement placement;
  std::string error;
  ASSERT_TRUE(cm::PlaceCones(sphere, topology, {}, placement, error)) << error;
  ASSERT_GE(placement.Cones.size(), 8u);
  int threes = 0, fives = 0;
  for (const cm::Cone& cone : placement.Cones)
  {
    threes += cone.Valence == 3;
    fives += cone.Valence == 5;
  }
  EXPECT_EQ(threes - fives, 8); // Gauss–Bonnet: Σ (4 − k) = 4χ = 8
  EXPECT_EQ(threes + fives, static_cast<int>(placement.Cones.size()));
  EXPECT_TRUE(placement.Metric.Converged);
  EXPECT_LE(placement.Metric.CurvatureError, 1e-10);
  // The round sphere is homogeneous: each cone goes where the remaining constant-curvature metric shrinks most,
  // far from the cones before it (measured 52.6°; a cube's corners are 70.5° apart; MinSeparation is 16°).
  double closest = M_PI;
  for (int i = 0; i < 8; ++i)
  {
    for (int j = i + 1; j < 8; ++j)
    {
      const Eigen::Vector3d p = sphere.Points[placement.Cones[i].Vertex], q = sphere.Points[placement.Cones[j].Vertex];
      closest = std::min(closest, std::acos(std::clamp(p.normalized().dot(q.normalized()), -1.0, 1.0)));
    }
  }
  EXPECT_GE(closest * 180.0 / M_PI, 45.0);
}

TEST(ConePlacement, FatTorusGetsPairsThatEvenTheAreaAndMovesThemToAbelJacobi)
{
  // A torus of revolution (R, r) = (3, 1.8) flattens with area factors up to (R + r)² / (R − r)² = 16 apart;
  // 3/5 pairs shrink the spread, and the Abel–Jacobi moves bring the holonomy to quarter turns up to the vertex spacing.
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.8, 96, 48);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  cm::ConePlacementOptions options;
  options.MaxSingularities = 4;
  cm::ConePlacement placement;
  std::string error;
  ASSERT_TRUE(cm::PlaceCones(torus, topology, options, placement, error)) << error;
  ASSERT_FALSE(placement.SpreadHistory.empty());
  EXPECT_GE(placement.Cones.size(), 2u);
  EXPECT_LE(placement.Cones.size(), 4u);
  EXPECT_LE(placement.Spread, 0.8 * placement.SpreadHistory.front());
  EXPECT_EQ(placement.Metric.DivisorIndex, 0);
  ASSERT_GE(placement.HolonomyHistory.size(), 2u);
  EXPECT_LT(placement.Metric.MaxHolonomyDeviation, 0.5 * placement.HolonomyHistory.front());
  EXPECT_LE(placement.Metric.MaxHolonomyDeviation, 0.01);
}

TEST(ConeMetric, DiskWithFourRightAngledCornersBecomesASquare)
{
  // A round disk with valence-1 cones (angle π/2) at four boundary points 90° apart and straight boundary
  // elsewhere (valence 2, angle π): the flat metric is a rectangle of the disk's area (its sides are boundary
  // paths between two corners, never flipped). The mesh is symmetric under x ↔ y and under the half turn, which
  // map the four sides onto each other: a square, every side √area, exactly.
  const int n = 32;
  cm::SurfaceMesh disk;
  std::vector<int> corners;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
      disk.Points.emplace_back(x * std::sqrt(1.0 - 0.5 * y * y), y * std::sqrt(1.0 - 0.5 * x * x), 0.0);
      if ((i == 0 || i == n) && (j == 0 || j == n))
      {
        corners.push_back(i * (n + 1) + j);
      }
    }
  }
  const auto id = [&](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      disk.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      disk.Faces.Add({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  const cm::MeshTopology topology(disk.NumberOfPoints(), disk.Faces);
  std::vector<cm::Cone> cones;
  for (int c : corners)
  {
    cones.push_back({ c, 1 });
  }
  cm::ConeMetric metric;
  std::string error;
  ASSERT_TRUE(cm::ComputeConeMetric(disk, topology, cones, {}, metric, error)) << error;
  EXPECT_LE(metric.CurvatureError, 1e-10);
  EXPECT_EQ(metric.DivisorIndex, 4);
  EXPECT_FALSE(metric.AbelJacobiComputed);
  double area = 0.0;
  for (int f = 0; f < disk.NumberOfFaces(); ++f)
  {
    const auto t = cm::Triangle(disk, f);
    area += 0.5 * (disk.Points[t[1]] - disk.Points[t[0]]).cross(disk.Points[t[2]] - disk.Points[t[0]]).norm();
  }
  // The four sides: i = 0, i = n, j = 0, j = n of the grid.
  for (int side = 0; side < 4; ++side)
  {
    double length = 0.0;
    for (int k = 0; k < n; ++k)
    {
      const int a = side == 0 ? id(0, k) : side == 1 ? id(n, k) : side == 2 ? id(k, 0) : id(k, n);
      const int b = side == 0 ? id(0, k + 1) : side == 1 ? id(n, k + 1) : side == 2 ? id(k + 1, 0) : id(k + 1, n);
      length += metric.FlatLengths[topology.FindEdge(a, b)];
    }
    EXPECT_NEAR(length, std::sqrt(area), 1e-8 * std::sqrt(area)) << "side " << side;
  }
}

TEST(ConeMetric, NewtonStepsFromAnEarlierFactorGiveTheSameMetric)
{
  // The conformal factor of a divisor is unique up to a constant, so Newton's method must reach the same u whether
  // its steps come from factoring each Hessian or from conjugate gradients preconditioned by the factor of an
  // earlier metric (NewtonWorkspace, as cone placement chains its solves): here that of another divisor.
  const int nu = 64, nv = 32;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, nu, nv);
  const cm::MeshTopology topology(torus.NumberOfPoints(), torus.Faces);
  const auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  const auto targets = [&](const std::vector<std::pair<int, int>>& cones) {
    Eigen::VectorXd theta = Eigen::VectorXd::Constant(torus.NumberOfPoints(), 2.0 * M_PI); // χ = 0
    for (const auto& [vertex, valence] : cones)
    {
      theta[vertex] = 0.5 * M_PI * valence;
    }
    return theta;
  };
  const auto first = targets({ { id(8, 5), 3 }, { id(-8, -5), 3 }, { id(24, 12), 5 }, { id(-24, -12), 5 } });
  const auto second = targets({ { id(10, 6), 3 }, { id(-10, -6), 3 }, { id(24, 12), 5 }, { id(-24, -12), 5 } });
  std::string error;

  cm::IntrinsicTriangulation chained(topology, torus.Points);
  chained.FlipToDelaunay();
  cm::ConeMetric chainedMetric;
  cm::NewtonWorkspace workspace;
  ASSERT_TRUE(cm::SolveConformalFactor(chained, first, {}, chainedMetric, error, &workspace)) << error;
  const int factorizationsBefore = workspace.Factorizations;
  ASSERT_TRUE(cm::SolveConformalFactor(chained, second, {}, chainedMetric, error, &workspace)) << error;
  EXPECT_LE(chainedMetric.CurvatureError, 1e-10);
  EXPECT_LT(workspace.Factorizations - factorizationsBefore, chainedMetric.Iterations)
    << "the second solve factored every Hessian";

  cm::IntrinsicTriangulation fresh(topology, torus.Points);
  fresh.FlipToDelaunay();
  cm::ConeMetric freshMetric;
  ASSERT_TRUE(cm::SolveConformalFactor(fresh, second, {}, freshMetric, error)) << error;
  const Eigen::VectorXd a = chainedMetric.U.array() - chainedMetric.U.mean();
  const Eigen::VectorXd b = freshMetric.U.array() - freshMetric.U.mean();
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-8);
}
