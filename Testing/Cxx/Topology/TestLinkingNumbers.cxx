// Linking numbers of closed polygons (exact Gauss integral) and exact integer kernels.
#include "IntegerLattice.h"
#include "LinkingNumbers.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <functional>

#include <cmath>
#include <numeric>

namespace
{

cm::Polygon Circle(const Eigen::Vector3d& centre, const Eigen::Vector3d& u, const Eigen::Vector3d& v, double radius,
  int n, double phase = 0.0)
{
  cm::Polygon p;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2.0 * M_PI * i / n + phase;
    p.push_back(centre + radius * (std::cos(t) * u + std::sin(t) * v));
  }
  return p;
}

cm::Polygon Reversed(cm::Polygon p)
{
  std::reverse(p.begin(), p.end());
  return p;
}

// (1, k) curve on the torus of radii R, r: θ = t, φ = k t + offset.
cm::Polygon TorusCurve(double R, double r, int k, double offset, int n)
{
  cm::Polygon p;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2.0 * M_PI * i / n;
    const double phi = k * t + offset;
    const double rho = R + r * std::cos(phi);
    p.emplace_back(rho * std::cos(t), rho * std::sin(t), r * std::sin(phi));
  }
  return p;
}

} // namespace

// Right-handed Hopf link: a counterclockwise unit circle in the xy-plane and a circle through its disk going up
// (+z): by Ampère's law (the Gauss integral is the circulation of the Biot–Savart field) lk = +1.
TEST(LinkingNumbers, HopfLinkIsPlusOneAndSymmetric)
{
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const cm::Polygon a = Circle(Eigen::Vector3d::Zero(), x, y, 1.0, 48);
  // (1 + cos t, 0, −sin t): passes the origin at t = π going in +z.
  const cm::Polygon b = Circle(x, x, -z, 1.0, 40, 0.1);
  const double value = cm::GaussLinkingIntegral(a, b);
  EXPECT_NEAR(value, 1.0, 1e-9);
  EXPECT_EQ(cm::LinkingNumber(a, b), 1);
  EXPECT_EQ(cm::LinkingNumber(b, a), 1);
  EXPECT_EQ(cm::LinkingNumber(Reversed(a), b), -1);
  EXPECT_EQ(cm::LinkingNumber(a, Reversed(b)), -1);
  EXPECT_EQ(cm::LinkingNumber(Reversed(a), Reversed(b)), 1);
}

TEST(LinkingNumbers, SeparatedAndNestedUnlinkedCirclesAreZero)
{
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const cm::Polygon a = Circle(Eigen::Vector3d::Zero(), x, y, 1.0, 32);
  EXPECT_EQ(cm::LinkingNumber(a, Circle(3.0 * x, x, z, 1.0, 32)), 0);
  // Concentric coplanar circles, and a small circle inside the disk but not through it.
  EXPECT_EQ(cm::LinkingNumber(a, Circle(Eigen::Vector3d::Zero(), x, y, 2.0, 32)), 0);
  EXPECT_EQ(cm::LinkingNumber(a, Circle(0.2 * z, x, y, 0.5, 17)), 0);
  // A small circle passing down and up through the disk is unlinked.
  EXPECT_NEAR(cm::GaussLinkingIntegral(a, Circle(0.5 * x, x, z, 0.3, 24)), 0.0, 1e-9);
}

// The torus link T(2, 2k): two parallel (1, k) curves on a torus link k times (sign fixed by orientation).
TEST(LinkingNumbers, TorusLinksT2_2k)
{
  int sign = 0;
  for (int k = 1; k <= 4; ++k)
  {
    const cm::Polygon a = TorusCurve(3.0, 1.0, k, 0.0, 64 * k);
    const cm::Polygon b = TorusCurve(3.0, 1.0, k, M_PI, 64 * k + 3);
    const int lk = cm::LinkingNumber(a, b);
    EXPECT_EQ(std::abs(lk), k) << "k = " << k;
    if (sign == 0)
    {
      sign = lk > 0 ? 1 : -1;
    }
    EXPECT_EQ(lk, sign * k);
    // The core circle of the torus links each (1, k) curve k times as well.
    const cm::Polygon core =
      Circle(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 3.0, 50);
    EXPECT_EQ(std::abs(cm::LinkingNumber(core, a)), k);
    // The z axis closed far away (a huge rectangle) links each curve once.
    const cm::Polygon axis{ { 0, 0, -100 }, { 0, 0, 100 }, { 1000, 0, 100 }, { 1000, 0, -100 } };
    EXPECT_EQ(std::abs(cm::LinkingNumber(axis, a)), 1);
  }
}

TEST(LinkingNumbers, IntersectingPolygonsAreRejected)
{
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  // Edge x = 1, y = 0 of the second square crosses edge y ∈ [−1, 1] of the first at (1, 0, 0).
  const cm::Polygon a{ { -1, -1, 0 }, { 1, -1, 0 }, { 1, 1, 0 }, { -1, 1, 0 } };
  const cm::Polygon b{ { 1, 0, -1 }, { 1, 0, 1 }, { 5, 0, 1 }, { 5, 0, -1 } };
  EXPECT_THROW(cm::LinkingNumber(a, b), std::runtime_error);
  // Moved off by 1e-7 either way, it is (un)linked: an integer, ±1 or 0.
  cm::Polygon inside = b, outside = b;
  for (auto& p : inside)
  {
    p[0] -= 1e-7;
  }
  for (auto& p : outside)
  {
    p[0] += 1e-7;
  }
  EXPECT_EQ(std::abs(cm::LinkingNumber(a, inside)), 1);
  EXPECT_EQ(cm::LinkingNumber(a, outside), 0);
  (void)x;
  (void)y;
  (void)z;
}

TEST(IntegerLattice, LeftKernelIsALatticeBasisNotARationalOne)
{
  // {c : 2 c1 + 4 c2 = 0} = Z (2, −1): a rational basis like (1, −1/2) scaled arbitrarily would be wrong mod 2.
  cm::IntegerMatrix m(2, 1);
  m << 2, 4;
  cm::IntegerMatrix k = cm::IntegerLeftKernel(m);
  ASSERT_EQ(k.rows(), 1);
  EXPECT_EQ(k(0, 0), 2);
  EXPECT_EQ(k(0, 1), -1);
  // cᵀ L = 0 for L = [[0, 2], [0, 0]]: c1 = 0, so the kernel is Z (0, 1), odd in the second entry, although 2 (0, 1)
  // spans the same rational kernel and vanishes mod 2.
  cm::IntegerMatrix l(2, 2);
  l << 0, 2, 0, 0;
  k = cm::IntegerLeftKernel(l);
  ASSERT_EQ(k.rows(), 1);
  EXPECT_EQ(k(0, 0), 0);
  EXPECT_EQ(k(0, 1), 1);
  EXPECT_EQ(cm::RankMod2(k), 1);
}

TEST(IntegerLattice, LeftKernelOfLinkingMatricesOfSolidTori)
{
  // A solid torus with meridian μ and longitude λ framed by the surface with lk(λ⁻, λ⁺) = f: L = [[0, 0], [±1, f]]
  // in the basis (μ, λ); only μ bounds inside, whatever f.
  for (int f = -3; f <= 3; ++f)
  {
    cm::IntegerMatrix l(2, 2);
    l << 0, 0, 1, f;
    const cm::IntegerMatrix k = cm::IntegerLeftKernel(l);
    ASSERT_EQ(k.rows(), 1);
    EXPECT_EQ(k(0, 0), 1);
    EXPECT_EQ(k(0, 1), 0);
  }
  // The complement of an unknotted solid torus inside a ball: λ + f μ bounds (the Seifert longitude), L = [[0, 1],
  // [0, f]] rows (μ, λ): c = (−f, 1) up to sign, odd in μ exactly when f is odd.
  for (int f = -3; f <= 3; ++f)
  {
    cm::IntegerMatrix l(2, 2);
    l << 0, 1, 0, f;
    const cm::IntegerMatrix k = cm::IntegerLeftKernel(l);
    ASSERT_EQ(k.rows(), 1);
    EXPECT_EQ((k.row(0) * l).norm(), 0);
    EXPECT_EQ(std::abs(k(0, 0)), std::abs(f));
    EXPECT_EQ(std::abs(k(0, 1)), 1);
  }
}

TEST(IntegerLattice, KernelOfRandomMatricesIsSaturated)
{
  // Deterministic pseudo-random integer matrices of rank r: the kernel has m − r rows, annihilates M and is
  // saturated (its Hermite form's gcd of maximal minors is 1: it contains every integer solution).
  unsigned state = 12345;
  auto next = [&]() {
    state = state * 1103515245u + 12345u;
    return static_cast<int>((state >> 16) % 7) - 3;
  };
  for (int trial = 0; trial < 30; ++trial)
  {
    const int m = 3 + trial % 4, r = 1 + trial % 3;
    cm::IntegerMatrix a(m, r), b(r, 4);
    for (int i = 0; i < a.size(); ++i)
    {
      a.data()[i] = next();
    }
    for (int i = 0; i < b.size(); ++i)
    {
      b.data()[i] = next();
    }
    const cm::IntegerMatrix M = a * b;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(M.cast<double>());
    const int rank = static_cast<int>(lu.rank());
    const cm::IntegerMatrix k = cm::IntegerLeftKernel(M);
    ASSERT_EQ(k.rows(), m - rank);
    EXPECT_TRUE((k * M).isZero());
    // Saturated (a basis of all integer solutions, not of a sublattice): the gcd of the maximal minors is 1.
    const int rows = static_cast<int>(k.rows());
    long long g = 0;
    std::vector<int> columns(rows);
    std::function<void(int, int)> minors = [&](int start, int depth) {
      if (depth == rows)
      {
        Eigen::MatrixXd sub(rows, rows);
        for (int i = 0; i < rows; ++i)
        {
          for (int j = 0; j < rows; ++j)
          {
            sub(i, j) = static_cast<double>(k(i, columns[j]));
          }
        }
        g = std::gcd(g, std::llabs(std::llround(sub.determinant())));
        return;
      }
      for (int c = start; c < m; ++c)
      {
        columns[depth] = c;
        minors(c + 1, depth + 1);
      }
    };
    minors(0, 0);
    EXPECT_EQ(g, 1) << "trial " << trial;
    EXPECT_EQ(cm::RankMod2(k), m - rank);
  }
}

TEST(IntegerLattice, NullSpaceMod2)
{
  cm::IntegerMatrix rows(2, 4);
  rows << 1, 1, 0, 0, 0, 1, 1, 1;
  const cm::IntegerMatrix n = cm::NullSpaceMod2(rows);
  ASSERT_EQ(n.rows(), 2);
  for (int i = 0; i < n.rows(); ++i)
  {
    for (int j = 0; j < rows.rows(); ++j)
    {
      EXPECT_EQ(rows.row(j).dot(n.row(i)) % 2, 0);
    }
  }
  EXPECT_EQ(cm::RankMod2(n), 2);
}
