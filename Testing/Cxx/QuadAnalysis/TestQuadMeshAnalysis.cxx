// cm::AnalyzeQuadMesh on hand-made quad meshes: valences, curvature, Gauss–Bonnet, colorability, bipartiteness,
// the IMR 2017 formula on planar faces with boundary, the Abel–Jacobi residual of a flat torus and of square-tiled
// surfaces of genus 3 (accuracy, convergence, negative controls), and the exact lattice reduction.
#include "LatticeReduction.h"
#include "QuadMeshAnalysis.h"
#include "QuadTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>

namespace
{

constexpr double Pi = 3.14159265358979323846;

cm::QuadMeshAnalysisResult Analyze(const cm::SurfaceMesh& mesh)
{
  cm::QuadMeshAnalysisResult result;
  std::string error;
  EXPECT_TRUE(cm::AnalyzeQuadMesh(mesh, {}, result, error)) << error;
  return result;
}

// Planar grid of unit squares (i, j) in [0, nx) × [0, ny) kept by `keep`, counterclockwise.
cm::SurfaceMesh PlanarGrid(int nx, int ny, const std::function<bool(int, int)>& keep)
{
  cm::SurfaceMesh mesh;
  std::map<std::pair<int, int>, int> ids;
  auto id = [&](int i, int j)
  {
    auto [it, added] = ids.emplace(std::make_pair(i, j), static_cast<int>(mesh.Points.size()));
    if (added)
    {
      mesh.Points.emplace_back(i, j, 0.0);
    }
    return it->second;
  };
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      if (keep(i, j))
      {
        mesh.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
      }
    }
  }
  return mesh;
}

cm::SurfaceMesh Cube()
{
  cm::SurfaceMesh mesh;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        mesh.Points.emplace_back(i, j, k);
  auto v = [](int i, int j, int k) { return i + 2 * j + 4 * k; };
  mesh.Faces.Add({ v(0, 0, 0), v(0, 1, 0), v(1, 1, 0), v(1, 0, 0) }); // bottom, outward −z
  mesh.Faces.Add({ v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1) }); // top
  mesh.Faces.Add({ v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1) }); // y = 0
  mesh.Faces.Add({ v(0, 1, 0), v(0, 1, 1), v(1, 1, 1), v(1, 1, 0) }); // y = 1
  mesh.Faces.Add({ v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0) }); // x = 0
  mesh.Faces.Add({ v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1) }); // x = 1
  return mesh;
}

// nu × nv quad grid on a torus of revolution.
cm::SurfaceMesh TorusGrid(int nu, int nv)
{
  cm::SurfaceMesh mesh;
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2 * Pi * i / nu, w = 2 * Pi * j / nv;
      mesh.Points.emplace_back((3 + std::cos(w)) * std::cos(u), (3 + std::cos(w)) * std::sin(u), std::sin(w));
    }
  }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
      mesh.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
  return mesh;
}

// A polygon with `sides` corners split into `sides` quads around a centre of valence `sides`.
cm::SurfaceMesh StarPolygon(int sides)
{
  cm::SurfaceMesh mesh;
  mesh.Points.emplace_back(0, 0, 0);
  for (int i = 0; i < sides; ++i)
  {
    const double a = 2 * Pi * i / sides, b = 2 * Pi * (i + 0.5) / sides;
    mesh.Points.emplace_back(std::cos(a), std::sin(a), 0.0);                   // corner 2i+1
    const double r = std::cos(Pi / sides);                                    // edge midpoint radius
    mesh.Points.emplace_back(r * std::cos(b), r * std::sin(b), 0.0);           // midpoint 2i+2
  }
  for (int i = 0; i < sides; ++i)
  {
    const int corner = 1 + 2 * i, mid = 2 + 2 * i, prevMid = i == 0 ? 2 * sides : 2 * i;
    mesh.Faces.Add({ 0, prevMid, corner, mid });
  }
  return mesh;
}

void ExpectGaussBonnet(const cm::QuadMeshAnalysisResult& r)
{
  EXPECT_EQ(r.GaussBonnetResidual, 0);
  double total = 0.0;
  for (double k : r.Curvature)
  {
    total += k;
  }
  EXPECT_NEAR(total, 2 * Pi * r.EulerCharacteristic, 1e-12);
}

} // namespace

TEST(QuadMeshAnalysis, CubeHasEightValenceThreeVertices)
{
  const cm::QuadMeshAnalysisResult r = Analyze(Cube());
  EXPECT_EQ(r.EulerCharacteristic, 2);
  EXPECT_TRUE(r.Closed);
  EXPECT_EQ(r.ValenceHistogram, (std::map<int, int>{ { 3, 8 } }));
  for (int v = 0; v < 8; ++v)
  {
    EXPECT_EQ(r.Valence[v], 3);
    EXPECT_EQ(r.Index[v], -1);
    EXPECT_NEAR(r.Curvature[v], Pi / 2, 1e-15);
  }
  ExpectGaussBonnet(r);
  EXPECT_FALSE(r.Colorable); // odd valences
  EXPECT_TRUE(r.Bipartite);  // the cube graph is bipartite
  EXPECT_TRUE(r.BoundaryRegions.empty());
  EXPECT_FALSE(r.AbelJacobi.Computed);
  EXPECT_EQ(r.AbelJacobi.Reason, "genus 0");
}

TEST(QuadMeshAnalysis, TorusGridIsRegularAndItsAbelJacobiResidualVanishes)
{
  for (auto [nu, nv, bipartite] : { std::make_tuple(8, 6, true), std::make_tuple(9, 6, false) })
  {
    const cm::QuadMeshAnalysisResult r = Analyze(TorusGrid(nu, nv));
    EXPECT_EQ(r.EulerCharacteristic, 0);
    EXPECT_EQ(r.Genus, 1);
    EXPECT_EQ(r.ValenceHistogram, (std::map<int, int>{ { 4, nu * nv } }));
    ExpectGaussBonnet(r);
    EXPECT_TRUE(r.Colorable);
    EXPECT_EQ(r.Bipartite, bipartite) << nu << "x" << nv; // odd cycles around the torus when nu is odd
    ASSERT_TRUE(r.AbelJacobi.Computed) << r.AbelJacobi.Reason;
    EXPECT_TRUE(r.AbelJacobi.Zeros.empty());
    EXPECT_LT(r.AbelJacobi.Residual, 1e-12);
    // Shortest vector of Z + τZ with τ = i nv/nu in the metric |z|²/Im τ: min(1, |τ|)/sqrt(Im τ).
    const double tau = static_cast<double>(nv) / nu;
    EXPECT_NEAR(r.AbelJacobi.ShortestLatticeVector, std::min(1.0, tau) / std::sqrt(tau), 1e-9);
  }
}

TEST(QuadMeshAnalysis, HandMadeValences)
{
  // Pentagon in 5 quads: one valence-5 centre; triangle in 3 quads: one valence-3 centre.
  for (int sides : { 3, 5, 6 })
  {
    const cm::QuadMeshAnalysisResult r = Analyze(StarPolygon(sides));
    EXPECT_EQ(r.Valence[0], sides);
    EXPECT_EQ(r.Index[0], sides - 4);
    EXPECT_NEAR(r.Curvature[0], Pi / 2 * (4 - sides), 1e-12);
    for (int i = 1; i <= 2 * sides; ++i)
    {
      EXPECT_EQ(r.IncidentQuads[i], i % 2 == 1 ? 1 : 2);
      EXPECT_EQ(r.Valence[i], i % 2 == 1 ? 2 : 3);
    }
    std::map<int, int> histogram{ { 2, sides }, { 3, sides } };
    ++histogram[sides]; // the centre (merges with the edge midpoints' valence 3 for the triangle)
    EXPECT_EQ(r.ValenceHistogram, histogram);
    ExpectGaussBonnet(r);
    EXPECT_EQ(r.Colorable, sides % 2 == 0);
    EXPECT_EQ(r.Bipartite, true);
  }
}

TEST(QuadMeshAnalysis, ImrFormulaRectangle)
{
  const cm::QuadMeshAnalysisResult r = Analyze(PlanarGrid(5, 3, [](int, int) { return true; }));
  ExpectGaussBonnet(r);
  ASSERT_EQ(r.BoundaryRegions.size(), 1u);
  const cm::BoundaryRegionResult& b = r.BoundaryRegions[0];
  EXPECT_EQ(b.EulerCharacteristic, 1);
  EXPECT_EQ(b.Predicted, 0); // −4 + 4 corners of type 1
  EXPECT_EQ(b.Found, 0);
  EXPECT_EQ(b.Corners, 4);
  EXPECT_EQ(b.MismatchedCorners, 0);
  EXPECT_TRUE(b.Holds());
  EXPECT_TRUE(r.Colorable);
  EXPECT_TRUE(r.Bipartite);
}

TEST(QuadMeshAnalysis, ImrFormulaLShape)
{
  // 4 × 4 grid without its upper-right 2 × 2 block: five convex corners (n_c = 1) and one reflex (n_c = 3).
  const cm::QuadMeshAnalysisResult r = Analyze(PlanarGrid(4, 4, [](int i, int j) { return i < 2 || j < 2; }));
  ExpectGaussBonnet(r);
  ASSERT_EQ(r.BoundaryRegions.size(), 1u);
  const cm::BoundaryRegionResult& b = r.BoundaryRegions[0];
  EXPECT_EQ(b.EulerCharacteristic, 1);
  EXPECT_EQ(b.Corners, 6);
  EXPECT_EQ(b.Predicted, 0);
  EXPECT_EQ(b.Found, 0);
  EXPECT_TRUE(b.Holds());
  int reflex = 0;
  for (size_t v = 0; v < r.CornerType.size(); ++v)
  {
    reflex += r.CornerType[v] == 3 ? 1 : 0;
  }
  EXPECT_EQ(reflex, 1);
}

TEST(QuadMeshAnalysis, ImrFormulaAnnulus)
{
  // 4 × 4 grid without its central 2 × 2 block: χ = 0, four convex outer and four reflex inner corners.
  const cm::QuadMeshAnalysisResult r =
    Analyze(PlanarGrid(4, 4, [](int i, int j) { return !(i >= 1 && i <= 2 && j >= 1 && j <= 2); }));
  ExpectGaussBonnet(r);
  ASSERT_EQ(r.BoundaryRegions.size(), 1u);
  const cm::BoundaryRegionResult& b = r.BoundaryRegions[0];
  EXPECT_EQ(b.EulerCharacteristic, 0);
  EXPECT_EQ(b.BoundaryLoops, 2);
  EXPECT_EQ(b.Corners, 8);
  EXPECT_EQ(b.Predicted, 0);
  EXPECT_EQ(b.Found, 0);
  EXPECT_TRUE(b.Holds());
}

TEST(QuadMeshAnalysis, ImrFormulaSquareWithRotatedSquareHole)
{
  // Outer square [−1, 1]², hole the diamond |x| + |y| ≤ a. Per quadrant: diamond tip D_i, outer edge midpoint
  // M_i, outer corner C_i, a point P_i on the diamond edge; quads (D_i, M_i, C_i, P_i), (P_i, C_i, M_{i+1}, D_{i+1}).
  const double a = 0.5;
  cm::SurfaceMesh mesh;
  auto rot = [](double x, double y, int k)
  {
    for (int i = 0; i < k; ++i)
    {
      const double t = x;
      x = -y;
      y = t;
    }
    return Eigen::Vector3d(x, y, 0.0);
  };
  for (int i = 0; i < 4; ++i)
  {
    mesh.Points.push_back(rot(a, 0, i));         // D_i = 4i
    mesh.Points.push_back(rot(1, 0, i));         // M_i = 4i+1
    mesh.Points.push_back(rot(1, 1, i));         // C_i = 4i+2
    mesh.Points.push_back(rot(a / 2, a / 2, i)); // P_i = 4i+3
  }
  for (int i = 0; i < 4; ++i)
  {
    const int n = (i + 1) % 4;
    mesh.Faces.Add({ 4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3 });
    mesh.Faces.Add({ 4 * i + 3, 4 * i + 2, 4 * n + 1, 4 * n });
  }
  const cm::QuadMeshAnalysisResult r = Analyze(mesh);
  ExpectGaussBonnet(r);
  ASSERT_EQ(r.BoundaryRegions.size(), 1u);
  const cm::BoundaryRegionResult& b = r.BoundaryRegions[0];
  EXPECT_EQ(b.EulerCharacteristic, 0);
  EXPECT_EQ(b.BoundaryLoops, 2);
  // Outer corners 90° (n_c = 1, +1 each), diamond tips 270° from the face (n_c = 3, −1 each): predicted 0, and
  // this mesh has no interior vertex. Its corners do not follow the types (2 quads at every corner): boundary
  // indices +1 at the outer corners and −1 at the tips, summing to 0.
  EXPECT_EQ(b.Predicted, 0);
  EXPECT_EQ(b.Found, 0);
  EXPECT_TRUE(b.Holds());
  EXPECT_EQ(b.Corners, 8);
  EXPECT_EQ(b.MismatchedCorners, 8);
  EXPECT_EQ(b.BoundaryIndexSum, 0);
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_EQ(r.CornerType[4 * i], 3);
    EXPECT_EQ(r.Index[4 * i], -1);
    EXPECT_EQ(r.CornerType[4 * i + 2], 1);
    EXPECT_EQ(r.Index[4 * i + 2], 1);
    EXPECT_EQ(r.CornerType[4 * i + 1], 2);
    EXPECT_EQ(r.CornerType[4 * i + 3], 2);
  }
  // Refined 2×2 twice: interior vertices appear, all regular; the boundary keeps its quad counts.
  const cm::QuadMeshAnalysisResult fine = Analyze(cm::RefineQuads(cm::RefineQuads(mesh)));
  ExpectGaussBonnet(fine);
  ASSERT_EQ(fine.BoundaryRegions.size(), 1u);
  EXPECT_EQ(fine.BoundaryRegions[0].Predicted, 0);
  EXPECT_EQ(fine.BoundaryRegions[0].Found, 0);
}

TEST(QuadMeshAnalysis, ImrFormulaPolygonsNeedInteriorSingularities)
{
  // Seed 003: a triangle with one element at each corner needs index −1; a pentagon +1; a hexagon +2.
  for (int sides : { 3, 5, 6 })
  {
    const cm::QuadMeshAnalysisResult r = Analyze(StarPolygon(sides));
    ASSERT_EQ(r.BoundaryRegions.size(), 1u);
    const cm::BoundaryRegionResult& b = r.BoundaryRegions[0];
    EXPECT_EQ(b.Predicted, sides - 4) << sides;
    EXPECT_EQ(b.Found, sides - 4) << sides;
    EXPECT_TRUE(b.Holds());
    EXPECT_EQ(b.MismatchedCorners, 0);
  }
}

TEST(QuadMeshAnalysis, ImrFormulaDetectsABoundaryThatDoesNotFollowTheCorners)
{
  // The unit square in 3 quads around a valence-3 centre: predicted 0, found −1; two corners carry two quads
  // and one straight boundary vertex carries one (boundary indices +1, +1, −1).
  cm::SurfaceMesh mesh;
  for (auto [x, y] : { std::pair{ 0.5, 0.5 }, { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 0.5 }, { 1.0, 1.0 }, { 0.0, 1.0 },
         { 0.0, 0.5 } })
  {
    mesh.Points.emplace_back(x, y, 0.0);
  }
  mesh.Faces.Add({ 0, 1, 2, 3 });
  mesh.Faces.Add({ 0, 3, 4, 5 });
  mesh.Faces.Add({ 0, 5, 6, 1 });
  const cm::QuadMeshAnalysisResult r = Analyze(mesh);
  ExpectGaussBonnet(r);
  ASSERT_EQ(r.BoundaryRegions.size(), 1u);
  const cm::BoundaryRegionResult& b = r.BoundaryRegions[0];
  EXPECT_EQ(b.Predicted, 0);
  EXPECT_EQ(b.Found, -1);
  EXPECT_FALSE(b.Holds());
  EXPECT_EQ(b.BoundaryIndexSum, 1); // Predicted − Found, by Gauss–Bonnet
  EXPECT_EQ(r.Index[1], 1);
  EXPECT_EQ(r.Index[5], 1);
  EXPECT_EQ(r.Index[6], -1);
}

TEST(QuadMeshAnalysis, SeveralComponentsGetOneRegionEach)
{
  cm::SurfaceMesh mesh = PlanarGrid(7, 2, [](int i, int) { return i != 3; });
  const cm::QuadMeshAnalysisResult r = Analyze(mesh);
  EXPECT_EQ(r.Components, 2);
  ASSERT_EQ(r.BoundaryRegions.size(), 2u);
  for (const auto& b : r.BoundaryRegions)
  {
    EXPECT_EQ(b.EulerCharacteristic, 1);
    EXPECT_TRUE(b.Holds());
  }
  EXPECT_FALSE(r.AbelJacobi.Computed);
}

TEST(QuadMeshAnalysis, RejectsInvalidInput)
{
  cm::QuadMeshAnalysisResult r;
  std::string error;
  cm::SurfaceMesh triangles;
  triangles.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  triangles.Faces.Add({ 0, 1, 2 });
  EXPECT_FALSE(cm::AnalyzeQuadMesh(triangles, {}, r, error));
  EXPECT_NE(error.find("face is not a quad"), std::string::npos) << error;

  // Three quads on one edge.
  cm::SurfaceMesh fin;
  fin.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 1, -1, 0 }, { 0, -1, 0 }, { 1, 0, 1 },
    { 0, 0, 1 } };
  fin.Faces.Add({ 0, 1, 2, 3 });
  fin.Faces.Add({ 1, 0, 5, 4 });
  fin.Faces.Add({ 0, 1, 6, 7 });
  error.clear();
  EXPECT_FALSE(cm::AnalyzeQuadMesh(fin, {}, r, error));
  EXPECT_NE(error.find("non-manifold"), std::string::npos) << error;
}

TEST(QuadMeshAnalysis, RefinementKeepsTheSurface)
{
  const cm::SurfaceMesh cube = Cube();
  const cm::SurfaceMesh fine = cm::RefineQuads(cube);
  EXPECT_EQ(fine.NumberOfFaces(), 24);
  EXPECT_EQ(fine.NumberOfPoints(), 8 + 12 + 6);
  const cm::QuadMeshAnalysisResult r = Analyze(fine);
  EXPECT_EQ(r.ValenceHistogram, (std::map<int, int>{ { 3, 8 }, { 4, 18 } }));
  ExpectGaussBonnet(r);
}

// --- Abel–Jacobi residual on generated translation surfaces (no files needed) -----------------------------------
//
// A square-tiled surface is a quad mesh whose quads are glued by translations, like the meshes vtkQuadFromFoliation
// makes; the two genus-3 origamis below lie in the stratum H(1,1,1,1) (four cones of angle 4π, valence 8, as for
// a foliation of genus 3 with simple zeros). `Asymmetric*` has no automorphism, `Hyperelliptic*` has the involution
// z ↦ −z (8 fixed points) and so behaves like every genus-2 mesh: its residual vanishes by symmetry.

namespace
{

const std::vector<int> AsymmetricRight = { 2, 3, 9, 7, 8, 4, 5, 1, 6, 0 };
const std::vector<int> AsymmetricTop = { 2, 0, 4, 6, 5, 1, 7, 3, 9, 8 };
const std::vector<int> HyperellipticRight = { 3, 2, 1, 7, 6, 0, 8, 5, 4 };
const std::vector<int> HyperellipticTop = { 7, 2, 3, 4, 8, 1, 5, 0, 6 };

cm::QuadMeshAnalysisResult AnalyzeWith(const cm::SurfaceMesh& mesh, const cm::QuadAnalysisOptions& options)
{
  cm::QuadMeshAnalysisResult result;
  std::string error;
  EXPECT_TRUE(cm::AnalyzeQuadMesh(mesh, options, result, error)) << error;
  EXPECT_TRUE(result.AbelJacobi.Computed) << result.AbelJacobi.Reason;
  return result;
}

// Integer symmetric g × g matrix with entries in −spread..spread (deterministic).
Eigen::MatrixXd IntegerSymmetric(int g, int spread, int seed)
{
  Eigen::MatrixXd b(g, g);
  for (int i = 0; i < g; ++i)
  {
    for (int j = i; j < g; ++j)
    {
      b(i, j) = b(j, i) = static_cast<double>((seed * 7 + i * 5 + j * 3) % (2 * spread + 1) - spread);
    }
  }
  return b;
}

// A Riemann matrix: Ω = X + iY with Y = AAᵀ + 0.3 I (positive definite).
Eigen::MatrixXcd RiemannMatrix(int g, int seed)
{
  Eigen::MatrixXd a(g, g), x(g, g);
  for (int i = 0; i < g; ++i)
  {
    for (int j = 0; j < g; ++j)
    {
      a(i, j) = std::sin(1.3 * (i + 1) * (j + 2) + seed);
      x(i, j) = 0.4 * std::cos(0.7 * (i + j + 1) + seed);
    }
  }
  const Eigen::MatrixXd y = a * a.transpose() + 0.3 * Eigen::MatrixXd::Identity(g, g);
  const Eigen::MatrixXd xs = 0.5 * (x + x.transpose());
  return xs.cast<std::complex<double>>() + std::complex<double>(0.0, 1.0) * y.cast<std::complex<double>>();
}

double Norm(const Eigen::MatrixXcd& omega, const Eigen::VectorXcd& z)
{
  const Eigen::MatrixXd yinv = omega.imag().inverse();
  const Eigen::VectorXd re = z.real(), im = z.imag();
  return std::sqrt(re.dot(yinv * re) + im.dot(yinv * im));
}

// Brute force over all coefficient vectors in a box.
double ShortestByEnumeration(const Eigen::MatrixXcd& omega, int bound)
{
  const int g = static_cast<int>(omega.rows());
  const int base = 2 * bound + 1;
  long long count = 1;
  for (int i = 0; i < 2 * g; ++i)
  {
    count *= base;
  }
  double best = std::numeric_limits<double>::infinity();
  for (long long code = 1; code < count; ++code)
  {
    long long c = code;
    Eigen::VectorXcd z = Eigen::VectorXcd::Zero(g);
    bool zero = true;
    for (int i = 0; i < 2 * g; ++i)
    {
      const double coefficient = static_cast<double>(c % base - bound);
      c /= base;
      zero = zero && coefficient == 0.0;
      z += coefficient * (i < g ? Eigen::VectorXcd::Unit(g, i) : Eigen::VectorXcd(omega.col(i - g)));
    }
    if (!zero)
    {
      best = std::min(best, Norm(omega, z));
    }
  }
  return best;
}

} // namespace

// LLL + enumeration: the shortest lattice vector and the nearest lattice point are exact and do not depend on the
// basis. Ω and Ω + B (B integer symmetric) span the same lattice; a box enumeration in the skewed basis (the
// previous method, |c| ≤ 3) misses short vectors once B is large.
TEST(QuadMeshAnalysis, LatticeReductionIsExactAndIndependentOfTheBasis)
{
  for (int g = 1; g <= 4; ++g)
  {
    for (int seed = 0; seed < 3; ++seed)
    {
      const Eigen::MatrixXcd omega = RiemannMatrix(g, seed);
      const double shortest = cm::ShortestLatticeVector(omega);
      if (g <= 2)
      {
        EXPECT_NEAR(shortest, ShortestByEnumeration(omega, g == 1 ? 12 : 5), 1e-12) << "g " << g;
      }
      const Eigen::MatrixXcd skewed = omega + IntegerSymmetric(g, 6, seed).cast<std::complex<double>>();
      EXPECT_NEAR(cm::ShortestLatticeVector(skewed), shortest, 1e-10 * shortest) << "g " << g;
      // A lattice point plus a small offset: the distance is the offset's length, the reduced vector the offset.
      Eigen::VectorXcd offset(g), point = Eigen::VectorXcd::Zero(g);
      for (int i = 0; i < g; ++i)
      {
        offset(i) = std::complex<double>(0.013 * (i + 1), -0.007 * (2 - i)) * shortest;
        point += double(3 * i - 4) * Eigen::VectorXcd::Unit(g, i) + double(5 - 2 * i) * Eigen::VectorXcd(skewed.col(i));
      }
      Eigen::VectorXcd reduced;
      EXPECT_NEAR(cm::LatticeDistance(omega, point + offset, &reduced), Norm(omega, offset), 1e-10);
      EXPECT_LT((reduced - offset).cwiseAbs().maxCoeff(), 1e-10);
      EXPECT_NEAR(cm::LatticeDistance(skewed, point + offset, nullptr), Norm(omega, offset), 1e-10);
    }
  }
}

TEST(QuadMeshAnalysis, TranslationFormOfTorusAndOrigamiButNotOfTheCube)
{
  const cm::SurfaceMesh torus = TorusGrid(8, 6);
  const cm::MeshTopology torusTopology(torus.NumberOfPoints(), torus.Faces);
  const Eigen::VectorXcd dz = cm::TranslationForm(torusTopology);
  ASSERT_EQ(dz.size(), torusTopology.NumberOfEdges());
  for (int f = 0; f < torus.NumberOfFaces(); ++f)
  {
    std::complex<double> circulation = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      circulation += double(torusTopology.FaceEdgeSign(f, c)) * dz(torusTopology.FaceEdge(f, c));
    }
    EXPECT_EQ(circulation, std::complex<double>(0.0, 0.0)); // closed, and every value is ±1 or ±i
  }
  const cm::SurfaceMesh cube = Cube();
  EXPECT_EQ(cm::TranslationForm(cm::MeshTopology(cube.NumberOfPoints(), cube.Faces)).size(), 0); // holonomy
  const cm::SurfaceMesh origami = cmtest::Origami(AsymmetricRight, AsymmetricTop, 4);
  const cm::QuadMeshAnalysisResult r = AnalyzeWith(origami, {});
  EXPECT_EQ(r.Genus, 3);
  EXPECT_EQ(r.ValenceHistogram, (std::map<int, int>{ { 4, 10 * 16 - 8 }, { 8, 4 } }));
  EXPECT_TRUE(r.AbelJacobi.TranslationSurface);
}

// The hyperelliptic involution σ (σ*dz = −dz) maps the configuration onto itself and acts by −1 on all forms,
// so μ(p) + μ(σp) is the same for every p and the residual vanishes to rounding whatever the discretization
// error: such meshes (all genus-2 meshes of the pipeline) do not test accuracy.
TEST(QuadMeshAnalysis, AbelJacobiResidualVanishesBySymmetryOnAHyperellipticOrigami)
{
  const cm::SurfaceMesh mesh = cmtest::Origami(HyperellipticRight, HyperellipticTop, 16);
  EXPECT_EQ(cmtest::CountAutomorphisms(mesh, -1.0), 1);
  const cm::QuadMeshAnalysisResult r = AnalyzeWith(mesh, {});
  EXPECT_EQ(r.Genus, 3);
  EXPECT_LT(r.AbelJacobi.Residual, 1e-10);
}

// The asymmetric origami (no automorphism) measures the discretization error itself: with the graded solver
// mesh the residual is ~1e-3 at 2560 quads and shrinks under 2×2 refinement (same basis, same φ); on the plain
// quad graph (the previous method: unit weights, first order next to the cones) it is more than ten times larger.
TEST(QuadMeshAnalysis, AbelJacobiResidualOnAnAsymmetricOrigamiShrinksUnderRefinement)
{
  const cm::SurfaceMesh coarse = cmtest::Origami(AsymmetricRight, AsymmetricTop, 16);
  for (std::complex<double> factor : { std::complex<double>(1, 0), std::complex<double>(-1, 0),
         std::complex<double>(0, 1), std::complex<double>(0, -1) })
  {
    EXPECT_EQ(cmtest::CountAutomorphisms(coarse, factor), 0) << factor;
  }
  const cm::QuadMeshAnalysisResult r0 = AnalyzeWith(coarse, {});
  ASSERT_GE(r0.Faces, 2000);
  EXPECT_LT(r0.AbelJacobi.Residual, 2e-3);
  EXPECT_GT(r0.AbelJacobi.Residual, 1e-6); // a genuine discretization error, not a symmetric cancellation
  for (const cm::ZeroLocation& z : r0.AbelJacobi.Zeros)
  {
    EXPECT_TRUE(z.Refined);
    EXPECT_EQ(z.Order, 1);
  }
  cm::QuadAnalysisOptions same;
  same.Form = r0.AbelJacobi.FormIndex;
  same.CanonicalCycles = cm::RefineWalks(coarse, r0.AbelJacobi.Cycles);
  const cm::QuadMeshAnalysisResult r1 = AnalyzeWith(cm::RefineQuads(coarse), same);
  EXPECT_EQ(r1.AbelJacobi.FormName, r0.AbelJacobi.FormName);
  EXPECT_LT(r1.AbelJacobi.Residual, 0.7 * r0.AbelJacobi.Residual);
  // Same period matrix to discretization error (the basis follows the refinement).
  EXPECT_LT((r1.AbelJacobi.Omega - r0.AbelJacobi.Omega).cwiseAbs().maxCoeff(), 1e-3);

  cm::QuadAnalysisOptions plain;
  plain.Subdivision = 1;
  plain.GradeCones = false;
  const cm::QuadMeshAnalysisResult p0 = AnalyzeWith(coarse, plain);
  EXPECT_EQ(p0.AbelJacobi.SolverVertices, r0.Vertices);
  EXPECT_GT(p0.AbelJacobi.Residual, 10.0 * r0.AbelJacobi.Residual);
}

// Negative controls: a divisor that is not a quad-mesh divisor. Moving one unit of multiplicity from a cone c to
// a neighbour w changes μ by μ(w) − μ(c), which is never a lattice vector: w − c principal would be a meromorphic
// function of degree 1, impossible in genus ≥ 1 (the Abel–Jacobi map is injective). Moving the whole cone by one
// edge changes it by 4(μ(w) − μ(c)), a non-zero vector shorter than the shortest lattice vector here.
TEST(QuadMeshAnalysis, AbelJacobiResidualOfAMovedDivisorPointIsLarge)
{
  const cm::SurfaceMesh mesh = cmtest::Origami(AsymmetricRight, AsymmetricTop, 16);
  const cm::QuadMeshAnalysisResult r = AnalyzeWith(mesh, {});
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  std::vector<std::pair<int, int>> divisor;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (r.Valence[v] != 4)
    {
      divisor.push_back({ v, r.Valence[v] - 4 });
    }
  }
  ASSERT_EQ(divisor.size(), 4u);
  const int cone = divisor[0].first;
  const auto& ends = topology.EdgeVertices(topology.VertexEdge(cone, 0));
  const int neighbour = ends[0] == cone ? ends[1] : ends[0];

  cm::QuadAnalysisOptions options;
  options.Divisor = divisor; // the mesh's own divisor: same as the default
  EXPECT_NEAR(AnalyzeWith(mesh, options).AbelJacobi.Residual, r.AbelJacobi.Residual, 1e-12);

  options.Divisor = divisor;
  options.Divisor[0].second -= 1;
  options.Divisor.push_back({ neighbour, 1 });
  const double oneUnit = AnalyzeWith(mesh, options).AbelJacobi.Residual;
  EXPECT_GT(oneUnit, 0.05);
  EXPECT_GT(oneUnit, 50.0 * r.AbelJacobi.Residual);

  options.Divisor = divisor;
  options.Divisor[0].first = neighbour;
  EXPECT_GT(AnalyzeWith(mesh, options).AbelJacobi.Residual, 0.05);

  options.Divisor = { { cone, 3 } };
  cm::QuadMeshAnalysisResult wrong;
  std::string error;
  ASSERT_TRUE(cm::AnalyzeQuadMesh(mesh, options, wrong, error));
  EXPECT_FALSE(wrong.AbelJacobi.Computed);
  EXPECT_NE(wrong.AbelJacobi.Reason.find("degree 3"), std::string::npos) << wrong.AbelJacobi.Reason;
}
