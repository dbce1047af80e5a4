// vtkStrictOBJReader: valid files (polygons kept, v/vt/vn corners, relative indices, ignored statements,
// comments, CRLF, vertices defined after the faces that use them) and every malformed kind with its exact
// line-numbered message and an empty output; through vtkMeshReader and cm::ValidateSurface, NaN, infinity and
// 1e308 coordinates are errors naming the line or the vertex.
#include "IOTestUtilities.h"

#include "MeshValidation.h"
#include "cmMeshConversion.h"
#include "cmMeshIO.h"
#include "vtkMeshReader.h"
#include "vtkStrictOBJReader.h"

#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

namespace
{

std::vector<vtkIdType> Cell(vtkCellArray* cells, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  cells->GetCellAtId(cell, ids);
  return std::vector<vtkIdType>(ids->begin(), ids->end());
}

const char* const Square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

} // namespace

TEST(StrictOBJReader, KeepsPolygonsAndTakesTheVertexIndexOfEveryCornerSyntax)
{
  cmtest::TempDir dir;
  const std::string text = std::string("# a square and a triangle\r\n") + "mtllib x.mtl\no thing\ng group\ns 1\n" +
    Square + "v 2 0 0 1.0\n" + "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nusemtl red\n" +
    "f 1/1/1 2/2/1 3/3/1 4//1 # quad\n" + "f 2/3 5/1 -3\r\n" + "l 1 2 5\np -1\n";
  const auto result = cmtest::RunReader<vtkStrictOBJReader>(dir.Write("sq.obj", text));
  ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  EXPECT_EQ(result.LastError, "");
  EXPECT_TRUE(result.ErrorEvents.empty());
  vtkPolyData* poly = result.Poly();
  ASSERT_EQ(poly->GetNumberOfPoints(), 5);
  EXPECT_EQ(poly->GetPoints()->GetDataType(), VTK_DOUBLE);
  double p[3];
  poly->GetPoint(4, p);
  EXPECT_EQ(p[0], 2.0);
  ASSERT_EQ(poly->GetNumberOfPolys(), 2);
  EXPECT_EQ(Cell(poly->GetPolys(), 0), (std::vector<vtkIdType>{ 0, 1, 2, 3 }));
  EXPECT_EQ(Cell(poly->GetPolys(), 1), (std::vector<vtkIdType>{ 1, 4, 2 })); // -3 of 5 vertices is vertex 3
  ASSERT_EQ(poly->GetNumberOfLines(), 1);
  EXPECT_EQ(Cell(poly->GetLines(), 0), (std::vector<vtkIdType>{ 0, 1, 4 }));
  ASSERT_EQ(poly->GetNumberOfVerts(), 1);
  EXPECT_EQ(Cell(poly->GetVerts(), 0), (std::vector<vtkIdType>{ 4 }));
}

TEST(StrictOBJReader, RelativeIndicesCountBackFromTheLineAndPositiveOnesMayComeFirst)
{
  cmtest::TempDir dir;
  // Two triangles, each written right after its vertices with relative indices; then a face by absolute
  // indices that names vertices defined later in the file.
  const std::string text = "f 1 2 7\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 0 0\nv 6 0 0\nv 5 1 0\n"
                           "f -3 -2 -1\nv 9 9 9\n";
  const auto result = cmtest::RunReader<vtkStrictOBJReader>(dir.Write("rel.obj", text));
  ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  vtkPolyData* poly = result.Poly();
  ASSERT_EQ(poly->GetNumberOfPolys(), 3);
  EXPECT_EQ(Cell(poly->GetPolys(), 0), (std::vector<vtkIdType>{ 0, 1, 6 }));
  EXPECT_EQ(Cell(poly->GetPolys(), 1), (std::vector<vtkIdType>{ 0, 1, 2 }));
  EXPECT_EQ(Cell(poly->GetPolys(), 2), (std::vector<vtkIdType>{ 3, 4, 5 }));
}

TEST(StrictOBJReader, ParsesNumbersExactlyAndLocaleIndependently)
{
  cmtest::TempDir dir;
  const auto result = cmtest::RunReader<vtkStrictOBJReader>(
    dir.Write("n.obj", "v +1.5 -2.25e-3 0.1\nv 1e-400 -0 1E2\nv 3 4 5\nf 1 2 3\n"));
  ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  double p[3];
  result.Poly()->GetPoint(0, p);
  EXPECT_EQ(p[0], 1.5);
  EXPECT_EQ(p[1], -2.25e-3);
  EXPECT_EQ(p[2], 0.1);
  result.Poly()->GetPoint(1, p);
  EXPECT_EQ(p[0], 0.0); // underflow rounds to zero
  EXPECT_EQ(p[2], 100.0);
}

TEST(StrictOBJReader, RejectsMalformedFilesWithTheLineNumber)
{
  cmtest::TempDir dir;
  struct Case
  {
    std::string Content;
    std::string Message; // after "<path> "
  };
  const std::vector<Case> cases = {
    { "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "line 1: coordinate 'nan' of vertex 1 is not finite (NaN or infinity)" },
    { "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: coordinate 'inf' of vertex 2 is not finite (NaN or infinity)" },
    { "v 0 0 0\nv 1 -Infinity 0\n", "line 2: coordinate '-Infinity' of vertex 2 is not finite (NaN or infinity)" },
    { "v 0 0 1e400\n", "line 1: coordinate '1e400' of vertex 1 is too large (overflows a double)" },
    { "v 0 0 1,5\n", "line 1: coordinate '1,5' of vertex 1 is not a number" },
    { "v 0 0\n", "line 1: vertex 1: expected 3 coordinates, found 2" },
    { "v 0 0 0 1 1 1 1 1\n", "line 1: vertex 1: expected at most 7 values (x y z [w] or x y z r g b), found 8" },
    { "v 0 0 0 x\n", "line 1: value 'x' of vertex 1 is not a number" },
    { std::string(Square) + "f 1 2 0\n", "line 5: face corner '0': vertex indices start at 1 (0 is not a valid OBJ index)" },
    { std::string(Square) + "\n\nf 1 2 9\n", "line 7: face corner '9' refers to vertex 9, but the file has 4 vertices" },
    { std::string(Square) + "f 1 2 -5\n", "line 5: face corner '-5' refers back 5 vertices, but only 4 are defined before this line" },
    { std::string(Square) + "f 1 2\n", "line 5: a face needs at least 3 vertices, found 2" },
    { std::string(Square) + "f 1 2 3x\n", "line 5: face corner '3x' does not start with an integer vertex index" },
    { std::string(Square) + "f 1 2 3/a\n", "line 5: face corner '3/a' is not of the form i, i/t, i//n or i/t/n with integers" },
    { std::string(Square) + "f 1 2 3/1/1/1\n", "line 5: face corner '3/1/1/1' is not of the form i, i/t, i//n or i/t/n with integers" },
    { std::string(Square) + "f 1 2 99999999999\n", "line 5: face corner '99999999999': vertex index 99999999999 is larger than the supported 2147483647" },
    { std::string(Square) + "l 1\n", "line 5: a line needs at least 2 vertices, found 1" },
    { "this is not an obj file\n", "line 1: 'this' is not an OBJ statement" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Content);
    const std::string path = dir.Write("bad.obj", c.Content);
    const auto result = cmtest::RunReader<vtkStrictOBJReader>(path);
    EXPECT_EQ(result.ErrorCode, vtkErrorCode::FileFormatError);
    EXPECT_EQ(result.LastError, path + " " + c.Message);
    EXPECT_EQ(result.Poly()->GetNumberOfPoints(), 0);
    EXPECT_EQ(result.ErrorEvents.size(), 1u);
  }
  for (const char* empty : { "", "# only a comment\n\n", "vt 0 0\nf 1 2 3\n" })
  {
    const std::string path = dir.Write("empty.obj", empty);
    const auto result = cmtest::RunReader<vtkStrictOBJReader>(path);
    EXPECT_EQ(result.LastError,
      path + ": the file contains no vertices ('v x y z' lines); it is empty or not an OBJ file")
      << empty;
  }
}

TEST(StrictOBJReader, MeshReaderUsesItAndNaNInfAndHugeCoordinatesAreErrors)
{
  cmtest::TempDir dir;
  const std::string tail = "v 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
  std::string error;
  for (const char* first : { "nan", "inf" })
  {
    const std::string path = dir.Write(std::string(first) + ".obj", "v " + std::string(first) + " 0 0\n" + tail);
    EXPECT_EQ(cm::ReadSurfaceFile(path, error), nullptr);
    EXPECT_EQ(error, path + " line 1: coordinate '" + first + "' of vertex 1 is not finite (NaN or infinity)");
  }
  // -1.7e308 and 1.6e308 are doubles, but their bounding box is not: the mesh cannot be normalized, the validation
  // says so and names the vertex.
  const std::string huge = dir.Write("huge.obj",
    "v -1.7e308 0 0\nv 1.6e308 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
  const vtkSmartPointer<vtkPolyData> poly = cm::ReadSurfaceFile(huge, error);
  ASSERT_NE(poly, nullptr) << error;
  cm::SurfaceMesh mesh;
  cm::ValidationReport report;
  EXPECT_FALSE(cm::ToValidSurface(poly, cm::ValidationOptions(), mesh, report, error));
  ASSERT_NE(report.Find(cm::ProblemKind::CoordinateTooLarge), nullptr);
  EXPECT_EQ(report.Find(cm::ProblemKind::CoordinateTooLarge)->Where, std::vector<int>{ 0 });
  EXPECT_EQ(report.Find(cm::ProblemKind::DegenerateFace), nullptr);
  EXPECT_NE(error.find("the coordinates are too large to normalize"), std::string::npos) << error;
  EXPECT_NE(error.find("the largest is point 0 at (-1.7e+308, 0, 0)"), std::string::npos) << error;
  EXPECT_EQ(error.find("zero area"), std::string::npos) << error;
}
