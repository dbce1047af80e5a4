// The hex-existence check (Erickson 2014) on exact generated quad surfaces, with both algorithms: genus 0 (cube
// grids, diagonal collapses), Mitchell's 3×4 tori and torus grids of every parity, genus-2 handlebodies, domains
// with disconnected boundary, bad inputs.
#include "HexExistence.h"
#include "LinkingNumbers.h"
#include "MeshTopology.h"
#include "MeshValidation.h"
#include "QuadSurfaces.h"
#include "Z2Homology.h"

#include <gtest/gtest.h>

#include <set>

namespace
{

using cm::HexCheckMethod;

cm::HexCheckResult Check(const cm::SurfaceMesh& mesh, HexCheckMethod method)
{
  cm::HexCheckOptions options;
  options.Method = method;
  return cm::CheckHexExistence(mesh, options);
}

bool BoundsByHomology(const cm::SurfaceMesh& mesh, const std::vector<std::vector<int>>& walks)
{
  const cm::TetrahedralMesh tets = cm::TetrahedralizeDomain(mesh);
  const cm::Z2DomainHomology homology(tets);
  std::vector<std::vector<int>> mapped;
  for (const auto& walk : walks)
  {
    mapped.emplace_back();
    for (int v : walk)
    {
      mapped.back().push_back(tets.SurfaceVertex.at(v));
    }
  }
  return homology.Bounds(mapped);
}

bool BoundsByLinking(const cm::SurfaceMesh& mesh, const std::vector<std::vector<int>>& walks)
{
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  const cm::HomologyGenerators generators = cm::TreeCotreeGenerators(topology, mesh.Points);
  const cm::LinkingAnalysis linking(mesh, generators);
  return linking.Bounds(walks, /*mod2=*/true);
}

// Every walk of the cycle runs along mesh edges, and the edge count is right.
void ExpectClosedWalks(const cm::SurfaceMesh& mesh, const cm::HandleCycle& cycle)
{
  const cm::MeshTopology topology(mesh.NumberOfPoints(), mesh.Faces);
  int edges = 0;
  for (const auto& walk : cycle.Walks)
  {
    cm::Chain chain;
    std::string error;
    EXPECT_TRUE(cm::ChainOfClosedWalk(topology, walk, chain, error)) << error;
    edges += static_cast<int>(walk.size());
  }
  EXPECT_EQ(edges, cycle.Edges);
  EXPECT_EQ(cycle.Odd, edges % 2 == 1);
}

// Runs the three methods; they must agree on the verdict, the reason and the parities of the handle basis, every
// handle cycle must bound in Ω by the other algorithm, and a witness must be odd. Returns the "both" result.
cm::HexCheckResult CheckAgreeing(const cm::SurfaceMesh& mesh)
{
  const cm::HexCheckResult linking = Check(mesh, HexCheckMethod::Linking);
  const cm::HexCheckResult homology = Check(mesh, HexCheckMethod::Homology);
  const cm::HexCheckResult both = Check(mesh, HexCheckMethod::Both);
  EXPECT_EQ(linking.Method, "linking");
  EXPECT_EQ(homology.Method, "homology");
  EXPECT_EQ(both.Method, "both");
  for (const cm::HexCheckResult* r : { &homology, &both })
  {
    EXPECT_EQ(r->AdmitsHexMesh, linking.AdmitsHexMesh);
    EXPECT_EQ(r->Reason, linking.Reason);
    EXPECT_EQ(r->HandleCycles.size(), linking.HandleCycles.size());
    EXPECT_EQ(r->Witness >= 0, linking.Witness >= 0);
  }
  int genus = 0;
  for (int g : linking.ComponentGenus)
  {
    genus += g;
  }
  EXPECT_EQ(static_cast<int>(linking.HandleCycles.size()), genus);
  // Cross-checks: linking handle cycles bound by Z2 homology, homology ones by linking numbers.
  for (const cm::HandleCycle& cycle : linking.HandleCycles)
  {
    ExpectClosedWalks(mesh, cycle);
    EXPECT_TRUE(BoundsByHomology(mesh, cycle.Walks));
  }
  for (const cm::HandleCycle& cycle : homology.HandleCycles)
  {
    ExpectClosedWalks(mesh, cycle);
    EXPECT_TRUE(BoundsByLinking(mesh, cycle.Walks));
  }
  for (const cm::HexCheckResult* r : { &linking, &homology, &both })
  {
    int odd = 0;
    for (const cm::HandleCycle& cycle : r->HandleCycles)
    {
      odd += cycle.Odd ? 1 : 0;
    }
    EXPECT_LE(odd, 1);
    if (r->Witness >= 0)
    {
      const cm::HandleCycle& w = r->HandleCycles[r->Witness];
      EXPECT_TRUE(w.Odd);
      EXPECT_EQ(w.Edges % 2, 1);
      EXPECT_TRUE(BoundsByHomology(mesh, w.Walks));
      EXPECT_TRUE(BoundsByLinking(mesh, w.Walks));
    }
    else
    {
      EXPECT_EQ(odd, 0);
    }
  }
  // Eppstein: a bipartite mesh (with an even number of quads per domain component) always admits.
  if (linking.Bipartite && linking.EvenQuadCount)
  {
    EXPECT_TRUE(linking.AdmitsHexMesh);
  }
  return both;
}

std::string InputError(const cm::SurfaceMesh& mesh, HexCheckMethod method = HexCheckMethod::Linking)
{
  try
  {
    Check(mesh, method);
  }
  catch (const cm::HexInputError& error)
  {
    return error.what();
  }
  catch (const std::exception& error)
  {
    return std::string("unexpected non-input error: ") + error.what();
  }
  return "no error";
}

// Voxels of a w × h × 1 slab with 1 × 1 holes at the given (x, y).
std::vector<cmtest::Voxel> SlabWithHoles(int w, int h, const std::vector<std::array<int, 2>>& holes)
{
  std::vector<cmtest::Voxel> removed;
  for (const auto& hole : holes)
  {
    removed.push_back({ hole[0], hole[1], 0 });
  }
  return cmtest::Without(cmtest::BoxVoxels(w, h, 1), removed);
}

// The top rim of the hole at (x, y) in a unit-thickness slab, and its new copy pushed radially outward in z = 1.
cm::SurfaceMesh WithStripAroundHole(const cm::SurfaceMesh& slab, int x, int y)
{
  const std::vector<int> rim = cmtest::FindVertices(slab,
    { { double(x), double(y), 1 }, { x + 1.0, double(y), 1 }, { x + 1.0, y + 1.0, 1 }, { double(x), y + 1.0, 1 } });
  const Eigen::Vector3d centre(x + 0.5, y + 0.5, 1.0);
  return cmtest::InsertQuadStrip(slab, rim, [&](const Eigen::Vector3d& p) { return p + 0.5 * (p - centre); });
}

std::vector<cmtest::Voxel> TorusVoidBlock()
{
  std::vector<cmtest::Voxel> ring;
  for (int i = 1; i <= 5; ++i)
  {
    for (int j = 1; j <= 5; ++j)
    {
      if (i == 1 || i == 5 || j == 1 || j == 5)
      {
        ring.push_back({ i, j, 1 });
      }
    }
  }
  return cmtest::Without(cmtest::BoxVoxels(7, 7, 3), ring);
}

} // namespace

// --- genus 0 ----------------------------------------------------------------------------------------------------

TEST(HexExistence, CubeGridBoundariesAdmit)
{
  for (const std::array<int, 3> n : { std::array<int, 3>{ 1, 1, 1 }, { 2, 3, 4 }, { 3, 3, 3 }, { 1, 2, 5 } })
  {
    const cm::SurfaceMesh mesh = cmtest::VoxelBoundary(cmtest::BoxVoxels(n[0], n[1], n[2]));
    const cm::HexCheckResult r = CheckAgreeing(mesh);
    EXPECT_TRUE(r.AdmitsHexMesh);
    EXPECT_EQ(r.Reason, "admits");
    EXPECT_EQ(r.Quads, 2 * (n[0] * n[1] + n[1] * n[2] + n[0] * n[2]));
    EXPECT_TRUE(r.EvenQuadCount);
    EXPECT_EQ(r.BoundaryComponents, 1);
    EXPECT_EQ(r.ComponentGenus, std::vector<int>{ 0 });
    EXPECT_TRUE(r.HandleCycles.empty());
    EXPECT_EQ(r.Witness, -1);
    EXPECT_TRUE(r.Bipartite); // lattice graphs are bipartite
    EXPECT_FALSE(r.Colorable); // the 8 corners have valence 3
  }
}

TEST(HexExistence, OneDiagonalCollapseMakesTheQuadCountOddTwoMakeItEvenAgain)
{
  const cm::SurfaceMesh cube = cmtest::VoxelBoundary(cmtest::BoxVoxels(1, 1, 1), 3); // 54 quads
  ASSERT_EQ(cube.NumberOfFaces(), 54);
  // Collapse the centre quad of the face z = 1 (all its corners have valence 4).
  const cm::SurfaceMesh once = cmtest::CollapseQuadDiagonal(cube, cmtest::NearestFace(cube, { 0.5, 0.5, 1.0 }));
  ASSERT_EQ(once.NumberOfFaces(), 53);
  EXPECT_FALSE(cmtest::HasFacesSharingTwoEdges(once));
  cm::ValidationOptions quads;
  quads.Faces = cm::RequiredFaces::Quads;
  EXPECT_FALSE(cm::ValidateSurface(once, quads).HasErrors());
  const cm::HexCheckResult odd = CheckAgreeing(once);
  EXPECT_FALSE(odd.AdmitsHexMesh);
  EXPECT_EQ(odd.Reason, "odd number of quads");
  EXPECT_FALSE(odd.EvenQuadCount);
  EXPECT_EQ(odd.ComponentGenus, std::vector<int>{ 0 });
  EXPECT_EQ(odd.Witness, -1); // genus 0: there is no odd bounding cycle, the quad count alone decides

  // A second collapse, on the face x = 0.
  const cm::SurfaceMesh twice = cmtest::CollapseQuadDiagonal(once, cmtest::NearestFace(once, { 0.0, 0.5, 0.5 }));
  ASSERT_EQ(twice.NumberOfFaces(), 52);
  EXPECT_FALSE(cmtest::HasFacesSharingTwoEdges(twice));
  EXPECT_FALSE(cm::ValidateSurface(twice, quads).HasErrors());
  const cm::HexCheckResult even = CheckAgreeing(twice);
  EXPECT_TRUE(even.AdmitsHexMesh);
  EXPECT_EQ(even.Reason, "admits");
  // The merged vertices have valence 6 and their neighbours 3: not colorable any more.
  EXPECT_FALSE(even.Colorable);
}

// --- Mitchell's 3×4 tori ---------------------------------------------------------------------------------------

TEST(HexExistence, MitchellsTwoEmbeddingsOfTheThreeByFourTorus)
{
  // The same 3×4 torus grid: as the boundary of a ring of three cubes (square sections, meridian 4) ...
  const cm::SurfaceMesh cubes = cmtest::TorusGrid(3, 4, 3.0, 1.0, M_PI / 4);
  // ... and as a tube of triangular cross-section (four triangular sections, meridian 3).
  const cm::SurfaceMesh tube = cmtest::TorusGrid(4, 3, 3.0, 1.0, M_PI / 2);
  // Combinatorially identical: vertex (i, j) of one is vertex (j, i) of the other, faces map to faces.
  {
    std::set<std::set<int>> a, b;
    for (int f = 0; f < cubes.NumberOfFaces(); ++f)
    {
      std::set<int> face;
      for (int k = 0; k < 4; ++k)
      {
        const int v = cubes.Faces.Vertex(f, k);
        face.insert((v % 4) * 3 + v / 4);
      }
      a.insert(face);
    }
    for (int f = 0; f < tube.NumberOfFaces(); ++f)
    {
      b.insert(std::set<int>(tube.Faces.Begin(f), tube.Faces.Begin(f) + 4));
    }
    EXPECT_EQ(a, b);
  }
  const cm::HexCheckResult ring = CheckAgreeing(cubes);
  EXPECT_TRUE(ring.AdmitsHexMesh);
  EXPECT_EQ(ring.Reason, "admits");
  EXPECT_EQ(ring.Quads, 12);
  EXPECT_EQ(ring.ComponentGenus, std::vector<int>{ 1 });
  EXPECT_FALSE(ring.Bipartite); // the longitude has 3 edges
  EXPECT_TRUE(ring.Colorable);  // every valence is 4
  ASSERT_EQ(ring.HandleCycles.size(), 1u);
  EXPECT_FALSE(ring.HandleCycles[0].Odd);

  const cm::HexCheckResult triangular = CheckAgreeing(tube);
  EXPECT_FALSE(triangular.AdmitsHexMesh);
  EXPECT_EQ(triangular.Reason, "odd cycle bounding in the domain");
  EXPECT_TRUE(triangular.EvenQuadCount);
  ASSERT_GE(triangular.Witness, 0);
  const cm::HandleCycle& witness = triangular.HandleCycles[triangular.Witness];
  ASSERT_EQ(witness.Walks.size(), 1u);
  EXPECT_EQ(witness.Edges, 3);
  // A meridian: the three vertices of one triangular section.
  std::set<int> vertices(witness.Walks[0].begin(), witness.Walks[0].end());
  ASSERT_EQ(vertices.size(), 3u);
  const int section = *vertices.begin() / 3;
  EXPECT_EQ(vertices, (std::set<int>{ 3 * section, 3 * section + 1, 3 * section + 2 }));
}

TEST(HexExistence, TorusGridsOfEveryParityAndBothRoles)
{
  // m sections (longitude of m edges, does not bound), n-gon sections (meridian of n edges, bounds): a hex mesh
  // exists iff m·n is even and n is even.
  for (int m = 3; m <= 6; ++m)
  {
    for (int n = 3; n <= 6; ++n)
    {
      const cm::SurfaceMesh mesh = cmtest::TorusGrid(m, n, 4.0, 1.0, M_PI / n);
      const cm::HexCheckResult r = CheckAgreeing(mesh);
      const bool evenQuads = (m * n) % 2 == 0;
      EXPECT_EQ(r.AdmitsHexMesh, evenQuads && n % 2 == 0) << m << " x " << n;
      EXPECT_EQ(r.EvenQuadCount, evenQuads);
      EXPECT_EQ(r.Reason, !evenQuads ? "odd number of quads" : (n % 2 == 0 ? "admits" : "odd cycle bounding in the domain"))
        << m << " x " << n;
      EXPECT_EQ(r.Bipartite, m % 2 == 0 && n % 2 == 0);
      EXPECT_TRUE(r.Colorable);
      ASSERT_EQ(r.HandleCycles.size(), 1u);
      // The bounding cycle's parity is the meridian's, whichever role the quad count plays.
      EXPECT_EQ(r.HandleCycles[0].Odd, n % 2 == 1) << m << " x " << n;
      if (n % 2 == 1)
      {
        ASSERT_GE(r.Witness, 0);
        EXPECT_EQ(r.HandleCycles[r.Witness].Edges, n) << m << " x " << n;
      }
    }
  }
}

// --- genus 2 -----------------------------------------------------------------------------------------------------

TEST(HexExistence, Genus2HandlebodyAdmitsUntilOneTunnelGetsAnOddCrossSection)
{
  const cm::SurfaceMesh slab = cmtest::VoxelBoundary(SlabWithHoles(5, 3, { { 1, 1 }, { 3, 1 } }));
  const cm::HexCheckResult r = CheckAgreeing(slab);
  EXPECT_TRUE(r.AdmitsHexMesh);
  EXPECT_EQ(r.ComponentGenus, std::vector<int>{ 2 });
  EXPECT_EQ(r.HandleCycles.size(), 2u);
  EXPECT_TRUE(r.Bipartite);

  // A strip of 4 quads around the top rim of the first hole: every meridian of that handle crosses it once and
  // gains an edge, the quad count stays even.
  const cm::SurfaceMesh odd = WithStripAroundHole(slab, 1, 1);
  ASSERT_EQ(odd.NumberOfFaces(), slab.NumberOfFaces() + 4);
  EXPECT_FALSE(cmtest::HasFacesSharingTwoEdges(odd));
  const cm::HexCheckResult s = CheckAgreeing(odd);
  EXPECT_FALSE(s.AdmitsHexMesh);
  EXPECT_EQ(s.Reason, "odd cycle bounding in the domain");
  EXPECT_EQ(s.ComponentGenus, std::vector<int>{ 2 });
  EXPECT_FALSE(s.Bipartite);
  ASSERT_GE(s.Witness, 0);
  // The witness is a meridian of the first handle: the shortest goes around one of the bars beside the first
  // hole (4 lattice edges + the strip's rung = 5).
  EXPECT_EQ(s.HandleCycles[s.Witness].Edges, 5);
  // Strips around both holes: both handles' meridians odd, the sum of the two even.
  const cm::SurfaceMesh both = WithStripAroundHole(odd, 3, 1);
  const cm::HexCheckResult b = CheckAgreeing(both);
  EXPECT_FALSE(b.AdmitsHexMesh);
  EXPECT_EQ(b.Reason, "odd cycle bounding in the domain");
}

// --- disconnected boundaries -------------------------------------------------------------------------------------

TEST(HexExistence, CubeWithCubicalVoid)
{
  const cm::SurfaceMesh shell = cmtest::VoxelBoundary(cmtest::Without(cmtest::BoxVoxels(3, 3, 3), { { 1, 1, 1 } }));
  const cm::HexCheckResult r = CheckAgreeing(shell);
  EXPECT_TRUE(r.AdmitsHexMesh);
  EXPECT_EQ(r.BoundaryComponents, 2);
  EXPECT_EQ(r.ComponentGenus, (std::vector<int>{ 0, 0 }));
  EXPECT_EQ(r.Domain.DomainComponents, 1);
  std::multiset<int> orientations(r.Domain.ComponentOrientation.begin(), r.Domain.ComponentOrientation.end());
  EXPECT_EQ(orientations, (std::multiset<int>{ -1, 1 }));
  std::multiset<int> quads(r.ComponentQuads.begin(), r.ComponentQuads.end());
  EXPECT_EQ(quads, (std::multiset<int>{ 6, 54 }));
}

TEST(HexExistence, OddBoundaryComponentsOfOneDomainStillAdmit)
{
  // Outer and inner sphere both odd (one collapse each): Ω is connected with H1(Ω) = 0, the total is even.
  const cm::SurfaceMesh shell =
    cmtest::VoxelBoundary(cmtest::Without(cmtest::BoxVoxels(3, 3, 3), { { 1, 1, 1 } }), 3);
  cm::SurfaceMesh mesh = cmtest::CollapseQuadDiagonal(shell, cmtest::NearestFace(shell, { 1.5, 1.5, 3.0 }));
  mesh = cmtest::CollapseQuadDiagonal(mesh, cmtest::NearestFace(mesh, { 1.5, 1.5, 2.0 }));
  const cm::HexCheckResult r = CheckAgreeing(mesh);
  ASSERT_EQ(r.ComponentQuads.size(), 2u);
  EXPECT_EQ(r.ComponentQuads[0] % 2, 1);
  EXPECT_EQ(r.ComponentQuads[1] % 2, 1);
  EXPECT_EQ(r.Domain.DomainComponents, 1);
  EXPECT_TRUE(r.EvenQuadCount);
  EXPECT_TRUE(r.AdmitsHexMesh);

  // Two separate cubes with odd quad counts: even in total, but each solid needs an even count.
  const cm::SurfaceMesh cube = cmtest::VoxelBoundary(cmtest::BoxVoxels(1, 1, 1), 3);
  const cm::SurfaceMesh oddCube = cmtest::CollapseQuadDiagonal(cube, cmtest::NearestFace(cube, { 0.5, 0.5, 1.0 }));
  const cm::SurfaceMesh pair = cmtest::Union(oddCube, cmtest::Translated(oddCube, { 2.0, 0.0, 0.0 }));
  const cm::HexCheckResult p = CheckAgreeing(pair);
  EXPECT_EQ(p.Quads, 106);
  EXPECT_EQ(p.Domain.DomainComponents, 2);
  EXPECT_FALSE(p.EvenQuadCount);
  EXPECT_FALSE(p.AdmitsHexMesh);
  EXPECT_EQ(p.Reason, "odd number of quads");
}

TEST(HexExistence, SolidWithInternalVoidOfGenusOne)
{
  const cm::SurfaceMesh mesh = cmtest::VoxelBoundary(TorusVoidBlock());
  const cm::HexCheckResult r = CheckAgreeing(mesh);
  EXPECT_TRUE(r.AdmitsHexMesh);
  EXPECT_EQ(r.BoundaryComponents, 2);
  std::multiset<int> genus(r.ComponentGenus.begin(), r.ComponentGenus.end());
  EXPECT_EQ(genus, (std::multiset<int>{ 0, 1 }));
  EXPECT_EQ(r.Domain.DomainComponents, 1);
  ASSERT_EQ(r.HandleCycles.size(), 1u);

  // A strip around the void's tube (its meridian, which does not bound in Ω): the void's longitude, which does,
  // crosses it once and becomes odd.
  const std::vector<int> meridian =
    cmtest::FindVertices(mesh, { { 3, 1, 1 }, { 3, 2, 1 }, { 3, 2, 2 }, { 3, 1, 2 } });
  const cm::SurfaceMesh odd = cmtest::InsertQuadStrip(
    mesh, meridian, [](const Eigen::Vector3d& p) { return Eigen::Vector3d(p[0] + 0.25, p[1], p[2]); });
  const cm::HexCheckResult s = CheckAgreeing(odd);
  EXPECT_FALSE(s.AdmitsHexMesh);
  EXPECT_EQ(s.Reason, "odd cycle bounding in the domain");
  ASSERT_GE(s.Witness, 0);
  // The witness lies on the void's surface (the genus-1 component, oriented towards the void's inside).
  const cm::MeshTopology topology(odd.NumberOfPoints(), odd.Faces);
  int voidComponent = -1;
  for (int c = 0; c < s.BoundaryComponents; ++c)
  {
    if (s.ComponentGenus[c] == 1)
    {
      voidComponent = c;
    }
  }
  ASSERT_GE(voidComponent, 0);
  EXPECT_EQ(s.Domain.ComponentOrientation[voidComponent], -1);
  std::vector<int> vertexComponent(odd.NumberOfPoints(), -1);
  for (int f = 0; f < odd.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < 4; ++k)
    {
      vertexComponent[odd.Faces.Vertex(f, k)] = topology.FaceComponent(f);
    }
  }
  ASSERT_EQ(s.HandleCycles[s.Witness].Walks.size(), 1u);
  for (int v : s.HandleCycles[s.Witness].Walks[0])
  {
    EXPECT_EQ(vertexComponent[v], voidComponent);
  }
}

TEST(HexExistence, ThickTorusShellHandlesSpanBothBoundaryComponents)
{
  // A 9 × 9 × 5 block with a 3 × 3 hole through it (a solid torus) minus a square ring void around the hole in the
  // middle layer: Ω ≅ T² × [0, 1], bounded by two tori. The bounding cycles are differences of parallel loops on
  // the outer and the inner torus: each has a walk on both components.
  std::vector<cmtest::Voxel> removed;
  for (int i = 0; i < 9; ++i)
  {
    for (int j = 0; j < 9; ++j)
    {
      const int ring = std::max(std::abs(i - 4), std::abs(j - 4));
      for (int k = 0; k < 5; ++k)
      {
        if (ring <= 1 || (ring == 3 && k == 2))
        {
          removed.push_back({ i, j, k });
        }
      }
    }
  }
  const cm::SurfaceMesh mesh = cmtest::VoxelBoundary(cmtest::Without(cmtest::BoxVoxels(9, 9, 5), removed));
  const cm::HexCheckResult r = CheckAgreeing(mesh);
  EXPECT_TRUE(r.AdmitsHexMesh);
  EXPECT_EQ(r.BoundaryComponents, 2);
  EXPECT_EQ(r.ComponentGenus, (std::vector<int>{ 1, 1 }));
  EXPECT_EQ(r.Domain.DomainComponents, 1);
  ASSERT_EQ(r.HandleCycles.size(), 2u);
  for (const cm::HandleCycle& cycle : r.HandleCycles)
  {
    EXPECT_EQ(cycle.Walks.size(), 2u);
  }
  // A strip around the void's tube: the void's longitude gains one edge, so the cycle (outer longitude − inner
  // longitude) becomes odd.
  const std::vector<int> meridian =
    cmtest::FindVertices(mesh, { { 4, 1, 2 }, { 4, 2, 2 }, { 4, 2, 3 }, { 4, 1, 3 } });
  const cm::SurfaceMesh odd = cmtest::InsertQuadStrip(
    mesh, meridian, [](const Eigen::Vector3d& p) { return Eigen::Vector3d(p[0] + 0.25, p[1], p[2]); });
  const cm::HexCheckResult s = CheckAgreeing(odd);
  EXPECT_FALSE(s.AdmitsHexMesh);
  EXPECT_EQ(s.Reason, "odd cycle bounding in the domain");
  ASSERT_GE(s.Witness, 0);
  EXPECT_EQ(s.HandleCycles[s.Witness].Walks.size(), 2u);
}

// --- knotted tubes: the bounding longitude is the Seifert one, found exactly over Z ----------------------------

TEST(HexExistence, KnottedSolidTorusAndKnottedTunnel)
{
  // A trefoil tube with triangular sections, twisted once more than the torus framing: its surface longitude links
  // the core k times, k odd.
  const int m = 120, n = 3;
  const cmtest::KnotTube tube = cmtest::TorusKnotTube(2, 3, m, n, 3.0, 1.2, 0.3, 1);
  const int k = cm::LinkingNumber(tube.Longitude, tube.Core);
  EXPECT_EQ(std::abs(k) % 2, 1) << "k = " << k;

  // Ω = the knotted solid torus: its meridian (3 edges) bounds a disk inside, odd.
  const cm::HexCheckResult solid = CheckAgreeing(tube.Mesh);
  EXPECT_FALSE(solid.AdmitsHexMesh);
  EXPECT_EQ(solid.Reason, "odd cycle bounding in the domain");
  ASSERT_GE(solid.Witness, 0);
  EXPECT_EQ(solid.HandleCycles[solid.Witness].Edges, 3);

  // Ω = a box minus the knotted tube (a knotted void): the loop bounding in Ω is the Seifert longitude
  // λ − k μ, of parity m + k n = 120 + 3k: odd. The surface longitude λ (120 edges, even) does not bound.
  const cm::SurfaceMesh box = cmtest::VoxelBoundary(cmtest::BoxVoxels(10, 10, 6, -5, -5, -3));
  const cm::SurfaceMesh tunnel = cmtest::Union(box, cmtest::Reversed(tube.Mesh));
  const cm::HexCheckResult complement = CheckAgreeing(tunnel);
  EXPECT_TRUE(complement.EvenQuadCount);
  EXPECT_EQ(complement.BoundaryComponents, 2);
  EXPECT_EQ(complement.Domain.DomainComponents, 1);
  ASSERT_EQ(complement.HandleCycles.size(), 1u);
  EXPECT_EQ(complement.HandleCycles[0].Odd, (m + k * n) % 2 != 0);
  EXPECT_FALSE(complement.AdmitsHexMesh);
  EXPECT_EQ(complement.Reason, "odd cycle bounding in the domain");
  // The surface longitude itself does not bound in Ω, by either method.
  std::vector<int> longitude;
  for (int i = 0; i < m; ++i)
  {
    longitude.push_back(box.NumberOfPoints() + i * n);
  }
  EXPECT_FALSE(BoundsByHomology(tunnel, { longitude }));
  EXPECT_FALSE(BoundsByLinking(tunnel, { longitude }));

  // With the torus framing (no extra twist) k = pq = 6 is even and the Seifert longitude is even: admits.
  const cmtest::KnotTube plain = cmtest::TorusKnotTube(2, 3, m, n, 3.0, 1.2, 0.3, 0);
  EXPECT_EQ(std::abs(cm::LinkingNumber(plain.Longitude, plain.Core)), 6);
  const cm::HexCheckResult even = CheckAgreeing(cmtest::Union(box, cmtest::Reversed(plain.Mesh)));
  EXPECT_TRUE(even.AdmitsHexMesh);
}

// --- bad inputs --------------------------------------------------------------------------------------------------

TEST(HexExistence, BadInputsAreRejectedWithTheirReason)
{
  const cm::SurfaceMesh cube = cmtest::VoxelBoundary(cmtest::BoxVoxels(1, 1, 1));
  // Triangles.
  cm::SurfaceMesh triangles;
  triangles.Points = cube.Points;
  for (int f = 0; f < cube.NumberOfFaces(); ++f)
  {
    const int* v = cube.Faces.Begin(f);
    triangles.Faces.Add({ v[0], v[1], v[2] });
    triangles.Faces.Add({ v[0], v[2], v[3] });
  }
  EXPECT_NE(InputError(triangles).find("12 faces are not quads"), std::string::npos) << InputError(triangles);
  // Open: a box without its top.
  cm::SurfaceMesh open;
  open.Points = cube.Points;
  for (int f = 0; f < cube.NumberOfFaces(); ++f)
  {
    if (f != cmtest::NearestFace(cube, { 0.5, 0.5, 1.0 }))
    {
      open.Faces.Add(cube.Faces.Begin(f), cube.Faces.Begin(f) + 4);
    }
  }
  EXPECT_NE(InputError(open).find("open"), std::string::npos) << InputError(open);
  // Non-manifold: two cubes sharing an edge.
  const cm::SurfaceMesh edgeTouching = cmtest::VoxelBoundary({ { 0, 0, 0 }, { 1, 1, 0 } });
  EXPECT_NE(InputError(edgeTouching).find("non-manifold"), std::string::npos) << InputError(edgeTouching);
  // Non-orientable surfaces cannot be closed in R³ without self-intersection; a flipped face is reported as an
  // inconsistent orientation.
  cm::SurfaceMesh flipped = cube;
  std::reverse(flipped.Faces.Indices.begin(), flipped.Faces.Indices.begin() + 4);
  EXPECT_NE(InputError(flipped).find("orientation"), std::string::npos) << InputError(flipped);
  // Inward orientation.
  EXPECT_NE(InputError(cmtest::Reversed(cube)).find("oriented inward"), std::string::npos)
    << InputError(cmtest::Reversed(cube));
  // A void oriented like an outer boundary: a unit cube inside a 3 × 3 × 3 box, both with outward normals.
  const cm::SurfaceMesh nested = cmtest::Union(
    cmtest::VoxelBoundary(cmtest::BoxVoxels(3, 3, 3, -1, -1, -1)), cmtest::Translated(cube, { 0.0, 0.0, 0.0 }));
  const std::string wrong = InputError(nested);
  EXPECT_NE(wrong.find("orientation does not describe a solid: 1 of 2 boundary components"), std::string::npos)
    << wrong;
  // Reversing the inner cube makes it a void: then it is fine.
  const cm::SurfaceMesh hollow =
    cmtest::Union(cmtest::VoxelBoundary(cmtest::BoxVoxels(3, 3, 3, -1, -1, -1)), cmtest::Reversed(cube));
  EXPECT_EQ(InputError(hollow), "no error");
  // Self-intersecting: two overlapping cubes, by both methods.
  const cm::SurfaceMesh overlapping = cmtest::Union(cube, cmtest::Translated(cube, { 0.5, 0.25, 0.375 }));
  for (HexCheckMethod method : { HexCheckMethod::Linking, HexCheckMethod::Homology })
  {
    EXPECT_NE(InputError(overlapping, method).find("the surface intersects itself"), std::string::npos)
      << InputError(overlapping, method);
  }
  // Coincident vertices.
  cm::SurfaceMesh pinched = cmtest::Union(cube, cmtest::Translated(cube, { 1.0, 1.0, 1.0 }));
  EXPECT_NE(InputError(pinched).find("same coordinates"), std::string::npos) << InputError(pinched);
}
