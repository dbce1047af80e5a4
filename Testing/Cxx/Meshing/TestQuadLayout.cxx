// The motorcycle graph and patch layout of quad meshes (QuadLayout.h) on exact generated quad surfaces.
#include "QuadLayout.h"
#include "QuadSurfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <set>

namespace
{

std::vector<std::array<int, 4>> Quads(const cm::SurfaceMesh& mesh)
{
  std::vector<std::array<int, 4>> quads;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const int* v = mesh.Faces.Begin(f);
    quads.push_back({ v[0], v[1], v[2], v[3] });
  }
  return quads;
}

/// Every patch is a rectangle of n_a × n_b quads whose product is its quad count, every trace is a straight chain
/// of quad edges, and every T-junction ends on a point of another trace (or of itself).
void ExpectRectangularLayout(const cm::QuadLayout& layout, int quads)
{
  EXPECT_EQ(layout.RectangularPatches, layout.Patches);
  std::map<int, int> size;
  for (int p : layout.QuadPatch)
  {
    ++size[p];
  }
  int total = 0;
  for (const auto& [p, n] : size)
  {
    EXPECT_EQ(layout.PatchEuler[p], 1) << "patch " << p;
    EXPECT_EQ(layout.PatchCorners[p], 4) << "patch " << p;
    EXPECT_EQ(layout.PatchConcave[p], 0) << "patch " << p;
    total += n;
  }
  EXPECT_EQ(total, quads);
  for (size_t t = 0; t < layout.Traces.size(); ++t)
  {
    if (layout.Traces[t].End != cm::TraceEnd::Junction)
    {
      continue;
    }
    const int end = layout.Traces[t].Points.back();
    bool onTrace = false;
    for (size_t s = 0; s < layout.Traces.size(); ++s)
    {
      const std::vector<int>& points = layout.Traces[s].Points;
      const auto last = points.end() - (s == t ? 1 : 0); // a trace may end on itself, before its end
      onTrace = onTrace || std::find(points.begin(), last, end) != last;
    }
    EXPECT_TRUE(onTrace) << "trace " << t << " ends at " << end << " on no trace";
  }
}

/// The planar grid [0, w] × [0, h] of unit quads without the cells of `drop` (x, y of their lower-left corners).
cm::SurfaceMesh PlanarGrid(int w, int h, const std::set<std::pair<int, int>>& drop)
{
  cm::SurfaceMesh mesh;
  std::map<std::pair<int, int>, int> id;
  auto point = [&](int x, int y) {
    const auto [it, inserted] = id.emplace(std::make_pair(x, y), mesh.NumberOfPoints());
    if (inserted)
    {
      mesh.Points.emplace_back(x, y, 0.0);
    }
    return it->second;
  };
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (!drop.count({ x, y }))
      {
        mesh.Faces.Add({ point(x, y), point(x + 1, y), point(x + 1, y + 1), point(x, y + 1) });
      }
    }
  }
  return mesh;
}

} // namespace

// A cube of 6 × 6 quads per face: from each of the 8 valence-3 corners three traces run along the cube's edges and
// meet the traces from the neighbouring corners head-on halfway: 24 traces, 12 segments, no T-junction, and the 6
// faces as patches of 36 quads.
TEST(QuadLayout, CubeIsSixPatches)
{
  for (const int n : { 6, 5 })
  {
    const cm::SurfaceMesh cube = cmtest::VoxelBoundary({ { 0, 0, 0 } }, n);
    const cm::QuadLayout layout = cm::ComputeQuadLayout(cube.NumberOfPoints(), Quads(cube));
    EXPECT_EQ(layout.IrregularVertices, 8);
    EXPECT_EQ(layout.Traces.size(), 24u);
    EXPECT_EQ(layout.Junctions, 0);
    EXPECT_EQ(layout.Patches, 6);
    ExpectRectangularLayout(layout, 6 * n * n);
    size_t edges = 0;
    for (const cm::QuadLayoutTrace& trace : layout.Traces)
    {
      EXPECT_EQ(trace.End, cm::TraceEnd::Meeting);
      edges += trace.Points.size() - 1;
    }
    EXPECT_EQ(edges, 12u * n); // every cube edge exactly once
  }
}

// A regular torus grid has no irregular vertex: no trace, one patch, which is not a disk.
TEST(QuadLayout, RegularTorusIsOnePatch)
{
  const cm::SurfaceMesh torus = cmtest::TorusGrid(12, 8);
  const cm::QuadLayout layout = cm::ComputeQuadLayout(torus.NumberOfPoints(), Quads(torus));
  EXPECT_EQ(layout.IrregularVertices, 0);
  EXPECT_TRUE(layout.Traces.empty());
  EXPECT_EQ(layout.Patches, 1);
  EXPECT_EQ(layout.PatchEuler[0], 0);
  EXPECT_EQ(layout.RectangularPatches, 0);
}

// An L of unit quads: the reflex boundary corner (4 edges, 3 quads) sends two traces across to the far sides, which
// cut the L into 3 rectangles; the convex corners (valence 2) have no interior edge to leave by.
TEST(QuadLayout, LShapeIsThreeRectangles)
{
  std::set<std::pair<int, int>> drop;
  for (int y = 3; y < 6; ++y)
  {
    for (int x = 4; x < 7; ++x)
    {
      drop.insert({ x, y });
    }
  }
  const cm::SurfaceMesh l = PlanarGrid(7, 6, drop);
  const cm::QuadLayout layout = cm::ComputeQuadLayout(l.NumberOfPoints(), Quads(l));
  EXPECT_EQ(layout.IrregularVertices, 6); // 5 convex corners and the reflex one
  ASSERT_EQ(layout.Traces.size(), 2u);
  for (const cm::QuadLayoutTrace& trace : layout.Traces)
  {
    EXPECT_EQ(trace.End, cm::TraceEnd::Boundary);
  }
  EXPECT_EQ(layout.Patches, 3);
  ExpectRectangularLayout(layout, l.NumberOfFaces());
}

// A polycube of 3 voxels in an L: its concave edges carry valence-5 vertices at their ends. The traces from the 16
// irregular vertices cut it into rectangles, with T-junctions where traces run into earlier ones.
TEST(QuadLayout, PolycubeLIsRectangles)
{
  const cm::SurfaceMesh polycube = cmtest::VoxelBoundary({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, 4);
  const cm::QuadLayout layout = cm::ComputeQuadLayout(polycube.NumberOfPoints(), Quads(polycube));
  EXPECT_GT(layout.IrregularVertices, 8);
  ExpectRectangularLayout(layout, polycube.NumberOfFaces());
  std::cout << "polycube L: " << layout.IrregularVertices << " irregular, " << layout.Traces.size() << " traces, "
            << layout.Junctions << " T-junctions, " << layout.Patches << " patches\n";
}

// One quad's diagonal collapsed on a torus grid (a valence-6 point between two valence-3 ones): the traces run
// around the torus along its grid circles and meet; a patch touches the valence-6 point twice (it would count as an
// annulus if the point were counted once), and cut open every patch is a rectangle.
TEST(QuadLayout, TorusWithAPairIsRectangles)
{
  const cm::SurfaceMesh torus = cmtest::CollapseQuadDiagonal(cmtest::TorusGrid(16, 10), 37);
  const cm::QuadLayout layout = cm::ComputeQuadLayout(torus.NumberOfPoints(), Quads(torus));
  EXPECT_EQ(layout.IrregularVertices, 3);
  ExpectRectangularLayout(layout, torus.NumberOfFaces());
  std::cout << "torus with a collapsed diagonal: " << layout.IrregularVertices << " irregular, "
            << layout.Traces.size() << " traces, " << layout.Junctions << " T-junctions, " << layout.Patches
            << " patches\n";
}
