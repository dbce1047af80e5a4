// Coordinates that reach cm::ValidateSurface (from any reader, or built in code): NaN and infinities, and finite
// values so large that areas and cotan weights overflow (|x| > cm::MaxCoordinateMagnitude = 1e75) are errors
// naming the first such vertex; faces at those vertices are not also reported as degenerate ("zero area"). The text
// readers (.off, .m) reject non-finite and overflowing numbers already, with the line.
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

TEST(InputCoordinates, HugeCoordinatesAreTooLargeNotZeroArea)
{
  for (const double huge : { 1e308, -1e200, 1e100, 1.0000001e75 })
  {
    SCOPED_TRACE(huge);
    const cm::ValidationReport report = cm::ValidateSurface(Tetrahedron({ 0, huge, 0 }));
    const cm::MeshProblem* problem = report.Find(cm::ProblemKind::CoordinateTooLarge);
    ASSERT_NE(problem, nullptr) << report.ErrorMessage();
    EXPECT_TRUE(problem->IsError);
    EXPECT_EQ(problem->Count, 1);
    EXPECT_EQ(problem->Where, std::vector<int>{ 0 });
    EXPECT_EQ(problem->Message.rfind("1 point has coordinates too large (magnitude above 1e+75, where areas and "
                                     "angles overflow), first is point 0 at (0, ",
                0),
      0u)
      << problem->Message;
    EXPECT_EQ(report.Find(cm::ProblemKind::DegenerateFace), nullptr) << report.ErrorMessage();
    EXPECT_STREQ(cm::ProblemKindName(problem->Kind), "coordinate_too_large");
  }
  // A mesh as large as the bound is fine: its areas are computed (no face is taken for degenerate).
  cm::SurfaceMesh big = Tetrahedron({ 0, 0, 0 });
  for (Eigen::Vector3d& p : big.Points)
  {
    p *= cm::MaxCoordinateMagnitude;
  }
  EXPECT_FALSE(cm::ValidateSurface(big).HasErrors()) << cm::ValidateSurface(big).ErrorMessage();
}

TEST(InputCoordinates, NonFiniteAndHugeAreReportedSeparately)
{
  cm::SurfaceMesh mesh = Tetrahedron({ std::numeric_limits<double>::infinity(), 0, 0 });
  mesh.Points[2].z() = -1e300;
  const cm::ValidationReport report = cm::ValidateSurface(mesh);
  ASSERT_NE(report.Find(cm::ProblemKind::NonFiniteCoordinate), nullptr);
  EXPECT_EQ(report.Find(cm::ProblemKind::NonFiniteCoordinate)->Where, std::vector<int>{ 0 });
  ASSERT_NE(report.Find(cm::ProblemKind::CoordinateTooLarge), nullptr);
  EXPECT_EQ(report.Find(cm::ProblemKind::CoordinateTooLarge)->Where, std::vector<int>{ 2 });
  EXPECT_EQ(report.Find(cm::ProblemKind::DegenerateFace), nullptr); // every face touches vertex 0 or 2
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
