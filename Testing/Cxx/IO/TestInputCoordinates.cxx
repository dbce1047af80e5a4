// Coordinates that reach cm::ValidateSurface (from any reader, or built in code): NaN and infinities are errors
// naming the first such vertex, and so are coordinates whose bounding box a double cannot hold (the mesh cannot be
// normalized); any other scale is valid, since the geometry is checked in the normalized frame. Faces at those
// vertices are not also reported as degenerate ("zero area"). The text readers (.off, .m) reject non-finite and
// overflowing numbers already, with the line.
#include "IOTestUtilities.h"

#include "MeshValidation.h"
#include "cmMeshIO.h"

#include <gtest/gtest.h>

#include <limits>

namespace
{

cm::SurfaceMesh Tetrahedron(const Eigen::Vector3d& first)
{
  cm::SurfaceMesh mesh;
  mesh.Points = { first, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  mesh.Faces.Add({ 0, 2, 1 });
  mesh.Faces.Add({ 0, 1, 3 });
  mesh.Faces.Add({ 1, 2, 3 });
  mesh.Faces.Add({ 2, 0, 3 });
  return mesh;
}

} // namespace

TEST(InputCoordinates, OnlyABoxTooLargeForADoubleIsTooLarge)
{
  // Opposite coordinates of 1.5e308: the bounding-box diagonal overflows, the mesh cannot be normalized.
  cm::SurfaceMesh mesh = Tetrahedron({ 0, 1.5e308, 0 });
  mesh.Points[3] = { 0, 0, -1.6e308 };
  const cm::ValidationReport report = cm::ValidateSurface(mesh);
  const cm::MeshProblem* problem = report.Find(cm::ProblemKind::CoordinateTooLarge);
  ASSERT_NE(problem, nullptr) << report.ErrorMessage();
  EXPECT_TRUE(problem->IsError);
  EXPECT_EQ(problem->Where, std::vector<int>{ 3 });
  EXPECT_EQ(problem->Message,
    "the coordinates are too large to normalize (the bounding-box diagonal overflows a double): the largest is "
    "point 3 at (0, 0, -1.6e+308); scale the mesh down");
  EXPECT_EQ(report.Find(cm::ProblemKind::DegenerateFace), nullptr) << report.ErrorMessage();
  EXPECT_STREQ(cm::ProblemKindName(problem->Kind), "coordinate_too_large");
}

TEST(InputCoordinates, AnyScaleIsValidInTheNormalizedFrame)
{
  // Areas of a tetrahedron of size 1e-300 underflow and those of size 1e300 overflow when computed as given;
  // validation computes them in the normalized frame.
  for (const double scale : { 1e-300, 1e-150, 1e150, 1e300 })
  {
    SCOPED_TRACE(scale);
    cm::SurfaceMesh mesh = Tetrahedron({ 0, 0, 0 });
    for (Eigen::Vector3d& p : mesh.Points)
    {
      p *= scale;
    }
    const cm::ValidationReport report = cm::ValidateSurface(mesh);
    EXPECT_FALSE(report.HasErrors()) << report.ErrorMessage();
  }
  // One vertex 1e100 away: its faces are needles (area / longest edge² = 1e-100), degenerate at any scale.
  const cm::ValidationReport needle = cm::ValidateSurface(Tetrahedron({ 0, 1e100, 0 }));
  ASSERT_NE(needle.Find(cm::ProblemKind::DegenerateFace), nullptr);
  EXPECT_EQ(needle.Find(cm::ProblemKind::CoordinateTooLarge), nullptr);
}

TEST(InputCoordinates, NonFiniteAndTooLargeAreReportedSeparately)
{
  cm::SurfaceMesh mesh = Tetrahedron({ std::numeric_limits<double>::infinity(), 0, 0 });
  mesh.Points[2].z() = -1.7e308;
  mesh.Points[3].z() = 1.6e308;
  const cm::ValidationReport report = cm::ValidateSurface(mesh);
  ASSERT_NE(report.Find(cm::ProblemKind::NonFiniteCoordinate), nullptr);
  EXPECT_EQ(report.Find(cm::ProblemKind::NonFiniteCoordinate)->Where, std::vector<int>{ 0 });
  ASSERT_NE(report.Find(cm::ProblemKind::CoordinateTooLarge), nullptr);
  EXPECT_EQ(report.Find(cm::ProblemKind::CoordinateTooLarge)->Where, std::vector<int>{ 2 });
  EXPECT_EQ(report.Find(cm::ProblemKind::DegenerateFace), nullptr); // no area means anything
}

TEST(InputCoordinates, TextReadersRejectNonFiniteAndOverflowingNumbersWithTheLine)
{
  cmtest::TempDir dir;
  std::string error;
  const std::string off = dir.Write("n.off", "OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(cm::ReadSurfaceFile(off, error), nullptr);
  EXPECT_EQ(error, off + " line 4: coordinate 'NaN' of vertex 1 is not finite (NaN or infinity)");
  const std::string big = dir.Write("b.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 -1e309\n3 0 1 2\n");
  EXPECT_EQ(cm::ReadSurfaceFile(big, error), nullptr);
  EXPECT_EQ(error, big + " line 5: coordinate '-1e309' of vertex 2 is too large (overflows a double)");
  const std::string m = dir.Write("i.m", "Vertex 1 0 0 0\nVertex 2 1 0 inf\nVertex 3 0 1 0\nFace 1 1 2 3\n");
  EXPECT_EQ(cm::ReadSurfaceFile(m, error), nullptr);
  EXPECT_EQ(error, m + " line 2: coordinate 'inf' of vertex 2 is not finite (NaN or infinity)");
}
