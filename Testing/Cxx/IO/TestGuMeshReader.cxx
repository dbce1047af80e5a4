// vtkGuMeshReader: id mapping (arbitrary vertex ids to 0-based points in file order), attributes, ignored
// records, and every malformed kind with its exact line-numbered message and an empty output.
#include "IOTestUtilities.h"

#include "MeshValidation.h"
#include "cmMeshConversion.h"
#include "vtkGuMeshReader.h"

#include <vtkCellData.h>
#include <vtkErrorCode.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

namespace
{

std::vector<vtkIdType> Face(vtkPolyData* poly, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  poly->GetCellPoints(cell, ids);
  return std::vector<vtkIdType>(ids->begin(), ids->end());
}

// A tetrahedron with non-contiguous vertex ids, attributes and the records that are ignored.
const char* const TetraM = "# Gu .m sample: a tetrahedron\n"
                           "Vertex 10 0 0 0 {uv=(0 0)}\n"
                           "Vertex 20 1 0 0\n"
                           "Vertex 5 0 1 0 {normal=(0 0 1) rgb=(1 0 0)}\n"
                           "Vertex 7 0 0 1.25\n"
                           "\n"
                           "Face 1 10 20 7\n"
                           "Face 2 20 5 7 {rgb=(1 1 1)}\n"
                           "Face 3 5 10 7\n"
                           "Face 4 10 5 20\n"
                           "Edge 10 20 {sharp}\n"
                           "Corner 1 10 {uv=(0 0)}\n";

const std::string ThreeVertices = "Vertex 1 0 0 0\nVertex 2 1 0 0\nVertex 3 0 1 0\n";

} // namespace

TEST(GuMeshReader, MapsVertexIdsToPointsInFileOrder)
{
  cmtest::TempDir dir;
  const auto result = cmtest::RunReader<vtkGuMeshReader>(dir.Write("tetra.m", TetraM));
  ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  EXPECT_EQ(result.LastError, "");
  vtkPolyData* tetra = result.Poly();
  ASSERT_EQ(tetra->GetNumberOfPoints(), 4);
  ASSERT_EQ(tetra->GetNumberOfPolys(), 4);
  double p[3];
  tetra->GetPoint(1, p);
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_EQ(p[2], 0.0);
  tetra->GetPoint(3, p);
  EXPECT_EQ(p[2], 1.25);
  // ids 10, 20, 5, 7 are points 0, 1, 2, 3.
  EXPECT_EQ(Face(tetra, 0), (std::vector<vtkIdType>{ 0, 1, 3 }));
  EXPECT_EQ(Face(tetra, 1), (std::vector<vtkIdType>{ 1, 2, 3 }));
  EXPECT_EQ(Face(tetra, 2), (std::vector<vtkIdType>{ 2, 0, 3 }));
  EXPECT_EQ(Face(tetra, 3), (std::vector<vtkIdType>{ 0, 2, 1 }));

  auto* vertexIds = vtkIdTypeArray::SafeDownCast(tetra->GetPointData()->GetArray("GuVertexId"));
  ASSERT_NE(vertexIds, nullptr);
  EXPECT_EQ(vertexIds->GetValue(0), 10);
  EXPECT_EQ(vertexIds->GetValue(2), 5);
  EXPECT_EQ(vertexIds->GetValue(3), 7);
  auto* faceIds = vtkIdTypeArray::SafeDownCast(tetra->GetCellData()->GetArray("GuFaceId"));
  ASSERT_NE(faceIds, nullptr);
  EXPECT_EQ(faceIds->GetValue(3), 4);

  // Closed, consistently oriented, genus 0.
  cm::SurfaceMesh mesh;
  std::string error;
  ASSERT_TRUE(cm::FromPolyData(tetra, mesh, error)) << error;
  const cm::ValidationReport report = cm::ValidateSurface(mesh);
  EXPECT_TRUE(report.Problems.empty()) << report.ErrorMessage();
  EXPECT_EQ(report.Summary.Genus(), 0);
  EXPECT_EQ(report.Summary.Edges, 6);
}

TEST(GuMeshReader, AcceptsLowerCaseKeywordsCRLFAttachedAttributesFacesBeforeVerticesAndPolygons)
{
  cmtest::TempDir dir;
  const std::string text = "face 9 4 3 2 1\r\n"
                           "vertex 1 0 0 0{uv=(0 0)}\r\n"
                           "VERTEX 2 1 0 0\r\n"
                           "Vertex 3 1 1 0 # comment\r\n"
                           "Vertex 4 0 1 -2e-3\r\n";
  const auto result = cmtest::RunReader<vtkGuMeshReader>(dir.Write("quad.m", text));
  ASSERT_EQ(result.ErrorCode, vtkErrorCode::NoError) << result.LastError;
  vtkPolyData* quad = result.Poly();
  ASSERT_EQ(quad->GetNumberOfPoints(), 4);
  ASSERT_EQ(quad->GetNumberOfPolys(), 1);
  EXPECT_EQ(Face(quad, 0), (std::vector<vtkIdType>{ 3, 2, 1, 0 }));
  double p[3];
  quad->GetPoint(3, p);
  EXPECT_EQ(p[2], -2e-3);
}

namespace
{

struct MalformedCase
{
  const char* Name;
  std::string Content;
  std::string Expected; // the message after the file's path
};

std::vector<MalformedCase> MalformedCases()
{
  return {
    { "empty", "", ": the file is empty (expected Vertex and Face records)" },
    { "only_comments", "# nothing\n\n", ": no Vertex records found (is this a .m mesh file?)" },
    { "only_faces_and_edges", "Edge 1 2\nCorner 1 1\n", ": no Vertex records found (is this a .m mesh file?)" },
    { "unknown_record", "Vertex 1 0 0 0\nVertx 2 1 0 0\n",
      " line 2: unknown record 'Vertx' (expected Vertex, Face, Edge or Corner)" },
    { "off_file_given_as_m", "OFF\n3 1 0\n", " line 1: unknown record 'OFF' (expected Vertex, Face, Edge or Corner)" },
    { "vertex_without_id", "Vertex\n", " line 1: Vertex record without an id" },
    { "too_few_coordinates", "Vertex 1 0 0 0\nVertex 2 1 0\n", " line 2: vertex 2: expected 3 coordinates, found 2" },
    { "truncated_mid_vertex", ThreeVertices + "Vertex 4 0.5 0.", " line 4: vertex 4: expected 3 coordinates, found 2" },
    { "extra_token", "Vertex 1 0 0 0 5\n",
      " line 1: vertex 1: unexpected '5' after the 3 coordinates (attributes belong in braces {...})" },
    { "non_numeric_coordinate", "Vertex 1 0 abc 0\n", " line 1: coordinate 'abc' of vertex 1 is not a number" },
    { "non_integer_vertex_id", "Vertex one 0 0 0\n", " line 1: vertex id 'one' is not an integer" },
    { "negative_vertex_id", "Vertex -4 0 0 0\n", " line 1: negative vertex id -4" },
    { "duplicate_vertex_id", "Vertex 1 0 0 0\nVertex 2 1 0 0\n# c\nVertex 1 0 1 0\n",
      " line 4: duplicate vertex id 1 (first defined on line 1)" },
    { "face_without_id", ThreeVertices + "Face\n", " line 4: Face record without an id" },
    { "face_with_two_vertices", ThreeVertices + "Face 1 1 2\n", " line 4: face 1 has 2 vertices (a face needs at least 3)" },
    { "face_with_one_vertex", ThreeVertices + "Face 1 1\n", " line 4: face 1 has 1 vertex (a face needs at least 3)" },
    { "non_integer_face_id", ThreeVertices + "Face f 1 2 3\n", " line 4: face id 'f' is not an integer" },
    { "non_integer_face_vertex", ThreeVertices + "Face 1 1 2 x\n", " line 4: vertex id 'x' is not an integer" },
    { "unknown_vertex_id", ThreeVertices + "Face 1 1 2 3\nFace 2 1 3 9\n",
      " line 5: face 2 refers to unknown vertex id 9" },
  };
}

} // namespace

TEST(GuMeshReader, EachMalformedFileGivesItsLineNumberedMessageAndAnEmptyOutput)
{
  cmtest::TempDir dir;
  for (const MalformedCase& c : MalformedCases())
  {
    SCOPED_TRACE(c.Name);
    const std::string path = dir.Write(std::string(c.Name) + ".m", c.Content);
    const auto result = cmtest::RunReader<vtkGuMeshReader>(path);
    EXPECT_EQ(result.LastError, path + c.Expected);
    EXPECT_NE(result.ErrorCode, vtkErrorCode::NoError);
    ASSERT_EQ(result.ErrorEvents.size(), 1u);
    EXPECT_NE(result.ErrorEvents[0].find(path + c.Expected), std::string::npos) << result.ErrorEvents[0];
    ASSERT_NE(result.Poly(), nullptr);
    EXPECT_EQ(result.Poly()->GetNumberOfPoints(), 0);
    EXPECT_EQ(result.Poly()->GetNumberOfCells(), 0);
  }
}

TEST(GuMeshReader, MissingFileAndRecovery)
{
  cmtest::TempDir dir;
  vtkNew<vtkGuMeshReader> reader;
  const std::string missing = dir.File("nope.m");
  auto result = cmtest::RunReader(reader.Get(), missing);
  EXPECT_EQ(result.LastError, "cannot read '" + missing + "': file not found");
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::FileNotFoundError);

  result = cmtest::RunReader(reader.Get(), dir.Write("tetra.m", TetraM));
  EXPECT_EQ(result.ErrorCode, vtkErrorCode::NoError);
  EXPECT_EQ(result.LastError, "");
  EXPECT_EQ(result.Poly()->GetNumberOfPolys(), 4);
}
