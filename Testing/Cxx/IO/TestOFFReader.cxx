// vtkOFFReader: valid files (comments, blank lines, counts on the header line, COFF/NOFF extra columns, face
// colours, CRLF) and every malformed kind, each with its exact line-numbered message and an empty output.
#include "IOTestUtilities.h"

#include "MeshValidation.h"
#include "cmMeshConversion.h"
#include "vtkOFFReader.h"

#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <chrono>

namespace
{

std::vector<vtkIdType> Face(vtkPolyData* poly, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  poly->GetCellPoints(cell, ids);
  return std::vector<vtkIdType>(ids->begin(), ids->end());
}

const char* const CubeOFF = "# a unit cube, faces outward\n"
                            "OFF\n"
                            "# counts\n"
                            "8 6 12\n"
                            "\n"
                            "0 0 0\n"
                            "1 0 0\n"
                            "1 1 0\n"
                            "0 1 0\n"
                            "0 0 1\n"
                            "1 0 1\n"
                            "1 1 1\n"
                            "0 1 1\n"
                            "4 0 3 2 1\n"
                            "4 4 5 6 7\n"
                            "4 0 1 5 4\n"
                            "4 2 3 7 6\n"
                            "4 1 2 6 5\n"
                            "4 3 0 4 7\n";

} // namespace

TEST(OFFReader, ReadsQuadCubeWithCommentsAndBlankLines)
{
  cmtest::TempDir dir;
  const auto result = cmtest::RunReader<vtkOFFReader>(dir.Write("cube.off", CubeOFF));
  ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  EXPECT_STREQ(result.LastError.c_str(), "");
  EXPECT_TRUE(result.ErrorEvents.empty());
  vtkPolyData* cube = result.Poly();
  ASSERT_NE(cube, nullptr);
  ASSERT_EQ(cube->GetNumberOfPoints(), 8);
  ASSERT_EQ(cube->GetNumberOfPolys(), 6);
  EXPECT_EQ(cube->GetNumberOfCells(), 6);
  EXPECT_EQ(cube->GetPoints()->GetDataType(), VTK_DOUBLE);
  double p[3];
  cube->GetPoint(6, p);
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[1], 1.0);
  EXPECT_EQ(p[2], 1.0);
  cube->GetPoint(3, p);
  EXPECT_EQ(p[0], 0.0);
  EXPECT_EQ(p[1], 1.0);
  EXPECT_EQ(p[2], 0.0);
  EXPECT_EQ(Face(cube, 0), (std::vector<vtkIdType>{ 0, 3, 2, 1 }));
  EXPECT_EQ(Face(cube, 5), (std::vector<vtkIdType>{ 3, 0, 4, 7 }));

  // The faces read describe a closed, consistently oriented genus-0 quad surface.
  cm::SurfaceMesh mesh;
  std::string error;
  ASSERT_TRUE(cm::FromPolyData(cube, mesh, error)) << error;
  cm::ValidationOptions options;
  options.Faces = cm::RequiredFaces::Quads;
  const cm::ValidationReport report = cm::ValidateSurface(mesh, options);
  EXPECT_TRUE(report.Problems.empty()) << report.ErrorMessage();
  EXPECT_EQ(report.Summary.Edges, 12);
  EXPECT_EQ(report.Summary.EulerCharacteristic, 2);
  EXPECT_EQ(report.Summary.Genus(), 0);
}

TEST(OFFReader, IgnoresColourColumnsAndAcceptsCountsOnHeaderLineAndCRLF)
{
  cmtest::TempDir dir;
  const std::string text = "COFF 3 1 0\r\n"
                           "0 0 0 255 0 0 255\r\n"
                           "1.5 0 0 0 255 0 255 # inline comment\r\n"
                           "+0 2.5e-1 -3 0 0 255 255\r\n"
                           "3 0 1 2 1.0 0.0 0.0\r\n";
  const auto result = cmtest::RunReader<vtkOFFReader>(dir.Write("colour.off", text));
  ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  vtkPolyData* tri = result.Poly();
  ASSERT_EQ(tri->GetNumberOfPoints(), 3);
  ASSERT_EQ(tri->GetNumberOfPolys(), 1);
  double p[3];
  tri->GetPoint(1, p);
  EXPECT_EQ(p[0], 1.5);
  EXPECT_EQ(p[1], 0.0);
  tri->GetPoint(2, p);
  EXPECT_EQ(p[0], 0.0);
  EXPECT_EQ(p[1], 0.25);
  EXPECT_EQ(p[2], -3.0);
  EXPECT_EQ(Face(tri, 0), (std::vector<vtkIdType>{ 0, 1, 2 }));
}

TEST(OFFReader, AcceptsNormalVariantAndMissingEdgeCountAndPolygons)
{
  cmtest::TempDir dir;
  const std::string text = "NOFF\n"
                           "5 2\n"
                           "0 0 0 0 0 1\n"
                           "1 0 0 0 0 1\n"
                           "1 1 0 0 0 1\n"
                           "0 1 0 0 0 1\n"
                           "0.5 2 0 0 0 1\n"
                           "5 0 1 4 2 3\n"
                           "3 0 1 2\n";
  const auto result = cmtest::RunReader<vtkOFFReader>(dir.Write("noff.off", text));
  ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  vtkPolyData* poly = result.Poly();
  ASSERT_EQ(poly->GetNumberOfPoints(), 5);
  ASSERT_EQ(poly->GetNumberOfPolys(), 2);
  EXPECT_EQ(Face(poly, 0), (std::vector<vtkIdType>{ 0, 1, 4, 2, 3 }));
  EXPECT_EQ(Face(poly, 1), (std::vector<vtkIdType>{ 0, 1, 2 }));
  double p[3];
  poly->GetPoint(4, p);
  EXPECT_EQ(p[0], 0.5);
  EXPECT_EQ(p[1], 2.0);
}

TEST(OFFReader, EmptyMeshWithZeroCountsIsValid)
{
  cmtest::TempDir dir;
  const auto result = cmtest::RunReader<vtkOFFReader>(dir.Write("zero.off", "OFF\n0 0 0\n"));
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  EXPECT_EQ(result.Poly()->GetNumberOfPoints(), 0);
}

namespace
{

struct MalformedCase
{
  const char* Name;
  std::string Content;
  std::string Expected; // the message after the file's path
  unsigned long Code;
};

const std::string ThreeVertices = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";

std::vector<MalformedCase> MalformedCases()
{
  const unsigned long format = vtkErrorCode::FileFormatError;
  const unsigned long premature = vtkErrorCode::PrematureEndOfFileError;
  return {
    { "empty", "", ": the file is empty (expected an 'OFF' header)", premature },
    { "only_comments", "# nothing here\n\n",
      " line 3: unexpected end of file: expected an 'OFF' header (the file has only comments or blank lines)",
      premature },
    { "wrong_header", "PLY\n3 1 0\n", " line 1: expected an 'OFF' header, found 'PLY'", format },
    { "wrong_header_prefix", "XOFF\n3 1 0\n", " line 1: expected an 'OFF' header, found 'XOFF'", format },
    { "binary_garbage", std::string("\x7f" "ELF\x01 \x02\x03\n", 9),
      " line 1: expected an 'OFF' header, found '\\x7fELF\\x01'", format },
    { "four_dimensional", "4OFF\n1 0 0\n0 0 0 0\n",
      " line 1: the 4OFF variant (vertices in 4 or n dimensions) is not supported", format },
    { "binary_off", "OFF BINARY\n", " line 1: binary OFF files are not supported (convert the file to ASCII OFF)",
      format },
    { "missing_counts", "OFF\n",
      " line 2: unexpected end of file: expected the vertex, face and edge counts after the 'OFF' header",
      premature },
    { "incomplete_counts", "OFF\n8\n", " line 2: expected the vertex, face and edge counts, found 1 value",
      format },
    { "non_numeric_count", "OFF\n8 six 0\n", " line 2: face count 'six' is not an integer", format },
    { "non_numeric_edge_count", "OFF\n3 1 x\n", " line 2: edge count 'x' is not an integer", format },
    { "negative_count", "OFF\n-3 1 0\n", " line 2: negative vertex count -3", format },
    { "negative_face_count", "OFF\n3 -1 0\n", " line 2: negative face count -1", format },
    { "count_too_large", "OFF\n3000000000 1 0\n",
      " line 2: vertex count 3000000000 is larger than the supported 2147483647", format },
    { "huge_counts_small_file", "OFF\n1000000000 1 0\n0 0 0\n3 0 0 0\n",
      " line 2: the counts (1000000000 vertices, 1 face) need at least 6000000007 bytes but the file has only "
      "33; the file is truncated or the counts are wrong",
      format },
    { "too_few_coordinates", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
      " line 4: expected 3 coordinates, found 2", format },
    { "non_numeric_coordinate", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
      " line 4: coordinate 'x' of vertex 1 is not a number", format },
    { "truncated_vertices", "OFF\n4 1 0\n0 0 0\n1 0 0\n# padding to pass the size check\n",
      " line 6: unexpected end of file: expected 4 vertices, found 2", premature },
    { "truncated_caught_by_size_check", "OFF\n4 1 0\n0 0 0\n1 0 0\n",
      " line 2: the counts (4 vertices, 1 face) need at least 31 bytes but the file has only 22; the file is "
      "truncated or the counts are wrong",
      format },
    { "truncated_mid_vertex", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1", " line 5: expected 3 coordinates, found 2",
      format },
    { "face_with_two_vertices", ThreeVertices + "2 0 1\n",
      " line 6: face 0 has 2 vertices (a face needs at least 3)", format },
    { "face_with_negative_size", ThreeVertices + "-1 0 1 2\n",
      " line 6: face 0 has -1 vertices (a face needs at least 3)", format },
    { "face_missing_indices", ThreeVertices + "3 0 1\n", " line 6: face 0: expected 3 vertex indices, found 2",
      format },
    { "face_huge_size", ThreeVertices + "1000000000 0 1 2\n",
      " line 6: face 0: expected 1000000000 vertex indices, found 3", format },
    { "index_out_of_range", ThreeVertices + "3 0 1 7\n", " line 6: face 0: vertex index 7 is out of range 0..2",
      format },
    { "negative_index", ThreeVertices + "3 0 -1 2\n", " line 6: face 0: vertex index -1 is out of range 0..2",
      format },
    { "non_integer_index", ThreeVertices + "3 0 1 2.5\n", " line 6: vertex index '2.5' of face 0 is not an integer",
      format },
    { "non_integer_face_size", ThreeVertices + "three 0 1 2\n",
      " line 6: vertex count 'three' of face 0 is not an integer", format },
    { "truncated_faces", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      " line 7: unexpected end of file: expected 2 faces, found 1", premature },
    { "truncated_after_comment", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n# the end\n",
      " line 8: unexpected end of file: expected 2 faces, found 1", premature },
  };
}

} // namespace

TEST(OFFReader, EachMalformedFileGivesItsLineNumberedMessageAndAnEmptyOutput)
{
  cmtest::TempDir dir;
  for (const MalformedCase& c : MalformedCases())
  {
    SCOPED_TRACE(c.Name);
    const std::string path = dir.Write(std::string(c.Name) + ".off", c.Content);
    const auto start = std::chrono::steady_clock::now();
    const auto result = cmtest::RunReader<vtkOFFReader>(path);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
    EXPECT_EQ(result.LastError, path + c.Expected);
    EXPECT_EQ(result.ErrorCode, c.Code);
    ASSERT_EQ(result.ErrorEvents.size(), 1u);
    EXPECT_NE(result.ErrorEvents[0].find(path + c.Expected), std::string::npos) << result.ErrorEvents[0];
    ASSERT_NE(result.Poly(), nullptr);
    EXPECT_EQ(result.Poly()->GetNumberOfPoints(), 0);
    EXPECT_EQ(result.Poly()->GetNumberOfCells(), 0);
  }
}

TEST(OFFReader, MissingFileDirectoryAndNoFileName)
{
  cmtest::TempDir dir;
  const std::string missing = dir.File("nope.off");
  auto result = cmtest::RunReader<vtkOFFReader>(missing);
  EXPECT_EQ(result.LastError, "cannot read '" + missing + "': file not found");
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::FileNotFoundError);
  EXPECT_EQ(result.Poly()->GetNumberOfPoints(), 0);

  const std::string folder = dir.File("folder.off");
  std::filesystem::create_directory(folder);
  result = cmtest::RunReader<vtkOFFReader>(folder);
  EXPECT_EQ(result.LastError, "cannot read '" + folder + "': it is a directory, not a file");
  EXPECT_NE(result.ErrorCode, vtkErrorCode::NoError);

  result = cmtest::RunReader<vtkOFFReader>("");
  EXPECT_EQ(result.LastError, "no file name given (call SetFileName)");
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::NoFileNameError);
}

TEST(OFFReader, RecoversAfterAFailure)
{
  cmtest::TempDir dir;
  vtkNew<vtkOFFReader> reader;
  auto bad = cmtest::RunReader(reader.Get(), dir.Write("bad.off", ThreeVertices + "3 0 1 9\n"));
  EXPECT_NE(bad.ErrorCode, vtkErrorCode::NoError);
  auto good = cmtest::RunReader(reader.Get(), dir.Write("good.off", CubeOFF));
  EXPECT_EQ(good.ErrorCode, vtkErrorCode::NoError);
  EXPECT_EQ(good.LastError, "");
  EXPECT_EQ(good.Poly()->GetNumberOfPoints(), 8);
  EXPECT_EQ(good.Poly()->GetNumberOfPolys(), 6);
  // And back to a failure: the output is emptied, not left with the cube.
  bad = cmtest::RunReader(reader.Get(), dir.Write("bad2.off", "OFF\n3 1 0\n0 0 0\n# padding padding padding\n"));
  EXPECT_EQ(bad.LastError, dir.File("bad2.off") + " line 5: unexpected end of file: expected 3 vertices, found 1");
  EXPECT_EQ(bad.Poly()->GetNumberOfPoints(), 0);
}
