// Boundary-aligned quads of surfaces with boundary that have no canonical flat domain (genus >= 1, planar domains
// whose loops all turn concavely): the symmetric part of an integer grid map of a symmetric form of the Schottky
// double (BoundaryQuadsSymmetric.cxx, Documentation/BoundaryQuads.md "General topology"). Generated surfaces, and
// the shared b_chipped_torus.obj (skipped when ../shared/data is absent).
#include "BoundaryQuadChecks.h"
#include "BoundaryQuads.h"
#include "BoundaryQuadsSteps.h"
#include "CubeMapQuads.h"
#include "MeshTopology.h"
#include "MeshValidation.h"
#include "SharedData.h"
#include "TestSurfaces.h"
#include "VTKTestUtilities.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"
#include "vtkGenusSurfaceSource.h"
#include "vtkQuadFromBoundaryMap.h"

#include <vtkFieldData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace
{

constexpr double Pi = 3.14159265358979323846;

cm::SurfaceMesh SurfaceOf(vtkPolyData* polyData)
{
  cm::SurfaceMesh mesh;
  std::string error;
  EXPECT_TRUE(cm::FromPolyData(polyData, mesh, error)) << error;
  return mesh;
}

double Diagonal(const cm::SurfaceMesh& mesh)
{
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : mesh.Points)
  {
    box.extend(p);
  }
  return box.diagonal().norm();
}

/// The facts every such result must show: the domain, each input loop exactly one quad loop, every boundary point
/// on the input boundary (brute force, relative to the diagonal), the IMR 2017 formula Σ = 4χ exactly, no fold, and
/// the singular vertices exactly at the form's zeros: an interior zero of order m a vertex of valence 4(m + 1), a
/// boundary zero a boundary vertex of valence 2(m + 1) + 1, nothing else singular; 2 × interior orders + boundary
/// orders = 2 genus(double) − 2.
void ExpectFaithful(const cm::SurfaceMesh& mesh, const cm::BoundaryQuadMesh& r, int loops, double hausdorff)
{
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  EXPECT_EQ(r.Domain, cm::BoundaryDomain::General);
  EXPECT_EQ(r.BoundaryLoops, loops);
  EXPECT_TRUE(r.ClosedBoundaryLoops);
  EXPECT_EQ(r.QuadBoundaryLoops, loops);
  int count = 0;
  EXPECT_LT(cmtest::BoundaryDistance(mesh, r.Points, r.Quads, count) / Diagonal(mesh), 1e-9);
  EXPECT_TRUE(r.FormulaHolds);
  EXPECT_EQ(r.FormulaSum, 4 * topology.EulerCharacteristic());
  EXPECT_EQ(r.FoldedQuads, 0);
  EXPECT_EQ(r.FormsGenus, 2 * topology.Genus() + loops - 1);
  std::vector<char> boundaryVertex(mesh.NumberOfPoints(), 0);
  for (const auto& loop : topology.BoundaryLoops())
  {
    for (int v : loop)
    {
      boundaryVertex[v] = 1;
    }
  }
  int orders = 0, interiorZeros = 0, boundaryZeros = 0;
  std::map<int, int> expected; // valence → how many singular points should have it
  for (const cm::Zero& z : r.FormZeros)
  {
    const bool onBoundary = z.Vertex < mesh.NumberOfPoints() && boundaryVertex[z.Vertex];
    orders += (onBoundary ? 1 : 2) * z.Order;
    (onBoundary ? boundaryZeros : interiorZeros) += 1;
    ++expected[onBoundary ? 2 * (z.Order + 1) + 1 : 4 * (z.Order + 1)];
  }
  if (r.CornerCones)
  {
    // Corners at the sharp turns: a reflex one with 3 quads (valence 4), a convex one with 1 (valence 2).
    for (size_t c = 0; c < r.Corners.size(); ++c)
    {
      EXPECT_TRUE(boundaryVertex[r.Corners[c]]);
      ++expected[r.CornerQuads[c] + 1];
      ++boundaryZeros;
    }
    EXPECT_EQ(r.SharpCandidates + r.ReflexCandidates, static_cast<int>(r.Corners.size()));
  }
  else
  {
    EXPECT_EQ(orders, 2 * r.FormsGenus - 2);
  }
  EXPECT_EQ(r.InteriorSingular, interiorZeros);
  EXPECT_EQ(r.BoundarySingular, boundaryZeros);
  std::map<int, int> found;
  for (size_t p = 0; p < r.Points.size(); ++p)
  {
    const bool onBoundary = r.PointLoop[p] >= 0;
    if (r.Valence[p] != (onBoundary ? 3 : 4))
    {
      ++found[r.Valence[p]];
    }
  }
  EXPECT_EQ(found, expected);
  EXPECT_TRUE(r.SingularAtZeros);
  double forward = 0.0, backward = 0.0;
  cm::QuadSurfaceHausdorff(mesh, r.Points, r.Quads, forward, backward);
  const double relative = std::max(forward, backward) / Diagonal(mesh);
  EXPECT_LT(relative, hausdorff);
  std::cout << r.Quads.size() << " quads, "
            << (r.CornerCones ? std::string("corner cones") : "form " + std::to_string(r.SymmetricForm))
            << " of the genus-" << r.FormsGenus
            << " double, " << interiorZeros << " interior and " << boundaryZeros << " boundary zeros, Hausdorff "
            << 100.0 * relative << "%, boundary snap " << r.BoundarySnap / Diagonal(mesh) << ", " << r.TotalMs
            << " ms\n";
}

double MinScaledJacobian(const cm::BoundaryQuadMesh& r)
{
  return cm::MinQuadScaledJacobian(r.Points, r.Quads);
}

cm::BoundaryQuadMesh Quads(const cm::SurfaceMesh& mesh, int target)
{
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  cm::BoundaryQuadOptions options;
  options.TargetQuadCount = target;
  cm::BoundaryQuadMesh r;
  std::string error;
  EXPECT_TRUE(cm::ComputeBoundaryQuads(mesh, topology, options, r, error)) << error;
  return r;
}

/// A torus of revolution (R = 2, r = 0.8, 96 × 40 cells) with `holes` round holes cut on its outer equator.
cm::SurfaceMesh TorusWithHoles(int holes)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 0.8, 96, 40);
  return cmtest::WithoutFaces(torus, [holes](const Eigen::Vector3d& c) {
    for (int k = 0; k < holes; ++k)
    {
      const double t = 2.0 * Pi * k / holes;
      if ((c - Eigen::Vector3d(2.8 * std::cos(t), 2.8 * std::sin(t), 0.0)).norm() < 0.35)
      {
        return true;
      }
    }
    return false;
  });
}

} // namespace

// Genus 1 with one hole: the double has genus 2, each symmetric form two zeros (2 × interior + boundary = 2).
TEST(BoundarySymmetricQuads, TorusWithOneHole)
{
  const cm::SurfaceMesh mesh = TorusWithHoles(1);
  const cm::BoundaryQuadMesh r = Quads(mesh, 3000);
  ExpectFaithful(mesh, r, 1, 0.01);
  EXPECT_NEAR(static_cast<double>(r.Quads.size()), 3000.0, 300.0);
}

// Genus 1 with a square hole (the cells of 6 × 6 parameter steps removed): its 4 reflex corners alone satisfy
// Gauss–Bonnet on the double (4 cones of valence 6: 4 × (4 − 6) = 4χ(D)), so the quads are the flat torus minus a
// rectangle: corners of 3 quads at the 4 turns, no other singular vertex, and nearly square quads.
TEST(BoundarySymmetricQuads, TorusWithSquareHoleHasItsCorners)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 0.8, 96, 40);
  const cm::SurfaceMesh mesh = cmtest::WithoutFaces(torus, [](const Eigen::Vector3d& c) {
    const double u = std::atan2(c.y(), c.x());
    const double v = std::atan2(c.z(), std::hypot(c.x(), c.y()) - 2.0);
    return std::abs(u) < 6.0 * Pi / 96.0 && std::abs(v) < 6.0 * Pi / 40.0;
  });
  const cm::BoundaryQuadMesh r = Quads(mesh, 3000);
  ASSERT_TRUE(r.CornerCones) << r.CornerConeFallback;
  ExpectFaithful(mesh, r, 1, 0.01);
  EXPECT_EQ(r.Corners.size(), 4u);
  EXPECT_EQ(r.InteriorSingular, 0);
  EXPECT_GT(MinScaledJacobian(r), 0.9);
}

// Genus 1 with two holes: the double has genus 3, total order 4.
TEST(BoundarySymmetricQuads, TorusWithTwoHoles)
{
  const cm::SurfaceMesh mesh = TorusWithHoles(2);
  ExpectFaithful(mesh, Quads(mesh, 3000), 2, 0.01);
}

// A pair of pants: the sphere with three small round holes, every loop turning concavely, so no loop can be an outer
// rectangle; χ = −1 needs singular vertices of total −4, which the form's zeros give. With a harmonic measure (an
// interior saddle, valence 8) the quads next to the saddle are large (|ζ| is small around it: 1.78% Hausdorff at
// 4000 quads); the combination that puts the outer loop's value between the holes' has its two zeros on that loop
// (boundary vertices with 4 quads), and is chosen.
cm::SurfaceMesh Pants()
{
  return SurfaceOf(cmtest::DiskWithRoundHoles(
    2.0, { Eigen::Vector3d(-0.9, 0.0, 0.4), Eigen::Vector3d(0.9, 0.0, 0.4) }, 0.08, 1.0));
}

TEST(BoundarySymmetricQuads, SphereWithThreeHoles)
{
  const cm::SurfaceMesh mesh = Pants();
  const cm::BoundaryQuadMesh r = Quads(mesh, 4000);
  ExpectFaithful(mesh, r, 3, 0.01);
  EXPECT_EQ(r.FormulaSum, -4);
}

// Genus 2 with one hole (vtkGenusSurfaceSource with the faces near one point removed): the double has genus 4.
TEST(BoundarySymmetricQuads, GenusTwoWithOneHole)
{
  vtkNew<vtkGenusSurfaceSource> source;
  source->SetGenus(2);
  source->SetResolution(40);
  source->Update();
  const cm::SurfaceMesh closed = SurfaceOf(source->GetOutput());
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : closed.Points)
  {
    box.extend(p);
  }
  const Eigen::Vector3d top = closed.Points[0];
  const double radius = 0.06 * box.diagonal().norm();
  const cm::SurfaceMesh mesh =
    cmtest::WithoutFaces(closed, [&](const Eigen::Vector3d& c) { return (c - top).norm() < radius; });
  ExpectFaithful(mesh, Quads(mesh, 4000), 1, 0.01);
}

// The annulus 1 <= r <= 2 through the symmetric form (not the default cylinder map): its only symmetric form is
// dθ up to scale, so the quads are the flat cylinder's grid with no singular vertex, n quads around and rows/n the
// modulus log 2 / 2π up to one row's rounding.
TEST(BoundarySymmetricQuads, AnnulusIsTheFlatCylinder)
{
  cm::SurfaceMesh mesh;
  const int n = 128, m = 24;
  for (int j = 0; j <= m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double r = std::pow(2.0, static_cast<double>(j) / m), t = 2.0 * Pi * (i + 0.5 * (j % 2)) / n;
      mesh.Points.emplace_back(r * std::cos(t), r * std::sin(t), 0.0);
    }
  }
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int a = j * n + i, b = j * n + (i + 1) % n, c = (j + 1) * n + i, d = (j + 1) * n + (i + 1) % n;
      if (j % 2 == 0)
      {
        mesh.Faces.Add({ a, b, c });
        mesh.Faces.Add({ b, d, c });
      }
      else
      {
        mesh.Faces.Add({ a, d, c });
        mesh.Faces.Add({ a, b, d });
      }
    }
  }
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  cm::BoundaryQuadOptions options;
  options.TargetQuadCount = 2000;
  cm::BoundaryQuadMesh r;
  r.BoundaryLoops = 2;
  r.EulerCharacteristic = 0;
  std::string error;
  ASSERT_TRUE(cm::boundaryquads::SymmetricFormQuads(mesh, topology, options, r, error)) << error;
  int outer = 0;
  for (size_t p = 0; p < r.Points.size(); ++p)
  {
    outer += r.PointLoop[p] >= 0 && r.Points[p].norm() > 1.5 ? 1 : 0;
  }
  const double rows = static_cast<double>(r.Quads.size()) / outer;
  EXPECT_DOUBLE_EQ(rows, std::round(rows)); // a grid: the same number of quads in every row
  EXPECT_NEAR(rows / outer, std::log(2.0) / (2.0 * Pi), 1.0 / outer);
  EXPECT_TRUE(r.FormZeros.empty());
  std::cout << "annulus: " << outer << " quads around, " << rows << " rows, modulus " << rows / outer
            << " (exact " << std::log(2.0) / (2.0 * Pi) << ")\n";
}

// The shared genus-1 surface with one boundary loop, through the filter (normalized frame, world units back).
TEST(BoundarySymmetricQuads, SharedChippedTorus)
{
  CM_REQUIRE_SHARED_FILE(path, "b_chipped_torus.obj");
  std::string error;
  vtkSmartPointer<vtkPolyData> surface = cm::ReadSurfaceFile(path, error);
  ASSERT_TRUE(surface) << error;
  vtkNew<vtkQuadFromBoundaryMap> filter;
  filter->SetInputData(surface);
  filter->SetTargetQuadCount(4000);
  filter->Update();
  ASSERT_NE(filter->GetResult(), nullptr);
  const cm::SurfaceMesh mesh = SurfaceOf(surface);
  // Its hole is a chip with 4 reflex turns of −86°: the flat torus minus a rectangle, corners of 3 quads there.
  const cm::BoundaryQuadMesh& r = *filter->GetResult();
  ExpectFaithful(mesh, r, 1, 0.01);
  EXPECT_TRUE(r.CornerCones) << r.CornerConeFallback;
  EXPECT_EQ(r.Corners.size(), 4u);
  EXPECT_EQ(r.InteriorSingular, 0);
  EXPECT_GT(MinScaledJacobian(r), 0.9);
  vtkFieldData* fd = filter->GetOutput()->GetFieldData();
  EXPECT_EQ(vtkStringArray::SafeDownCast(fd->GetAbstractArray("Map"))->GetValue(0), "symmetric_form");
  EXPECT_EQ(fd->GetArray("FormsGenus")->GetComponent(0, 0), 2.0);
  EXPECT_EQ(fd->GetArray("CornerCones")->GetComponent(0, 0), 1.0);
}

// Random tori with holes: 1 to 3 holes, each a rectangle of parameter cells (sharp corners) or a round cut (a
// staircase), on grids of 24..60 × 12..30 cells, at 50..1500 quads. Every call either fails with a reason or returns
// quads whose loops are the input's, on its boundary, with Σ = 4χ, singular exactly at the zeros or corners.
TEST(BoundarySymmetricQuads, RandomToriWithHolesSucceedOrSayWhy)
{
  std::mt19937 random(20261218);
  int succeeded = 0, refused = 0, corners = 0;
  for (int trial = 0; trial < 30; ++trial)
  {
    const int nu = std::uniform_int_distribution<int>(24, 60)(random);
    const int nv = std::uniform_int_distribution<int>(12, 30)(random);
    const int holes = std::uniform_int_distribution<int>(1, 3)(random);
    std::vector<std::array<double, 4>> cuts; // (u, v, half-width, 1 for a rectangle / 0 for a round cut)
    for (int k = 0; k < holes; ++k)
    {
      cuts.push_back({ 2.0 * Pi * k / holes, std::uniform_real_distribution<double>(-1.0, 1.0)(random),
        std::uniform_real_distribution<double>(0.15, 0.5)(random),
        std::uniform_int_distribution<int>(0, 1)(random) == 1 ? 1.0 : 0.0 });
    }
    const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(2.0, 0.8, nu, nv);
    const cm::SurfaceMesh mesh = cmtest::WithoutFaces(torus, [&](const Eigen::Vector3d& c) {
      const double u = std::atan2(c.y(), c.x());
      const double v = std::atan2(c.z(), std::hypot(c.x(), c.y()) - 2.0);
      for (const auto& cut : cuts)
      {
        const double du = std::remainder(u - cut[0], 2.0 * Pi), dv = std::remainder(v - cut[1], 2.0 * Pi);
        if (cut[3] == 1.0 ? std::abs(du) < cut[2] && std::abs(dv) < 2.0 * cut[2] : std::hypot(du, dv) < cut[2])
        {
          return true;
        }
      }
      return false;
    });
    const cm::ValidationReport report = cmtest::ValidateOpenSurface(mesh);
    if (report.HasErrors() || report.Topology->BoundaryLoops().empty())
    {
      continue; // a pinched vertex between two cuts: not this function's input
    }
    cm::BoundaryQuadOptions options;
    options.TargetQuadCount = std::uniform_int_distribution<int>(50, 1500)(random);
    cm::BoundaryQuadMesh r;
    std::string error;
    bool ok = false;
    EXPECT_NO_THROW(ok = cm::ComputeBoundaryQuads(mesh, *report.Topology, options, r, error)) << "trial " << trial;
    if (!ok)
    {
      EXPECT_FALSE(error.empty()) << "trial " << trial;
      std::cout << "trial " << trial << ": " << error.substr(0, 160) << "\n";
      ++refused;
      continue;
    }
    ++succeeded;
    corners += r.CornerCones ? 1 : 0;
    EXPECT_TRUE(r.FormulaHolds) << "trial " << trial;
    EXPECT_TRUE(r.ClosedBoundaryLoops) << "trial " << trial;
    EXPECT_TRUE(r.SingularAtZeros) << "trial " << trial;
    int count = 0;
    EXPECT_LT(cmtest::BoundaryDistance(mesh, r.Points, r.Quads, count) / Diagonal(mesh), 1e-9) << "trial " << trial;
  }
  std::cout << "random tori with holes: " << succeeded << " meshed (" << corners << " with corner cones), "
            << refused << " refused with a reason\n";
  EXPECT_GT(succeeded, 0);
}

